// `imu-sim live` without a Pi: the real hal/linux bus and the live loop over the i2c-dev seam
// answered by the MPU-6050 register model, on a simulated clock. A recorded run must replay
// (`imu-sim replay`'s machinery) to bit-identical rows, faults included; Ctrl-C keeps the rows;
// a device that cannot be opened is named with its errno text.
#include <gtest/gtest.h>

#include <unistd.h>

#include <csignal>
#include <cstring>
#include <fstream>
#include <sstream>

#include "host_sim/lib/app_replay.hpp"
#include "host_sim/lib/estimate_csv.hpp"
#include "host_sim/lib/live.hpp"
#include "host_sim/lib/live_command.hpp"
#include "host_sim/lib/trace_format.hpp"
#include "tests/hal/linux/model_io.hpp"

namespace {

using imu_sim::EstimateRow;
using test_support::ModelIo;

/// The run's time is the model's simulated clock: a sleep moves it to the deadline.
class SimTime final : public imu_sim::LiveTime {
  public:
    explicit SimTime(hal::host::SimClock& clock) : clock_{clock} {}
    std::uint64_t now_us() override { return clock_.now_us(); }
    void sleep_until_us(std::uint64_t t_us) override { clock_.advance_to_us(t_us); }

  private:
    hal::host::SimClock& clock_;
};

/// A sensor turning about two axes, so the estimates change at every sample.
mpu6050::sim::PhysicalState turning() {
    mpu6050::sim::PhysicalState s;
    s.gyro_rad_s[0] = 0.4;
    s.gyro_rad_s[2] = -0.7;
    s.accel_g[0] = 0.05;
    s.accel_g[2] = 0.99;
    return s;
}

struct Sim {
    hal::host::SimClock clock{1'000'000}; // a monotonic clock is never at zero
    mpu6050::sim::Model model{clock};
    ModelIo io{model, clock};
    SimTime time{clock};
    Sim() { model.set_physical(turning()); }
};

bool same_bits(const EstimateRow& a, const EstimateRow& b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

/// The live run's recording, through the text format and back, replayed as `imu-sim replay`.
imu_sim::AppReplayResult replay_recording(const imu_sim::LiveRun& run, const std::string& filter,
                                          protocol::OutputMode mode) {
    const auto parsed = imu_sim::parse_trace(imu_sim::format_trace(run.trace), "live.trace");
    EXPECT_TRUE(parsed.trace) << parsed.error;
    imu_sim::AppReplayOptions options;
    options.filter = filter;
    options.mode = mode;
    return imu_sim::replay_through_app(*parsed.trace, "live.trace", options);
}

void expect_identical(const std::vector<EstimateRow>& live,
                      const std::vector<EstimateRow>& replay) {
    ASSERT_EQ(live.size(), replay.size());
    for (std::size_t i = 0; i < live.size(); ++i) {
        ASSERT_TRUE(same_bits(live[i], replay[i]))
            << "row " << i << ": live t=" << live[i].t_s << " replay t=" << replay[i].t_s;
    }
}

class LiveReplay : public ::testing::TestWithParam<const char*> {};

TEST_P(LiveReplay, RecordingReplaysToBitIdenticalRowsWithFaults) {
    Sim sim;
    // Faults after the bring-up: a NACK as the Pi reports it, a timeout, a lost arbitration.
    sim.io.fail_at(60, EREMOTEIO);
    sim.io.fail_at(75, ETIMEDOUT);
    sim.io.fail_at(90, EAGAIN);
    imu_sim::LiveOptions options;
    options.filter = GetParam();
    options.max_samples = 300;
    const imu_sim::LiveRun run = imu_sim::run_live(sim.io, sim.time, options);
    ASSERT_TRUE(run.error.empty()) << run.error;
    EXPECT_EQ(run.rows.size(), 300U);
    EXPECT_EQ(run.stop_reason, "--samples reached");
    EXPECT_EQ(run.counters.read_errors, 3U);
    const auto replayed = replay_recording(run, GetParam(), options.mode);
    ASSERT_TRUE(replayed.error.empty()) << replayed.error;
    EXPECT_EQ(replayed.records, run.trace.records.size());
    expect_identical(run.rows, replayed.rows);
    EXPECT_EQ(replayed.uart, run.uart);
}

INSTANTIATE_TEST_SUITE_P(EveryFilter, LiveReplay,
                         ::testing::Values("robust", "classic", "robust-fixed", "classic-fixed"));

TEST(LiveCalibration, IsAppliedAndTheRawRecordingReplaysWithItToTheSameRows) {
    mpu6050::SensorCalibration c;
    c.accel_offset_g[0] = 0.02f; // 20 mg: about 1.1 degrees of tilt
    c.gyro_offset_rad_s[2] = 0.01f;
    c.accel_gain[1][1] = 1.01f;
    imu_sim::LiveOptions options;
    options.max_samples = 300;
    Sim plain_sim;
    const imu_sim::LiveRun plain = imu_sim::run_live(plain_sim.io, plain_sim.time, options);
    options.calibration = c;
    Sim sim;
    const imu_sim::LiveRun run = imu_sim::run_live(sim.io, sim.time, options);
    ASSERT_TRUE(run.error.empty()) << run.error;
    ASSERT_EQ(run.rows.size(), plain.rows.size());
    EXPECT_NE(run.rows.back().qy, plain.rows.back().qy) << "the calibration changes the estimate";
    EXPECT_EQ(run.trace.records.size(), plain.trace.records.size()) << "the recording stays raw";
    const auto parsed = imu_sim::parse_trace(imu_sim::format_trace(run.trace), "live.trace");
    ASSERT_TRUE(parsed.trace) << parsed.error;
    imu_sim::AppReplayOptions replay;
    replay.calibration = c;
    const auto replayed = imu_sim::replay_through_app(*parsed.trace, "live.trace", replay);
    ASSERT_TRUE(replayed.error.empty()) << replayed.error;
    expect_identical(run.rows, replayed.rows);
}

TEST(LiveReplayText, TextProtocolReplaysIdenticallyToo) {
    Sim sim;
    imu_sim::LiveOptions options;
    options.mode = protocol::OutputMode::Text;
    options.max_samples = 100;
    const imu_sim::LiveRun run = imu_sim::run_live(sim.io, sim.time, options);
    ASSERT_TRUE(run.error.empty()) << run.error;
    const auto replayed = replay_recording(run, "robust", options.mode);
    ASSERT_TRUE(replayed.error.empty()) << replayed.error;
    expect_identical(run.rows, replayed.rows);
}

TEST(LivePacing, ReadsOncePerPeriodOnTheClock) {
    Sim sim;
    imu_sim::LiveOptions options;
    options.rate_hz = 100;
    options.max_seconds = 2.0;
    const imu_sim::LiveRun run = imu_sim::run_live(sim.io, sim.time, options);
    ASSERT_TRUE(run.error.empty()) << run.error;
    EXPECT_EQ(run.stop_reason, "--duration reached");
    EXPECT_EQ(run.period_us, 10'000U);
    // Sample reads are the 14-byte bursts from ACCEL_XOUT_H (0x3B), one per deadline.
    std::vector<std::uint64_t> reads;
    for (const auto& r : run.trace.records) {
        if (r.tx == std::vector<std::uint8_t>{0x3B} && r.rx.size() == 14) {
            reads.push_back(r.t_us);
        }
    }
    ASSERT_GT(reads.size(), 150U);
    // Each period starts at its deadline; a burst comes later by the transfers before it in the
    // same period (a register re-check every few reads: 95 us at 400 kHz), never drifting.
    for (std::size_t i = 1; i < reads.size(); ++i) {
        EXPECT_NEAR(static_cast<double>(reads[i] - reads[i - 1]), 10'000.0, 500.0) << "read " << i;
    }
    EXPECT_NEAR(static_cast<double>(reads.back() - reads[1]),
                10'000.0 * static_cast<double>(reads.size() - 2), 500.0);
    EXPECT_EQ(run.counters.missed, 0U);
}

TEST(LiveAddress, A0x69RecordingReplaysAtItsAddress) {
    hal::host::SimClock clock{1'000'000};
    mpu6050::sim::ModelOptions model_options;
    model_options.address = 0x69;
    mpu6050::sim::Model model{clock, model_options};
    model.set_physical(turning());
    ModelIo io{model, clock};
    SimTime time{clock};
    imu_sim::LiveOptions options;
    options.address = 0x69;
    options.max_samples = 50;
    const imu_sim::LiveRun run = imu_sim::run_live(io, time, options);
    ASSERT_TRUE(run.error.empty()) << run.error;
    EXPECT_EQ(run.trace.meta("address"), std::optional<std::string>{"0x69"});
    const auto replayed = replay_recording(run, "robust", options.mode);
    ASSERT_TRUE(replayed.error.empty()) << replayed.error;
    expect_identical(run.rows, replayed.rows);
}

TEST(LiveFaults, AbsentSensorFailsTheBringUpAndKeepsTheRecording) {
    Sim sim;
    sim.model.set_present(false);
    imu_sim::LiveOptions options;
    options.max_samples = 10;
    const imu_sim::LiveRun run = imu_sim::run_live(sim.io, sim.time, options);
    EXPECT_NE(run.error.find("sensor bring-up failed at address 0x68"), std::string::npos)
        << run.error;
    EXPECT_EQ(run.last_errno, EREMOTEIO);
    EXPECT_FALSE(run.trace.records.empty());
    EXPECT_TRUE(run.rows.empty());
}

TEST(LiveFaults, BusyBusEndsTheRunWithUnsupportedRecoveryRecordedAndReplayed) {
    Sim sim;
    sim.io.fail_at(80, EBUSY);
    imu_sim::LiveOptions options;
    options.max_samples = 200;
    const imu_sim::LiveRun run = imu_sim::run_live(sim.io, sim.time, options);
    EXPECT_NE(run.error.find("the driver gave up"), std::string::npos) << run.error;
    ASSERT_FALSE(run.trace.records.empty());
    const auto& last = run.trace.records.back();
    EXPECT_EQ(last.op, hal::trace::Op::Recover);
    EXPECT_EQ(hal::host::to_string(last.status), "unsupported");
    // Replayed, the driver gives up at the same record: every record replayed, same rows.
    const auto replayed = replay_recording(run, "robust", options.mode);
    EXPECT_TRUE(replayed.error.empty()) << replayed.error;
    EXPECT_TRUE(replayed.health.fatal);
    expect_identical(run.rows, replayed.rows);
}

// --- the command ------------------------------------------------------------------------------

std::string read_all(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// The rows of an estimate CSV (every line after the header), as text.
/// The estimate rows of a CSV as text (t_s and the quaternion at full precision), whatever other
/// columns it has: live writes decode's `t_s,qw,qx,qy,qz,seq,flags`, replay `t_s,qw,qx,qy,qz`.
std::string rows_of(const std::string& path) {
    imu_sim::EstimateFile file;
    std::string error;
    if (!imu_sim::read_estimate_csv(path, file, error)) {
        return "unreadable: " + error;
    }
    std::string text;
    for (const auto& r : file.rows) {
        imu_sim::append_estimate_row(text, r);
        text += '\n';
    }
    return text;
}

struct CommandRig {
    Sim sim;
    imu_sim::LiveDevice device;
    std::string dir = ::testing::TempDir();
    CommandRig() {
        device.time = &sim.time;
        device.open = [this](const std::string& /*path*/, std::uint32_t /*timeout_ms*/,
                             std::string& /*error*/) {
            return std::unique_ptr<hal::linux_os::I2cDevIo>(new Forward{sim.io});
        };
    }
    /// The command owns what open() returns; the rig keeps the model's io.
    struct Forward final : hal::linux_os::I2cDevIo {
        explicit Forward(ModelIo& io) : inner{io} {}
        int rdwr(i2c_rdwr_ioctl_data& data) override { return inner.rdwr(data); }
        ModelIo& inner;
    };
};

TEST(LiveCommand, RecordedRunReplaysToTheSameCsvRows) {
    CommandRig rig;
    const std::string csv = rig.dir + "live_cmd.csv";
    const std::string trace = rig.dir + "live_cmd.trace";
    rig.sim.io.fail_at(70, ETIMEDOUT);
    ASSERT_EQ(imu_sim::live_command({"--i2c", "/dev/i2c-1", "-o", csv, "--record", trace,
                                     "--samples", "250", "--filter", "classic"},
                                    rig.device),
              0);
    const auto loaded = imu_sim::load_trace(trace);
    ASSERT_TRUE(loaded.trace) << loaded.error;
    imu_sim::AppReplayOptions options;
    options.filter = "classic";
    const auto replayed = imu_sim::replay_through_app(*loaded.trace, trace, options);
    ASSERT_TRUE(replayed.error.empty()) << replayed.error;
    const std::string replay_csv = rig.dir + "live_cmd_replay.csv";
    std::string error;
    ASSERT_TRUE(imu_sim::write_estimate_csv(replay_csv, replayed.rows, error)) << error;
    EXPECT_EQ(read_all(csv).rfind("t_s,qw,qx,qy,qz,seq,flags\n", 0), 0U); // decode's columns
    const std::string live_rows = rows_of(csv);
    EXPECT_EQ(std::count(live_rows.begin(), live_rows.end(), '\n'), 250);
    EXPECT_EQ(live_rows, rows_of(replay_csv));
}

TEST(LiveCommand, CtrlCEndsCleanlyWithEveryRowKept) {
    CommandRig rig;
    const std::string csv = rig.dir + "live_sigint.csv";
    const std::string trace = rig.dir + "live_sigint.trace";
    rig.sim.io.before = [](std::size_t index) {
        if (index == 200) {
            std::raise(SIGINT); // the command's handler sets its stop flag
        }
    };
    ::testing::internal::CaptureStdout();
    const int rc = imu_sim::live_command(
        {"--i2c", "/dev/i2c-1", "-o", csv, "--record", trace, "--duration", "100"}, rig.device);
    const std::string report = ::testing::internal::GetCapturedStdout();
    EXPECT_EQ(rc, 0);
    EXPECT_NE(report.find("stopped:           interrupted"), std::string::npos) << report;
    const std::string rows = rows_of(csv);
    const auto n = std::count(rows.begin(), rows.end(), '\n');
    EXPECT_GT(n, 100);
    EXPECT_NE(report.find("frames:            " + std::to_string(n) + "\n"), std::string::npos)
        << report;
    const auto loaded = imu_sim::load_trace(trace);
    ASSERT_TRUE(loaded.trace) << loaded.error;
    const auto replayed = imu_sim::replay_through_app(*loaded.trace, trace, {});
    ASSERT_TRUE(replayed.error.empty()) << replayed.error;
    EXPECT_EQ(replayed.rows.size(), static_cast<std::size_t>(n));
}

TEST(LiveCommand, NonexistentBusNamesThePathAndErrnoAndExitsOne) {
    ::testing::internal::CaptureStderr();
    const int rc =
        imu_sim::live_command({"--i2c", "/dev/i2c-99", "-o", ::testing::TempDir() + "never.csv"},
                              imu_sim::kernel_device());
    const std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(rc, 1);
    EXPECT_NE(err.find("/dev/i2c-99: cannot open: No such file or directory"), std::string::npos)
        << err;
    EXPECT_NE(access((::testing::TempDir() + "never.csv").c_str(), F_OK), 0);
}

TEST(LiveCommand, UsageErrorsExitTwo) {
    CommandRig rig;
    ::testing::internal::CaptureStderr();
    EXPECT_EQ(imu_sim::live_command({"-o", "x.csv"}, rig.device), 2);
    EXPECT_EQ(imu_sim::live_command({"--i2c", "/dev/i2c-1", "-o", "x.csv", "--address", "0x70"},
                                    rig.device),
              2);
    EXPECT_EQ(imu_sim::live_command({"--i2c", "/dev/i2c-1", "-o", "x.csv", "--filter", "nope"},
                                    rig.device),
              2);
    EXPECT_EQ(
        imu_sim::live_command({"--i2c", "/dev/i2c-1", "-o", "x.csv", "--rate", "0"}, rig.device),
        2);
    (void)::testing::internal::GetCapturedStderr();
}

} // namespace
