#pragma once
// Full 32 x 32 -> 64-bit products for the fixed-point code. On ARMv7-M they are one SMULL /
// UMULL (the plain C++ product compiles to that). ARMv6-M (Cortex-M0) has only a 32 x 32 -> 32
// MULS, and GCC calls the generic 64 x 64 __aeabi_lmul (about 48 instructions); the versions
// here form the product from four 16 x 16 partial products inline (about 20 instructions):
//   a b = ah bh 2^32 + (ah bl + al bh) 2^16 + al bl   (a = ah 2^16 + al, unsigned halves).
// The same code is compiled on the host under FUSION_FIXED_PORTABLE_MUL for the tests.
#include <cstdint>

#include "fusion/fixed/inline.hpp"

namespace fusion::fixed::detail {

FUSION_INLINE constexpr std::uint64_t umul32x32_parts(std::uint32_t a, std::uint32_t b) {
    const std::uint32_t al = a & 0xFFFFu, ah = a >> 16, bl = b & 0xFFFFu, bh = b >> 16;
    const std::uint32_t ll = al * bl;
    const std::uint32_t hh = ah * bh;
    const std::uint32_t m1 = al * bh;
    const std::uint32_t m2 = ah * bl;
    const std::uint32_t mid = m1 + m2;
    const std::uint32_t mid_carry = mid < m1 ? 0x10000u : 0u; // carry out of the middle sum
    const std::uint32_t lo = ll + (mid << 16);
    const std::uint32_t lo_carry = lo < ll ? 1u : 0u;
    const std::uint32_t hi = hh + (mid >> 16) + mid_carry + lo_carry;
    return (static_cast<std::uint64_t>(hi) << 32) | lo;
}

FUSION_INLINE constexpr std::int64_t smul32x32_parts(std::int32_t a, std::int32_t b) {
    const bool negative = (a < 0) != (b < 0);
    const std::uint32_t ua =
        a < 0 ? 0u - static_cast<std::uint32_t>(a) : static_cast<std::uint32_t>(a);
    const std::uint32_t ub =
        b < 0 ? 0u - static_cast<std::uint32_t>(b) : static_cast<std::uint32_t>(b);
    const std::uint64_t p = umul32x32_parts(ua, ub); // <= 2^62
    return negative ? -static_cast<std::int64_t>(p) : static_cast<std::int64_t>(p);
}

#if defined(__ARM_ARCH_6M__) || defined(FUSION_FIXED_PORTABLE_MUL)
FUSION_INLINE constexpr std::int64_t smul64(std::int32_t a, std::int32_t b) {
    return smul32x32_parts(a, b);
}
FUSION_INLINE constexpr std::uint64_t umul64(std::uint32_t a, std::uint32_t b) {
    return umul32x32_parts(a, b);
}
#else
FUSION_INLINE constexpr std::int64_t smul64(std::int32_t a, std::int32_t b) {
    return static_cast<std::int64_t>(a) * b;
}
FUSION_INLINE constexpr std::uint64_t umul64(std::uint32_t a, std::uint32_t b) {
    return static_cast<std::uint64_t>(a) * b;
}
#endif

} // namespace fusion::fixed::detail
