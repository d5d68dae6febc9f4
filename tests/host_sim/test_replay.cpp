// replay_samples(): one estimate per row, the header's scales and rate, the filter registry.
#include <gtest/gtest.h>

#include <cmath>

#include "host_sim/lib/filter_replay.hpp"

namespace {

imu_sim::SampleFile level_file(int n) {
    imu_sim::SampleFile f;
    f.sample_rate_hz = 100.0;
    f.accel_fs_g = 2;
    f.gyro_fs_dps = 250;
    for (int i = 0; i < n; ++i) {
        // 131 LSB = 1 deg/s about z, accel 1 g on z (16384 LSB at +-2 g)
        f.rows.push_back({i * 0.01, 0, 0, 16384, 0, 0, 0, 131, NAN, NAN, NAN, NAN, false});
    }
    return f;
}

TEST(Replay, GivesOneEstimatePerRowUsingHeaderScalesAndRate) {
    const auto f = level_file(1000); // 10 s at 1 deg/s about z
    for (const auto& name : imu_sim::filter_names()) {
        imu_sim::FilterOptions o;
        o.kind = *imu_sim::filter_from_name(name);
        if (o.kind == imu_sim::FilterKind::Robust || o.kind == imu_sim::FilterKind::RobustFixed) {
            continue; // the rest detector would (rightly) learn a constant rate about gravity
        }
        const auto r = imu_sim::replay_samples(f, o);
        ASSERT_TRUE(r.error.empty()) << r.error;
        ASSERT_EQ(r.rows.size(), 1000u);
        const auto& last = r.rows.back();
        // 1000 samples x 0.01 s x 1 deg/s = 10 deg about z: q = (cos 5, 0, 0, sin 5)
        EXPECT_NEAR(2 * std::atan2(last.qz, last.qw) * 180 / M_PI, 10.0, 0.01) << name;
    }
}

TEST(Replay, GivesTheBiasEstimateAfterEveryRow) {
    // At rest and level with a constant 1 deg/s on x: the rest detector engages after its
    // 1.5 s and moves the bias toward the gyro mean with a 2 s time constant.
    auto f = level_file(1000);
    for (auto& r : f.rows) {
        r.gx = 131;
        r.gz = 0;
    }
    const auto r = imu_sim::replay_samples(f, {});
    ASSERT_TRUE(r.error.empty()) << r.error;
    ASSERT_EQ(r.bias_rad_s.size(), r.rows.size());
    EXPECT_EQ(r.bias_rad_s.front()[0], 0.0); // nothing learnt from the first sample
    EXPECT_EQ(r.bias_rad_s.back(), r.final_bias_rad_s);
    const double deg = M_PI / 180;
    EXPECT_NEAR(r.bias_rad_s.back()[0], 1.0 * deg, 0.05 * deg); // 1 - exp(-8 s / 2 s) = 0.98
    EXPECT_NEAR(r.bias_rad_s.back()[1], 0.0, 1e-6);
    EXPECT_NEAR(r.bias_rad_s.back()[2], 0.0, 1e-6);
    EXPECT_LT(r.bias_rad_s[100][0], r.bias_rad_s[900][0]); // it grows with time
}

TEST(Replay, RejectsBadHeaders) {
    auto f = level_file(3);
    f.gyro_fs_dps = 300;
    EXPECT_NE(imu_sim::replay_samples(f, {}).error.find("gyro_fs_dps"), std::string::npos);
    f = level_file(3);
    f.sample_rate_hz = 0;
    EXPECT_NE(imu_sim::replay_samples(f, {}).error.find("sample_rate_hz"), std::string::npos);
}

TEST(FilterRegistry, SettingsOverridesChangeTheFilterAndUnknownNamesAreErrors) {
    imu_sim::FilterOptions o;
    std::string err;
    ASSERT_TRUE(imu_sim::parse_settings_overrides("accel_tau_s=1.5,rest_bias=0", o, err)) << err;
    ASSERT_EQ(o.set.size(), 2u);
    EXPECT_EQ(o.set[0].first, "accel_tau_s");
    EXPECT_EQ(o.set[0].second, 1.5);
    EXPECT_NE(imu_sim::make_filter(o, err), nullptr) << err;
    // A constant 1 deg/s about z with the rest detector off is integrated, not learnt as bias.
    const auto f = level_file(1000);
    o.kind = imu_sim::FilterKind::Robust;
    const auto r = imu_sim::replay_samples(f, o);
    ASSERT_TRUE(r.error.empty()) << r.error;
    EXPECT_NEAR(2 * std::atan2(r.rows.back().qz, r.rows.back().qw) * 180 / M_PI, 10.0, 0.01);
    imu_sim::FilterOptions bad;
    EXPECT_FALSE(imu_sim::parse_settings_overrides("zeta", bad, err));
    ASSERT_TRUE(imu_sim::parse_settings_overrides("nope=1", bad, err));
    EXPECT_EQ(imu_sim::make_filter(bad, err), nullptr);
    EXPECT_NE(err.find("unknown setting 'nope'"), std::string::npos) << err;
}

TEST(FilterRegistry, RejectsAGainBeyondTheFloatRange) {
    imu_sim::FilterOptions o;
    o.beta = 1e300;
    std::string err;
    EXPECT_EQ(imu_sim::make_filter(o, err), nullptr);
    EXPECT_NE(err.find("out of the float range"), std::string::npos) << err;
}

TEST(FilterRegistry, KnowsTheFourNamesAndRejectsOthers) {
    for (const char* n : {"classic", "robust", "classic-fixed", "robust-fixed"}) {
        const auto k = imu_sim::filter_from_name(n);
        ASSERT_TRUE(k) << n;
        EXPECT_STREQ(imu_sim::filter_name(*k), n);
    }
    EXPECT_FALSE(imu_sim::filter_from_name("madgwick"));
    std::string err;
    imu_sim::FilterOptions o;
    o.beta = -3.0;
    EXPECT_EQ(imu_sim::make_filter(o, err), nullptr);
    EXPECT_NE(err.find("beta"), std::string::npos);
}

} // namespace
