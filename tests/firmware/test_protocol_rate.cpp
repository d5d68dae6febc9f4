// Output decimation (firmware/protocol/rate.hpp): frames per second a UART carries at 10 bit
// times per byte (8N1), and the divider that keeps the output within it. Expected figures are
// baud / (10 * bytes) worked out by hand; docs/protocol.md prints the same table.
#include <cstdint>

#include <gtest/gtest.h>

#include "firmware/protocol/rate.hpp"

namespace {

using protocol::OutputMode;

TEST(BytesPerSample, IsThirtyForBinaryAndTheWorstCaseLineForText) {
    EXPECT_EQ(protocol::bytes_per_sample(OutputMode::Binary, {}, false), 30U);
    EXPECT_EQ(protocol::bytes_per_sample(OutputMode::Text, {}, false), 71U);
    EXPECT_EQ(protocol::bytes_per_sample(OutputMode::Text, {}, true), 95U);
}

struct Row {
    std::uint32_t baud;
    std::uint32_t binary;
    std::uint32_t text;
    std::uint32_t text_euler;
};

TEST(MaxFramesPerSecond, MatchesTheTableInTheProtocolDocument) {
    const Row table[] = {
        {9600, 32, 13, 10},      {57600, 192, 81, 60},     {115200, 384, 162, 121},
        {230400, 768, 324, 242}, {460800, 1536, 649, 485}, {921600, 3072, 1298, 970},
    };
    for (const Row& r : table) {
        EXPECT_EQ(protocol::max_frames_per_second(r.baud, 30), r.binary) << r.baud;
        EXPECT_EQ(protocol::max_frames_per_second(r.baud, 71), r.text) << r.baud;
        EXPECT_EQ(protocol::max_frames_per_second(r.baud, 95), r.text_euler) << r.baud;
    }
}

TEST(MinDivider, IsTheSmallestDividerWhoseOutputFitsTheLink) {
    // 1 kHz samples, binary at 115200: 1000 frames/s need 300 kbit/s; 1000/3 = 333 <= 384.
    EXPECT_EQ(protocol::min_divider(1000, 115200, 30), 3U);
    EXPECT_EQ(protocol::min_divider(1000, 921600, 30), 1U); // 3072 >= 1000
    EXPECT_EQ(protocol::min_divider(10000, 9600, 30), 4U);  // 100 Hz -> 25 Hz <= 32
    EXPECT_EQ(protocol::min_divider(1000, 9600, 71), 74U);  // 13.5 >= 1000/74, 1000/73 > 13.52
    EXPECT_EQ(protocol::min_divider(2500, 115200, 30), 2U); // 400 Hz -> 200 <= 384
    // Exactly at capacity: 36-byte frames at 320 Hz (3125 us) need 115200 bit/s; 1 us less fails.
    EXPECT_EQ(protocol::min_divider(3125, 115200, 36), 1U); // 320 Hz * 360 bit = 115200
    EXPECT_EQ(protocol::min_divider(3124, 115200, 36), 2U);
}

TEST(MinDivider, SurvivesZeroInputsWithoutDividingByZero) {
    EXPECT_GE(protocol::min_divider(0, 115200, 30), 1U);
    EXPECT_GE(protocol::min_divider(1000, 0, 30), 1U);
    EXPECT_EQ(protocol::max_frames_per_second(115200, 0), 11520U);
}

TEST(DividerForRate, RoundsToTheNearestDivider) {
    EXPECT_EQ(protocol::divider_for_rate(1000, 50000), 20U);  // 1 kHz -> 50 Hz
    EXPECT_EQ(protocol::divider_for_rate(1000, 300000), 3U);  // 3.33 -> 3
    EXPECT_EQ(protocol::divider_for_rate(1000, 400000), 3U);  // 2.5 -> 3 (half up)
    EXPECT_EQ(protocol::divider_for_rate(1000, 5000000), 1U); // faster than the samples
    EXPECT_EQ(protocol::divider_for_rate(10000, 12500), 8U);  // 100 Hz -> 12.5 Hz
}

TEST(ChooseDivider, RaisesARequestTheLinkCannotCarry) {
    EXPECT_EQ(protocol::choose_divider(1, 1000, 115200, 30), 3U);
    EXPECT_EQ(protocol::choose_divider(10, 1000, 115200, 30), 10U);
}

} // namespace
