// de Casteljau Bezier curves in R3 (checked against the Bernstein form) and on S3 (end points,
// end tangents by numerical derivative, agreement with slerp at degree 1, sign independence).
#include "maths_test_support.hpp"

#include <array>

namespace {

using fusion::Quaterniond;
using fusion::Vec3d;
using maths_test::Rng;

constexpr int kCases = 1000;

/// Bernstein form of a cubic: sum C(3,i) (1-t)^(3-i) t^i p_i, the independent truth for R3.
Vec3d bernstein_cubic(const std::array<Vec3d, 4>& p, double t) {
    const double s = 1.0 - t;
    return p[0] * (s * s * s) + p[1] * (3 * s * s * t) + p[2] * (3 * s * t * t) +
           p[3] * (t * t * t);
}

TEST(BezierR3, MatchesTheBernsteinFormAndInterpolatesItsEndPoints) {
    Rng rng;
    for (int n = 0; n < kCases; ++n) {
        const std::array<Vec3d, 4> p{rng.vector(5.0), rng.vector(5.0), rng.vector(5.0),
                                     rng.vector(5.0)};
        const double t = rng.uniform(0.0, 1.0);
        ASSERT_LT(maths_test::max_abs_diff(fusion::bezier(p, t), bernstein_cubic(p, t)), 1e-13);
        ASSERT_LT(maths_test::max_abs_diff(fusion::bezier(p, 0.0), p[0]), 1e-300);
        ASSERT_LT(maths_test::max_abs_diff(fusion::bezier(p, 1.0), p[3]), 1e-300);
    }
}

TEST(BezierR3, HasEndTangentsAlongTheControlPolygon) {
    Rng rng;
    for (int n = 0; n < kCases; ++n) {
        const std::array<Vec3d, 4> p{rng.vector(5.0), rng.vector(5.0), rng.vector(5.0),
                                     rng.vector(5.0)};
        ASSERT_LT(maths_test::max_abs_diff(fusion::bezier_tangent(p, 0.0), (p[1] - p[0]) * 3.0),
                  1e-13);
        ASSERT_LT(maths_test::max_abs_diff(fusion::bezier_tangent(p, 1.0), (p[3] - p[2]) * 3.0),
                  1e-13);
        // Central difference in the middle, as an independent check of the hodograph.
        const double t = rng.uniform(0.1, 0.9), h = 1e-6;
        const Vec3d numeric = (fusion::bezier(p, t + h) - fusion::bezier(p, t - h)) / (2 * h);
        ASSERT_LT(maths_test::max_abs_diff(fusion::bezier_tangent(p, t), numeric), 1e-7);
    }
    // Quadratic closed form: B(1/2) = (p0 + 2 p1 + p2) / 4.
    const std::array<Vec3d, 3> q{Vec3d{0, 0, 0}, Vec3d{2, 4, 0}, Vec3d{4, 0, 8}};
    EXPECT_LT(maths_test::max_abs_diff(fusion::bezier(q, 0.5), Vec3d{2, 2, 2}), 1e-15);
}

/// Angular velocity (body frame, rad per unit t) of a curve at t by a one-sided difference.
template <class Curve> Vec3d angular_velocity(const Curve& curve, double t, double h) {
    return fusion::to_rotation_vector(curve(t).conjugate() * curve(t + h)) / h;
}

TEST(BezierS3, InterpolatesItsEndPointsWithUnitNorm) {
    Rng rng;
    for (int n = 0; n < kCases; ++n) {
        const std::array<Quaterniond, 4> q{rng.rotation(), rng.rotation(), rng.rotation(),
                                           rng.rotation()};
        ASSERT_LT(maths_test::orientation_diff(fusion::bezier(q, 0.0), q[0]), 1e-300);
        ASSERT_LT(maths_test::orientation_diff(fusion::bezier(q, 1.0), q[3]), 1e-15);
        for (int i = 1; i < 10; ++i) {
            ASSERT_NEAR(fusion::bezier(q, i / 10.0).norm(), 1.0, 1e-14);
        }
    }
}

TEST(BezierS3, HasEndTangentsTowardsTheNeighbouringControlPoints) {
    Rng rng;
    for (int n = 0; n < kCases; ++n) {
        const std::array<Quaterniond, 4> q{rng.rotation(), rng.rotation(), rng.rotation(),
                                           rng.rotation()};
        const std::array<Quaterniond, 4> c = fusion::hemisphere_consistent(q);
        const auto curve = [&](double t) { return fusion::bezier(q, t); };
        // At t = 0 the curve leaves q0 towards q1 at 3 times the q0 -> q1 angular velocity (as
        // dB/dt = 3 (p1 - p0) in R3): omega = 3 rotvec(q0* q1).
        const double h = 1e-7;
        const Vec3d w0 = angular_velocity(curve, 0.0, h);
        const Vec3d expected0 = fusion::to_rotation_vector(c[0].conjugate() * c[1]) * 3.0;
        ASSERT_LT((w0 - expected0).norm(), 1e-4 * (1.0 + expected0.norm()));
        const Vec3d w1 = angular_velocity(curve, 1.0 - h, h);
        const Vec3d expected1 = fusion::to_rotation_vector(c[2].conjugate() * c[3]) * 3.0;
        ASSERT_LT((w1 - expected1).norm(), 1e-4 * (1.0 + expected1.norm()));
    }
}

TEST(BezierS3, OfDegreeOneIsSlerpAndIgnoresInputSigns) {
    Rng rng;
    for (int n = 0; n < kCases; ++n) {
        const Quaterniond a = rng.rotation(), b = rng.rotation(), c = rng.rotation();
        const double t = rng.uniform(0.0, 1.0);
        const std::array<Quaterniond, 2> line{a, b};
        ASSERT_LT(maths_test::orientation_diff(fusion::bezier(line, t), fusion::slerp(a, b, t)),
                  1e-15);
        const std::array<Quaterniond, 3> quad{a, b, c}, flipped{a, -b, -c};
        ASSERT_LT(maths_test::orientation_diff(fusion::bezier(quad, t), fusion::bezier(flipped, t)),
                  1e-15);
    }
}

TEST(BezierPose, SamplesPositionAndOrientationAtTheSameParameter) {
    const std::array<Vec3d, 4> path{Vec3d{0, 0, 0}, Vec3d{1, 0, 0}, Vec3d{2, 1, 0}, Vec3d{3, 1, 1}};
    const Quaterniond yaw90 = fusion::from_axis_angle(Vec3d{0, 0, 1}, fusion::pi_v<double> / 2);
    const std::array<Quaterniond, 2> look{Quaterniond::identity(), yaw90};
    const fusion::Pose<double> start = fusion::bezier_pose(path, look, 0.0);
    const fusion::Pose<double> mid = fusion::bezier_pose(path, look, 0.5);
    const fusion::Pose<double> end = fusion::bezier_pose(path, look, 1.0);
    EXPECT_LT(maths_test::max_abs_diff(start.position, path[0]), 1e-300);
    EXPECT_LT(maths_test::max_abs_diff(end.position, path[3]), 1e-15);
    EXPECT_LT(maths_test::max_abs_diff(mid.position, bernstein_cubic(path, 0.5)), 1e-15);
    EXPECT_NEAR(fusion::angular_distance(mid.orientation, Quaterniond::identity()),
                fusion::pi_v<double> / 4, 1e-15);
    EXPECT_LT(maths_test::orientation_diff(end.orientation, yaw90), 1e-15);
}

} // namespace
