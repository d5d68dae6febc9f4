// The filters' settings -> coefficients conversion (Robust<T>::coefficients, Classic<T>):
// float coefficients are computed in float (so configure() on the Cortex-M4F links no soft
// double). Reference: the former computation, every intermediate in double and rounded to T once
// at the end (written out again here, independent of the header). For the default settings the
// float and fixed-point values must equal the reference bit for bit (the recorded accuracy and
// the host-vs-QEMU identity rest on them); for other settings the float quotients are exact and
// the products within 2 ulp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "fusion/filter/classic.hpp"
#include "fusion/filter/robust.hpp"

namespace {
using fusion::filter::Classic;
using fusion::filter::ClassicSettings;
using fusion::filter::Robust;
using fusion::filter::RobustSettings;
using fusion::fixed::Q24;

/// Every coefficient of Robust as double, in declaration order, from the former all-double
/// formulas (rounding to T is left to the caller).
struct Reference {
    double beta, max_dt, inv_accel_tau, inv_accel_rotation, startup_gain, startup_time,
        startup_slope, zeta;
    double rest_dev2, rest_max2, rest_acc2, rest_time, inv_rest_lpf_tau, inv_rest_bias_tau;
    double reject_lo2, reject_hi2, gyro_limit, recovery_time;
};

Reference reference(const RobustSettings& s, double dt_limit) {
    const double deg = 3.14159265358979323846 / 180.0;
    const auto d = [](float v) { return static_cast<double>(v); };
    const double dev = d(s.rest_gyro_dev_dps) * deg;
    const double mx = d(s.rest_gyro_max_dps) * deg;
    const double acc = d(s.rest_accel_g);
    const double rj = d(s.accel_reject_g);
    return {d(s.beta),
            d(s.max_dt_s) < dt_limit ? d(s.max_dt_s) : dt_limit,
            s.accel_tau_s > 0.0f ? 1.0 / d(s.accel_tau_s) : 0.0,
            s.accel_rotation_rad > 0.0f ? 1.0 / d(s.accel_rotation_rad) : 0.0,
            d(s.startup_gain),
            d(s.startup_time_s),
            s.startup_time_s > 0.0f ? d(s.startup_gain - s.beta) / d(s.startup_time_s) : 0.0,
            d(s.zeta),
            dev * dev,
            mx * mx,
            acc * acc,
            d(s.rest_time_s),
            1.0 / d(s.rest_lpf_tau_s),
            1.0 / d(s.rest_bias_tau_s),
            rj < 1.0 ? (1.0 - rj) * (1.0 - rj) : 0.0,
            (1.0 + rj) * (1.0 + rj),
            0.98 * d(s.gyro_range_dps) * deg,
            d(s.recovery_time_s)};
}

struct Named {
    const char* name;
    double reference;
    float value;
};

std::vector<Named> pair_up(const Reference& r, const Robust<float>::Coefficients& c) {
    return {{"beta", r.beta, c.beta},
            {"max_dt", r.max_dt, c.max_dt},
            {"inv_accel_tau", r.inv_accel_tau, c.inv_accel_tau},
            {"inv_accel_rotation", r.inv_accel_rotation, c.inv_accel_rotation},
            {"startup_gain", r.startup_gain, c.startup_gain},
            {"startup_time", r.startup_time, c.startup_time},
            {"startup_slope", r.startup_slope, c.startup_slope},
            {"zeta", r.zeta, c.zeta},
            {"rest_dev2", r.rest_dev2, c.rest_dev2},
            {"rest_max2", r.rest_max2, c.rest_max2},
            {"rest_acc2", r.rest_acc2, c.rest_acc2},
            {"rest_time", r.rest_time, c.rest_time},
            {"inv_rest_lpf_tau", r.inv_rest_lpf_tau, c.inv_rest_lpf_tau},
            {"inv_rest_bias_tau", r.inv_rest_bias_tau, c.inv_rest_bias_tau},
            {"reject_lo2", r.reject_lo2, c.reject_lo2},
            {"reject_hi2", r.reject_hi2, c.reject_hi2},
            {"gyro_limit", r.gyro_limit, c.gyro_limit},
            {"recovery_time", r.recovery_time, c.recovery_time}};
}

std::uint32_t bits(float v) {
    std::uint32_t u = 0;
    std::memcpy(&u, &v, sizeof u);
    return u;
}

/// Distance in units in the last place between two finite floats of the same sign.
std::uint32_t ulps(float a, float b) {
    const std::uint32_t x = bits(a), y = bits(b);
    return x > y ? x - y : y - x;
}

void expect_same_bits(const Robust<float>::Coefficients& a, const Robust<float>::Coefficients& b) {
    const Reference unused{};
    const auto fa = pair_up(unused, a);
    const auto fb = pair_up(unused, b);
    for (std::size_t i = 0; i < fa.size(); ++i) {
        EXPECT_EQ(bits(fa[i].value), bits(fb[i].value)) << fa[i].name;
    }
    EXPECT_EQ(a.init_from_accel, b.init_from_accel);
    EXPECT_EQ(a.rest_bias, b.rest_bias);
    EXPECT_EQ(a.reject, b.reject);
}

/// Settings read through a volatile, so that the compiler cannot fold coefficients() at compile
/// time: this is the run-time path configure() takes.
RobustSettings at_run_time(const RobustSettings& s) {
    volatile float beta = s.beta;
    RobustSettings r = s;
    r.beta = beta;
    return r;
}

TEST(FilterCoefficients, FloatDefaultsEqualTheAllDoubleComputationBitForBit) {
    const Reference r = reference(RobustSettings{}, 100.0);
    for (const Named& f : pair_up(r, Robust<float>::default_coefficients)) {
        EXPECT_EQ(bits(f.value), bits(static_cast<float>(f.reference))) << f.name;
    }
}

TEST(FilterCoefficients, FloatDefaultsEqualWhatConfigureComputesAtRunTime) {
    expect_same_bits(Robust<float>::coefficients(at_run_time(RobustSettings{})),
                     Robust<float>::default_coefficients);
}

TEST(FilterCoefficients, AConfiguredFloatFilterRunsLikeTheDefaultOne) {
    // configure(RobustSettings{}) at run time and the constructor's constexpr defaults must give
    // the same filter: identical quaternions, bit for bit, over a moving sequence.
    Robust<float> by_default;
    Robust<float> configured;
    ASSERT_EQ(configured.configure(at_run_time(RobustSettings{})),
              fusion::filter::SettingsError::Ok);
    for (int i = 0; i < 2000; ++i) {
        const float t = static_cast<float>(i) * 0.005f;
        const fusion::Vec3<float> g{0.3f * std::sin(t), 0.01f, -0.2f * std::cos(2.0f * t)};
        const fusion::Vec3<float> a{0.1f * std::sin(t), 0.05f, 0.99f};
        by_default.update(g, a, 0.005f);
        configured.update(g, a, 0.005f);
        ASSERT_EQ(bits(by_default.quaternion().w), bits(configured.quaternion().w)) << i;
        ASSERT_EQ(bits(by_default.quaternion().x), bits(configured.quaternion().x)) << i;
        ASSERT_EQ(bits(by_default.quaternion().y), bits(configured.quaternion().y)) << i;
        ASSERT_EQ(bits(by_default.quaternion().z), bits(configured.quaternion().z)) << i;
    }
}

TEST(FilterCoefficients, FloatBetaChangesGiveTheAllDoubleValuesExactly) {
    // `beta B` on the board changes beta and the start-up slope (gain - beta) / time: a float
    // quotient of two floats, correctly rounded like the double one.
    for (const float beta : {0.0f, 0.001f, 0.033f, 0.041f, 0.1f, 0.5f, 1.9f, 2.0f, 7.3f, 10.0f}) {
        RobustSettings s;
        s.beta = beta;
        const Reference r = reference(s, 100.0);
        const auto c = Robust<float>::coefficients(at_run_time(s));
        EXPECT_EQ(bits(c.beta), bits(static_cast<float>(r.beta))) << beta;
        EXPECT_EQ(bits(c.startup_slope), bits(static_cast<float>(r.startup_slope))) << beta;
    }
}

TEST(FilterCoefficients, FloatCoefficientsOfRandomSettingsAreWithinTwoUlpOfDouble) {
    const unsigned seed = 20261213u;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (int i = 0; i < 5000; ++i) {
        RobustSettings s;
        s.beta = 10.0f * unit(rng);
        s.accel_tau_s = 0.01f + 99.0f * unit(rng);
        s.accel_rotation_rad = 10.0f + 9990.0f * unit(rng);
        s.startup_gain = 10.0f * unit(rng);
        s.startup_time_s = 60.0f * unit(rng);
        s.rest_gyro_dev_dps = 0.01f + 20.0f * unit(rng);
        s.rest_gyro_max_dps = 0.01f + 50.0f * unit(rng);
        s.rest_accel_g = 0.001f + unit(rng);
        s.rest_lpf_tau_s = 0.001f + 600.0f * unit(rng);
        s.rest_bias_tau_s = 0.001f + 600.0f * unit(rng);
        s.accel_reject_g = 16.0f * unit(rng);
        s.gyro_range_dps = 100.0f + 4900.0f * unit(rng);
        const Reference r = reference(s, 100.0);
        for (const Named& f : pair_up(r, Robust<float>::coefficients(at_run_time(s)))) {
            ASSERT_LE(ulps(f.value, static_cast<float>(f.reference)), 2u)
                << f.name << " (seed " << seed << ", case " << i << ")";
        }
    }
}

TEST(FilterCoefficients, FixedPointDefaultsEqualTheAllDoubleComputation) {
    const Reference r = reference(RobustSettings{}, 0.5);
    const auto& c = Robust<Q24>::default_coefficients;
    const auto q = [](double v) { return Q24::from_double(v).raw(); };
    // Norm2 thresholds: value * 2^48, rounded to nearest.
    const auto n2 = [](double v) {
        return static_cast<std::uint64_t>(std::llround(v * 281474976710656.0));
    };
    EXPECT_EQ(c.beta.raw(), q(r.beta));
    EXPECT_EQ(c.max_dt.raw(), q(r.max_dt));
    EXPECT_EQ(c.inv_accel_tau.raw(), q(r.inv_accel_tau));
    EXPECT_EQ(c.inv_accel_rotation.raw(), q(r.inv_accel_rotation));
    EXPECT_EQ(c.startup_gain.raw(), q(r.startup_gain));
    EXPECT_EQ(c.startup_time.raw(), q(r.startup_time));
    EXPECT_EQ(c.startup_slope.raw(), q(r.startup_slope));
    EXPECT_EQ(c.zeta.raw(), q(r.zeta));
    EXPECT_EQ(c.rest_dev2, n2(r.rest_dev2));
    EXPECT_EQ(c.rest_max2, n2(r.rest_max2));
    EXPECT_EQ(c.rest_acc2, n2(r.rest_acc2));
    EXPECT_EQ(c.rest_time.raw(), q(r.rest_time));
    EXPECT_EQ(c.inv_rest_lpf_tau.raw(), q(r.inv_rest_lpf_tau));
    EXPECT_EQ(c.inv_rest_bias_tau.raw(), q(r.inv_rest_bias_tau));
    EXPECT_EQ(c.reject_lo2, n2(r.reject_lo2));
    EXPECT_EQ(c.reject_hi2, n2(r.reject_hi2));
    EXPECT_EQ(c.gyro_limit.raw(), q(r.gyro_limit));
    EXPECT_EQ(c.recovery_time.raw(), q(r.recovery_time));
}

TEST(FilterCoefficients, ClassicFloatDefaultsEqualWhatConfigureComputesAtRunTime) {
    volatile float beta = ClassicSettings{}.beta;
    ClassicSettings s;
    s.beta = beta;
    const auto c = Classic<float>::coefficients(s);
    const auto& d = Classic<float>::default_coefficients;
    EXPECT_EQ(bits(c.beta), bits(d.beta));
    EXPECT_EQ(bits(c.max_dt), bits(d.max_dt));
    EXPECT_EQ(c.init_from_accel, d.init_from_accel);
    EXPECT_EQ(bits(d.beta), bits(0.033f));
    EXPECT_EQ(bits(d.max_dt), bits(1.0f));
}

} // namespace
