#pragma once
// The few scalar operations the filter templates need beyond + - * and comparisons, for float and
// for the fixed-point fusion::fixed::Q<F>. The filter code is written once over T and calls only
// these, so the float and fixed variants run the same algorithm (house style: one template).
//   constant(v)      compile-time constant (fixed: rounded at compile time, no float at run time)
//   normalize3/4     scale to unit length; returns false (values unchanged) for the zero vector
//   bounded(x,y,z,l) false for NaN, infinity or |v|^2 >= l (float); always true for fixed point
// Exact square root for float (std::sqrt: vsqrt.f32 on the M4F with -fno-math-errno); the
// fixed-point version uses the integer inverse square root of fusion/fixed/inv_sqrt.hpp on the
// exact int64 sum of squares, so small vectors (a converged gradient of 1e-4) keep full precision.
#include <cmath>
#include <cstdint>

#include "fusion/fixed/inv_sqrt.hpp"
#include "fusion/fixed/q.hpp"

namespace fusion::filter {

template <class T>
struct Arith;

template <>
struct Arith<float> {
    static constexpr float constant(double v) { return static_cast<float>(v); }
    static constexpr float from_settings(float v) { return v; }
    /// |v|^2 < limit2: false for NaN, +-inf and values whose square overflows (comparisons with
    /// NaN are false), so one test per vector is the whole finiteness guard.
    static constexpr bool bounded(float x, float y, float z, float limit2) {
        return x * x + y * y + z * z < limit2;
    }
    static bool normalize3(float& x, float& y, float& z) {
        const float n2 = x * x + y * y + z * z;
        if (!(n2 > 0.0f)) {
            return false;
        }
        const float r = 1.0f / std::sqrt(n2);
        x *= r;
        y *= r;
        z *= r;
        return true;
    }
    static bool normalize4(float& w, float& x, float& y, float& z) {
        const float n2 = w * w + x * x + y * y + z * z;
        if (!(n2 > 0.0f)) {
            return false;
        }
        const float r = 1.0f / std::sqrt(n2);
        w *= r;
        x *= r;
        y *= r;
        z *= r;
        return true;
    }
};

template <int F>
struct Arith<fixed::Q<F>> {
    using Q = fixed::Q<F>;
    static constexpr Q constant(double v) { return Q::from_double(v); }
    /// Settings are floats in natural units; this conversion is for constexpr settings (or host).
    static constexpr Q from_settings(float v) { return Q::from_double(static_cast<double>(v)); }
    /// Fixed point has no NaN or infinity and saturates: every value is usable.
    static constexpr bool bounded(Q, Q, Q, float) { return true; }

    static constexpr std::uint64_t square(Q v) {
        const std::int64_t r = v.raw();
        return static_cast<std::uint64_t>(r * r); // <= 2^62
    }
    /// c * 2^F / sqrt(n2) for a component c of the vector whose raw sum of squares is n2.
    static constexpr Q scale(Q c, fixed::Rsqrt inv) {
        const std::int64_t p = static_cast<std::int64_t>(c.raw()) * static_cast<std::int64_t>(inv.r);
        const int shift = 62 - F - inv.h; // >= 1 for F <= 30 and h <= 31
        return Q::from_raw(fixed::detail::saturate32(fixed::detail::round_shift(p, shift)));
    }
    static constexpr bool normalize3(Q& x, Q& y, Q& z) {
        const std::uint64_t n2 = square(x) + square(y) + square(z); // < 3 * 2^62
        if (n2 == 0) {
            return false;
        }
        const fixed::Rsqrt inv = fixed::inv_sqrt_u64(n2);
        x = scale(x, inv);
        y = scale(y, inv);
        z = scale(z, inv);
        return true;
    }
    static constexpr bool normalize4(Q& w, Q& x, Q& y, Q& z) {
        // Four squares can reach 2^64: halve each (1 bit of 62 lost, far below the result's LSB).
        const std::uint64_t n2 = (square(w) >> 1) + (square(x) >> 1) + (square(y) >> 1) + (square(z) >> 1);
        if (n2 == 0) {
            return false;
        }
        const fixed::Rsqrt half = fixed::inv_sqrt_u64(n2); // of half the sum of squares
        w = scale_half(w, half);
        x = scale_half(x, half);
        y = scale_half(y, half);
        z = scale_half(z, half);
        return true;
    }

  private:
    /// c / sqrt(2 n2) = c * r * 2^(h-62) / sqrt(2): multiply by 1/sqrt(2) in Q1.30.
    static constexpr Q scale_half(Q c, fixed::Rsqrt inv) {
        constexpr std::int64_t inv_sqrt2_q30 = 759250125; // round(2^30 / sqrt(2))
        const std::int64_t r = (static_cast<std::int64_t>(inv.r) * inv_sqrt2_q30 + (std::int64_t{1} << 29)) >> 30;
        return scale(c, fixed::Rsqrt{static_cast<std::uint32_t>(r), inv.h});
    }
};

} // namespace fusion::filter
