// imu-sim gen: motion scenarios and the MPU-6050 sensor model against closed-form truths.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "fusion/axis_angle.hpp"
#include "fusion/filter/robust.hpp"
#include "host_sim/lib/generate.hpp"

namespace {
using imu_sim::generate;
using imu_sim::ScenarioOptions;
using imu_sim::SensorModelConfig;
constexpr double kPi = 3.14159265358979323846;

ScenarioOptions scenario(const char* name, double duration_s, std::uint64_t seed = 1) {
    ScenarioOptions o;
    o.name = name;
    o.duration_s = duration_s;
    o.seed = seed;
    return o;
}

SensorModelConfig ideal_sensor() {
    SensorModelConfig c;
    c.ideal = true;
    return c;
}

TEST(Generate, IdealConstantRotationGivesTheDatasheetRawRateAndTheClosedFormTruth) {
    auto o = scenario("rotate-z", 6.0);
    o.rate_dps = 90.0;
    const auto g = generate(o, ideal_sensor());
    ASSERT_TRUE(g.error.empty()) << g.error;
    ASSERT_EQ(g.file.rows.size(), 1201U); // 6 s at 200 Hz, both ends
    for (const auto& r : g.file.rows) {
        if (r.t_s < o.rest_s) {
            EXPECT_EQ(r.gz, 0);
            continue;
        }
        EXPECT_EQ(r.gz, 5895); // 90 dps x 65.5 LSB/dps (FS_SEL=1), PS Table 6.1
        EXPECT_EQ(r.gx, 0);
        // z up and rotating about z: the accelerometer reads +1 g = 8192 LSB at +-4 g on z.
        EXPECT_EQ(r.az, 8192);
        const double angle = 90.0 * kPi / 180.0 * (r.t_s - o.rest_s);
        // q and -q are one orientation (the truth is written with w >= 0).
        EXPECT_NEAR(std::abs(r.qw * std::cos(angle / 2) + r.qz * std::sin(angle / 2)), 1.0, 1e-9);
    }
}

TEST(Generate, StaticTiltPutsGravityWhereTheTruthSaysUpIs) {
    auto o = scenario("static", 1.0);
    o.roll_deg = 30.0;
    o.tilt_given = true;
    auto sensor = ideal_sensor();
    sensor.accel_fs_g = 2; // 16384 LSB/g
    const auto g = generate(o, sensor);
    ASSERT_TRUE(g.error.empty());
    const auto& r = g.file.rows.front();
    // Rolled 30 degrees about x: up in sensor coordinates is (0, sin 30, cos 30).
    EXPECT_EQ(r.ax, 0);
    EXPECT_EQ(r.ay, static_cast<std::int16_t>(std::lround(16384 * 0.5)));
    EXPECT_EQ(r.az, static_cast<std::int16_t>(std::lround(16384 * std::sqrt(3.0) / 2)));
    // 25 C in TEMP_OUT: (25 - 36.53) * 340 = -3920 (the constant of tests/data/broad).
    EXPECT_EQ(r.temp, -3920);
}

TEST(Generate, SmoothMotionGyroIntegratesToTheTruthOrientation) {
    const auto g = generate(scenario("smooth", 20.0, 7), ideal_sensor());
    ASSERT_TRUE(g.error.empty());
    using Q = fusion::Quaternion<double>;
    const auto& rows = g.file.rows;
    Q q{rows[0].qw, rows[0].qx, rows[0].qy, rows[0].qz};
    const double lsb_rad = kPi / 180.0 / 65.5;
    double worst_deg = 0;
    for (std::size_t i = 1; i < rows.size(); ++i) {
        // Trapezoidal body rate over the step, integrated as one rotation vector.
        const auto& a = rows[i - 1];
        const auto& b = rows[i];
        const fusion::Vec3<double> w{(a.gx + b.gx) * 0.5 * lsb_rad, (a.gy + b.gy) * 0.5 * lsb_rad,
                                     (a.gz + b.gz) * 0.5 * lsb_rad};
        q = (q * fusion::from_rotation_vector(w * (b.t_s - a.t_s))).normalized();
        const Q truth{b.qw, b.qx, b.qy, b.qz};
        const double d = std::abs(q.dot(truth));
        worst_deg = std::max(worst_deg, 2 * std::acos(std::min(1.0, d)) * 180 / kPi);
    }
    // Only gyro quantisation (1/65.5 dps) and the integration rule separate the two.
    EXPECT_LT(worst_deg, 1.0);
}

TEST(Generate, SameSeedReproducesDifferentSeedDiffers) {
    const auto a = generate(scenario("smooth", 5.0, 11), SensorModelConfig{});
    const auto b = generate(scenario("smooth", 5.0, 11), SensorModelConfig{});
    const auto c = generate(scenario("smooth", 5.0, 12), SensorModelConfig{});
    ASSERT_EQ(a.file.rows.size(), b.file.rows.size());
    bool all_same = true;
    bool any_differs = false;
    for (std::size_t i = 0; i < a.file.rows.size(); ++i) {
        all_same = all_same && a.file.rows[i].gx == b.file.rows[i].gx &&
                   std::memcmp(&a.file.rows[i].t_s, &b.file.rows[i].t_s, sizeof(double)) == 0;
        any_differs = any_differs || a.file.rows[i].gx != c.file.rows[i].gx;
    }
    EXPECT_TRUE(all_same);
    EXPECT_TRUE(any_differs);
}

TEST(Generate, NoGyroBiasChangesTheGyroByTheTrueBiasAndNothingElse) {
    // The same seed with and without gyro bias: every other error and random draw is the same,
    // so the accelerometer, temperature and times are identical and the gyro differs by the
    // model's true bias (within one LSB of quantisation).
    SensorModelConfig off;
    off.gyro_bias = false;
    std::string error;
    auto with = imu_sim::Generator::create(scenario("smooth", 20.0, 3), SensorModelConfig{}, error);
    auto without = imu_sim::Generator::create(scenario("smooth", 20.0, 3), off, error);
    ASSERT_TRUE(with && without);
    constexpr double kLsbPerRad = 65.5 * 180.0 / kPi; // the default 500 deg/s range
    imu_sim::SampleRow a{};
    imu_sim::SampleRow b{};
    double largest_bias = 0.0;
    while (with->next(a)) {
        ASSERT_TRUE(without->next(b));
        ASSERT_EQ(a.ax, b.ax);
        ASSERT_EQ(a.az, b.az);
        ASSERT_EQ(a.temp, b.temp);
        ASSERT_EQ(std::memcmp(&a.t_s, &b.t_s, sizeof(double)), 0);
        const fusion::Vec3<double> bias = with->gyro_bias_rad_s();
        const fusion::Vec3<double> none = without->gyro_bias_rad_s();
        ASSERT_DOUBLE_EQ(none.x, 0.0);
        ASSERT_NEAR(a.gx - b.gx, bias.x * kLsbPerRad, 1.0);
        ASSERT_NEAR(a.gz - b.gz, bias.z * kLsbPerRad, 1.0);
        largest_bias = std::max(largest_bias, std::fabs(bias.x));
    }
    EXPECT_GT(largest_bias, 0.0);
}

TEST(Generate, RestDetectorLearnsTheModelsTrueGyroBias) {
    // The realistic sensor (2 deg/s bias, 1 sigma) held still for 10 s: at the end of the rest
    // the robust filter's bias estimate is the model's true bias (truth columns
    // gyro_bias_*_rad_s of gen --truth) within 0.1 deg/s on every axis, for seeds 1-5 (the
    // rest detector engages after 2 s and converges with 2 s; measured worst 0.077 deg/s).
    constexpr double kDeg = kPi / 180.0;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        ScenarioOptions o = scenario("smooth", 10.0, seed);
        o.rest_s = 10.0;
        std::string error;
        auto gen = imu_sim::Generator::create(o, SensorModelConfig{}, error);
        ASSERT_TRUE(gen) << error;
        fusion::filter::Robust<float> filter;
        const double gyro_rad_per_lsb = kDeg / 65.5;
        const double accel_g_per_lsb = 4.0 / 32768.0;
        const auto f = [](double v) { return static_cast<float>(v); };
        imu_sim::SampleRow row{};
        while (gen->next(row)) {
            filter.update({f(row.gx * gyro_rad_per_lsb), f(row.gy * gyro_rad_per_lsb),
                           f(row.gz * gyro_rad_per_lsb)},
                          {f(row.ax * accel_g_per_lsb), f(row.ay * accel_g_per_lsb),
                           f(row.az * accel_g_per_lsb)},
                          0.005f);
        }
        const fusion::Vec3<double> truth = gen->gyro_bias_rad_s();
        const auto& b = filter.bias();
        EXPECT_NEAR(static_cast<double>(b.x), truth.x, 0.1 * kDeg) << "seed " << seed;
        EXPECT_NEAR(static_cast<double>(b.y), truth.y, 0.1 * kDeg) << "seed " << seed;
        EXPECT_NEAR(static_cast<double>(b.z), truth.z, 0.1 * kDeg) << "seed " << seed;
    }
}

TEST(Generate, NoiseMatchesTheSpecifiedDensity) {
    SensorModelConfig sensor;
    sensor.gyro_bias_walk_dps_rts = 0.0;
    sensor.temp_drift_c_per_min = 0.0;
    sensor.gyro_fs_dps = 250; // 131 LSB/dps: the noise spans several LSB
    const auto g = generate(scenario("static", 60.0), sensor);
    double sum = 0;
    double sum2 = 0;
    for (const auto& r : g.file.rows) {
        sum += r.gx;
        sum2 += static_cast<double>(r.gx) * r.gx;
    }
    const double n = static_cast<double>(g.file.rows.size());
    const double sigma_dps = std::sqrt(sum2 / n - (sum / n) * (sum / n)) / 131.0;
    // 0.005 dps/sqrt(Hz) over a 100 Hz bandwidth: 0.05 dps rms (PS Table 6.1 "total RMS noise").
    EXPECT_NEAR(sigma_dps, 0.05, 0.006);
}

TEST(Generate, RatesBeyondFullScaleSaturateAtInt16) {
    auto o = scenario("rotate-x", 3.0);
    o.rate_dps = 600.0;
    const auto g = generate(o, ideal_sensor()); // +-500 dps
    EXPECT_EQ(g.file.rows.back().gx, 32767);
    o.rate_dps = -600.0;
    EXPECT_EQ(generate(o, ideal_sensor()).file.rows.back().gx, -32768);
}

TEST(Generate, RejectsUnknownScenariosAndBadDurations) {
    EXPECT_NE(generate(scenario("spin-forever", 1.0), SensorModelConfig{}).error.find("unknown"),
              std::string::npos);
    EXPECT_FALSE(generate(scenario("static", 0.0), SensorModelConfig{}).error.empty());
    EXPECT_FALSE(generate(scenario("static", std::nan("")), SensorModelConfig{}).error.empty());
}

} // namespace
