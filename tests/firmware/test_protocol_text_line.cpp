// Text output lines (firmware/protocol/text_line.hpp) against strings written out by hand.
#include <cstdint>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "firmware/protocol/output.hpp"
#include "firmware/protocol/text_line.hpp"
#include "tests/firmware/text_line_test_support.hpp"

namespace {

std::string line(const protocol::Sample& s, const protocol::TextOptions& o,
                 const protocol::EulerDeg* e, const protocol::SensorValues* v = nullptr) {
    char buf[protocol::kMaxTextLine] = {};
    return {buf, protocol::encode_text_line(s, o, e, buf, v)};
}

const protocol::Sample kSample{42, 420000, {1 << 30, 0, -(1 << 29), 1 << 28}, 0};

protocol::EulerDeg deg(double a, double b, double c) {
    return {text_line_test::euler_deg_fixed(a), text_line_test::euler_deg_fixed(b),
            text_line_test::euler_deg_fixed(c)};
}

TEST(TextLine, WritesSequenceTimeQuaternionAndFlagsAsCsv) {
    EXPECT_EQ(line(kSample, {}, nullptr),
              "42,420000,1.0000000,0.0000000,-0.5000000,0.2500000,0\r\n");
}

TEST(TextLine, RoundsQ30ToTheChosenDecimals) {
    const protocol::Sample s{0, 1, {107374180, -107374180, 1, 5}, 0x25};
    // 107374180 / 2^30 = 0.1 - 2.4 / 2^30 = 0.09999999776...
    EXPECT_EQ(line(s, {7, 2}, nullptr), "0,1,0.1000000,-0.1000000,0.0000000,0.0000000,37\r\n");
    EXPECT_EQ(line(s, {9, 2}, nullptr),
              "0,1,0.099999998,-0.099999998,0.000000001,0.000000005,37\r\n");
    EXPECT_EQ(line(s, {3, 2}, nullptr), "0,1,0.100,-0.100,0.000,0.000,37\r\n");
}

TEST(TextLine, AppendsEulerAnglesPassedInByTheCaller) {
    const protocol::EulerDeg e = deg(10.0, -45.5, 180.0);
    EXPECT_EQ(line(kSample, {7, 2}, &e),
              "42,420000,1.0000000,0.0000000,-0.5000000,0.2500000,10.00,-45.50,180.00,0\r\n");
    EXPECT_EQ(
        line(kSample, {7, 0}, &e),
        "42,420000,1.0000000,0.0000000,-0.5000000,0.2500000,10,-46,180,0\r\n"); // -45.5 -> even
}

TEST(TextLine, WritesNanForAnglesThatAreNoneOrBeyond360) {
    const protocol::EulerDeg e = deg(std::numeric_limits<double>::quiet_NaN(), 400.0, -360.0);
    EXPECT_EQ(line(kSample, {7, 1}, &e),
              "42,420000,1.0000000,0.0000000,-0.5000000,0.2500000,nan,nan,-360.0,0\r\n");
}

// The longest sensor values: -128 in Q7.24 and -327.68 degC.
const protocol::SensorValues kWorstValues{
    {INT32_MIN, INT32_MIN, INT32_MIN}, {INT32_MIN, INT32_MIN, INT32_MIN}, INT16_MIN};

TEST(TextLine, WritesTheSensorValuesAfterTheFlags) {
    // 1.5 rad/s, -0.25 rad/s, 2^-24 (rounds to 0.00000); 1 g, -0.5 g, 3.000001 g; 24.07 and
    // -0.05 degC.
    const protocol::SensorValues v{{3 << 23, -(1 << 22), 1}, {1 << 24, -(1 << 23), 50331665}, 2407};
    EXPECT_EQ(line(kSample, {7, 1}, nullptr, &v),
              "42,420000,1.0000000,0.0000000,-0.5000000,0.2500000,0,1.50000,-0.25000,0.00000,"
              "1.00000,-0.50000,3.00000,24.07\r\n");
    const protocol::SensorValues cold{{0, 0, 0}, {0, 0, 0}, -5};
    EXPECT_EQ(line(kSample, {7, 1}, nullptr, &cold).substr(52),
              ",0.00000,0.00000,0.00000,0.00000,0.00000,0.00000,-0.05\r\n");
}

TEST(TextLine, NeverExceedsTheStatedMaximumLength) {
    const protocol::Sample worst{
        0xFFFFFFFFU,
        0xFFFFFFFFU,
        {std::numeric_limits<std::int32_t>::min(), std::numeric_limits<std::int32_t>::min(),
         std::numeric_limits<std::int32_t>::min(), std::numeric_limits<std::int32_t>::min()},
        0xFF};
    const protocol::EulerDeg e = deg(-360.0, -359.999, -123.456);
    for (std::uint8_t qd = 0; qd <= 12; ++qd) {
        for (std::uint8_t ed = 0; ed <= 5; ++ed) {
            const protocol::TextOptions o{qd, ed};
            EXPECT_EQ(line(worst, o, &e).size(), protocol::max_text_line_length(o, true));
            EXPECT_EQ(line(worst, o, nullptr).size(), protocol::max_text_line_length(o, false));
            EXPECT_EQ(line(worst, o, &e, &kWorstValues).size(),
                      protocol::max_text_line_length(o, true, true));
        }
    }
    EXPECT_EQ(protocol::max_text_line_length({}, false), 71U);
    EXPECT_EQ(protocol::max_text_line_length({}, true), 95U);
}

TEST(TextMessage, StartsWithHashAndBlanksControlCharacters) {
    char buf[protocol::kMaxTextLine] = {};
    const std::string text = "ok\r\n1,2,3";
    EXPECT_EQ(std::string(buf, protocol::encode_text_message(text.data(), text.size(), buf)),
              "# ok  1,2,3\r\n");
    const std::string long_text(300, 'x');
    const std::size_t n = protocol::encode_text_message(long_text.data(), long_text.size(), buf);
    EXPECT_EQ(n, protocol::kMaxTextLine);
    EXPECT_EQ(std::string(buf + n - 2, 2), "\r\n");
}

TEST(EncodeOutput, GivesTheSameBytesAsTheModeSpecificEncoders) {
    std::uint8_t out[protocol::kMaxOutputBytes] = {};
    std::size_t n = protocol::encode_output(protocol::OutputMode::Text, kSample, {}, nullptr, out);
    EXPECT_EQ(std::string(reinterpret_cast<const char*>(out), n), line(kSample, {}, nullptr));
    n = protocol::encode_output(protocol::OutputMode::Binary, kSample, {}, nullptr, out);
    std::uint8_t frame[protocol::kSampleFrameSize] = {};
    ASSERT_EQ(n, protocol::encode_sample_frame(kSample, frame));
    EXPECT_EQ(std::string(out, out + n), std::string(frame, frame + n));
    n = protocol::encode_message(protocol::OutputMode::Text, "hi", 2, out);
    EXPECT_EQ(std::string(out, out + n), "# hi\r\n");
}

} // namespace
