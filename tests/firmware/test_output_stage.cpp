// app::OutputStage: what goes out on the UART and how often. The divider figures are the 8N1
// arithmetic worked by hand (10 bit times per byte), the bytes are read back by the host
// decoder, an implementation independent of the encoders.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "firmware/app/output_stage.hpp"
#include "host_sim/lib/decode_session.hpp"

#include "string_io.hpp"

namespace {

using firmware_test::StringSink;

using Stage = app::OutputStage<StringSink>;

protocol::Sample sample(std::uint32_t k) {
    // A rotation of 0.2 rad about z: (cos 0.1, 0, 0, sin 0.1) in Q30.
    return protocol::Sample{k, 1000U * k, {1068377587, 0, 0, 107195315}, 0};
}

TEST(OutputStage, RaisesTheDividerUntilTheModeFitsTheLink) {
    StringSink uart;
    app::AppSettings settings{};
    settings.baud = 115200;
    Stage stage{uart, settings, 1000}; // 1 kHz samples
    // Binary: 30-byte frames, 300 bits each: 115200 / 300 = 384 frames/s, so every 3rd sample.
    EXPECT_EQ(stage.divider(), 3U);
    // Text without angles: at most 71 bytes a line: 710 bits, 162 lines/s: every 7th.
    stage.set_mode(protocol::OutputMode::Text);
    EXPECT_EQ(stage.divider(), 7U);
    // With the Euler columns, 95 bytes: 950 bits, 121 lines/s: every 9th.
    stage.set_euler(true, fusion::EulerSequence::ZYX, fusion::EulerConvention::Intrinsic);
    EXPECT_EQ(stage.divider(), 9U);
    // A request above the floor is kept, and the floor follows the mode back down.
    stage.set_divider(20);
    EXPECT_EQ(stage.divider(), 20U);
    stage.set_euler(false, fusion::EulerSequence::ZYX, fusion::EulerConvention::Intrinsic);
    stage.set_mode(protocol::OutputMode::Binary);
    EXPECT_EQ(stage.divider(), 20U);
    stage.set_divider(0); // taken as 1, then raised
    EXPECT_EQ(stage.divider(), 3U);
    // 4 Hz out of 1 kHz samples: every 250th.
    stage.set_rate_mhz(4000);
    EXPECT_EQ(stage.divider(), 250U);
}

TEST(OutputStage, SendsEveryDivisorthSampleAndTheDecoderReadsItBack) {
    StringSink uart;
    app::AppSettings settings{};
    settings.divider = 4;
    Stage stage{uart, settings, 5000}; // 200 Hz: the link carries any divider
    ASSERT_EQ(stage.divider(), 4U);
    for (std::uint32_t k = 0; k < 40; ++k) {
        if (stage.due()) {
            stage.send(sample(k), [] { return protocol::SensorValues{}; });
        }
    }
    EXPECT_EQ(stage.outputs(), 10U);
    const auto run = imu_sim::decode::decode_bytes(uart.bytes, imu_sim::decode::StreamMode::Binary);
    ASSERT_EQ(run.rows.size(), 10U);
    EXPECT_EQ(run.stats.crc_errors + run.stats.malformed + run.stats.garbage_bytes, 0U);
    // The 4th, 8th, ... sample (k = 3, 7, ...): time 3 ms, then every 4 ms.
    EXPECT_DOUBLE_EQ(run.rows[0].t_s, 0.003);
    EXPECT_DOUBLE_EQ(run.rows[9].t_s, 0.039);
    EXPECT_NEAR(run.rows[0].qw, 0.99500417, 1e-8);
    EXPECT_NEAR(run.rows[0].qz, 0.09983342, 1e-8);
}

TEST(OutputStage, TextLinesCarryTheEulerAnglesWhenOn) {
    StringSink uart;
    app::AppSettings settings{};
    settings.mode = protocol::OutputMode::Text;
    Stage stage{uart, settings, 5000};
    stage.set_euler(true, fusion::EulerSequence::ZYX, fusion::EulerConvention::Intrinsic);
    stage.send(sample(1), [] { return protocol::SensorValues{}; });
    // Yaw 0.2 rad = 11.459156 deg about z, no pitch or roll; angles with two decimals.
    EXPECT_EQ(uart.bytes, "1,1000,0.9950042,0.0000000,0.0000000,0.0998334,11.46,0.00,0.00,0\r\n");
}

TEST(OutputStage, RepliesOnlyWhenTheSettingsAnnounce) {
    StringSink uart;
    app::AppSettings settings{};
    settings.mode = protocol::OutputMode::Text;
    Stage loud{uart, settings, 5000};
    loud.reply(app::Reply{} << "ok: divider " << std::uint32_t{12});
    EXPECT_EQ(uart.bytes, "# ok: divider 12\r\n");
    settings.announce = false;
    StringSink quiet_uart;
    Stage quiet{quiet_uart, settings, 5000};
    quiet.reply(app::Reply{} << "ok");
    quiet.message("error: ", "x");
    EXPECT_TRUE(quiet_uart.bytes.empty());
}

} // namespace
