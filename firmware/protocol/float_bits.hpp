#pragma once
// Exact decomposition of an IEEE-754 binary32 float into sign, integer mantissa and power of two,
// without type punning through unions or pointers (__builtin_bit_cast is C++20's std::bit_cast,
// available as a builtin in C++17 mode in GCC >= 11 and Clang >= 9, and constexpr).
// Layout: IEEE 754-2008 section 3.4: 1 sign bit, 8 exponent bits (bias 127), 23 fraction bits.
#include <cstdint>

namespace protocol {

enum class FloatKind : std::uint8_t { Finite, Infinite, NaN };

/// |value| == mantissa * 2^exp2 exactly when kind == Finite (mantissa < 2^24).
struct FloatParts {
    FloatKind kind;
    bool negative;
    std::uint32_t mantissa;
    int exp2;
};

constexpr std::uint32_t float_bits(float value) {
    return __builtin_bit_cast(std::uint32_t, value);
}

constexpr FloatParts decompose(float value) {
    const std::uint32_t bits = float_bits(value);
    const bool negative = (bits >> 31U) != 0U;
    const std::uint32_t biased = (bits >> 23U) & 0xFFU;
    const std::uint32_t fraction = bits & 0x7FFFFFU;
    if (biased == 0xFFU) {
        return {fraction != 0U ? FloatKind::NaN : FloatKind::Infinite, negative, 0U, 0};
    }
    if (biased == 0U) { // zero or subnormal: fraction * 2^-149
        return {FloatKind::Finite, negative, fraction, -149};
    }
    return {FloatKind::Finite, negative, fraction | 0x800000U, static_cast<int>(biased) - 150};
}

} // namespace protocol
