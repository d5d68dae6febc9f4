// The application loop (firmware/app/application.hpp) over the MPU-6050 register model and a
// simulated clock: what reaches the UART per sample, the missed-sample count, a failed read,
// commands, and the bring-up report. The UART bytes are decoded by the host decoder, an
// implementation independent of the encoder.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "drivers/mpu6050/sim/model.hpp"
#include "firmware/app/application.hpp"
#include "firmware/app/filter_bank.hpp"
#include "fusion/euler.hpp"
#include "hal/host/fault_bus.hpp"
#include "hal/host/sim_clock.hpp"
#include "host_sim/lib/decode_session.hpp"
#include "host_sim/lib/frame_decoder.hpp"

#include "string_io.hpp"

namespace {
using hal::host::FaultBus;
using hal::host::SimClock;
using mpu6050::sim::Model;

using firmware_test::StringSink;
using firmware_test::StringSource;

using Bus = FaultBus<Model>;
using Filters = app::FilterBank<float>;
using App = app::Application<Bus, SimClock, StringSink, Filters>;

struct Rig {
    SimClock clock;
    Model model{clock};
    Bus bus{model};
    StringSink uart;
    App application;
    explicit Rig(app::AppSettings settings = {})
        : application{bus, clock, uart, settings, Filters::coefficients(settings.filters)} {}

    /// One sample period later, then one step.
    mpu6050::Status tick(std::uint32_t periods = 1) {
        clock.advance_us(std::uint64_t{periods} * application.period_us());
        return application.step();
    }
    imu_sim::decode::DecodeRun decoded(bool text = false) const {
        return imu_sim::decode::decode_bytes(uart.bytes, text
                                                             ? imu_sim::decode::StreamMode::Text
                                                             : imu_sim::decode::StreamMode::Binary);
    }
};

/// The OR of the status flags of every sample frame in `bytes` (host decoder).
std::uint8_t all_flags(const std::string& bytes) {
    std::uint8_t flags = 0;
    imu_sim::decode::BinaryFrameDecoder decoder{
        imu_sim::decode::DecodeSinks{[&](const imu_sim::decode::DecodedSample& s) {
                                         flags = static_cast<std::uint8_t>(flags | s.flags);
                                     },
                                     nullptr}};
    decoder.feed(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    decoder.finish();
    return flags;
}

/// The sample lines of a text stream, split into their comma-separated numbers.
std::vector<std::vector<double>> text_rows(const std::string& bytes) {
    std::vector<std::vector<double>> rows;
    std::istringstream in{bytes};
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') {
            continue;
        }
        std::vector<double> row;
        std::istringstream fields{line};
        for (std::string f; std::getline(fields, f, ',');) {
            row.push_back(std::stod(f));
        }
        rows.push_back(row);
    }
    return rows;
}

/// Euler columns on: every line carries the angles of its own quaternion, in degrees with two
/// decimals, as the double fusion::to_euler gives them (test_euler.cpp checks that against
/// Eigen), for an intrinsic and an extrinsic sequence, while the estimate turns and tilts.
TEST(Application, TextLinesCarryTheEulerAnglesOfTheirOwnQuaternion) {
    app::AppSettings settings;
    settings.mode = protocol::OutputMode::Text;
    Rig rig{settings};
    // Tilted about 20 degrees (1 g at +-2 g scale) and turning at 7 deg/s about z (+-250 dps).
    rig.model.serve(
        std::vector<mpu6050::sim::ModelSample>(2000, {5000, -3000, 15000, -3920, 100, -80, 900}));
    ASSERT_TRUE(rig.application.bring_up().ok());
    for (const char* command : {"euler ZYX\n", "euler xzx\n"}) {
        const bool intrinsic = command[6] == 'Z';
        StringSource rx{command};
        rig.application.poll_commands(rx);
        rig.uart.bytes.clear();
        for (int i = 0; i < 400; ++i) {
            ASSERT_TRUE(rig.tick().ok());
        }
        const auto rows = text_rows(rig.uart.bytes);
        // 95-byte lines at 200 Hz do not fit 115200 baud: the divider went up to 2.
        ASSERT_EQ(rig.application.divider(), 2U);
        ASSERT_EQ(rows.size(), 200U);
        double turned = 0.0;
        for (const auto& r : rows) {
            ASSERT_EQ(r.size(), 10U); // seq, t_us, 4 components, 3 angles, flags
            const fusion::Quaterniond q = fusion::Quaterniond{r[2], r[3], r[4], r[5]}.normalized();
            const auto ref = intrinsic
                                 ? fusion::to_euler_deg(fusion::EulerSequence::ZYX,
                                                        fusion::EulerConvention::Intrinsic, q)
                                 : fusion::to_euler_deg(fusion::EulerSequence::XZX,
                                                        fusion::EulerConvention::Extrinsic, q);
            const double expected[3] = {ref.angles.first, ref.angles.second, ref.angles.third};
            for (std::size_t k = 0; k < 3; ++k) {
                // Half a unit of the second decimal, plus the 7-decimal rounding of the line's
                // quaternion (1e-5 degree); angles at +-180 compare modulo a turn.
                EXPECT_LE(std::abs(std::remainder(r[6 + k] - expected[k], 360.0)), 0.00501)
                    << command << " angle " << k << ": " << r[6 + k] << " vs " << expected[k];
            }
            turned = std::max(turned, std::abs(r[6] - rows.front()[6]));
        }
        EXPECT_GT(turned, 1.0) << command; // the angles really moved
    }
}

/// Every decoded sample of a stream, values included (host decoders), and its messages.
struct Decoded {
    std::vector<imu_sim::decode::DecodedSample> samples;
    std::vector<std::string> messages;
};
Decoded decode_samples(const std::string& bytes, imu_sim::decode::StreamMode mode) {
    Decoded d;
    imu_sim::decode::DecodeRun run;
    imu_sim::decode::DecodeOptions options;
    options.on_sample = [&](const imu_sim::decode::DecodedSample& s,
                            const imu_sim::decode::DecodeStats&) { d.samples.push_back(s); };
    options.on_message = [&](const std::string& m) { d.messages.push_back(m); };
    imu_sim::decode::StreamDecoder decoder{mode, run, options};
    decoder.feed(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    decoder.finish();
    return d;
}

/// `raw on`: each sample carries the sensor's values, in both modes; the truth is the served
/// motion (the model's stream is given at +-2 g / +-250 deg/s: 16384 LSB/g, 131 LSB/(deg/s),
/// PS §6.1-6.2, whatever range the driver configured) and the temperature formula (RM §4.18).
/// `raw off` ends them.
TEST(Application, SensorValuesGoOutWithEachSampleWhenAsked) {
    const double kPi = 3.14159265358979323846;
    for (const auto mode : {protocol::OutputMode::Binary, protocol::OutputMode::Text}) {
        const bool text = mode == protocol::OutputMode::Text;
        SCOPED_TRACE(text ? "text" : "binary");
        app::AppSettings settings;
        settings.mode = mode;
        settings.baud = 921600; // every sample fits, values and all: divider 1
        Rig rig{settings};
        rig.model.serve(std::vector<mpu6050::sim::ModelSample>(
            400, {5000, -3000, 15000, -3920, 100, -80, 900}));
        ASSERT_TRUE(rig.application.bring_up().ok());
        StringSource on{"raw on\n"};
        rig.application.poll_commands(on);
        for (int i = 0; i < 20; ++i) {
            ASSERT_TRUE(rig.tick().ok());
        }
        StringSource off{"raw off\n"};
        rig.application.poll_commands(off);
        for (int i = 0; i < 5; ++i) {
            ASSERT_TRUE(rig.tick().ok());
        }
        const Decoded d =
            decode_samples(rig.uart.bytes, text ? imu_sim::decode::StreamMode::Text
                                                : imu_sim::decode::StreamMode::Binary);
        ASSERT_EQ(d.samples.size(), 25U);
        EXPECT_NE(std::find(d.messages.begin(), d.messages.end(), "ok: raw on"), d.messages.end());
        EXPECT_NE(std::find(d.messages.begin(), d.messages.end(), "ok: raw off"), d.messages.end());
        // Text writes 5 decimals; Q7.24 in binary is within 6e-8.
        const double tol = text ? 5e-6 : 1e-7;
        const double rad_per_lsb = kPi / 180.0 / 131.0;
        for (std::size_t i = 0; i < 20; ++i) {
            ASSERT_TRUE(d.samples[i].values.has_value()) << i;
            const auto& v = *d.samples[i].values;
            EXPECT_NEAR(v.accel_g[0], 5000.0 / 16384.0, tol);
            EXPECT_NEAR(v.accel_g[1], -3000.0 / 16384.0, tol);
            EXPECT_NEAR(v.accel_g[2], 15000.0 / 16384.0, tol);
            EXPECT_NEAR(v.gyro_rad_s[0], 100.0 * rad_per_lsb, tol);
            EXPECT_NEAR(v.gyro_rad_s[1], -80.0 * rad_per_lsb, tol);
            EXPECT_NEAR(v.gyro_rad_s[2], 900.0 * rad_per_lsb, tol);
            EXPECT_NEAR(v.temp_c, -3920.0 / 340.0 + 36.53, 0.005);
        }
        for (std::size_t i = 20; i < 25; ++i) {
            EXPECT_FALSE(d.samples[i].values.has_value()) << i;
        }
    }
}

TEST(Application, RawNeedsOnOrOff) {
    Rig rig;
    rig.model.serve(std::vector<mpu6050::sim::ModelSample>(10, {0, 0, 8192, 0, 0, 0, 0}));
    ASSERT_TRUE(rig.application.bring_up().ok());
    rig.uart.bytes.clear();
    StringSource rx{"raw maybe\n"};
    rig.application.poll_commands(rx);
    const Decoded d = decode_samples(rig.uart.bytes, imu_sim::decode::StreamMode::Binary);
    ASSERT_EQ(d.messages.size(), 1U);
    EXPECT_EQ(d.messages[0], "error: expected on or off");
}

TEST(Application, StatusAndDividerRepliesNameTheFilterTheCountersAndTheDivider) {
    app::AppSettings settings;
    settings.mode = protocol::OutputMode::Text;
    Rig rig{settings};
    ASSERT_TRUE(rig.application.bring_up().ok());
    for (int i = 0; i < 7; ++i) {
        ASSERT_TRUE(rig.tick().ok());
    }
    ASSERT_TRUE(rig.tick(3).ok()); // two samples missed
    rig.uart.bytes.clear();
    StringSource rx{"status\ndiv 12\n"};
    rig.application.poll_commands(rx);
    // div 2: 71-byte lines at 200 Hz need 142,000 baud, more than 115200 carries.
    EXPECT_EQ(rig.uart.bytes, "# status: filter robust samples 8 errors 0 missed 2 div 2\r\n"
                              "# ok: divider 12\r\n");
}

/// The float bank with a quaternion that is not finite (what a filter fault would give).
struct NanFilters : Filters {
    using Filters::Filters;
    [[nodiscard]] protocol::Sample output(std::uint32_t sequence, std::uint32_t time_us,
                                          std::uint8_t flags) const {
        const float nan = std::numeric_limits<float>::quiet_NaN();
        return protocol::make_sample(sequence, time_us, nan, 0.0f, 0.0f, 1.0f, flags);
    }
};

TEST(Application, EulerColumnsOfAQuaternionThatIsNotFiniteAreNan) {
    app::AppSettings settings;
    settings.mode = protocol::OutputMode::Text;
    settings.baud = 921600; // every sample goes out (divider 1)
    SimClock clock;
    Model model{clock};
    Bus bus{model};
    StringSink uart;
    app::Application<Bus, SimClock, StringSink, NanFilters> application{
        bus, clock, uart, settings, Filters::coefficients(settings.filters)};
    ASSERT_TRUE(application.bring_up().ok());
    StringSource rx{"euler ZYX\n"};
    application.poll_commands(rx);
    uart.bytes.clear();
    clock.advance_us(application.period_us());
    ASSERT_TRUE(application.step().ok());
    // (NaN, 0, 0, 1) goes out as (0, 0, 0, 1) with kQuatOutOfRange: the angles of that
    // stand-in would be plausible numbers, so they are written nan.
    ASSERT_EQ(application.divider(), 1U);
    const std::string tail = ",0.0000000,0.0000000,0.0000000,1.0000000,nan,nan,nan," +
                             std::to_string(protocol::status::kQuatOutOfRange) + "\r\n";
    ASSERT_GE(uart.bytes.size(), tail.size());
    EXPECT_EQ(uart.bytes.substr(uart.bytes.size() - tail.size()), tail) << uart.bytes;
    EXPECT_EQ(uart.bytes.rfind("0,", 0), 0U) << uart.bytes; // sequence 0
}

TEST(Reply, NumbersThatDoNotFitAreCutDigitByDigitLikeText) {
    app::Reply r;
    r << std::string(90, 'x').c_str() << 1234567890U;
    EXPECT_EQ(std::string(r.text, r.n), std::string(90, 'x') + "123456");
    app::Reply s;
    s << "samples " << 4294967295U << " div " << 7U;
    EXPECT_EQ(std::string(s.text, s.n), "samples 4294967295 div 7");
}

TEST(Application, ReportsTheSensorOnTheUartAfterBringUp) {
    Rig rig;
    ASSERT_TRUE(rig.application.bring_up().ok());
    const imu_sim::decode::DecodeRun run = rig.decoded();
    EXPECT_EQ(run.stats.messages, 1U);
    EXPECT_EQ(run.rows.size(), 0U);
    EXPECT_NE(rig.uart.bytes.find("WHO_AM_I 0x68"), std::string::npos);
}

TEST(Application, SendsOneFrameWithTheSampleTimePerSampleLevelAtRest) {
    Rig rig;
    ASSERT_TRUE(rig.application.bring_up().ok());
    for (int i = 0; i < 50; ++i) {
        ASSERT_TRUE(rig.tick().ok());
    }
    const auto run = rig.decoded();
    ASSERT_EQ(run.rows.size(), 50U);
    EXPECT_EQ(run.stats.crc_errors, 0U);
    EXPECT_EQ(run.stats.gaps, 0U);
    // The model rests level (+1 g on z): the estimate is the identity up to Q30 resolution.
    EXPECT_NEAR(run.rows.back().qw, 1.0, 1e-6);
    EXPECT_NEAR(run.rows.back().qx, 0.0, 1e-6);
    // Frame times are the driver's read times, one configured period apart (200 Hz).
    EXPECT_NEAR(run.rows[1].t_s - run.rows[0].t_s, 0.005, 1e-9);
    EXPECT_EQ(rig.application.counters().samples, 50U);
    EXPECT_EQ(rig.application.counters().outputs, 50U);
}

TEST(Application, CountsSamplesLostBetweenReadsAndFlagsTheNextFrame) {
    Rig rig;
    ASSERT_TRUE(rig.application.bring_up().ok());
    ASSERT_TRUE(rig.tick().ok());
    ASSERT_TRUE(rig.tick(4).ok()); // three sample periods passed without a read
    EXPECT_EQ(rig.application.counters().missed, 3U);
    const auto run = rig.decoded();
    ASSERT_EQ(run.rows.size(), 2U);
    EXPECT_NE(all_flags(rig.uart.bytes) & protocol::status::kSamplesMissed, 0);
}

TEST(Application, BringUpBackOffDoublesFrom100MsAndStopsAt5s) {
    app::AppSettings settings;
    settings.bring_up_attempts = 20;
    Rig rig{settings};
    rig.bus.add({hal::host::BusFault::Kind::AddressNack, 0, 1'000'000}); // no sensor answers
    const std::uint64_t start = rig.clock.now_us();
    EXPECT_FALSE(rig.application.bring_up().ok());
    const std::uint64_t waited_us = rig.clock.now_us() - start;
    // 100 + 200 + ... + 3200 ms, then 5 s for each of the other 14 waits (the driver's own
    // probe retries add a little per attempt). Doubling without the cap would be 29 hours and
    // overflow the 32-bit microsecond wait.
    const std::uint64_t backoff_us = (6'300ULL + 14ULL * 5'000ULL) * 1000ULL;
    EXPECT_GE(waited_us, backoff_us);
    EXPECT_LT(waited_us, backoff_us + 20ULL * 1'000'000ULL);
}

TEST(Application, AFailedReadGivesNoFrameAndFlagsTheNextOne) {
    Rig rig;
    ASSERT_TRUE(rig.application.bring_up().ok());
    ASSERT_TRUE(rig.tick().ok());
    rig.bus.add({hal::host::BusFault::Kind::Timeout, rig.bus.transactions(), 1});
    EXPECT_FALSE(rig.tick().ok());
    ASSERT_TRUE(rig.tick().ok());
    EXPECT_EQ(rig.application.counters().read_errors, 1U);
    const auto run = rig.decoded();
    EXPECT_EQ(run.rows.size(), 2U); // the failed read sent nothing
    EXPECT_NE(all_flags(rig.uart.bytes) & protocol::status::kSensorError, 0);
}

TEST(Application, CommandsSwitchTheModeDividerAndFilterAndRejectGarbage) {
    Rig rig;
    ASSERT_TRUE(rig.application.bring_up().ok());
    StringSource rx{"mode text\r\ndiv 2\nfilter classic\n\x01\x02zz\nfilter robust-fixed\n"};
    rig.application.poll_commands(rx);
    rig.application.poll_commands(rx); // bounded per call: the rest arrives on the next poll
    EXPECT_EQ(rig.application.divider(), 2U);
    EXPECT_EQ(rig.application.filters().selected(), app::FilterChoice::Classic);
    EXPECT_EQ(rig.application.counters().commands, 4U);       // incl. the refused filter
    EXPECT_EQ(rig.application.counters().command_errors, 2U); // garbage line, fixed filter
    rig.uart.bytes.clear();
    for (int i = 0; i < 10; ++i) {
        ASSERT_TRUE(rig.tick().ok());
    }
    const auto run = rig.decoded(true);
    EXPECT_EQ(run.rows.size(), 5U); // every 2nd sample, as text lines
    EXPECT_EQ(run.stats.malformed, 0U);
}

/// Text output of 1 kHz samples at 115200 baud: more than the UART carries.
app::AppSettings text_at_1khz() {
    app::AppSettings settings;
    settings.sensor.sample_rate_hz = 1000;
    settings.baud = 115200;
    settings.mode = protocol::OutputMode::Text;
    return settings;
}

TEST(Application, RaisesTheDividerUntilTheOutputFitsTheBaudRate) {
    Rig rig{text_at_1khz()};
    // A text line of at most 71 bytes is 710 bits: 162 lines/s at 115200 baud, so 1 kHz needs
    // every 7th sample (docs/protocol.md).
    EXPECT_EQ(rig.application.divider(), 7U);
}

TEST(Application, RepliesWithTheDividerInForceNotTheOneAskedFor) {
    Rig rig{text_at_1khz()};
    StringSource rx{"div 3\ndiv 20\nrate 1000\n"};
    rig.application.poll_commands(rx);
    // 3 does not fit 115200 baud at 1 kHz (7 is the least that does, test above); 20 does.
    EXPECT_NE(rig.uart.bytes.find("ok: divider 7\r\n"), std::string::npos) << rig.uart.bytes;
    EXPECT_NE(rig.uart.bytes.find("ok: divider 20\r\n"), std::string::npos) << rig.uart.bytes;
    EXPECT_EQ(rig.application.divider(), 7U); // rate 1000 Hz asks for every sample: raised to 7
}

TEST(Application, MissedSamplesFollowTheConfiguredPeriod) {
    EXPECT_EQ(app::sample_period_us(mpu6050::Config{}), 5000U); // 200 Hz
    EXPECT_EQ(app::missed_between(5000, 5000), 0U);
    EXPECT_EQ(app::missed_between(7500, 5000), 0U); // 1.5 periods: jitter, not a loss
    EXPECT_EQ(app::missed_between(10000, 5000), 1U);
    EXPECT_EQ(app::missed_between(20000, 5000), 3U);
}

TEST(Application, MissedSamplesAreTheRoundedPeriodsMinusOneForAnyGap) {
    // Against round(dt / period) - 1, up to and beyond 2^32 us (a gap of 71.6 min is counted in
    // full, not clamped at 1,431,655 samples of 3 ms), and saturated at UINT32_MAX for gaps no
    // counter could hold, for odd and even periods.
    for (const std::uint32_t period : {5000U, 4999U, 3000U, 1000U, 3U}) {
        for (const std::uint64_t base : {0xFFFFFFFFULL, 0x100000000ULL * 3U, 0x7FFFFFFFFFFFULL}) {
            for (std::uint64_t dt = base; dt > base - 3ULL * period; --dt) {
                const std::uint64_t want = (dt + period / 2U) / period - 1U;
                ASSERT_EQ(app::missed_between(dt, period),
                          want > 0xFFFFFFFFULL ? 0xFFFFFFFFU : want)
                    << dt << " / " << period;
            }
        }
        for (std::uint32_t dt = period + period / 2U + 1U; dt < 20U * period; dt += 7U) {
            const std::uint64_t want = (std::uint64_t{dt} + period / 2U) / period - 1U;
            ASSERT_EQ(app::missed_between(dt, period), want) << dt << " / " << period;
        }
    }
    // A gap of 2^32 + 3,000,000 us at 3 ms: 1,432,655 samples, not the 1,431,655 of a clamp.
    EXPECT_EQ(app::missed_between(0x100000000ULL + 3'000'000U, 3000U), 1'432'655U);
    EXPECT_EQ(app::saturating_add(0xFFFFFFF0U, 0x20U), 0xFFFFFFFFU);
    EXPECT_EQ(app::saturating_add(5U, 7U), 12U);
}

TEST(Application, CalWritesTheOffsetRegistersWithoutACalibrationModel) {
    Rig rig{app::AppSettings{}};
    // At rest with a gyro bias of (60, -40, 20) LSB at the stream's +-250 dps: (30, -20, 10) at
    // the driver's +-500 dps (65.5 LSB per deg/s), i.e. -15, 10, -5 units of XG/YG/ZG_OFFS_USR
    // (32.8 per deg/s).
    rig.model.serve(std::vector<mpu6050::sim::ModelSample>(600, {0, 0, 16384, -3920, 60, -40, 20}));
    ASSERT_TRUE(rig.application.bring_up().ok());
    StringSource rx{"cal\n"};
    rig.application.poll_commands(rx);
    EXPECT_NE(rig.uart.bytes.find("gyro offsets written"), std::string::npos) << rig.uart.bytes;
    const auto reg16 = [&rig](std::uint8_t a) {
        return static_cast<std::int16_t>(rig.model.reg(a) << 8 | rig.model.reg(a + 1));
    };
    EXPECT_EQ(reg16(0x13), -15);
    EXPECT_EQ(reg16(0x15), 10);
    EXPECT_EQ(reg16(0x17), -5);
}

} // namespace
