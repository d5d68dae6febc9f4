#pragma once
// The few scalar operations the filter templates need beyond + - * and comparisons, for float and
// for the fixed-point fusion::fixed::Q<F>. The filter code is written once over T and calls only
// these, so the float and fixed variants run the same algorithm (house style: one template).
// - constant(v): compile-time constant (fixed: rounded at compile time, no run-time float).
// - sq3 / sq4: squared norm as Norm2 (fixed: the exact uint64 sum of raw^2).
// - below(n2, limit2): n2 < limit2; false for NaN/inf (float); always true for fixed point.
// - positive(n2): n2 > 0. nonzero(n2): !(n2 <= 0), lets NaN through to usable().
// - usable(n2): float 1e-30 <= n2 <= 1e30 (false for NaN and inf); fixed n2 != 0.
// - inv_norm(n2, k): k / sqrt(n2) as InvNorm (a gain k > 0 folded into the normalisation);
//   apply(c, r): one component scaled by an InvNorm.
// - bound<B>(v): fixed: saturate to B bits (explicit input saturation); float: v.
// - dot2 / dot3: a b + c d (+ e f); fixed point rounds once. half(v): v / 2 (fixed: a rounded
//   shift instead of a multiply).
// - norm2_constant(v): a squared-norm threshold in Norm2 units.
// - normalize3: scale to unit length; false (values unchanged) for the zero vector.
// Exact square root for float (std::sqrt: vsqrt.f32 on the M4F with -fno-math-errno); fixed point
// uses the integer inverse square root of fusion/fixed/inv_sqrt.hpp on the exact int64 sum of
// squares, so small vectors (a converged gradient of 1e-4) keep full precision.
#include <cmath>
#include <cstdint>

#include "fusion/fixed/inline.hpp"
#include "fusion/fixed/inv_sqrt.hpp"
#include "fusion/fixed/q.hpp"

namespace fusion::filter {

template <class T> struct Arith;

template <> struct Arith<float> {
    using Norm2 = float;
    using InvNorm = float;
    using InvNormScaled = float;
    static constexpr float constant(double v) { return static_cast<float>(v); }
    static constexpr float from_settings(float v) { return v; }
    static FUSION_INLINE float sq3(float x, float y, float z) { return x * x + y * y + z * z; }
    static FUSION_INLINE float sq4(float w, float x, float y, float z) {
        return w * w + x * x + y * y + z * z;
    }
    /// Comparisons with NaN are false, and squares of huge values overflow to inf: one test per
    /// vector is the whole finiteness guard.
    static FUSION_INLINE bool below(float n2, float limit2) { return n2 < limit2; }
    static FUSION_INLINE bool positive(float n2) { return n2 > 0.0f; }
    /// A squared norm that can be normalised to full float precision: in [1e-30, 1e30]; false
    /// for NaN and inf. The lower bound matters: a gradient step of length gain dt >= 1 (start-up
    /// gain 2 and a 0.5 s gap) can cancel the quaternion to ~1e-21, whose square is denormal and
    /// normalises to |q| = 1.00009 (found by fuzz_filters); such a p is kept out instead.
    static FUSION_INLINE bool usable(float n2) { return n2 >= 1e-30f && n2 <= 1e30f; }
    /// Not exactly zero (NaN passes, so that it propagates to the final usable() check).
    static FUSION_INLINE bool nonzero(float n2) { return !(n2 <= 0.0f); }
    static FUSION_INLINE float inv_norm(float n2, float k = 1.0f) { return k / std::sqrt(n2); }
    static FUSION_INLINE float apply(float c, float r) { return c * r; }
    /// Input bounding for fixed point; float keeps its values (its guard rejects instead).
    template <int B> static FUSION_INLINE float bound(float v) { return v; }
    static constexpr bool bounds_inputs = false;
    static FUSION_INLINE float half(float v) { return v * 0.5f; }
    static FUSION_INLINE float dot2(float a, float b, float c, float d) { return a * b + c * d; }
    static FUSION_INLINE float dot3(float a, float b, float c, float d, float e, float f) {
        return a * b + c * d + e * f;
    }
    static constexpr float norm2_constant(double v) { return static_cast<float>(v); }
    /// Largest dt the variant accepts (its headroom analysis assumes it).
    static constexpr float dt_limit = 100.0f;
    static FUSION_INLINE bool normalize3(float& x, float& y, float& z) {
        const float n2 = sq3(x, y, z);
        if (!positive(n2)) {
            return false;
        }
        const float r = inv_norm(n2);
        x *= r;
        y *= r;
        z *= r;
        return true;
    }
};

template <int F> struct Arith<fixed::Q<F>> {
    using Q = fixed::Q<F>;
    using Norm2 = std::uint64_t; ///< sum of raw^2 = |v|^2 * 2^(2F), exact
    static constexpr Q constant(double v) { return Q::from_double(v); }
    /// Settings are floats in natural units; this conversion is for constexpr settings (or host).
    static constexpr Q from_settings(float v) { return Q::from_double(static_cast<double>(v)); }

    static FUSION_INLINE std::uint64_t square(Q v) {
        return static_cast<std::uint64_t>(fixed::detail::smul64(v.raw(), v.raw())); // <= 2^62
    }
    static FUSION_INLINE std::uint64_t sq3(Q x, Q y, Q z) {
        return square(x) + square(y) + square(z);
    }
    /// Four squares of at most 2^62 each: only four saturated INT32_MIN components reach 2^64
    /// and wrap to 0, which the callers treat as the zero vector (no correction, no NaN).
    static FUSION_INLINE std::uint64_t sq4(Q w, Q x, Q y, Q z) {
        return square(w) + square(x) + square(y) + square(z);
    }
    /// Explicit saturation at the filter's entry: v clamped to [-limit, limit].
    template <int B> static FUSION_INLINE Q bound(Q v) { return v.template saturated_bits<B>(); }
    static constexpr bool bounds_inputs = true;
    /// v / 2 rounded to nearest (half up): one add and one shift.
    static FUSION_INLINE Q half(Q v) { return Q::from_raw((v.raw() >> 1) + (v.raw() & 1)); }
    /// a b + c d with one rounding (int64 accumulation: smull + smlal on the M3).
    static FUSION_INLINE Q dot2(Q a, Q b, Q c, Q d) {
        const std::int64_t p =
            fixed::detail::smul64(a.raw(), b.raw()) + fixed::detail::smul64(c.raw(), d.raw());
        return Q::from_raw(static_cast<std::int32_t>(fixed::detail::round_shift(p, F)));
    }
    static FUSION_INLINE Q dot3(Q a, Q b, Q c, Q d, Q e, Q f) {
        const std::int64_t p = fixed::detail::smul64(a.raw(), b.raw()) +
                               fixed::detail::smul64(c.raw(), d.raw()) +
                               fixed::detail::smul64(e.raw(), f.raw());
        return Q::from_raw(static_cast<std::int32_t>(fixed::detail::round_shift(p, F)));
    }
    /// A squared-norm threshold (value v, e.g. (2 deg/s)^2 in rad^2/s^2) in Norm2 units.
    static constexpr std::uint64_t norm2_constant(double v) {
        // v >= 0, so +0.5 and truncation round to nearest; std::lround is not constexpr in C++17.
        // NOLINTNEXTLINE(bugprone-incorrect-roundings)
        return static_cast<std::uint64_t>(v * static_cast<double>(std::uint64_t{1} << F) *
                                              static_cast<double>(std::uint64_t{1} << F) +
                                          0.5);
    }
    /// Largest dt accepted: keeps w dt / 2 <= 20 for the bounded gyro (headroom, classic.hpp).
    static constexpr float dt_limit = 0.5f;
    /// Fixed point has no NaN or infinity and saturates: every value is usable.
    static FUSION_INLINE bool below(std::uint64_t, float) { return true; }
    static FUSION_INLINE bool positive(std::uint64_t n2) { return n2 != 0; }
    static FUSION_INLINE bool usable(std::uint64_t n2) { return n2 != 0; }
    static FUSION_INLINE bool nonzero(std::uint64_t n2) { return n2 != 0; }

    /// 1 / |v| for apply(): the component pre-shift `pre` and the mantissa r, such that
    /// c / |v| in Q<F> = (c 2^pre) r / 2^(61 - F). With 1/sqrt(n2) = r 2^(h - 62) (inv_sqrt_u64)
    /// and |c| <= sqrt(n2) < 2^(32 - h), c 2^(h - 1) fits an int32; a fixed final shift then
    /// replaces a variable 64-bit one (5 instructions per component on the M3). h = 0 (|v| of
    /// 128 or more, outside the filters' bounded ranges) is folded to h = 1 with r / 2.
    struct InvNorm {
        std::uint32_t r;
        int pre;
    };
    /// inv_norm with a gain 0 < k < 1 folded into the mantissa: r k / 2^F. For a step gain
    /// beta dt ~ 1e-4 that keeps ~18 bits, far more than the ~2^11-LSB results need.
    using InvNormScaled = InvNorm;
    static FUSION_INLINE InvNorm inv_norm(std::uint64_t n2) {
        const fixed::Rsqrt r = fixed::inv_sqrt_u64(n2);
        return r.h >= 1 ? InvNorm{r.r, r.h - 1} : InvNorm{r.r >> 1, 0};
    }
    static FUSION_INLINE InvNorm inv_norm(std::uint64_t n2, Q k) {
        const InvNorm n = inv_norm(n2);
        constexpr std::int32_t below_one = (std::int32_t{1} << F) - 1; // saturate k below 1
        const std::uint32_t kr = static_cast<std::uint32_t>(
            k.raw() < 0 ? 0 : (k.raw() > below_one ? below_one : k.raw()));
        return {static_cast<std::uint32_t>(fixed::detail::umul64(n.r, kr) >> F), n.pre};
    }
    static FUSION_INLINE Q apply(Q c, InvNorm inv) {
        constexpr int shift = 61 - F;
        const std::int32_t cp =
            static_cast<std::int32_t>(static_cast<std::uint32_t>(c.raw()) << inv.pre);
        const std::int64_t p =
            fixed::detail::smul64(cp, static_cast<std::int32_t>(inv.r)); // r < 2^31
        return Q::from_raw(static_cast<std::int32_t>(fixed::detail::round_shift(p, shift)));
    }
    static FUSION_INLINE bool normalize3(Q& x, Q& y, Q& z) {
        const std::uint64_t n2 = sq3(x, y, z);
        if (n2 == 0) {
            return false;
        }
        const InvNorm inv = inv_norm(n2);
        x = apply(x, inv);
        y = apply(y, inv);
        z = apply(z, inv);
        return true;
    }
};

} // namespace fusion::filter
