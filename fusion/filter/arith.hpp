#pragma once
// The few scalar operations the filter templates need beyond + - * and comparisons, for float and
// for the fixed-point fusion::fixed::Q<F>. The filter code is written once over T and calls only
// these, so the float and fixed variants run the same algorithm (house style: one template).
//   constant(v)            compile-time constant (fixed: rounded at compile time, no run-time float)
//   sq3 / sq4              squared norm as Norm2 (float; fixed: the exact uint64 sum of raw^2)
//   below(n2, limit2)      n2 < limit2; false for NaN/inf (float); always true for fixed point
//   positive(n2)           n2 > 0
//   usable(n2)             0 < n2 < 1e30 (float: false for NaN and inf); fixed: n2 != 0
//   nonzero(n2)            !(n2 <= 0): zero vector test that lets NaN through to usable()
//   inv_norm(n2, k)        k / sqrt(n2) as InvNorm (k > 0 a gain folded into the normalisation)
//   apply(c, r)            c * r: one component scaled by an InvNorm
//   normalize3 / 4         scale to unit length; false (values unchanged) for the zero vector
// Exact square root for float (std::sqrt: vsqrt.f32 on the M4F with -fno-math-errno); fixed point
// uses the integer inverse square root of fusion/fixed/inv_sqrt.hpp on the exact int64 sum of
// squares, so small vectors (a converged gradient of 1e-4) keep full precision.
#include <cmath>
#include <cstdint>

#include "fusion/fixed/inline.hpp"
#include "fusion/fixed/inv_sqrt.hpp"
#include "fusion/fixed/q.hpp"


namespace fusion::filter {

template <class T>
struct Arith;

template <>
struct Arith<float> {
    using Norm2 = float;
    using InvNorm = float;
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
    /// A squared norm that can be normalised: in (0, 1e30); false for NaN and inf.
    static FUSION_INLINE bool usable(float n2) { return n2 > 0.0f && n2 < 1e30f; }
    /// Not exactly zero (NaN passes, so that it propagates to the final usable() check).
    static FUSION_INLINE bool nonzero(float n2) { return !(n2 <= 0.0f); }
    static FUSION_INLINE float inv_norm(float n2, float k = 1.0f) { return k / std::sqrt(n2); }
    static FUSION_INLINE float apply(float c, float r) { return c * r; }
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

template <int F>
struct Arith<fixed::Q<F>> {
    using Q = fixed::Q<F>;
    using Norm2 = std::uint64_t; ///< sum of raw^2 = |v|^2 * 2^(2F), exact
    using InvNorm = fixed::Rsqrt;
    static constexpr Q constant(double v) { return Q::from_double(v); }
    /// Settings are floats in natural units; this conversion is for constexpr settings (or host).
    static constexpr Q from_settings(float v) { return Q::from_double(static_cast<double>(v)); }

    static FUSION_INLINE std::uint64_t square(Q v) {
        const std::int64_t r = v.raw();
        return static_cast<std::uint64_t>(r * r); // <= 2^62
    }
    static FUSION_INLINE std::uint64_t sq3(Q x, Q y, Q z) { return square(x) + square(y) + square(z); }
    /// Four squares of at most 2^62 each: only four saturated INT32_MIN components reach 2^64
    /// and wrap to 0, which the callers treat as the zero vector (no correction, no NaN).
    static FUSION_INLINE std::uint64_t sq4(Q w, Q x, Q y, Q z) {
        return square(w) + square(x) + square(y) + square(z);
    }
    /// Fixed point has no NaN or infinity and saturates: every value is usable.
    static FUSION_INLINE bool below(std::uint64_t, float) { return true; }
    static FUSION_INLINE bool positive(std::uint64_t n2) { return n2 != 0; }
    static FUSION_INLINE bool usable(std::uint64_t n2) { return n2 != 0; }
    static FUSION_INLINE bool nonzero(std::uint64_t n2) { return n2 != 0; }

    /// k / sqrt(n2) as r * 2^(h - 62 + F) ... in the units apply() expects (see there).
    static FUSION_INLINE fixed::Rsqrt inv_norm(std::uint64_t n2) { return fixed::inv_sqrt_u64(n2); }
    static FUSION_INLINE fixed::Rsqrt inv_norm(std::uint64_t n2, Q k) {
        const fixed::Rsqrt r = fixed::inv_sqrt_u64(n2);
        // r * k.raw < 2^31 * 2^31; keep the top 31 bits: shift s = 33 - clz (when positive).
        const std::uint64_t p = static_cast<std::uint64_t>(r.r) *
                                static_cast<std::uint64_t>(k.raw() > 0 ? k.raw() : 0);
        if (p == 0) {
            return {0, 0};
        }
        const int lz = fixed::detail::leading_zeros64(p);
        const int s = lz >= 33 ? 0 : 33 - lz;
        return {static_cast<std::uint32_t>(p >> s), r.h + s - F};
    }
    /// c / |v| (times k) in Q<F>: c.raw * r * 2^(F + h - 62) with |v| = sqrt(n2) / 2^F.
    static FUSION_INLINE Q apply(Q c, fixed::Rsqrt inv) {
        const std::int64_t p = static_cast<std::int64_t>(c.raw()) * static_cast<std::int64_t>(inv.r);
        const int shift = 62 - F - inv.h;
        if (shift >= 63) {
            return Q{};
        }
        if (shift < 1) {
            return Q::from_raw(p > 0 ? INT32_MAX : (p < 0 ? INT32_MIN : 0));
        }
        return Q::from_raw(fixed::detail::saturate32(fixed::detail::round_shift(p, shift)));
    }
    static FUSION_INLINE bool normalize3(Q& x, Q& y, Q& z) {
        const std::uint64_t n2 = sq3(x, y, z);
        if (n2 == 0) {
            return false;
        }
        const fixed::Rsqrt inv = fixed::inv_sqrt_u64(n2);
        x = apply(x, inv);
        y = apply(y, inv);
        z = apply(z, inv);
        return true;
    }
};

} // namespace fusion::filter
