// The SSE2 Hamilton products for float and double (fusion/detail/hamilton.hpp) against the scalar
// reference, bit for bit: the firmware's float output is compared bit for bit between the host
// and the emulated MCU, which only runs the scalar path. Inputs mix unit quaternions with signed
// zeros, denormals, values whose products overflow or underflow, infinities and NaNs. A NaN result
// only has to be NaN in both paths: IEEE 754-2019 section 6.3 leaves the sign of a NaN result
// unspecified (x - y and x + (-y) may differ there, and Arm's default NaN differs from x86's).
#include "maths_test_support.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>

#include "fusion/detail/hamilton.hpp"

namespace {

using fusion::Quaternion;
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

/// The unsigned integer type of T's bits, and T's IEEE 754 binary format parameters.
template <class T> struct Format;
template <> struct Format<float> {
    using Bits = std::uint32_t;
    static constexpr int mantissa_bits = 23, max_exponent = 127;
};
template <> struct Format<double> {
    using Bits = std::uint64_t;
    static constexpr int mantissa_bits = 52, max_exponent = 1023;
};

template <class T> typename Format<T>::Bits bits(T f) {
    typename Format<T>::Bits u = 0;
    std::memcpy(&u, &f, sizeof u);
    return u;
}

template <class T> T from_bits(typename Format<T>::Bits u) {
    T f = 0;
    std::memcpy(&f, &u, sizeof f);
    return f;
}

template <class T> typename Format<T>::Bits random_bits(Rng& rng) {
    typename Format<T>::Bits u = 0;
    for (std::size_t i = 0; i < sizeof u / 2; ++i) {
        u = (u << 16U) | static_cast<std::uint16_t>(rng.index(1 << 16));
    }
    return u;
}

/// +-m 2^e with m in [1, 2).
template <class T> T signed_power(Rng& rng, bool negative, int e) {
    const T m = static_cast<T>(std::ldexp(rng.uniform(1.0, 2.0), e));
    return negative ? -m : m;
}

/// One value of a random class: ordinary, any finite bit pattern, signed zero, denormal, large
/// (its products overflow), tiny (its products underflow into denormals), infinity, NaN.
template <class T> T random_value(Rng& rng) {
    using Bits = typename Format<T>::Bits;
    constexpr int p = Format<T>::mantissa_bits, emax = Format<T>::max_exponent;
    constexpr Bits sign_bit = Bits{1} << (sizeof(Bits) * 8 - 1);
    constexpr Bits mantissa = (Bits{1} << p) - 1U, quiet = Bits{1} << (p - 1);
    constexpr Bits exponent = ~sign_bit & ~mantissa;
    const Bits r = random_bits<T>(rng);
    const Bits sign = r & sign_bit;
    const int kind = rng.index(16); // weights: 5 ordinary, 3 any finite, 2 each zero/denormal
    if (kind < 5) {
        return static_cast<T>(rng.uniform(-1.0, 1.0));
    }
    if (kind < 8) {
        const T f = from_bits<T>(r);
        return std::isfinite(f) ? f : from_bits<T>(r & ~exponent); // all-ones exponent -> denormal
    }
    switch (kind) {
    case 8:
    case 9: return from_bits<T>(sign);
    case 10:
    case 11: return from_bits<T>(sign | (r & mantissa));
    case 12: return signed_power<T>(rng, sign != 0U, emax / 3 + rng.index(emax - emax / 3));
    case 13: return signed_power<T>(rng, sign != 0U, 1 - emax + rng.index(emax / 2));
    case 14: return from_bits<T>(sign | exponent);
    default: return from_bits<T>(sign | exponent | quiet | (r & (quiet - 1U))); // any payload
    }
}

/// Mostly unit quaternions (the filters' case), else four values of random classes.
template <class T> Quaternion<T> random_quaternion(Rng& rng) {
    if (rng.index(4) == 0) {
        const fusion::Quaterniond q = rng.rotation();
        return {static_cast<T>(q.w), static_cast<T>(q.x), static_cast<T>(q.y), static_cast<T>(q.z)};
    }
    return {random_value<T>(rng), random_value<T>(rng), random_value<T>(rng), random_value<T>(rng)};
}

/// Identical bits, or NaN in both (see the file comment).
template <class T>::testing::AssertionResult same_value(const char* what, T reference, T simd) {
    if (bits(reference) == bits(simd) || (std::isnan(reference) && std::isnan(simd))) {
        return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure()
           << what << ": scalar 0x" << std::hex << bits(reference) << " (" << reference
           << "), simd 0x" << bits(simd) << " (" << simd << ")";
}

template <class T>
::testing::AssertionResult same_quaternion(const Quaternion<T>& reference,
                                           const Quaternion<T>& simd) {
    for (const auto& r :
         {same_value("w", reference.w, simd.w), same_value("x", reference.x, simd.x),
          same_value("y", reference.y, simd.y), same_value("z", reference.z, simd.z)}) {
        if (!r) {
            return r;
        }
    }
    return ::testing::AssertionSuccess();
}

template <class T> std::string describe(const Quaternion<T>& q) {
    char text[200];
    std::snprintf(text, sizeof text, "(%a, %a, %a, %a)", static_cast<double>(q.w),
                  static_cast<double>(q.x), static_cast<double>(q.y), static_cast<double>(q.z));
    return text;
}

template <class T> void expect_bit_identical_on_random_inputs() {
    Rng rng;
    int finite = 0, denormal = 0, negative_zero = 0; // result components, for coverage
    for (int n = 0; n < kCases; ++n) {
        const Quaternion<T> a = random_quaternion<T>(rng), b = random_quaternion<T>(rng);
        const Quaternion<T> reference = fusion::detail::hamilton_scalar(a, b);
        ASSERT_TRUE(same_quaternion(reference, fusion::detail::hamilton_simd(a, b)))
            << "case " << n << ": a = " << describe(a) << ", b = " << describe(b);
        ASSERT_TRUE(same_quaternion(reference, a * b)) << "operator* dispatch, case " << n;
        for (T c : {reference.w, reference.x, reference.y, reference.z}) {
            finite += std::isfinite(c) ? 1 : 0;
            denormal += std::fpclassify(c) == FP_SUBNORMAL ? 1 : 0;
            negative_zero += (std::fpclassify(c) == FP_ZERO && std::signbit(c)) ? 1 : 0;
        }
    }
    // Coverage: a good share of numbers (not NaN against NaN), denormal and -0 results included.
    EXPECT_GT(finite, kCases) << "of " << 4 * kCases << " components";
    EXPECT_GT(denormal, 1000);
    EXPECT_GT(negative_zero, 100);
}

TEST(QuaternionSimd, FloatProductIsBitIdenticalToTheScalarReference) {
    expect_bit_identical_on_random_inputs<float>();
}

TEST(QuaternionSimd, DoubleProductIsBitIdenticalToTheScalarReference) {
    expect_bit_identical_on_random_inputs<double>();
}

template <class T> void expect_signed_zeros_and_denormals_keep_their_bits() {
    // Exact cancellation: q * conj(q) has vector part (+0 or -0) by the round-to-nearest zero-sign
    // rule (IEEE 754-2019 section 6.3); with -0 inputs every sign combination occurs.
    const T zeros[] = {T(0), -T(0)};
    const T denormal = std::numeric_limits<T>::denorm_min();
    for (T z0 : zeros) {
        for (T z1 : zeros) {
            for (T z2 : zeros) {
                for (T d : {denormal, -denormal, T(3) * denormal}) {
                    const Quaternion<T> a{z0, d, z1, -d}, b{d, z2, z1, z0};
                    EXPECT_TRUE(same_quaternion(fusion::detail::hamilton_scalar(a, b),
                                                fusion::detail::hamilton_simd(a, b)))
                        << describe(a) << " * " << describe(b);
                    const Quaternion<T> q{T(0.5), d, z2, T(0.25)};
                    EXPECT_TRUE(same_quaternion(fusion::detail::hamilton_scalar(q, q.conjugate()),
                                                fusion::detail::hamilton_simd(q, q.conjugate())))
                        << describe(q);
                }
            }
        }
    }
}

TEST(QuaternionSimd, SignedZerosAndDenormalsKeepTheirBits) {
    expect_signed_zeros_and_denormals_keep_their_bits<float>();
    expect_signed_zeros_and_denormals_keep_their_bits<double>();
}

template <class T> int count_differences_from_left_to_right_sums() {
    Rng rng;
    int differing = 0;
    for (int n = 0; n < 10000; ++n) {
        const Quaternion<T> a = random_quaternion<T>(rng), b = random_quaternion<T>(rng);
        const Quaternion<T> left_to_right{a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
                                          a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
                                          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
                                          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
        differing += same_quaternion(fusion::detail::hamilton_simd(a, b), left_to_right) ? 0 : 1;
    }
    return differing;
}

TEST(QuaternionSimd, InputsDetectAChangeInTheOrderOfAdditions) {
    // The bit-identity tests can fail: the same inputs tell the reference association apart from
    // the plain left-to-right sum a.w b.w - a.x b.x - a.y b.y - a.z b.z (and likewise per lane).
    EXPECT_GT(count_differences_from_left_to_right_sums<float>(), 100);
    EXPECT_GT(count_differences_from_left_to_right_sums<double>(), 100);
}

/// The association of the header comment for double (grouped by the component of a), computed
/// in T: the double reference must be it, the float reference (what the M4F runs) must not.
template <class T> Quaternion<T> grouped_by_a(const Quaternion<T>& a, const Quaternion<T>& b) {
    return {(a.w * b.w - a.z * b.z) - (a.x * b.x + a.y * b.y),
            (a.w * b.x - a.z * b.y) + (a.x * b.w + a.y * b.z),
            (a.w * b.y + a.z * b.x) + (a.y * b.w - a.x * b.z),
            (a.w * b.z + a.z * b.w) - (a.y * b.x - a.x * b.y)};
}

TEST(QuaternionSimd, DoubleUsesTheGroupedByAAssociationAndFloatKeepsItsOwn) {
    Rng rng;
    int float_differs = 0;
    for (int n = 0; n < 10000; ++n) {
        const Quaternion<double> a = random_quaternion<double>(rng),
                                 b = random_quaternion<double>(rng);
        ASSERT_TRUE(same_quaternion(fusion::detail::hamilton_scalar(a, b), grouped_by_a(a, b)))
            << "case " << n << ": a = " << describe(a) << ", b = " << describe(b);
        const Quaternionf af = random_quaternion<float>(rng), bf = random_quaternion<float>(rng);
        float_differs +=
            same_quaternion(fusion::detail::hamilton_scalar(af, bf), grouped_by_a(af, bf)) ? 0 : 1;
    }
    EXPECT_GT(float_differs, 100) << "the float reference changed association (M4F bits)";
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

// Constant evaluation takes the scalar path (the kernels are not constexpr).
constexpr Quaternionf kI{0.0F, 1.0F, 0.0F, 0.0F}, kJ{0.0F, 0.0F, 1.0F, 0.0F};
constexpr Quaternionf kK = kI * kJ;
static_assert(!(kK.z < 1.0F) && !(kK.z > 1.0F) && !(kK.w < 0.0F) && !(kK.w > 0.0F),
              "float product is constexpr (Hamilton: i j = k)");

} // namespace
