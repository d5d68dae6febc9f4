// Axis-angle, rotation vector, exp/log/power and angular distance against Eigen::AngleAxisd and
// closed forms. Tolerances: 1e-14 (double, away from 0 and pi), 1e-6 (float).
#include "maths_test_support.hpp"

namespace {

using fusion::Quaterniond;
using fusion::Vec3d;
using maths_test::Rng;
using maths_test::to_eigen;

constexpr int kCases = 5000;
const double kPi = fusion::pi_v<double>;

TEST(AxisAngle, MatchesEigenAngleAxisBothWays) {
    Rng rng;
    for (int n = 0; n < kCases; ++n) {
        const Vec3d axis = rng.unit_vector();
        const double angle = rng.uniform(0.0, kPi);
        const Quaterniond q = fusion::from_axis_angle(axis, angle);
        const Quaterniond e =
            maths_test::from_eigen(Eigen::Quaterniond(Eigen::AngleAxisd(angle, to_eigen(axis))));
        ASSERT_LT(maths_test::orientation_diff(q, e), 1e-15 * 4);
        const fusion::AxisAngle<double> back = fusion::to_axis_angle(q);
        ASSERT_NEAR(back.angle_rad, angle, 1e-14);
        if (angle > 1e-6) {
            ASSERT_LT((back.axis - axis).norm(), 1e-14 / std::sin(angle / 2.0) * 4);
        }
        const Eigen::AngleAxisd ea(to_eigen(q));
        ASSERT_NEAR(ea.angle(), back.angle_rad, 1e-14);
    }
}

TEST(AxisAngle, NormalisesTheAxisAndMapsAZeroAxisToIdentity) {
    const Quaterniond q = fusion::from_axis_angle(Vec3d{0.0, 0.0, 5.0}, kPi / 2.0);
    EXPECT_NEAR(q.z, std::sqrt(0.5), 2e-16);
    const Quaterniond id = fusion::from_axis_angle(Vec3d{0.0, 0.0, 0.0}, 1.0);
    EXPECT_EQ(id.w, 1.0);
    const fusion::AxisAngle<double> aa = fusion::to_axis_angle(Quaterniond::identity());
    EXPECT_EQ(aa.angle_rad, 0.0);
    EXPECT_EQ(aa.axis.x, 1.0);
}

TEST(AxisAngle, ReportsAnglesAboveHalfTurnAsTheShortRotation) {
    const Quaterniond q = fusion::from_axis_angle(Vec3d{0.0, 1.0, 0.0}, 1.5 * kPi);
    const fusion::AxisAngle<double> aa = fusion::to_axis_angle(q);
    EXPECT_NEAR(aa.angle_rad, 0.5 * kPi, 1e-15);
    EXPECT_NEAR(aa.axis.y, -1.0, 1e-15);
}

TEST(RotationVector, RoundTripsIncludingTinyAndHalfTurnAngles) {
    Rng rng;
    for (int n = 0; n < kCases; ++n) {
        const Vec3d axis = rng.unit_vector();
        const double pick = rng.uniform(0.0, 1.0);
        const double angle = pick < 0.3   ? rng.uniform(0.0, 1e-9)
                             : pick < 0.6 ? kPi - rng.uniform(0.0, 1e-9)
                                          : rng.uniform(0.0, kPi);
        const Vec3d r = axis * angle;
        const Quaterniond q = fusion::from_rotation_vector(r);
        ASSERT_NEAR(q.norm(), 1.0, 1e-15);
        const Quaterniond e =
            maths_test::from_eigen(Eigen::Quaterniond(Eigen::AngleAxisd(angle, to_eigen(axis))));
        ASSERT_LT(maths_test::orientation_diff(q, e), 1e-15 * 4);
        const Vec3d back = fusion::to_rotation_vector(q);
        ASSERT_LT((back - r).norm(), 1e-14) << "angle " << angle;
    }
}

TEST(RotationVector, IsZeroForIdentityAndExactForSmallAnglesInFloat) {
    const Vec3d z = fusion::to_rotation_vector(Quaterniond::identity());
    EXPECT_EQ(z.norm(), 0.0);
    const fusion::Vec3f r{1e-5F, -2e-5F, 3e-6F};
    const fusion::Vec3f back = fusion::to_rotation_vector(fusion::from_rotation_vector(r));
    EXPECT_NEAR(static_cast<double>(back.x), 1e-5, 1e-11);
    EXPECT_NEAR(static_cast<double>(back.y), -2e-5, 1e-11);
}

TEST(QuaternionExpLog, AreInverseAndMatchClosedForms) {
    Rng rng;
    for (int n = 0; n < kCases; ++n) {
        const Quaterniond q = rng.rotation() * rng.uniform(0.1, 3.0);
        const Quaterniond back = fusion::exp(fusion::log(q));
        ASSERT_LT((back - q).norm(), 1e-14);
        // For a unit quaternion, log is (0, angle/2 * axis): half the rotation vector.
        const Quaterniond u = q.normalized().canonical();
        const Quaterniond l = fusion::log(u);
        const Vec3d half_r = fusion::to_rotation_vector(u) * 0.5;
        ASSERT_NEAR(l.w, 0.0, 1e-15);
        ASSERT_LT((l.vec() - half_r).norm(), 1e-14);
    }
    // exp(i pi/2) = i
    const Quaterniond i = fusion::exp(Quaterniond{0.0, kPi / 2.0, 0.0, 0.0});
    EXPECT_NEAR(i.x, 1.0, 1e-16);
    EXPECT_NEAR(i.w, 0.0, 1e-16);
}

TEST(QuaternionPower, ScalesTheRotationAngle) {
    Rng rng;
    for (int n = 0; n < kCases; ++n) {
        const Quaterniond q = rng.rotation().canonical();
        const double t = rng.uniform(-2.0, 2.0);
        const fusion::AxisAngle<double> aa = fusion::to_axis_angle(q);
        const Quaterniond expected = fusion::from_axis_angle(aa.axis, aa.angle_rad * t);
        ASSERT_LT(maths_test::orientation_diff(fusion::power(q, t), expected), 1e-14);
    }
    const Quaterniond q = fusion::from_axis_angle(Vec3d{1.0, 0.0, 0.0}, 1.0);
    EXPECT_LT((fusion::power(q, 0.0) - Quaterniond::identity()).norm(), 1e-16);
    EXPECT_LT((fusion::power(q, 1.0) - q).norm(), 1e-15);
    EXPECT_LT((fusion::power(q, 2.0) - q * q).norm(), 1e-15);
}

TEST(AngularDistance, MatchesEigenAngularDistanceAndIgnoresSign) {
    Rng rng;
    for (int n = 0; n < kCases; ++n) {
        const Quaterniond a = rng.rotation(), b = rng.rotation();
        const double d = fusion::angular_distance(a, b);
        ASSERT_NEAR(d, to_eigen(a).angularDistance(to_eigen(b)), 1e-12);
        ASSERT_NEAR(fusion::angular_distance(a, -b), d, 1e-15);
        ASSERT_LE(d, kPi);
    }
    // Exact for nearly equal orientations, where acos(|a . b|) would return 0 or ~1e-8.
    const Quaterniond a = Quaterniond::identity();
    const Quaterniond b = fusion::from_axis_angle(Vec3d{0.0, 0.0, 1.0}, 1e-10);
    EXPECT_NEAR(fusion::angular_distance(a, b), 1e-10, 1e-24);
}

} // namespace
