#pragma once
// Integer inverse square root, no float: 1/sqrt(N) for an unsigned 64-bit N, as a mantissa r in
// Q1.30 (r in [1, 2]) and a half-exponent h such that 1/sqrt(N) = r * 2^(h - 62).
// Method: normalise N by an even left shift e = 2h into [2^62, 2^64) and keep the top 32 bits,
// m = top / 2^32 in [1/4, 1); interpolate linearly in a 193-entry table of 1/sqrt(m) (interval
// 1/256; curvature error <= (1/256)^2 / 8 * max f''/f = 2.3e-5, one 16 x 16-bit multiply), round
// that to 16 bits (r0, error <= 1.5e-5 more), then one Newton-Raphson step in the form
// r = r0 (1 + d / 2), d = 1 - m r0^2 (quadratic: 3.8e-5 -> 1.5 * 3.8e-5^2 = 2.2e-9; Newton for
// 1/sqrt, e.g. Hacker's Delight 2nd ed. section 11-1). With a 16-bit r0, r0^2 is exact in 32
// bits and r0 d is a 32-bit product, so the step costs one 32 x 32 -> 64 product (m r0^2): cheap
// on ARMv6-M, which has no long multiply. Error bound tested in tests/fusion/filter/test_fixed.cpp.
// Only shifts, adds and integer multiplies: no divide, no float, no pointer punning.
#include <cstddef>
#include <cstdint>

#include "fusion/fixed/inline.hpp"
#include "fusion/fixed/mul.hpp"

namespace fusion::fixed {

namespace detail {

/// floor(sqrt(v)) for a 64-bit v, bit by bit (compile-time table construction only).
constexpr std::uint64_t isqrt64(std::uint64_t v) {
    std::uint64_t res = 0;
    std::uint64_t bit = std::uint64_t{1} << 62;
    while (bit > v) {
        bit >>= 2;
    }
    while (bit != 0) {
        if (v >= res + bit) {
            v -= res + bit;
            res = (res >> 1) + bit;
        } else {
            res >>= 1;
        }
        bit >>= 2;
    }
    return res;
}

struct RsqrtTable {
    std::uint32_t r[193];
};

/// Entry i is 2^30 / sqrt(m) at the interval start m = (i + 64) / 256, i = 0..192 (m in [1/4, 1]).
constexpr RsqrtTable make_rsqrt_table() {
    RsqrtTable t{};
    for (int i = 0; i < 192; ++i) {
        const std::uint64_t m32 = static_cast<std::uint64_t>(i + 64) << 24; // m * 2^32
        // 2^30 / sqrt(m32 / 2^32) = 2^62 / sqrt(m32 * 2^32)
        t.r[i] = static_cast<std::uint32_t>((std::uint64_t{1} << 62) / isqrt64(m32 << 32));
    }
    t.r[192] = std::uint32_t{1} << 30; // m = 1
    return t;
}

inline constexpr RsqrtTable rsqrt_table = make_rsqrt_table();

/// The top 32 bits of n << e, e = the even shift that brings n (> 0) into [2^62, 2^64), from
/// 32-bit words (ARMv6-M has no 64-bit shift or count-leading-zeros instruction).
struct Normalised {
    std::uint32_t top; ///< in [2^30, 2^32)
    int e;
};
/// v << z for the largest even z that keeps v (> 0) below 2^32: the top two bits become
/// non-zero (one CLZ on ARMv7-M; __clzsi2, a table-based 16-instruction routine, on ARMv6-M).
FUSION_INLINE constexpr std::uint32_t shift_even(std::uint32_t v, int& z) {
#if defined(__GNUC__)
    z = __builtin_clz(v) & ~1;
#else
    z = 0;
    while (v < (std::uint32_t{1} << (30 - z))) {
        z += 2;
    }
#endif
    return v << z;
}

FUSION_INLINE constexpr Normalised normalise_even(std::uint64_t n) {
    const std::uint32_t hi = static_cast<std::uint32_t>(n >> 32),
                        lo = static_cast<std::uint32_t>(n);
    int z = 0;
    if (hi == 0) {
        const std::uint32_t top = shift_even(lo, z);
        return {top, 32 + z};
    }
    const std::uint32_t top = shift_even(hi, z);
    return {z == 0 ? top : top | (lo >> (32 - z)), z};
}

} // namespace detail

struct Rsqrt {
    std::uint32_t r; ///< mantissa, Q1.30, in [2^30, 2^31)
    int h;           ///< half-exponent: 1/sqrt(N) = r * 2^(h - 62)
};

/// 1/sqrt(n) for n >= 1 (n == 0 gives {0, 0}: the caller must treat zero itself).
/// Ranges: r0 in [2^15, 2^16) (Q15; 2^16 at m = 1/4 is lowered by one), r0^2 < 2^32 (Q30);
/// m r0^2 = hi32(top r0^2) in Q30 is 2^30 (1 + O(1e-4)), so d in Q28 is below 2^15 and
/// r0 d < 2^31.
FUSION_INLINE constexpr Rsqrt inv_sqrt_u64(std::uint64_t n) {
    if (n == 0) {
        return {0, 0};
    }
    const detail::Normalised nm = detail::normalise_even(n);
    const std::size_t i = static_cast<std::size_t>(nm.top >> 24) - 64; // top 8 bits: 64..255
    const std::uint32_t frac = (nm.top >> 8) & 0xFFFFu;                // next 16 bits
    const std::uint32_t t0 = detail::rsqrt_table.r[i];
    const std::uint32_t dt = (t0 - detail::rsqrt_table.r[i + 1]) >> 10; // < 2^14
    const std::uint32_t r30 = t0 - ((dt * frac) >> 6);                  // Q30, dt frac < 2^30
    std::uint32_t r0 = (r30 + (1u << 14)) >> 15;                        // Q15, rounded
    r0 -= r0 >> 16;                                                     // 2^16 -> 2^16 - 1
    const std::uint32_t mr2 = static_cast<std::uint32_t>(detail::umul64(nm.top, r0 * r0) >> 32);
    const std::int32_t d28 = static_cast<std::int32_t>((1u << 30) - mr2) >> 2; // 1 - m r0^2
    const std::int32_t step = (static_cast<std::int32_t>(r0) * d28) >> 14;     // r0 d / 2, Q30
    std::uint32_t r = (r0 << 15) + static_cast<std::uint32_t>(step);
    r -= r >> 31; // exact powers of 4 give 2^31: keep r < 2^31 (callers use it as an int32)
    return {r, nm.e / 2};
}

} // namespace fusion::fixed
