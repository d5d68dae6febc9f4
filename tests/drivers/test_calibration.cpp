// Gyro bias calibration at rest: offsets written in +-1000 dps units so the bias vanishes;
// refused with the reason when the device moves; kept across a re-initialisation. Runs on
// synthetic streams (seeded noise) and on the real MPU-6050 recordings.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "drivers/mpu6050/calibration.hpp"
#include "drivers/mpu6050/registers.hpp"
#include "fixture.hpp"
#include "host_sim/lib/sample_csv.hpp"
#include "host_sim/lib/sample_stream.hpp"

namespace {

using namespace driver_test;
using mpu6050::ErrorCode;
using mpu6050::MotionReason;

mpu6050::sim::ModelOptions at_driver_scale() {
    mpu6050::sim::ModelOptions o;
    o.stream_accel = mpu6050::AccelRange::G4;
    o.stream_gyro = mpu6050::GyroRange::Dps500;
    return o;
}

std::vector<mpu6050::sim::ModelSample> still(std::uint32_t seed, std::size_t n,
                                             std::int16_t az = 8192) {
    std::mt19937 rng{seed};
    std::normal_distribution<double> noise{0.0, 2.0};
    std::vector<mpu6050::sim::ModelSample> s;
    for (std::size_t i = 0; i < n; ++i) {
        const auto jitter = [&] { return static_cast<std::int16_t>(std::lround(noise(rng))); };
        s.push_back({jitter(), jitter(), static_cast<std::int16_t>(az + jitter()), -3920,
                     static_cast<std::int16_t>(60 + jitter()),
                     static_cast<std::int16_t>(-33 + jitter()),
                     static_cast<std::int16_t>(12 + jitter())});
    }
    return s;
}

double dps(fusion::fixed::Q24 rad_s) {
    return rad_s.to_double() * 180.0 / 3.14159265358979323846;
}

double mean_gyro(Rig& rig, int axis, int n) {
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
        rig.clock.advance_us(rig.driver.sample_period_us());
        const auto r = rig.driver.read();
        EXPECT_TRUE(r.ok());
        sum += r.ok() ? r.value().raw.gyro[axis] : 0.0;
    }
    return sum / n;
}

TEST(Mpu6050Calibration, RemovesTheBiasAtRest) {
    const std::uint32_t seed = 20261213;
    std::printf("seed %u\n", seed);
    Rig rig{mpu6050::Config{}, at_driver_scale()};
    ASSERT_TRUE(rig.driver.init().ok());
    rig.model.serve(still(seed, 2000));
    const auto c = rig.driver.calibrate_gyro_bias();
    ASSERT_TRUE(c.ok()) << mpu6050::to_string(c.error().code);
    EXPECT_NEAR(dps(c.value().bias_rad_s[0]), 60.0 / 65.5, 0.01);
    EXPECT_NEAR(dps(c.value().bias_rad_s[1]), -33.0 / 65.5, 0.01);
    // Offset units: 32.8 LSB per deg/s, negated to cancel.
    EXPECT_EQ(c.value().offsets[0], static_cast<std::int16_t>(std::lround(-60.0 / 65.5 * 32.8)));
    EXPECT_EQ(rig.model.reg(mpu6050::addr(mpu6050::Reg::XG_OFFS_USRH)),
              static_cast<std::uint8_t>(static_cast<std::uint16_t>(c.value().offsets[0]) >> 8));
    for (int axis = 0; axis < 3; ++axis) {
        EXPECT_NEAR(mean_gyro(rig, axis, 200), 0.0, 1.2) << "residual within one offset step";
    }
}

TEST(Mpu6050Calibration, RefusesWhenTheGyroMoves) {
    Rig rig{mpu6050::Config{}, at_driver_scale()};
    ASSERT_TRUE(rig.driver.init().ok());
    auto s = still(1, 2000);
    for (std::size_t i = 0; i < s.size(); ++i) {
        s[i].gz = static_cast<std::int16_t>(i * 2); // a slow turn about z
    }
    rig.model.serve(s);
    const auto c = rig.driver.calibrate_gyro_bias();
    ASSERT_FALSE(c.ok());
    EXPECT_EQ(c.error().code, ErrorCode::Moving);
    EXPECT_EQ(c.error().value, static_cast<std::uint8_t>(MotionReason::GyroSpread));
    EXPECT_EQ(c.error().reg, mpu6050::addr(mpu6050::Reg::GYRO_ZOUT_H));
    EXPECT_FALSE(rig.driver.has_gyro_offsets()) << "nothing written on refusal";
    EXPECT_EQ(rig.model.reg(mpu6050::addr(mpu6050::Reg::ZG_OFFS_USRH)), 0);
}

TEST(Mpu6050Calibration, RefusesWhenTheAccelerometerIsShaken) {
    Rig rig{mpu6050::Config{}, at_driver_scale()};
    ASSERT_TRUE(rig.driver.init().ok());
    auto s = still(2, 2000);
    for (std::size_t i = 0; i < s.size(); i += 50) {
        s[i].az = 12000; // taps
    }
    rig.model.serve(s);
    const auto c = rig.driver.calibrate_gyro_bias();
    ASSERT_FALSE(c.ok());
    EXPECT_EQ(c.error().value, static_cast<std::uint8_t>(MotionReason::AccelSpread));
}

TEST(Mpu6050Calibration, RefusesWhenGravityIsNotOneG) {
    Rig rig{mpu6050::Config{}, at_driver_scale()};
    ASSERT_TRUE(rig.driver.init().ok());
    rig.model.serve(still(3, 2000, 16384)); // reads 2 g at rest: wrong scale or in free fall
    const auto c = rig.driver.calibrate_gyro_bias();
    ASSERT_FALSE(c.ok());
    EXPECT_EQ(c.error().value, static_cast<std::uint8_t>(MotionReason::NotOneG));
}

TEST(Mpu6050Calibration, OffsetsAreRewrittenAfterASilentReset) {
    Rig rig{mpu6050::Config{}, at_driver_scale()};
    ASSERT_TRUE(rig.driver.init().ok());
    rig.model.serve(still(4, 5000));
    const auto c = rig.driver.calibrate_gyro_bias();
    ASSERT_TRUE(c.ok());
    rig.model.brown_out(); // DEVICE_RESET-like: clears XG_OFFS_USR
    EXPECT_EQ(rig.model.reg(mpu6050::addr(mpu6050::Reg::XG_OFFS_USRL)), 0);
    rig.clock.advance_us(rig.driver.sample_period_us());
    EXPECT_FALSE(rig.driver.read().ok());
    rig.clock.advance_us(rig.driver.sample_period_us());
    ASSERT_TRUE(rig.driver.read().ok());
    const auto u = static_cast<std::uint16_t>(c.value().offsets[0]);
    EXPECT_EQ(rig.model.reg(mpu6050::addr(mpu6050::Reg::XG_OFFS_USRH)), u >> 8);
    EXPECT_EQ(rig.model.reg(mpu6050::addr(mpu6050::Reg::XG_OFFS_USRL)), u & 0xFF);
}

/// The driver over a real MPU-6050 recording served at its logged times and ranges.
struct RealRig {
    explicit RealRig(const std::string& file) {
        const auto loaded =
            imu_sim::load_sample_csv(std::string(TEST_DATA_DIR) + "/mpu6050_real/" + file);
        EXPECT_TRUE(loaded.file) << loaded.error;
        if (loaded.file) {
            stream = imu_sim::to_model_stream(*loaded.file);
        }
        config.accel_range = stream.accel_range;
        config.gyro_range = stream.gyro_range;
        config.sample_rate_hz = 100;
        rig = std::make_unique<Rig>(config, imu_sim::model_options_for(stream));
    }
    imu_sim::ModelStream stream;
    mpu6050::Config config;
    std::unique_ptr<Rig> rig;
};

TEST(Mpu6050Calibration, AcceptsTheRealUnmovedRecording) {
    RealRig real{"sunsided_unmoved-with-x-pointing-forward.csv.gz"};
    ASSERT_TRUE(real.rig->driver.init().ok());
    real.rig->model.serve(real.stream.samples, real.stream.times_us);
    mpu6050::CalibrationOptions o;
    o.samples = 100;
    const auto c = real.rig->driver.calibrate_gyro_bias(o);
    ASSERT_TRUE(c.ok()) << mpu6050::to_string(c.error().code) << " reason " << int(c.error().value);
    // The recording's first rows: gx about 600 LSB at 131 LSB/(deg/s), i.e. about 4.6 deg/s.
    EXPECT_NEAR(dps(c.value().bias_rad_s[0]), 4.6, 0.3);
}

TEST(Mpu6050Calibration, RefusesTheRealRotationRecording) {
    RealRig real{"sunsided_rotate-ccw-around-z-pointing-up.csv.gz"};
    ASSERT_TRUE(real.rig->driver.init().ok());
    real.rig->model.serve(real.stream.samples, real.stream.times_us);
    mpu6050::CalibrationOptions o;
    o.samples = 100;
    const auto c = real.rig->driver.calibrate_gyro_bias(o);
    ASSERT_FALSE(c.ok());
    EXPECT_EQ(c.error().code, ErrorCode::Moving);
}

TEST(StillWindow, IntegerSquareRootIsTheFloorOfTheRoot) {
    for (std::uint64_t v = 0; v < 200000; ++v) {
        const auto r = mpu6050::isqrt32(static_cast<std::uint32_t>(v));
        ASSERT_LE(std::uint64_t{r} * r, v) << v;
        ASSERT_GT((std::uint64_t{r} + 1) * (r + 1), v) << v;
    }
    for (const std::uint32_t v : {3u * 32768u * 32768u, 0xFFFFFFFFu, 1073741824u, 1073741823u}) {
        EXPECT_EQ(mpu6050::isqrt32(v),
                  static_cast<std::uint32_t>(std::floor(std::sqrt(double(v)))));
    }
}

TEST(StillWindow, MeansAndOffsetUnitsMatchTheFloatingPointFormulas) {
    std::mt19937 rng{7};
    std::uniform_int_distribution<int> noise{-40, 40};
    mpu6050::StillWindow w;
    double sum_g[3] = {};
    double sum_a[3] = {};
    const int base_g[3] = {600, -7, 147};
    const int base_a[3] = {120, -80, 8192 - 300};
    const int n = 4999;
    for (int k = 0; k < n; ++k) {
        mpu6050::RawSample r{};
        for (int i = 0; i < 3; ++i) {
            r.gyro[i] = static_cast<std::int16_t>(base_g[i] + noise(rng));
            r.accel[i] = static_cast<std::int16_t>(base_a[i] + noise(rng));
            sum_g[i] += r.gyro[i];
            sum_a[i] += r.accel[i];
        }
        w.add(r);
    }
    for (unsigned i = 0; i < 3; ++i) {
        const double g = sum_g[i] / n / 65.5; // +-500 dps: 65.5 LSB per deg/s (PS 6.1)
        EXPECT_NEAR(dps(w.gyro_mean(i, mpu6050::GyroRange::Dps500)), g, 1e-5) << i;
        EXPECT_NEAR(w.accel_mean(i, mpu6050::AccelRange::G4).to_double(), sum_a[i] / n / 8192.0,
                    1e-6)
            << i;
        // Offset registers: 32.8 LSB per deg/s at +-1000 dps, negated (RM 4.1).
        EXPECT_EQ(w.offset_units(i, mpu6050::GyroRange::Dps500), std::lround(-g * 32.8)) << i;
    }
    const auto v = w.check({}, mpu6050::GyroRange::Dps500, mpu6050::AccelRange::G4);
    EXPECT_TRUE(v.still) << "80 LSB spread = 1.2 deg/s < 2; |a| = 0.97 g";
}

TEST(StillWindow, ThresholdsAreTheDocumentedOnes) {
    // A gyro spread of exactly 2 deg/s at +-250 dps (262 LSB) passes, 263 LSB does not.
    const auto spread = [](std::int16_t hi) {
        mpu6050::StillWindow w;
        w.add({{0, 0, 16384}, 0, {0, 0, 0}});
        w.add({{0, 0, 16384}, 0, {hi, 0, 0}});
        return w.check({}, mpu6050::GyroRange::Dps250, mpu6050::AccelRange::G2);
    };
    EXPECT_TRUE(spread(262).still);
    EXPECT_FALSE(spread(263).still);
    EXPECT_EQ(spread(263).reason, MotionReason::GyroSpread);
    // 1 g +- 100 mg: 1.1 g passes at +-2 g, 1.11 g does not (NotOneG).
    const auto gravity = [](std::int16_t z) {
        mpu6050::StillWindow w;
        w.add({{0, 0, z}, 0, {0, 0, 0}});
        return w.check({}, mpu6050::GyroRange::Dps250, mpu6050::AccelRange::G2);
    };
    EXPECT_TRUE(gravity(18022).still);
    EXPECT_EQ(gravity(18187).reason, MotionReason::NotOneG);
    EXPECT_FALSE(
        mpu6050::StillWindow{}.check({}, mpu6050::GyroRange::Dps250, mpu6050::AccelRange::G2).still)
        << "an empty window is not still";
}

TEST(AccelOffsetRegisters, AreTheFamilysAndReadBack) {
    // MPU-6050: 0x06/0x08/0x0A; 6500 class: 0x77/0x7A/0x7D (MPU-6500 register map 4.30-4.32).
    for (const std::uint8_t who : {std::uint8_t{0x68}, std::uint8_t{0x70}}) {
        mpu6050::sim::ModelOptions o = at_driver_scale();
        o.who_am_i = who;
        mpu6050::Config config;
        config.accept = mpu6050::AcceptSet::all_known();
        Rig rig{config, o};
        std::int16_t now[3];
        EXPECT_EQ(rig.driver.read_accel_offsets(now).error().code, ErrorCode::NotReady);
        ASSERT_TRUE(rig.driver.init().ok());
        ASSERT_TRUE(rig.driver.read_accel_offsets(now).ok());
        EXPECT_EQ(now[0], 0x1001) << "the model's factory trim";
        const std::int16_t want[3] = {0x0FE1, 0x1101, -2};
        ASSERT_TRUE(rig.driver.write_accel_offsets(want).ok());
        const std::uint8_t base = who == 0x68 ? 0x06 : 0x77;
        const std::uint8_t step = who == 0x68 ? 2 : 3;
        EXPECT_EQ(rig.model.reg(base), 0x0F);
        EXPECT_EQ(rig.model.reg(base + 1), 0xE1);
        EXPECT_EQ(rig.model.reg(static_cast<std::uint8_t>(base + 2 * step)), 0xFF);
        EXPECT_EQ(rig.model.reg(static_cast<std::uint8_t>(base + 2 * step + 1)), 0xFE);
    }
}

TEST(AccelOffsetRegisters, AWriteThatDoesNotStickIsAMismatch) {
    Rig rig{mpu6050::Config{}, at_driver_scale()};
    ASSERT_TRUE(rig.driver.init().ok());
    // Flip a bit of the first register's written low byte on the bus: the read-back differs.
    rig.faults.add({hal::host::BusFault::Kind::BitFlip, rig.transactions(), 1, 2, 3, true});
    const std::int16_t want[3] = {0x1001, 0x1101, 0x1201};
    const auto s = rig.driver.write_accel_offsets(want);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().code, ErrorCode::ConfigMismatch);
    EXPECT_EQ(s.error().reg, 0x06);
}

TEST(StillWindow, AccelThresholdsAreTheDocumentedOnes) {
    const auto window = [](std::int16_t z0, std::int16_t z1) {
        mpu6050::StillWindow w;
        w.add({{0, 0, z0}, 0, {0, 0, 0}});
        w.add({{0, 0, z1}, 0, {0, 0, 0}});
        return w.check({}, mpu6050::GyroRange::Dps250, mpu6050::AccelRange::G2);
    };
    // |a| spread of 50 mg (819.2 LSB at +-2 g): 819 passes, 820 does not.
    EXPECT_TRUE(window(16384 - 409, 16384 + 410).still);
    EXPECT_EQ(window(16384 - 410, 16384 + 410).reason, MotionReason::AccelSpread);
    // Mean within 100 mg of 1 g (1638.4 LSB): 18022 passes, 18023 does not.
    EXPECT_TRUE(window(18022, 18022).still);
    EXPECT_EQ(window(18023, 18023).reason, MotionReason::NotOneG);
    EXPECT_TRUE(window(14746, 14746).still);
    EXPECT_EQ(window(14745, 14745).reason, MotionReason::NotOneG);
}

} // namespace
