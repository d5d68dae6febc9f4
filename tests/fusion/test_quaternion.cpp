// Quaternion algebra against Eigen and closed-form cases. Tolerances: 1e-14 for double products
// of unit quaternions (a few ulp of the largest component), 2e-6 for float.
#include "maths_test_support.hpp"

namespace {

using fusion::Quaterniond;
using fusion::Quaternionf;
using fusion::Vec3d;
using maths_test::Rng;
using maths_test::to_eigen;

constexpr int kCases = 5000;
constexpr double kTol = 1e-14;

TEST(QuaternionProduct, MatchesEigenHamiltonProduct) {
    Rng rng;
    for (int n = 0; n < kCases; ++n) {
        const Quaterniond a = rng.rotation(), b = rng.rotation();
        const Eigen::Quaterniond e = to_eigen(a) * to_eigen(b);
        const Quaterniond c = a * b;
        ASSERT_NEAR(c.norm(), 1.0, 1e-15) << "unit times unit stays unit";
        ASSERT_NEAR(c.w, e.w(), kTol);
        ASSERT_NEAR(c.x, e.x(), kTol);
        ASSERT_NEAR(c.y, e.y(), kTol);
        ASSERT_NEAR(c.z, e.z(), kTol);
    }
}

TEST(QuaternionRotate, MatchesEigenAndPreservesLength) {
    Rng rng;
    for (int n = 0; n < kCases; ++n) {
        const Quaterniond q = rng.rotation();
        const Vec3d v = rng.vector(10.0);
        const Vec3d r = q.rotate(v);
        const Eigen::Vector3d e = to_eigen(q) * to_eigen(v);
        ASSERT_LT(maths_test::max_abs_diff(r, Vec3d{e.x(), e.y(), e.z()}), 1e-13);
        ASSERT_NEAR(r.norm(), v.norm(), 1e-13);
        // (0, r) == q (0, v) q*: the sandwich product, done the long way.
        const Quaterniond s = q * Quaterniond::pure(v) * q.conjugate();
        ASSERT_NEAR(s.w, 0.0, 1e-13);
        ASSERT_LT(maths_test::max_abs_diff(s.vec(), r), 1e-13);
    }
}

TEST(QuaternionProduct, ComposesRightFactorFirst) {
    Rng rng;
    for (int n = 0; n < kCases; ++n) {
        const Quaterniond a = rng.rotation(), b = rng.rotation();
        const Vec3d v = rng.vector(1.0);
        ASSERT_LT(maths_test::max_abs_diff((a * b).rotate(v), a.rotate(b.rotate(v))), 1e-14);
    }
}

TEST(QuaternionAlgebra, SatisfiesCompositionIdentities) {
    Rng rng;
    for (int n = 0; n < kCases; ++n) {
        const Quaterniond a = rng.rotation(), b = rng.rotation(), c = rng.rotation();
        // Associativity, (ab)* = b* a*, q q^-1 = 1, |ab| = |a||b|.
        EXPECT_LT(maths_test::orientation_diff((a * b) * c, a * (b * c)), 1e-14);
        EXPECT_LT(((a * b).conjugate() - b.conjugate() * a.conjugate()).norm(), 1e-15);
        const Quaterniond scaled = a * 3.0;
        EXPECT_LT((scaled * scaled.inverse() - Quaterniond::identity()).norm(), 1e-15);
        EXPECT_NEAR((scaled * b).norm(), 3.0, 1e-14);
    }
}

TEST(QuaternionNormalize, GivesUnitNormAndTurnsZeroIntoIdentity) {
    Rng rng;
    for (int n = 0; n < kCases; ++n) {
        Quaterniond q = rng.rotation() * rng.uniform(1e-6, 1e6);
        q.normalize();
        ASSERT_NEAR(q.norm(), 1.0, 1e-15);
    }
    const Quaterniond zero{0.0, 0.0, 0.0, 0.0};
    EXPECT_EQ(zero.normalized().w, 1.0);
    EXPECT_EQ(zero.inverse().w, 1.0);
    const Quaternionf zf{0.0F, 0.0F, 0.0F, 0.0F};
    EXPECT_EQ(zf.normalized().w, 1.0F);
}

TEST(QuaternionCanonical, HasNonNegativeScalarAndSameOrientation) {
    Rng rng;
    for (int n = 0; n < kCases; ++n) {
        const Quaterniond q = rng.rotation();
        const Quaterniond c = (-q).canonical();
        ASSERT_GE(c.w, 0.0);
        ASSERT_LT(maths_test::orientation_diff(c, q), 1e-16);
    }
    const Quaterniond half_turn{0.0, -1.0, 0.0, 0.0};
    EXPECT_EQ(half_turn.canonical().x, 1.0);
}

TEST(QuaternionRotate, TurnsAxesByNinetyDegreesAsTheRightHandRuleSays) {
    const double h = std::sqrt(0.5);
    const Quaterniond about_z{h, 0.0, 0.0, h};
    const Vec3d x_to_y = about_z.rotate({1.0, 0.0, 0.0});
    EXPECT_NEAR(x_to_y.x, 0.0, 1e-15);
    EXPECT_NEAR(x_to_y.y, 1.0, 1e-15);
    const Quaterniond about_x{h, h, 0.0, 0.0};
    const Vec3d y_to_z = about_x.rotate({0.0, 1.0, 0.0});
    EXPECT_NEAR(y_to_z.z, 1.0, 1e-15);
    const Quaterniond about_y{h, 0.0, h, 0.0};
    const Vec3d z_to_x = about_y.rotate({0.0, 0.0, 1.0});
    EXPECT_NEAR(z_to_x.x, 1.0, 1e-15);
    // Inverse rotation goes back (earth -> sensor).
    const Vec3d back = about_z.rotate_inverse(x_to_y);
    EXPECT_NEAR(back.x, 1.0, 1e-15);
}

TEST(QuaternionProduct, HalfTurnsAboutXThenYThenZReturnToStart) {
    const Quaterniond rx{0.0, 1.0, 0.0, 0.0}, ry{0.0, 0.0, 1.0, 0.0}, rz{0.0, 0.0, 0.0, 1.0};
    const Quaterniond all = rz * ry * rx; // x first
    EXPECT_EQ(maths_test::orientation_diff(all, Quaterniond::identity()), 0.0);
    // ijk = -1: the same orientation as identity, with the sign Hamilton's rule gives.
    const Quaterniond ijk = rx * ry * rz;
    EXPECT_EQ(ijk.w, -1.0);
}

TEST(QuaternionFloat, AgreesWithDoubleToFloatPrecision) {
    Rng rng;
    for (int n = 0; n < kCases; ++n) {
        const Quaterniond a = rng.rotation(), b = rng.rotation();
        const Quaternionf af = maths_test::to_float(a), bf = maths_test::to_float(b);
        const Quaterniond c = maths_test::to_double((af * bf).normalized());
        ASSERT_LT(maths_test::orientation_diff(c, a * b), 2e-6);
        const fusion::Vec3f r = af.rotate({1.0F, -2.0F, 0.5F});
        const Vec3d rd = a.rotate({1.0, -2.0, 0.5});
        ASSERT_NEAR(static_cast<double>(r.x), rd.x, 2e-6);
        ASSERT_NEAR(static_cast<double>(r.z), rd.z, 2e-6);
    }
}

constexpr bool same(double a, double b) {
    return !(a < b) && !(b < a);
}
constexpr Quaterniond kConstA{0.5, 0.5, 0.5, 0.5};
static_assert(same((kConstA * kConstA.conjugate()).w, 1.0), "product and conjugate are constexpr");
static_assert(same(kConstA.rotate({1.0, 0.0, 0.0}).y, 1.0), "rotate is constexpr (120 deg, 111)");

} // namespace
