#pragma once
// Integer inverse square root, no float: 1/sqrt(N) for an unsigned 64-bit N, as a mantissa r in
// Q1.30 (r in [1, 2]) and a half-exponent h such that 1/sqrt(N) = r * 2^(h - 62).
// Method: normalise N by an even left shift e = 2h into M = N * 2^e in [2^62, 2^64), so
// m = M / 2^64 lies in [1/4, 1); interpolate linearly in a 97-entry table of 1/sqrt(m) (interval
// 1/128; curvature error <= (1/128)^2 / 8 * max f''/f = 9e-5, one 16 x 16-bit multiply), then
// one Newton-Raphson step r <- r (3 - m r^2) / 2 (quadratic: 9e-5 -> 1.2e-8; Newton for 1/sqrt,
// e.g. Hacker's Delight 2nd ed. section 11-1). Error bound tested in
// tests/fusion/filter/test_fixed.cpp.
// Only shifts, adds and 64-bit multiplies: no divide, no float, no pointer punning.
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
    std::uint32_t r[97];
};

/// Entry i is 2^30 / sqrt(m) at the interval start m = (i + 32) / 128, i = 0..96 (m in [1/4, 1]).
constexpr RsqrtTable make_rsqrt_table() {
    RsqrtTable t{};
    for (int i = 0; i < 96; ++i) {
        const std::uint64_t m32 = static_cast<std::uint64_t>(i + 32) << 25; // m * 2^32
        // 2^30 / sqrt(m32 / 2^32) = 2^62 / sqrt(m32 * 2^32)
        t.r[i] = static_cast<std::uint32_t>((std::uint64_t{1} << 62) / isqrt64(m32 << 32));
    }
    t.r[96] = std::uint32_t{1} << 30; // m = 1
    return t;
}

inline constexpr RsqrtTable rsqrt_table = make_rsqrt_table();

FUSION_INLINE constexpr int leading_zeros64(std::uint64_t v) {
#if defined(__GNUC__)
    return v == 0 ? 64 : __builtin_clzll(v);
#else
    int n = 0;
    for (std::uint64_t bit = std::uint64_t{1} << 63; bit != 0 && (v & bit) == 0; bit >>= 1) {
        ++n;
    }
    return n;
#endif
}

} // namespace detail

struct Rsqrt {
    std::uint32_t r; ///< mantissa, Q1.30, in [2^30, 2^31)
    int h;           ///< half-exponent: 1/sqrt(N) = r * 2^(h - 62)
};

/// 1/sqrt(n) for n >= 1 (n == 0 gives {0, 0}: the caller must treat zero itself).
/// Newton in 32-bit words where the ranges allow (one umull per product on ARMv7-M):
/// r <= 2^30 / sqrt(m) <= 2^31 (Newton for 1/sqrt approaches from below after the first step),
/// r^2 / 2^31 <= 2^31, m r^2 in Q30 ~ 2^30, 3 - m r^2 < 2^32.
FUSION_INLINE constexpr Rsqrt inv_sqrt_u64(std::uint64_t n) {
    if (n == 0) {
        return {0, 0};
    }
    const int e = detail::leading_zeros64(n) & ~1;
    const std::uint64_t m = n << e;                                           // [2^62, 2^64)
    const std::uint32_t m31 = static_cast<std::uint32_t>(m >> 33);            // m in Q0.31
    const std::size_t i = static_cast<std::size_t>(m >> 57) - 32;             // top 7 bits: 32..127
    const std::uint32_t frac = static_cast<std::uint32_t>(m >> 41) & 0xFFFFu; // next 16 bits
    const std::uint32_t r0 = detail::rsqrt_table.r[i];
    const std::uint32_t d = (r0 - detail::rsqrt_table.r[i + 1]) >> 10; // < 2^15
    std::uint32_t r = r0 - ((d * frac) >> 6);                          // d frac < 2^31
    const std::uint32_t r2 = static_cast<std::uint32_t>(detail::umul64(r, r) >> 31);     // Q29
    const std::uint32_t mr2 = static_cast<std::uint32_t>(detail::umul64(m31, r2) >> 30); // Q30
    const std::uint32_t t = (std::uint32_t{3} << 30) - mr2;
    r = static_cast<std::uint32_t>(detail::umul64(r, t) >> 31);
    r -= r >> 31; // exact powers of 4 give 2^31: keep r < 2^31 (callers use it as an int32)
    return {r, e / 2};
}

} // namespace fusion::fixed
