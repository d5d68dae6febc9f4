// The SSE Hamilton product for float (fusion/detail/hamilton.hpp) against the scalar reference,
// bit for bit: the firmware's float output is compared bit for bit between the host and the
// emulated MCU, which only runs the scalar path. Inputs mix unit quaternions with signed zeros,
// denormals, values whose products overflow or underflow, infinities and NaNs. A NaN result only
// has to be NaN in both paths: IEEE 754-2019 section 6.3 leaves the sign of a NaN result
// unspecified (x - y and x + (-y) may differ there, and Arm's default NaN differs from x86's).
#include "maths_test_support.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>

#include "fusion/detail/hamilton.hpp"

namespace {

using fusion::Quaternionf;
using maths_test::Rng;

#if (defined(__x86_64__) || defined(__i386__)) && !defined(FUSION_NO_SIMD)
TEST(QuaternionSimd, KernelIsCompiledInOnX86Hosts) {
    // A compiler without the builtins would silently fall back to the slower scalar path.
    EXPECT_EQ(FUSION_SIMD_HAMILTON, 1);
}
#endif

#if FUSION_SIMD_HAMILTON

constexpr int kCases = 200000;

std::uint32_t bits(float f) {
    std::uint32_t u = 0;
    std::memcpy(&u, &f, sizeof u);
    return u;
}

float from_bits(std::uint32_t u) {
    float f = 0.0F;
    std::memcpy(&f, &u, sizeof f);
    return f;
}

std::uint32_t random_bits(Rng& rng) {
    const auto half = [&rng] { return static_cast<std::uint32_t>(rng.index(1 << 16)); };
    return (half() << 16U) | half();
}

/// +-m 2^e with m in [1, 2).
float signed_power(Rng& rng, std::uint32_t sign, int e) {
    const double m = std::ldexp(rng.uniform(1.0, 2.0), e);
    return static_cast<float>(sign != 0U ? -m : m);
}

/// One float of a random class: ordinary, any finite bit pattern, signed zero, denormal, large
/// (its products overflow), tiny (its products underflow into denormals), infinity, NaN.
float random_float(Rng& rng) {
    const std::uint32_t r = random_bits(rng);
    const std::uint32_t sign = r & 0x80000000U;
    const int kind = rng.index(16); // weights: 5 ordinary, 3 any finite, 2 each zero/denormal
    if (kind < 5) {
        return static_cast<float>(rng.uniform(-1.0, 1.0));
    }
    if (kind < 8) {
        const float f = from_bits(r);
        return std::isfinite(f) ? f : from_bits(r & 0x807FFFFFU); // exponent 255 -> denormal
    }
    switch (kind) {
    case 8:
    case 9: return from_bits(sign);
    case 10:
    case 11: return from_bits(sign | (r & 0x007FFFFFU));
    case 12: return signed_power(rng, sign, 40 + rng.index(87));   // 2^40..2^126
    case 13: return signed_power(rng, sign, -126 + rng.index(66)); // 2^-126..2^-61
    case 14: return from_bits(sign | 0x7F800000U);
    default: return from_bits(sign | 0x7FC00000U | (r & 0x003FFFFFU)); // quiet NaN, any payload
    }
}

/// Mostly unit quaternions (the filters' case), else four floats of random classes.
Quaternionf random_quaternion(Rng& rng) {
    if (rng.index(4) == 0) {
        return maths_test::to_float(rng.rotation());
    }
    return {random_float(rng), random_float(rng), random_float(rng), random_float(rng)};
}

/// Identical bits, or NaN in both (see the file comment).
::testing::AssertionResult same_float(const char* what, float reference, float simd) {
    if (bits(reference) == bits(simd) || (std::isnan(reference) && std::isnan(simd))) {
        return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure()
           << what << ": scalar 0x" << std::hex << bits(reference) << " (" << reference
           << "), simd 0x" << bits(simd) << " (" << simd << ")";
}

::testing::AssertionResult same_quaternion(const Quaternionf& reference, const Quaternionf& simd) {
    for (const auto& r :
         {same_float("w", reference.w, simd.w), same_float("x", reference.x, simd.x),
          same_float("y", reference.y, simd.y), same_float("z", reference.z, simd.z)}) {
        if (!r) {
            return r;
        }
    }
    return ::testing::AssertionSuccess();
}

std::string describe(const Quaternionf& q) {
    char text[160];
    std::snprintf(text, sizeof text, "(%a, %a, %a, %a)", static_cast<double>(q.w),
                  static_cast<double>(q.x), static_cast<double>(q.y), static_cast<double>(q.z));
    return text;
}

TEST(QuaternionSimd, ProductIsBitIdenticalToTheScalarReference) {
    Rng rng;
    int finite = 0, denormal = 0, negative_zero = 0; // result components, for coverage
    for (int n = 0; n < kCases; ++n) {
        const Quaternionf a = random_quaternion(rng), b = random_quaternion(rng);
        const Quaternionf reference = fusion::detail::hamilton_scalar(a, b);
        ASSERT_TRUE(same_quaternion(reference, fusion::detail::hamilton_simd(a, b)))
            << "case " << n << ": a = " << describe(a) << ", b = " << describe(b);
        ASSERT_TRUE(same_quaternion(reference, a * b)) << "operator* dispatch, case " << n;
        for (float c : {reference.w, reference.x, reference.y, reference.z}) {
            finite += std::isfinite(c) ? 1 : 0;
            denormal += std::fpclassify(c) == FP_SUBNORMAL ? 1 : 0;
            negative_zero += bits(c) == 0x80000000U ? 1 : 0;
        }
    }
    // Coverage: a good share of numbers (not NaN against NaN), denormal and -0 results included.
    EXPECT_GT(finite, kCases) << "of " << 4 * kCases << " components";
    EXPECT_GT(denormal, 1000);
    EXPECT_GT(negative_zero, 100);
}

TEST(QuaternionSimd, SignedZerosAndDenormalsKeepTheirBits) {
    // Exact cancellation: q * conj(q) has vector part (+0 or -0) by the round-to-nearest zero-sign
    // rule (IEEE 754-2019 section 6.3); with -0 inputs every sign combination occurs.
    const float zeros[] = {0.0F, -0.0F};
    const float denormal = std::numeric_limits<float>::denorm_min();
    for (float z0 : zeros) {
        for (float z1 : zeros) {
            for (float z2 : zeros) {
                for (float d : {denormal, -denormal, 3.0F * denormal}) {
                    const Quaternionf a{z0, d, z1, -d}, b{d, z2, z1, z0};
                    EXPECT_TRUE(same_quaternion(fusion::detail::hamilton_scalar(a, b),
                                                fusion::detail::hamilton_simd(a, b)))
                        << describe(a) << " * " << describe(b);
                    const Quaternionf q{0.5F, d, z2, 0.25F};
                    EXPECT_TRUE(same_quaternion(fusion::detail::hamilton_scalar(q, q.conjugate()),
                                                fusion::detail::hamilton_simd(q, q.conjugate())))
                        << describe(q);
                }
            }
        }
    }
}

TEST(QuaternionSimd, InputsDetectAChangeInTheOrderOfAdditions) {
    // The bit-identity test can fail: the same inputs tell the reference association apart from
    // the plain left-to-right sum a.w b.w - a.x b.x - a.y b.y - a.z b.z (and likewise per lane).
    Rng rng;
    int differing = 0;
    for (int n = 0; n < 10000; ++n) {
        const Quaternionf a = maths_test::to_float(rng.rotation());
        const Quaternionf b = maths_test::to_float(rng.rotation());
        const Quaternionf left_to_right{a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
                                        a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
                                        a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
                                        a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
        differing += same_quaternion(fusion::detail::hamilton_simd(a, b), left_to_right) ? 0 : 1;
    }
    EXPECT_GT(differing, 100);
}

TEST(QuaternionSimd, ProductMatchesEigenToFloatPrecision) {
    Rng rng;
    for (int n = 0; n < 5000; ++n) {
        const Quaternionf a = maths_test::to_float(rng.rotation());
        const Quaternionf b = maths_test::to_float(rng.rotation());
        const Eigen::Quaternionf e =
            Eigen::Quaternionf(a.w, a.x, a.y, a.z) * Eigen::Quaternionf(b.w, b.x, b.y, b.z);
        const Quaternionf c = fusion::detail::hamilton_simd(a, b);
        ASSERT_NEAR(c.w, e.w(), 1e-6F);
        ASSERT_NEAR(c.x, e.x(), 1e-6F);
        ASSERT_NEAR(c.y, e.y(), 1e-6F);
        ASSERT_NEAR(c.z, e.z(), 1e-6F);
    }
}

#else

TEST(QuaternionSimd, ProductIsBitIdenticalToTheScalarReference) {
    GTEST_SKIP() << "no SIMD Hamilton product in this build (FUSION_SIMD_HAMILTON == 0)";
}

#endif // FUSION_SIMD_HAMILTON

// Constant evaluation takes the scalar path (the kernel is not constexpr).
constexpr Quaternionf kI{0.0F, 1.0F, 0.0F, 0.0F}, kJ{0.0F, 0.0F, 1.0F, 0.0F};
constexpr Quaternionf kK = kI * kJ;
static_assert(!(kK.z < 1.0F) && !(kK.z > 1.0F) && !(kK.w < 0.0F) && !(kK.w > 0.0F),
              "float product is constexpr (Hamilton: i j = k)");

} // namespace
