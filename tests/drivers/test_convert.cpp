// Raw -> SI conversions against the datasheet tables (PS-MPU-6000A-00 §6.1/6.2, RM §4.18),
// computed independently in double over the whole int16 range.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "drivers/mpu6050/convert.hpp"
#include "drivers/mpu6050/sample.hpp"

namespace {

using mpu6050::AccelRange;
using mpu6050::GyroRange;

constexpr double kPi = 3.14159265358979323846;

// The datasheet tables as printed (independent of the code's switch statements).
constexpr double kDatasheetGyroLsbPerDps[4] = {131.0, 65.5, 32.8, 16.4};
constexpr double kDatasheetAccelLsbPerG[4] = {16384.0, 8192.0, 4096.0, 2048.0};

double rel_tol(double expected) {
    return 2e-7 * std::fabs(expected) + 1e-9;
}

TEST(Mpu6050Convert, GyroDpsMatchesDatasheetSensitivityOverWholeInt16Range) {
    for (int fs = 0; fs < 4; ++fs) {
        const auto range = static_cast<GyroRange>(fs);
        for (int raw = INT16_MIN; raw <= INT16_MAX; ++raw) {
            const double expected = raw / kDatasheetGyroLsbPerDps[fs];
            const double got =
                static_cast<double>(mpu6050::gyro_dps(static_cast<std::int16_t>(raw), range));
            ASSERT_NEAR(got, expected, rel_tol(expected)) << "FS_SEL " << fs << " raw " << raw;
        }
    }
}

TEST(Mpu6050Convert, GyroRadPerSecondIsDpsTimesPiOver180) {
    for (int fs = 0; fs < 4; ++fs) {
        const auto range = static_cast<GyroRange>(fs);
        for (int raw = INT16_MIN; raw <= INT16_MAX; ++raw) {
            const double expected = raw / kDatasheetGyroLsbPerDps[fs] * kPi / 180.0;
            const double got =
                static_cast<double>(mpu6050::gyro_rad_s(static_cast<std::int16_t>(raw), range));
            ASSERT_NEAR(got, expected, 4e-7 * std::fabs(expected) + 1e-9) << "raw " << raw;
        }
    }
}

TEST(Mpu6050Convert, AccelGMatchesDatasheetSensitivityOverWholeInt16Range) {
    for (int fs = 0; fs < 4; ++fs) {
        const auto range = static_cast<AccelRange>(fs);
        for (int raw = INT16_MIN; raw <= INT16_MAX; ++raw) {
            const double expected = raw / kDatasheetAccelLsbPerG[fs];
            // Power-of-two scales: the float result is exact.
            ASSERT_EQ(static_cast<double>(mpu6050::accel_g(static_cast<std::int16_t>(raw), range)),
                      expected);
        }
    }
}

TEST(Mpu6050Convert, FullScaleCodesLandAtTheNominalRange) {
    EXPECT_NEAR(mpu6050::gyro_dps(INT16_MAX, GyroRange::Dps250), 250.13, 0.01);
    EXPECT_NEAR(mpu6050::gyro_dps(INT16_MIN, GyroRange::Dps2000), -1998.05, 0.01);
    EXPECT_FLOAT_EQ(mpu6050::accel_g(INT16_MIN, AccelRange::G16), -16.0f);
    EXPECT_FLOAT_EQ(mpu6050::accel_g(16384, AccelRange::G2), 1.0f);
    EXPECT_FLOAT_EQ(mpu6050::gyro_dps(131, GyroRange::Dps250), 1.0f);
    EXPECT_FLOAT_EQ(mpu6050::gyro_dps(164, GyroRange::Dps2000), 10.0f);
}

TEST(Mpu6050Convert, TemperatureUsesTheFamilyFormula) {
    // RM §4.18: 340 LSB/degC, 36.53 degC at 0; -3920 is the 25 degC constant of the BROAD files.
    EXPECT_NEAR(mpu6050::temperature_c_mpu6050(0), 36.53f, 1e-5f);
    EXPECT_NEAR(mpu6050::temperature_c_mpu6050(-3920), 25.0f, 1e-3f);
    EXPECT_NEAR(mpu6050::temperature_c_mpu6050(340), 37.53f, 1e-5f);
    // MPU-6500: 333.87 LSB/degC, 21 degC at 0.
    EXPECT_NEAR(mpu6050::temperature_c_mpu6500(0), 21.0f, 1e-6f);
    EXPECT_NEAR(mpu6050::temperature_c_mpu6500(3339), 31.0f, 1e-3f);
    for (int raw = INT16_MIN; raw <= INT16_MAX; ++raw) {
        const auto r = static_cast<std::int16_t>(raw);
        ASSERT_NEAR(static_cast<double>(mpu6050::temperature_c_mpu6050(r)), raw / 340.0 + 36.53,
                    rel_tol(128.0));
        ASSERT_NEAR(static_cast<double>(mpu6050::temperature_c_mpu6500(r)), raw / 333.87 + 21.0,
                    rel_tol(128.0));
    }
}

// The integer temperature of the sensor-values output is the datasheet formula in double,
// rounded to a hundredth of a degree (half away from zero), for every int16 code.
TEST(Mpu6050Convert, TemperatureInCentidegreesIsTheFormulaRounded) {
    for (int raw = -32768; raw <= 32767; ++raw) {
        const auto r = static_cast<std::int16_t>(raw);
        const double c6050 = (static_cast<double>(raw) / 340.0) * 100.0;
        const double c6500 = (static_cast<double>(raw) / 333.87) * 100.0;
        ASSERT_EQ(mpu6050::temperature_cdeg(r, false), std::lround(c6050) + 3653) << raw;
        ASSERT_EQ(mpu6050::temperature_cdeg(r, true), std::lround(c6500) + 2100) << raw;
    }
    EXPECT_EQ(mpu6050::temperature_cdeg(-3920, false), 2500); // 25.00 degC (RM §4.18)
}

TEST(Mpu6050Convert, RangesRoundTripThroughTheirFullScaleNumbers) {
    for (int fs = 0; fs < 4; ++fs) {
        const auto g =
            mpu6050::gyro_range_from_dps(mpu6050::gyro_full_scale_dps(static_cast<GyroRange>(fs)));
        ASSERT_TRUE(g.ok());
        EXPECT_EQ(static_cast<int>(g.value()), fs);
        const auto a =
            mpu6050::accel_range_from_g(mpu6050::accel_full_scale_g(static_cast<AccelRange>(fs)));
        ASSERT_TRUE(a.ok());
        EXPECT_EQ(static_cast<int>(a.value()), fs);
    }
    EXPECT_EQ(mpu6050::gyro_full_scale_dps(GyroRange::Dps1000), 1000);
    EXPECT_EQ(mpu6050::accel_full_scale_g(AccelRange::G8), 8);
    EXPECT_FALSE(mpu6050::gyro_range_from_dps(300).ok());
    EXPECT_FALSE(mpu6050::accel_range_from_g(3).ok());
    static_assert(mpu6050::gyro_range_from_dps(2000).value() == GyroRange::Dps2000);
    static_assert(mpu6050::accel_g(8192, AccelRange::G4) > 0.99f);
}

TEST(Mpu6050Convert, GyroQ24IsTheDatasheetRateRoundedTo2ToTheMinus24) {
    // Q7.24 of raw / LSB-per-deg/s * pi / 180, to within one unit in the last place (the
    // multiplier is rounded to 2^-40 rad/s per LSB; the result once more to 2^-24).
    for (int fs = 0; fs < 4; ++fs) {
        const auto range = static_cast<GyroRange>(fs);
        for (int raw = INT16_MIN; raw <= INT16_MAX; ++raw) {
            const double expected = std::ldexp(raw / kDatasheetGyroLsbPerDps[fs] * kPi / 180.0, 24);
            const auto got = mpu6050::gyro_rad_s_q24(static_cast<std::int16_t>(raw), range).raw();
            ASSERT_LE(std::fabs(got - expected), 1.0) << "FS_SEL " << fs << " raw " << raw;
        }
    }
}

TEST(Mpu6050Convert, AccelQ24IsExact) {
    // 2^24 / (16384 >> AFS_SEL) is a power of two: raw * 2^(10 + AFS_SEL), exactly.
    for (int fs = 0; fs < 4; ++fs) {
        const auto range = static_cast<AccelRange>(fs);
        for (int raw = INT16_MIN; raw <= INT16_MAX; ++raw) {
            ASSERT_EQ(mpu6050::accel_g_q24(static_cast<std::int16_t>(raw), range).raw(),
                      raw * (1 << (10 + fs)))
                << "AFS_SEL " << fs << " raw " << raw;
        }
    }
}

TEST(Mpu6050Sample, ConvertsAtTheRangesItWasReadAt) {
    mpu6050::Sample s{};
    s.raw = mpu6050::RawSample{{2048, -4096, 1}, -3920, {164, -328, 0}};
    s.gyro_range = GyroRange::Dps2000;
    s.accel_range = AccelRange::G16;
    // 164 LSB at 16.4 LSB/(deg/s) = 10 deg/s; 2048 LSB at 2048 LSB/g = 1 g.
    EXPECT_NEAR(s.gyro_rad_s().x, 10.0 * kPi / 180.0, 1e-7);
    EXPECT_NEAR(s.gyro_rad_s().y, -20.0 * kPi / 180.0, 1e-7);
    EXPECT_FLOAT_EQ(s.accel_g().x, 1.0f);
    EXPECT_FLOAT_EQ(s.accel_g().y, -2.0f);
    EXPECT_NEAR(std::ldexp(s.gyro_rad_s_q24().x.raw(), -24), 10.0 * kPi / 180.0, 0x1p-24);
    EXPECT_EQ(s.accel_g_q24().x.raw(), 1 << 24);
    EXPECT_EQ(s.accel_g_q24().z.raw(), 1 << 13); // 1 LSB = 2^-11 g
    // gyro<T>() / accel<T>() are the same conversions, chosen by the filter's scalar type.
    EXPECT_EQ(s.gyro<float>().y, s.gyro_rad_s().y);
    EXPECT_EQ(s.accel<fusion::fixed::Q24>().y.raw(), s.accel_g_q24().y.raw());
    EXPECT_NEAR(s.temperature_c(), 25.0f, 1e-3f); // MPU-6050 formula
    s.mpu6500 = true;
    EXPECT_NEAR(s.temperature_c(), -3920 / 333.87 + 21.0, 1e-3);
    // The same raw values read at the power-on ranges are 8 times smaller.
    s.gyro_range = GyroRange::Dps250;
    s.accel_range = AccelRange::G2;
    EXPECT_NEAR(s.gyro_rad_s().x, 164 / 131.0 * kPi / 180.0, 1e-7);
    EXPECT_FLOAT_EQ(s.accel_g().x, 0.125f);
}

} // namespace
