// Quaternion <-> rotation matrix against Eigen (toRotationMatrix, Quaterniond(Matrix3d)).
// Tolerances: 1e-14 per element / component for double, 1e-6 for float.
#include "maths_test_support.hpp"

namespace {

using fusion::Mat3d;
using fusion::Quaterniond;
using fusion::Vec3d;
using maths_test::Rng;
using maths_test::to_eigen;

constexpr int kCases = 5000;

TEST(QuaternionToMatrix, MatchesEigenAndTheStatedConvention) {
    Rng rng;
    for (int n = 0; n < kCases; ++n) {
        const Quaterniond q = rng.rotation();
        const Mat3d m = fusion::to_matrix(q);
        ASSERT_LT(maths_test::max_abs_diff(m, to_eigen(q).toRotationMatrix()), 1e-15);
        ASSERT_DOUBLE_EQ(m(0, 1), 2.0 * (q.x * q.y - q.w * q.z));
        // v_earth = R v_sensor = q.rotate(v_sensor)
        const Vec3d v = rng.vector(1.0);
        ASSERT_LT(maths_test::max_abs_diff(m * v, q.rotate(v)), 1e-15);
    }
}

TEST(QuaternionToMatrix, GivesOneMatrixForQAndMinusQ) {
    Rng rng;
    for (int n = 0; n < kCases; ++n) {
        const Quaterniond q = rng.rotation();
        const Mat3d a = fusion::to_matrix(q), b = fusion::to_matrix(-q);
        ASSERT_LT(maths_test::max_abs_diff(a, to_eigen(b)), 1e-16);
        ASSERT_NEAR(a.determinant(), 1.0, 1e-14);
    }
}

TEST(MatrixToQuaternion, RoundTripsAndMatchesEigen) {
    Rng rng;
    for (int n = 0; n < kCases; ++n) {
        const Quaterniond q = rng.rotation();
        const Mat3d m = fusion::to_matrix(q);
        const Quaterniond back = fusion::from_matrix(m);
        ASSERT_LT(maths_test::orientation_diff(back, q), 1e-15 * 4);
        ASSERT_GE(back.w, 0.0);
        const Quaterniond eig = maths_test::from_eigen(Eigen::Quaterniond(to_eigen(m)));
        ASSERT_LT(maths_test::orientation_diff(back, eig), 1e-15 * 4);
    }
}

TEST(MatrixToQuaternion, IsAccurateAtHalfTurnsWhereTheTraceIsMinusOne) {
    Rng rng;
    for (int n = 0; n < kCases; ++n) {
        const Vec3d axis = rng.unit_vector();
        // 180 deg and within 1e-9 rad of it: w ~ 0, the trace branch would divide by ~0.
        const double angle = fusion::pi_v<double> - rng.uniform(0.0, 1e-9);
        const Quaterniond q = fusion::from_axis_angle(axis, angle);
        const Quaterniond back = fusion::from_matrix(fusion::to_matrix(q));
        ASSERT_LT(maths_test::orientation_diff(back, q), 1e-15 * 4);
    }
    // Closed form: diag(1, -1, -1) is 180 deg about x.
    const Mat3d half_x{{{1.0, 0.0, 0.0}, {0.0, -1.0, 0.0}, {0.0, 0.0, -1.0}}};
    const Quaterniond q = fusion::from_matrix(half_x);
    EXPECT_EQ(q.x, 1.0);
    EXPECT_EQ(q.w, 0.0);
    const Mat3d half_y{{{-1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, -1.0}}};
    EXPECT_EQ(fusion::from_matrix(half_y).y, 1.0);
    const Mat3d half_z{{{-1.0, 0.0, 0.0}, {0.0, -1.0, 0.0}, {0.0, 0.0, 1.0}}};
    EXPECT_EQ(fusion::from_matrix(half_z).z, 1.0);
}

TEST(MatrixToQuaternion, AcceptsSlightlyNonOrthonormalInput) {
    Rng rng;
    for (int n = 0; n < kCases; ++n) {
        const Quaterniond q = rng.rotation();
        Mat3d m = fusion::to_matrix(q);
        for (auto& row : m.m) {
            for (double& e : row) {
                e = e + rng.uniform(-1e-6, 1e-6); // e.g. a matrix printed with 6 decimals
            }
        }
        const Quaterniond back = fusion::from_matrix(m);
        ASSERT_NEAR(back.norm(), 1.0, 1e-15);
        ASSERT_LT(fusion::angular_distance(back, q), 1e-5);
    }
}

TEST(MatrixToQuaternion, ReturnsAUnitQuaternionForGarbageInput) {
    const Mat3d zero{};
    const Quaterniond q = fusion::from_matrix(zero);
    EXPECT_NEAR(q.norm(), 1.0, 1e-15);
}

TEST(AxisRotationMatrix, TurnsEachAxisNinetyDegreesLikeEigen) {
    for (int axis = 0; axis < 3; ++axis) {
        const double angle = fusion::pi_v<double> / 2.0;
        const Mat3d m = fusion::axis_rotation_matrix(axis, angle);
        const Eigen::Matrix3d e =
            Eigen::AngleAxisd(angle, maths_test::eigen_axis(axis)).toRotationMatrix();
        EXPECT_LT(maths_test::max_abs_diff(m, e), 1e-16) << "axis " << axis;
    }
    // 90 deg about z takes x to y: column 0 is (0, 1, 0).
    const Mat3d rz = fusion::axis_rotation_matrix(2, fusion::pi_v<double> / 2.0);
    EXPECT_NEAR(rz(1, 0), 1.0, 1e-16);
    EXPECT_NEAR(rz(0, 1), -1.0, 1e-16);
}

TEST(MatrixToQuaternion, IsAccurateOnBothSidesOfItsTraceTest) {
    // w is taken when tr > 0, even where a diagonal element is larger (Shepperd would take that
    // one): rotations near 120 deg (tr = 1 + 2 cos(angle) = 0) and between 90 and 115 deg about
    // a near-coordinate axis (tr > 0 but m00 ~ 1 > tr), in double against Eigen and the input.
    Rng rng;
    int w_case = 0, diagonal_case = 0;
    for (int n = 0; n < kCases; ++n) {
        const double angle = n % 2 == 0 ? 2 * fusion::pi_v<double> / 3 + rng.uniform(-1e-9, 1e-9)
                                        : rng.uniform(fusion::pi_v<double> / 2, 2.0);
        const Vec3d axis =
            n % 2 == 0 ? rng.unit_vector() : (Vec3d{1.0, 0.0, 0.0} + rng.vector(0.1)).normalized();
        const Quaterniond q = fusion::from_axis_angle(axis, angle);
        const Mat3d m = fusion::to_matrix(q);
        ++(m.trace() > 0.0 ? w_case : diagonal_case);
        const Quaterniond back = fusion::from_matrix(m);
        ASSERT_NEAR(back.norm(), 1.0, 1e-15);
        ASSERT_GE(back.w, 0.0);
        ASSERT_LT(maths_test::orientation_diff(back, q), 1e-14);
        const Quaterniond e = maths_test::from_eigen(Eigen::Quaterniond(to_eigen(m)));
        ASSERT_LT(maths_test::orientation_diff(back, e), 1e-14);
    }
    EXPECT_GT(w_case, kCases / 10);
    EXPECT_GT(diagonal_case, kCases / 10);
}

TEST(MatrixToQuaternionFloat, RoundTripsToFloatPrecision) {
    Rng rng;
    for (int n = 0; n < kCases; ++n) {
        const Quaterniond q = rng.rotation();
        const fusion::Quaternionf qf = maths_test::to_float(q);
        const fusion::Quaternionf back = fusion::from_matrix(fusion::to_matrix(qf));
        ASSERT_LT(maths_test::orientation_diff(maths_test::to_double(back), q), 1e-6);
    }
}

} // namespace
