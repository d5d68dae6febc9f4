// Regression tests for inputs the libFuzzer harnesses (tests/fuzz, docs/reliability.md) found.
#include <gtest/gtest.h>

#include <string>

#include "host_sim/lib/trace_format.hpp"

namespace {

/// format_trace(parse_trace(text)) must parse back to the same text (a fixed point after one
/// round): saving a loaded trace again changes nothing (CR and LF inside a value, which a line
/// cannot hold, become spaces in the first save).
void expect_round_trip_fixed_point(const std::string& text) {
    const auto first = imu_sim::parse_trace(text, "in");
    ASSERT_TRUE(first.trace.has_value()) << first.error;
    const std::string once = imu_sim::format_trace(*first.trace);
    const auto second = imu_sim::parse_trace(once, "once");
    ASSERT_TRUE(second.trace.has_value()) << second.error;
    EXPECT_EQ(imu_sim::format_trace(*second.trace), once);
}

// fuzz_trace_parser crash-07bd9437: a CR inside a metadata value (not at the line end) was kept
// by the parser, written as a space, and trimmed away on the next load.
TEST(TraceFormatFuzzRegression, MetadataStartingWithAnEmbeddedCarriageReturnSurvivesARoundTrip) {
    expect_round_trip_fixed_point(std::string("imu-trace 1\n@devi: \r)ec\r\x05\r\rid  ok\n"));
}

TEST(TraceFormatFuzzRegression, MetadataEndingInCarriageReturnsSurvivesARoundTrip) {
    expect_round_trip_fixed_point("imu-trace 1\n@device: mpu6050\r \r\r\n");
}

TEST(TraceFormatFuzzRegression, CommentWithEmbeddedCarriageReturnsSurvivesARoundTrip) {
    expect_round_trip_fixed_point("imu-trace 1\n0.000000 0x68 wr 75 68 ok # \r who \r am i \r\n");
}

} // namespace
