// Every input guard of the four variants: non-finite input, dt <= 0 and huge, zero accelerometer,
// exactly zero gradient, saturated values; the quaternion stays finite and of unit norm.
#include <cstring>
#include <limits>

#include "filter_test_util.hpp"

namespace {
using namespace filter_test;
using fusion::filter::SettingsError;
using fusion::filter::UpdateResult;

template <class F> class FilterGuards : public ::testing::Test {};
using Variants = ::testing::Types<Classic<float>, Robust<float>, Classic<Q24>, Robust<Q24>>;
TYPED_TEST_SUITE(FilterGuards, Variants);

template <class F> void expect_unit_finite(const F& f) {
    const Qd q = to_qd(f.quaternion());
    ASSERT_TRUE(std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) &&
                std::isfinite(q.z));
    EXPECT_NEAR(norm(q), 1.0, 1e-6);
}

TYPED_TEST(FilterGuards, RejectsDtOfZeroNegativeAndHugeAndCountsThem) {
    using T = typename TypeParam::Scalar;
    TypeParam f;
    const auto g = vec<T>(0.1, 0.2, 0.3);
    const auto a = vec<T>(0, 0, 1);
    EXPECT_EQ(f.update(g, a, from_d<T>(0.0)), UpdateResult::Rejected);
    EXPECT_EQ(f.update(g, a, from_d<T>(-0.01)), UpdateResult::Rejected);
    EXPECT_EQ(f.update(g, a, from_d<T>(50.0)), UpdateResult::Rejected); // > max_dt_s = 1 s
    EXPECT_EQ(f.rejected_count(), 3u);
    EXPECT_EQ(to_qd(f.quaternion()).w, 1.0); // state untouched
    EXPECT_NE(f.update(g, a, from_d<T>(0.01)), UpdateResult::Rejected);
    expect_unit_finite(f);
}

TYPED_TEST(FilterGuards, ZeroAccelerometerStillIntegratesTheGyro) {
    using T = typename TypeParam::Scalar;
    TypeParam f;
    for (int i = 0; i < 100; ++i) {
        EXPECT_EQ(f.update(vec<T>(0, 0, 1.0), vec<T>(0, 0, 0), from_d<T>(0.01)),
                  UpdateResult::GyroOnly);
    }
    // 100 x 0.01 s at 1 rad/s about z: exactly 1 rad about z from identity.
    EXPECT_NEAR(angle_deg(to_qd(f.quaternion()), exp_rv(0, 0, 1.0)), 0.0, 0.01);
    expect_unit_finite(f);
}

TYPED_TEST(FilterGuards, ExactlyZeroGradientGivesNoNan) {
    using T = typename TypeParam::Scalar;
    TypeParam f; // starts level from the first sample: gravity exactly predicted, gradient 0
    for (int i = 0; i < 10; ++i) {
        f.update(vec<T>(0, 0, 0), vec<T>(0, 0, 1), from_d<T>(0.01));
        expect_unit_finite(f);
    }
    EXPECT_NEAR(angle_deg(to_qd(f.quaternion()), Qd{1, 0, 0, 0}), 0.0, 1e-4);
}

TYPED_TEST(FilterGuards, SaturatedInputsKeepAUnitQuaternion) {
    using T = typename TypeParam::Scalar;
    TypeParam f;
    // Float: 1e30 would overflow the state and is rejected (|gyro| >= 100 rad/s); fixed point
    // saturates at 128, so its largest values are accepted and must still give a unit quaternion.
    const bool is_float = std::is_same_v<T, float>;
    const double big = is_float ? 1e30 : 127.0;
    for (int i = 0; i < 50; ++i) {
        f.update(vec<T>(big, -big, big), vec<T>(-big, big, big), from_d<T>(0.01));
        expect_unit_finite(f);
    }
    EXPECT_EQ(f.rejected_count(), is_float ? 50u : 0u);
    for (int i = 0; i < 50; ++i) { // just inside the float limits
        f.update(vec<T>(57, -57, 57), vec<T>(-57, 57, 57), from_d<T>(0.01));
        expect_unit_finite(f);
    }
    // INT16_MIN-like extreme of the 2000 deg/s range: -2000 deg/s on every axis.
    for (int i = 0; i < 50; ++i) {
        f.update(vec<T>(-34.9, -34.9, -34.9), vec<T>(-16, -16, -16), from_d<T>(0.0035));
        expect_unit_finite(f);
    }
}

template <class F> class FloatGuards : public ::testing::Test {};
using FloatVariants = ::testing::Types<Classic<float>, Robust<float>>;
TYPED_TEST_SUITE(FloatGuards, FloatVariants);

TYPED_TEST(FloatGuards, RejectsNanAndInfinityInEveryInput) {
    TypeParam f;
    const float bad[] = {std::numeric_limits<float>::quiet_NaN(),
                         std::numeric_limits<float>::infinity(),
                         -std::numeric_limits<float>::infinity()};
    std::uint32_t expected = 0;
    for (float b : bad) {
        for (int slot = 0; slot < 7; ++slot) {
            float v[7] = {0.1f, 0.2f, 0.3f, 0.0f, 0.0f, 1.0f, 0.01f};
            v[slot] = b;
            EXPECT_EQ(f.update({v[0], v[1], v[2]}, {v[3], v[4], v[5]}, v[6]),
                      UpdateResult::Rejected)
                << "slot " << slot;
            ++expected;
            expect_unit_finite(f);
        }
    }
    EXPECT_EQ(f.rejected_count(), expected);
    EXPECT_EQ(to_qd(f.quaternion()).w, 1.0);
}

float from_bits(std::uint32_t u) {
    float f = 0.0f;
    std::memcpy(&f, &u, sizeof f);
    return f;
}

// Found by fuzz_filters (tests/fuzz/corpus/filters/regress_norm-1.000093): an upside-down
// start (a = -2 g, so q = 180 deg about x, where the gradient is pure rounding noise), then a
// sample with a denormal accelerometer and dt = 0.5 s at start-up gain 2: the normalised
// gradient step of length 1 cancelled q to |p| ~ 1.7e-21, and normalising its denormal square
// gave |q| = 1.000093. The filter must keep a unit quaternion (here: the previous one).
TEST(FloatGuardsRegression, ACorrectionStepThatCancelsTheQuaternionKeepsAUnitOne) {
    Robust<float> f;
    const std::uint32_t samples[2][7] = {
        {0x003ba300, 0x380064c4, 0x1e2000ff, 0x06ffec00, 0x0a380064, 0xc000063f, 0x000a7f13},
        {0x0000ff17, 0x12003b01, 0x00000012, 0x00000000, 0x00000000, 0x003f8000, 0x3f000000}};
    for (const auto& v : samples) {
        f.update({from_bits(v[0]), from_bits(v[1]), from_bits(v[2])},
                 {from_bits(v[3]), from_bits(v[4]), from_bits(v[5])}, from_bits(v[6]));
        expect_unit_finite(f);
    }
    EXPECT_EQ(f.rejected_count(), 0u); // both samples were accepted (dt > 0, finite)
    EXPECT_NEAR(std::fabs(to_qd(f.quaternion()).x), 1.0, 1e-6); // still upside down
}

// The start from an accelerometer within 1e-38 .. 1e-20 of straight down (w = 1 + az cancels):
// a unit quaternion that is upside down (heading unobservable: only gravity is compared).
TYPED_TEST(FloatGuards, StartFromAnAccelerometerAlmostStraightDownIsUpsideDown) {
    for (const float tiny : {1e-20f, 3e-23f, 1e-30f, 1e-38f}) {
        TypeParam f;
        f.update({0.0f, 0.0f, 0.0f}, {tiny, tiny, -1.0f}, 0.01f);
        expect_unit_finite(f);
        EXPECT_NEAR(f.gravity().z, -1.0f, 1e-6f) << tiny;
    }
}

TEST(FilterSettings, ValidationRejectsOutOfRangeValuesAndKeepsThePreviousSettings) {
    Robust<float> f;
    fusion::filter::RobustSettings s;
    s.beta = -1.0f;
    EXPECT_EQ(f.configure(s), SettingsError::BetaOutOfRange);
    s = {};
    s.accel_tau_s = 0.001f;
    EXPECT_EQ(f.configure(s), SettingsError::AccelTauOutOfRange);
    s = {};
    s.max_dt_s = 0.0f;
    EXPECT_EQ(f.configure(s), SettingsError::MaxDtOutOfRange);
    s = {};
    s.rest_time_s = 0.0f;
    EXPECT_EQ(f.configure(s), SettingsError::RestOutOfRange);
    s = {};
    s.gyro_range_dps = 50.0f;
    EXPECT_EQ(f.configure(s), SettingsError::GyroRangeOutOfRange);
    s = {};
    s.accel_rotation_rad = 5.0f;
    EXPECT_EQ(f.configure(s), SettingsError::AccelRotationOutOfRange);
    s.accel_rotation_rad = 0.0f; // off
    EXPECT_EQ(f.configure(s), SettingsError::Ok);
    s = {};
    s.beta = std::numeric_limits<float>::quiet_NaN();
    EXPECT_EQ(f.configure(s), SettingsError::BetaOutOfRange);
    EXPECT_EQ(f.configure(fusion::filter::RobustSettings{}), SettingsError::Ok);
    Classic<float> c;
    fusion::filter::ClassicSettings cs;
    cs.beta = 11.0f;
    EXPECT_EQ(c.configure(cs), SettingsError::BetaOutOfRange);
}

TEST(FilterReset, ReturnsToTheInitialStateAndClearsTheCounters) {
    Robust<float> f;
    f.update({0.1f, 0, 0}, {0, 1, 0}, 0.01f);
    f.update({0, 0, 0}, {0, 0, 1}, -1.0f);
    f.reset();
    EXPECT_EQ(f.rejected_count(), 0u);
    EXPECT_EQ(to_qd(f.quaternion()).w, 1.0);
    EXPECT_TRUE(f.flags().initialising);
}

} // namespace
