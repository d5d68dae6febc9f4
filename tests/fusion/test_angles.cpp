// Angle units, wrapping and Euler-angle interpolation across the +-180 deg seam.
#include "maths_test_support.hpp"

namespace {

using fusion::EulerAngles;
using maths_test::Rng;

const double kPi = fusion::pi_v<double>;

TEST(AngleUnits, ConvertDegreesAndRadians) {
    EXPECT_DOUBLE_EQ(fusion::deg_to_rad(180.0), kPi);
    EXPECT_DOUBLE_EQ(fusion::rad_to_deg(kPi / 2), 90.0);
    EXPECT_FLOAT_EQ(fusion::deg_to_rad(90.0F), fusion::pi_v<float> / 2.0F);
}

TEST(WrapPi, MapsIntoHalfOpenRangeAndKeepsTheAngleModuloTwoPi) {
    Rng rng;
    for (int n = 0; n < 10000; ++n) {
        const double a = rng.uniform(-100.0, 100.0);
        const double w = fusion::wrap_pi(a);
        ASSERT_GE(w, -kPi);
        ASSERT_LT(w, kPi);
        ASSERT_NEAR(std::remainder(a - w, 2 * kPi), 0.0, 1e-12);
        const double w2 = fusion::wrap_two_pi(a);
        ASSERT_GE(w2, 0.0);
        ASSERT_LT(w2, 2 * kPi);
        ASSERT_NEAR(std::remainder(a - w2, 2 * kPi), 0.0, 1e-12);
    }
    EXPECT_DOUBLE_EQ(fusion::wrap_pi(kPi), -kPi);
    EXPECT_DOUBLE_EQ(fusion::wrap_pi(3 * kPi / 2), -kPi / 2);
    EXPECT_DOUBLE_EQ(fusion::wrap_pi(0.25), 0.25);
    EXPECT_DOUBLE_EQ(fusion::wrap_two_pi(-kPi / 2), 3 * kPi / 2);
}

TEST(AngleDifference, TakesTheShortWayAcrossTheSeam) {
    const double a = fusion::deg_to_rad(179.0), b = fusion::deg_to_rad(-179.0);
    EXPECT_NEAR(fusion::angle_difference(a, b), fusion::deg_to_rad(2.0), 1e-14);
    EXPECT_NEAR(fusion::angle_difference(b, a), fusion::deg_to_rad(-2.0), 1e-14);
}

TEST(LerpAngle, PassesThroughOneEightyNotZero) {
    const double a = fusion::deg_to_rad(170.0), b = fusion::deg_to_rad(-170.0);
    EXPECT_NEAR(std::abs(fusion::lerp_angle(a, b, 0.5)), kPi, 1e-14);
    EXPECT_NEAR(fusion::lerp_angle(a, b, 0.25), fusion::deg_to_rad(175.0), 1e-14);
    EXPECT_NEAR(fusion::lerp_angle(a, b, 0.75), fusion::deg_to_rad(-175.0), 1e-14);
    EXPECT_NEAR(fusion::lerp_angle(a, b, 0.0), a, 1e-15);
    EXPECT_NEAR(fusion::lerp_angle(a, b, 1.0), b, 1e-14);
}

TEST(LerpEuler, WrapsEachAngleIndependentlyAndHitsTheEndpoints) {
    const EulerAngles<double> a{fusion::deg_to_rad(178.0), 0.1, fusion::deg_to_rad(-10.0)};
    const EulerAngles<double> b{fusion::deg_to_rad(-178.0), 0.3, fusion::deg_to_rad(10.0)};
    const EulerAngles<double> mid = fusion::lerp_euler(a, b, 0.5);
    EXPECT_NEAR(std::abs(mid.first), kPi, 1e-14);
    EXPECT_NEAR(mid.second, 0.2, 1e-15);
    EXPECT_NEAR(mid.third, 0.0, 1e-15);
    const EulerAngles<double> end = fusion::lerp_euler(a, b, 1.0);
    EXPECT_NEAR(end.first, b.first, 1e-14);
    // The whole sweep stays within 4 deg of the seam: never through 0.
    for (int i = 0; i <= 100; ++i) {
        const EulerAngles<double> e = fusion::lerp_euler(a, b, i / 100.0);
        ASSERT_GT(std::abs(e.first), fusion::deg_to_rad(177.9));
    }
}

} // namespace
