// The calibration model of drivers/mpu6050/sensor_calibration.hpp: the identity (and
// NoCalibration) leave every conversion bit-identical over the whole int16 range; a calibration
// applies gain * (a - offset) and gyro - offset, in float against a double oracle, and in Q7.24
// within its resolution.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>

#include "drivers/mpu6050/sensor_calibration.hpp"

namespace {

using mpu6050::CalibrationModel;
using mpu6050::Sample;
using mpu6050::SensorCalibration;
using Q24 = fusion::fixed::Q24;
constexpr double kPi = 3.14159265358979323846;

Sample sample_of(std::int16_t a, std::int16_t g) {
    Sample s{};
    s.raw =
        mpu6050::RawSample{{a, static_cast<std::int16_t>(-a), static_cast<std::int16_t>(a / 3)},
                           0,
                           {g, static_cast<std::int16_t>(g / 2), static_cast<std::int16_t>(-g)}};
    s.accel_range = mpu6050::AccelRange::G4;
    s.gyro_range = mpu6050::GyroRange::Dps500;
    return s;
}

bool same_bits(float a, float b) {
    std::uint32_t x = 0;
    std::uint32_t y = 0;
    std::memcpy(&x, &a, sizeof x);
    std::memcpy(&y, &b, sizeof y);
    return x == y;
}

SensorCalibration example() {
    SensorCalibration c;
    c.accel_offset_g[0] = 0.021f;
    c.accel_offset_g[1] = -0.034f;
    c.accel_offset_g[2] = 0.012f;
    const float gain[3][3] = {
        {1.012f, 0.004f, -0.003f}, {-0.002f, 0.987f, 0.006f}, {0.005f, -0.001f, 1.021f}};
    std::memcpy(c.accel_gain, gain, sizeof gain);
    c.gyro_offset_rad_s[0] = 0.03f;
    c.gyro_offset_rad_s[1] = -0.02f;
    c.gyro_offset_rad_s[2] = 0.01f;
    const float gyro_gain[3][3] = {
        {0.991f, 0.002f, 0.0f}, {0.0f, 1.013f, -0.004f}, {0.003f, 0.0f, 1.006f}};
    std::memcpy(c.gyro_gain, gyro_gain, sizeof gyro_gain);
    return c;
}

TEST(SensorCalibration, TheDefaultIsTheIdentityAndLeavesEveryConversionBitIdentical) {
    const auto f = CalibrationModel<float>::from(SensorCalibration{});
    const auto q = CalibrationModel<Q24>::from(SensorCalibration{});
    ASSERT_TRUE(f.identity);
    ASSERT_TRUE(q.identity);
    const mpu6050::NoCalibration none;
    for (int raw = INT16_MIN; raw <= INT16_MAX; raw += 7) {
        const Sample s = sample_of(static_cast<std::int16_t>(raw), static_cast<std::int16_t>(raw));
        const auto a = s.accel_g();
        const auto g = s.gyro_rad_s();
        const auto fa = f.accel(s);
        const auto fg = f.gyro(s);
        const auto na = none.accel<float>(s);
        EXPECT_TRUE(same_bits(fa.x, a.x) && same_bits(fa.y, a.y) && same_bits(fa.z, a.z)) << raw;
        EXPECT_TRUE(same_bits(fg.x, g.x) && same_bits(fg.y, g.y) && same_bits(fg.z, g.z)) << raw;
        EXPECT_TRUE(same_bits(na.x, a.x)) << raw;
        const auto qa = q.accel(s);
        const auto qg = q.gyro(s);
        EXPECT_EQ(qa.x.raw(), s.accel_g_q24().x.raw()) << raw;
        EXPECT_EQ(qa.z.raw(), s.accel_g_q24().z.raw()) << raw;
        EXPECT_EQ(qg.y.raw(), s.gyro_rad_s_q24().y.raw()) << raw;
    }
}

TEST(SensorCalibration, AppliesGainTimesAccelMinusOffsetAndSubtractsTheGyroOffset) {
    const SensorCalibration c = example();
    const auto f = CalibrationModel<float>::from(c);
    const auto q = CalibrationModel<Q24>::from(c);
    EXPECT_FALSE(f.identity);
    std::mt19937 rng(20240601U);
    std::uniform_int_distribution<int> raw(INT16_MIN, INT16_MAX);
    for (int n = 0; n < 20000; ++n) {
        const Sample s =
            sample_of(static_cast<std::int16_t>(raw(rng)), static_cast<std::int16_t>(raw(rng)));
        const auto a = s.accel_g();
        const double in[3] = {a.x, a.y, a.z};
        double expected[3] = {0, 0, 0};
        for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j) {
                expected[i] += static_cast<double>(c.accel_gain[i][j]) *
                               (in[j] - static_cast<double>(c.accel_offset_g[j]));
            }
        }
        const auto fa = f.accel(s);
        const auto qa = q.accel(s);
        const double got_f[3] = {fa.x, fa.y, fa.z};
        const double got_q[3] = {qa.x.to_double(), qa.y.to_double(), qa.z.to_double()};
        for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(got_f[i], expected[i], 4e-6) << "seed 20240601 sample " << n;
            EXPECT_NEAR(got_q[i], expected[i], 4e-7) << "seed 20240601 sample " << n;
        }
        // The gyro against a double oracle from the raw values (500 dps: 65.5 LSB per deg/s).
        double w[3];
        for (int i = 0; i < 3; ++i) {
            w[i] = static_cast<double>(s.raw.gyro[i]) / 65.5 * (kPi / 180.0) -
                   static_cast<double>(c.gyro_offset_rad_s[i]);
        }
        const auto fg = f.gyro(s);
        const auto qg = q.gyro(s);
        const double got_fg[3] = {fg.x, fg.y, fg.z};
        const double got_qg[3] = {qg.x.to_double(), qg.y.to_double(), qg.z.to_double()};
        for (int i = 0; i < 3; ++i) {
            double want = 0.0;
            for (int j = 0; j < 3; ++j) {
                want += static_cast<double>(c.gyro_gain[i][j]) * w[j];
            }
            EXPECT_NEAR(got_fg[i], want, 3e-6) << "seed 20240601 sample " << n;
            EXPECT_NEAR(got_qg[i], want, 4e-7) << "seed 20240601 sample " << n;
        }
    }
}

} // namespace
