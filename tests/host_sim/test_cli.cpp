// host_sim/lib/cli.hpp number parsing: what a user types on the command line.
#include <gtest/gtest.h>

#include <limits>

#include "host_sim/lib/cli.hpp"

namespace {

using imu_sim::cli::parse_int;

TEST(CliParseInt, ReadsDecimalWithLeadingZerosAsDecimalNotOctal) {
    EXPECT_EQ(parse_int("010"), 10);
    EXPECT_EQ(parse_int("0"), 0);
    EXPECT_EQ(parse_int("-012"), -12);
    EXPECT_EQ(parse_int("115200"), 115200);
    EXPECT_FALSE(parse_int("09x"));
}

TEST(CliParseInt, ReadsHexOnlyAfter0x) {
    EXPECT_EQ(parse_int("0x68"), 0x68);
    EXPECT_EQ(parse_int("0X7f"), 0x7F);
    EXPECT_FALSE(parse_int("68h"));
    EXPECT_FALSE(parse_int("0x"));
    EXPECT_FALSE(parse_int("1e3"));
}

TEST(CliToFloat, ConvertsWithinTheFloatRangeOnly) {
    EXPECT_EQ(imu_sim::cli::to_float(0.041), 0.041f);
    EXPECT_EQ(imu_sim::cli::to_float(-3.0e38), -3.0e38f);
    EXPECT_FALSE(imu_sim::cli::to_float(1e300));
    EXPECT_FALSE(imu_sim::cli::to_float(-1e39));
    EXPECT_FALSE(imu_sim::cli::to_float(std::numeric_limits<double>::quiet_NaN()));
}

TEST(CliParseInt, RejectsBlanksAndOverflow) {
    EXPECT_FALSE(parse_int(""));
    EXPECT_FALSE(parse_int(" 1"));
    EXPECT_FALSE(parse_int("1 "));
    EXPECT_FALSE(parse_int("99999999999999999999"));
}

} // namespace
