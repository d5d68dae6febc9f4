// The board's calibration workflow (firmware/app/calibration_control.hpp) over the register
// model and a RAM flash region: the gyro bias at rest and the six-position session against the
// simulator's known errors, the record saved and loaded at the next boot, and every way a stored
// record must be refused (none, corrupt, another sensor, other ranges, a save cut by power loss).
// Float and fixed-point builds alike.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "drivers/mpu6050/sim/model.hpp"
#include "firmware/app/application.hpp"
#include "firmware/app/filter_bank.hpp"
#include "hal/host/fault_bus.hpp"
#include "hal/host/sim_clock.hpp"
#include "hal/ram_flash.hpp"
#include "host_sim/lib/calibration_solve.hpp"
#include "host_sim/lib/generate.hpp"
#include "host_sim/lib/sample_stream.hpp"

#include "string_io.hpp"

namespace {

using hal::host::SimClock;
using mpu6050::sim::Model;

using firmware_test::StringSink;
using firmware_test::StringSource;

using Flash = hal::RamFlash<1024>;
using Bus = hal::host::FaultBus<Model>;

template <class T> struct Board {
    using Filters = app::FilterBank<T>;
    using App =
        app::Application<Bus, SimClock, StringSink, Filters, mpu6050::CalibrationModel<T>, Flash>;
    SimClock clock;
    Model model;
    Bus bus{model};
    StringSink uart;
    App application;

    Board(Flash& flash, const app::AppSettings& settings, const mpu6050::sim::ModelOptions& o)
        : model{clock, o}, application{bus, clock, uart, settings,
                                       Filters::coefficients(settings.filters)} {
        application.attach_storage(flash);
    }
    void command(const std::string& line) {
        StringSource rx{line + "\n"};
        application.poll_commands(rx);
    }
    void steps(std::size_t n) {
        for (std::size_t i = 0; i < n; ++i) {
            clock.advance_us(application.period_us());
            (void)application.step();
        }
    }
    [[nodiscard]] bool said(const std::string& text) const {
        return uart.bytes.find(text) != std::string::npos;
    }
};

app::AppSettings text_settings(mpu6050::AccelRange accel = mpu6050::AccelRange::G4,
                               mpu6050::GyroRange gyro = mpu6050::GyroRange::Dps500) {
    app::AppSettings s;
    s.mode = protocol::OutputMode::Text;
    s.sensor.accel_range = accel;
    s.sensor.gyro_range = gyro;
    s.baud = 0xFFFFFFFFU;
    s.divider = 1000; // replies, not samples, are what these tests read
    s.sensor.accept = mpu6050::AcceptSet::all_known();
    return s;
}

mpu6050::sim::ModelOptions chip(std::uint8_t who_am_i = 0x68) {
    mpu6050::sim::ModelOptions o;
    o.who_am_i = who_am_i;
    o.stream_accel = mpu6050::AccelRange::G4;
    o.stream_gyro = mpu6050::GyroRange::Dps500;
    return o;
}

/// Still, +z up, a gyro bias of (600, -7, 147) LSB at +-500 dps (9.16, -0.11, 2.24 deg/s).
std::vector<mpu6050::sim::ModelSample> still(std::size_t n) {
    std::vector<mpu6050::sim::ModelSample> s;
    for (std::size_t i = 0; i < n; ++i) {
        const auto j = static_cast<std::int16_t>(static_cast<int>(i % 5) - 2);
        s.push_back({j, static_cast<std::int16_t>(-j), static_cast<std::int16_t>(8192 + j), 0,
                     static_cast<std::int16_t>(600 + j), -7, 147});
    }
    return s;
}

double dps(std::int32_t q24) {
    return q24 / 16777216.0 * 180.0 / 3.14159265358979323846;
}

template <class T> class CalibrationOnTheBoard : public ::testing::Test {};
using Scalars = ::testing::Types<float, fusion::fixed::Q24>;
TYPED_TEST_SUITE(CalibrationOnTheBoard, Scalars);

TYPED_TEST(CalibrationOnTheBoard, GyroBiasAtRestIsMeasuredSavedAndLoadedAtTheNextBoot) {
    Flash flash;
    {
        Board<TypeParam> b{flash, text_settings(), chip()};
        b.model.serve(still(3000));
        ASSERT_TRUE(b.application.bring_up().ok());
        EXPECT_TRUE(b.said("calibration not applied: no record")) << b.uart.bytes;
        b.command("cal 400");
        ASSERT_TRUE(b.said("ok: gyro bias mdps 9160 -107 2244")) << b.uart.bytes;
        const auto& v = b.application.calibration().values();
        EXPECT_NEAR(dps(v.gyro_offset[0]), 600.0 / 65.5, 1e-4); // PS 6.1: 65.5 LSB per deg/s
        EXPECT_NEAR(dps(v.gyro_offset[2]), 147.0 / 65.5, 1e-4);
        EXPECT_EQ(b.application.calibration().source(), app::CalibrationSource::Measured);
        b.command("cal save");
        EXPECT_TRUE(b.said("ok: calibration saved")) << b.uart.bytes;
        EXPECT_EQ(flash.erases(), 1U);
    }
    Board<TypeParam> next{flash, text_settings(), chip()};
    next.model.serve(still(3000));
    ASSERT_TRUE(next.application.bring_up().ok());
    EXPECT_TRUE(next.said("calibration loaded from flash")) << next.uart.bytes;
    EXPECT_EQ(next.application.calibration().source(), app::CalibrationSource::Flash);
    EXPECT_NEAR(dps(next.application.calibration().values().gyro_offset[0]), 600.0 / 65.5, 1e-4);
    EXPECT_EQ(flash.erases(), 1U) << "loading never writes";
    next.command("cal show");
    EXPECT_TRUE(next.said("cal: in use flash, sensor 0x68, +-500 dps, +-4 g")) << next.uart.bytes;
    EXPECT_TRUE(next.said("cal: gyro offset mdps 9160 -107 2244")) << next.uart.bytes;
}

TYPED_TEST(CalibrationOnTheBoard, TheCalibrationIsAppliedBeforeTheFilter) {
    // With the bias removed the still sensor's heading stays put; without it, it turns at
    // 9.16 deg/s about z.
    const auto heading_after = [](bool calibrate) {
        Flash flash;
        Board<TypeParam> b{flash, text_settings(), chip()};
        b.model.serve(still(4000));
        EXPECT_TRUE(b.application.bring_up().ok());
        if (calibrate) {
            b.command("cal 400");
        }
        b.steps(1000); // 5 s
        const auto q = b.application.filters().output(0, 0, 0).quat_q30;
        const double w = q[0] / 1073741824.0; // Q30
        const double z = q[3] / 1073741824.0;
        return std::abs(2.0 * std::atan2(z, w) * 180.0 / 3.14159265358979323846);
    };
    // (The robust filter learns some of the bias at rest by itself: 7.2 deg instead of 11.2.)
    EXPECT_GT(heading_after(false), 5.0);
    EXPECT_LT(heading_after(true), 0.1);
}

TYPED_TEST(CalibrationOnTheBoard, RefusesARecordOfAnotherSensorOrOtherRanges) {
    Flash flash;
    {
        Board<TypeParam> b{flash, text_settings(), chip(0x68)};
        b.model.serve(still(3000));
        ASSERT_TRUE(b.application.bring_up().ok());
        b.command("cal");
        b.command("cal save");
        ASSERT_TRUE(b.said("ok: calibration saved"));
    }
    Board<TypeParam> clone{flash, text_settings(), chip(0x70)};
    clone.model.serve(still(3000));
    ASSERT_TRUE(clone.application.bring_up().ok());
    EXPECT_TRUE(clone.said("calibration not applied: record of another sensor"))
        << clone.uart.bytes;
    EXPECT_EQ(clone.application.calibration().source(), app::CalibrationSource::None);

    Board<TypeParam> ranges{flash, text_settings(mpu6050::AccelRange::G8), chip(0x68)};
    ranges.model.serve(still(3000));
    ASSERT_TRUE(ranges.application.bring_up().ok());
    EXPECT_TRUE(ranges.said("calibration not applied: record measured at other full-scale ranges"))
        << ranges.uart.bytes;
}

TYPED_TEST(CalibrationOnTheBoard, RefusesACorruptRecordAndEraseLeavesNone) {
    struct Corruptible : Flash {
        void flip(std::size_t i) { cells_[i] ^= 0x10U; }
    } flash;
    {
        Board<TypeParam> b{flash, text_settings(), chip()};
        b.model.serve(still(3000));
        ASSERT_TRUE(b.application.bring_up().ok());
        b.command("cal");
        b.command("cal save");
    }
    flash.flip(40); // a value byte
    Board<TypeParam> b{flash, text_settings(), chip()};
    b.model.serve(still(3000));
    ASSERT_TRUE(b.application.bring_up().ok());
    EXPECT_TRUE(b.said("calibration not applied: record CRC mismatch")) << b.uart.bytes;
    b.command("cal erase");
    EXPECT_TRUE(b.said("ok: calibration erased, none in use"));
    EXPECT_EQ(app::load_record(flash).error(), app::RecordError::Empty);
}

TYPED_TEST(CalibrationOnTheBoard, RefusesACalibrationWhileMoving) {
    Flash flash;
    Board<TypeParam> b{flash, text_settings(), chip()};
    auto s = still(3000);
    for (std::size_t i = 0; i < s.size(); ++i) {
        s[i].gz = static_cast<std::int16_t>(i * 3);
    }
    b.model.serve(s);
    ASSERT_TRUE(b.application.bring_up().ok());
    b.command("cal");
    EXPECT_TRUE(b.said("error: calibration refused: ")) << b.uart.bytes;
    EXPECT_EQ(b.application.calibration().source(), app::CalibrationSource::None);
    EXPECT_EQ(b.application.counters().command_errors, 1U);
}

/// A six-position capture of the realistic sensor (gen --scenario six-position --sensor-seed).
struct SixCapture {
    imu_sim::ModelStream stream;
    double rate_hz = 0;
    double offset_g[3] = {};
    double scale[3] = {};
};

SixCapture six_capture(std::uint64_t seed) {
    imu_sim::ScenarioOptions o;
    o.name = "six-position";
    o.duration_s = 60.0;
    o.seed = seed;
    o.rest_s = 10.0;
    imu_sim::SensorModelConfig sensor;
    sensor.seed = 100 + seed;
    std::string error;
    auto g = imu_sim::Generator::create(o, sensor, error);
    EXPECT_TRUE(g) << error;
    SixCapture out;
    imu_sim::SampleFile file = g->header();
    imu_sim::SampleRow row{};
    while (g->next(row)) {
        file.rows.push_back(row);
    }
    out.stream = imu_sim::to_model_stream(file);
    out.rate_hz = file.sample_rate_hz;
    const auto b = g->model().accel_offset_g();
    out.offset_g[0] = b.x;
    out.offset_g[1] = b.y;
    out.offset_g[2] = b.z;
    for (int i = 0; i < 3; ++i) {
        out.scale[i] = g->model().accel_matrix()[i][i];
    }
    return out;
}

TYPED_TEST(CalibrationOnTheBoard, SixPositionFindsTheSimulatorsOffsetsAndScales) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        const SixCapture cap = six_capture(seed);
        Flash flash;
        app::AppSettings settings = text_settings(cap.stream.accel_range, cap.stream.gyro_range);
        settings.sensor.sample_rate_hz = static_cast<std::uint16_t>(cap.rate_hz);
        Board<TypeParam> b{flash, settings, imu_sim::model_options_for(cap.stream)};
        b.model.serve(cap.stream.samples, cap.stream.times_us);
        ASSERT_TRUE(b.application.bring_up().ok());
        b.command("cal six");
        EXPECT_TRUE(
            b.said("six-position: hold each face still for 2 s; missing: +X -X +Y -Y +Z -Z"))
            << b.uart.bytes;
        b.steps(cap.stream.samples.size());
        ASSERT_TRUE(b.said("captured; missing: none")) << "seed " << seed << b.uart.bytes;
        EXPECT_FALSE(b.application.calibration().six_running());
        const auto& v = b.application.calibration().values();
        for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(v.accel_offset[i] / 16777216.0, cap.offset_g[i], 2e-3)
                << "seed " << seed << " axis " << i;
            // gain = 1 / scale: the product is 1 within 0.2 %.
            EXPECT_NEAR(v.accel_gain[i][i] / 16777216.0 * cap.scale[i], 1.0, 2e-3)
                << "seed " << seed << " axis " << i;
        }
    }
}

TYPED_TEST(CalibrationOnTheBoard, TakesAHostCalibrationLineByLineAndKeepsIt) {
    // imu-sim calibrate's six-position solution (cross-axis terms and gyro gain included) for
    // the simulator's sensor 42, sent as its --commands lines, then saved and loaded again.
    imu_sim::ScenarioOptions o;
    o.name = "six-position";
    o.duration_s = 95.0;
    o.seed = 1;
    o.rest_s = 10.0;
    imu_sim::SensorModelConfig sensor;
    sensor.seed = 42;
    std::string error;
    auto g = imu_sim::Generator::create(o, sensor, error);
    ASSERT_TRUE(g) << error;
    imu_sim::SampleFile file = g->header();
    imu_sim::SampleRow row{};
    while (g->next(row)) {
        file.rows.push_back(row);
    }
    namespace cal = imu_sim::calibration;
    const cal::Capture capture = cal::capture_from_samples(file);
    const auto poses = cal::detect_poses(capture);
    cal::Solution solution = cal::solve(poses, cal::Method::SixPosition);
    cal::solve_gyro_gain(capture, poses, solution);
    ASSERT_TRUE(solution.ok && solution.gyro_gain_fitted);
    const mpu6050::CalibrationQ24 want = solution.to_board();

    Flash flash;
    {
        Board<TypeParam> b{flash, text_settings(), chip()};
        b.model.serve(still(3000));
        ASSERT_TRUE(b.application.bring_up().ok());
        std::string lines = cal::board_commands(want);
        std::size_t at = 0;
        int sent = 0;
        while (at < lines.size()) {
            const std::size_t end = lines.find('\n', at);
            b.command(lines.substr(at, end - at));
            at = end + 1;
            ++sent;
        }
        EXPECT_EQ(sent, 24);
        EXPECT_EQ(b.application.counters().command_errors, 0U) << b.uart.bytes;
        EXPECT_EQ(b.application.calibration().source(), app::CalibrationSource::Set);
        b.command("cal save");
        ASSERT_TRUE(b.said("ok: calibration saved"));
    }
    Board<TypeParam> next{flash, text_settings(), chip()};
    next.model.serve(still(3000));
    ASSERT_TRUE(next.application.bring_up().ok());
    const auto& got = next.application.calibration().values();
    std::size_t differing = 0;
    app::detail::for_each_value(got, [&](std::size_t k, const std::int32_t& v) {
        app::detail::for_each_value(want, [&](std::size_t j, const std::int32_t& w) {
            differing += (k == j && v != w) ? 1U : 0U;
        });
    });
    EXPECT_EQ(differing, 0U) << "the board holds the host's values to the bit";
    EXPECT_NE(got.gyro_gain[1][1], mpu6050::CalibrationQ24::kOne) << "a gyro gain came across";
}

TYPED_TEST(CalibrationOnTheBoard, SixPositionSaysWhichFacesAreMissingAndCanBeStopped) {
    Flash flash;
    Board<TypeParam> b{flash, text_settings(), chip()};
    b.model.serve(still(3000));
    ASSERT_TRUE(b.application.bring_up().ok());
    b.command("cal six");
    b.steps(1000);
    EXPECT_TRUE(b.said("six-position: +Z captured; missing: +X -X +Y -Y -Z")) << b.uart.bytes;
    EXPECT_TRUE(b.application.calibration().six_running());
    b.command("cal stop");
    EXPECT_TRUE(b.said("ok: six-position stopped, calibration unchanged"));
    EXPECT_FALSE(b.application.calibration().six_running());
    b.command("cal stop");
    EXPECT_TRUE(b.said("error: no six-position session running"));
}

/// Six faces at +-4 g (8192 LSB per g), each held 2.5 s after 0.5 s of turning, with the
/// offsets `o` (LSB) and scales `k` of a known sensor; then +z up again.
std::vector<mpu6050::sim::ModelSample> six_faces(const int (&o)[3], const double (&k)[3]) {
    std::vector<mpu6050::sim::ModelSample> s;
    for (int face = 0; face < 7; ++face) {
        const int axis = face == 6 ? 2 : face / 2;
        const int sign = face == 6 || face % 2 == 0 ? 1 : -1;
        for (int n = 0; n < 600; ++n) {
            std::int16_t a[3];
            for (int i = 0; i < 3; ++i) {
                const double g = i == axis ? sign * 8192.0 * k[i] : 0.0;
                a[i] = static_cast<std::int16_t>(std::lround(g + o[i] + (n % 3) - 1));
            }
            const auto turning = static_cast<std::int16_t>(n < 100 ? 3000 : (n % 2));
            s.push_back({a[0], a[1], a[2], 0, turning, static_cast<std::int16_t>(-turning / 2), 0});
        }
    }
    return s;
}

TYPED_TEST(CalibrationOnTheBoard, ChipMovesTheOffsetsIntoTheFamilysRegisters) {
    const int o[3] = {100, -200, 300}; // 12.2, -24.4, 36.6 mg
    const double k[3] = {1.01, 0.99, 1.02};
    for (const std::uint8_t who : {std::uint8_t{0x68}, std::uint8_t{0x70}}) {
        Flash flash;
        Board<TypeParam> b{flash, text_settings(), chip(who)};
        b.model.serve(six_faces(o, k));
        ASSERT_TRUE(b.application.bring_up().ok());
        b.command("cal six");
        b.steps(6 * 600);
        ASSERT_TRUE(b.said("captured; missing: none")) << b.uart.bytes;
        const auto& v = b.application.calibration().values();
        for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(v.accel_offset[i] / 16777216.0, o[i] / 8192.0, 2e-4) << i;
            EXPECT_NEAR(v.accel_gain[i][i] / 16777216.0, 1.0 / k[i], 1e-4) << i;
        }
        b.command("cal chip");
        ASSERT_TRUE(b.said("ok: offsets in the sensor's registers, gains in the calibration"))
            << b.uart.bytes;
        EXPECT_EQ(b.application.calibration().values().accel_offset[2], 0);
        // The family's registers moved by -offset in +-16 g LSB (2048 per g, bit 0 kept); the
        // other family's addresses untouched.
        const std::uint8_t base = who == 0x68 ? 0x06 : 0x77;
        const std::uint8_t step = who == 0x68 ? 2 : 3;
        const std::uint8_t other = who == 0x68 ? 0x77 : 0x06;
        const std::int16_t factory[3] = {0x1001, 0x1101, 0x1201};
        for (int i = 0; i < 3; ++i) {
            const auto a = static_cast<std::uint8_t>(base + step * i);
            const auto trim = static_cast<std::int16_t>(
                b.model.reg(a) << 8 | b.model.reg(static_cast<std::uint8_t>(a + 1)));
            EXPECT_EQ(trim & 1, 1) << "bit 0 kept";
            EXPECT_NEAR(trim - factory[i], -o[i] / 4.0, 1.0) << "axis " << i; // 8192 -> 2048
            EXPECT_EQ(b.model.reg(static_cast<std::uint8_t>(other + step * i)), 0) << i;
        }
        // The sensor itself now reads without the offset: +z up reads k_z g and 0 across.
        b.steps(200);
        double sum[3] = {};
        for (int n = 0; n < 100; ++n) {
            b.steps(1);
            for (int i = 0; i < 3; ++i) {
                sum[i] += b.application.last_sample().raw.accel[i];
            }
        }
        // Within the registers' 0.98 mg step: 0.49 mg = 4 LSB at +-4 g, plus the noise.
        EXPECT_NEAR(sum[0] / 100, 0.0, 4.5) << "x offset removed by the chip";
        EXPECT_NEAR(sum[1] / 100, 0.0, 4.5);
        EXPECT_NEAR(sum[2] / 100, 8192.0 * k[2], 4.5);
    }
}

TYPED_TEST(CalibrationOnTheBoard, ChipWritesTheGyroOffsetRegisters) {
    Flash flash;
    Board<TypeParam> b{flash, text_settings(), chip()};
    b.model.serve(still(4000));
    ASSERT_TRUE(b.application.bring_up().ok());
    b.command("cal 400");
    b.command("cal chip");
    ASSERT_TRUE(b.said("ok: offsets in the sensor's registers")) << b.uart.bytes;
    // 600 LSB at 65.5 LSB per deg/s = 9.16 deg/s -> -300 units at 32.8 LSB per deg/s.
    const auto x = static_cast<std::int16_t>(b.model.reg(0x13) << 8 | b.model.reg(0x14));
    EXPECT_EQ(x, -300);
    double sum = 0;
    for (int n = 0; n < 100; ++n) {
        b.steps(1);
        sum += b.application.last_sample().raw.gyro[0];
    }
    EXPECT_NEAR(sum / 100, 0.0, 1.5) << "the sensor reads without its bias";
    EXPECT_EQ(b.application.calibration().values().gyro_offset[0], 0);
}

} // namespace
