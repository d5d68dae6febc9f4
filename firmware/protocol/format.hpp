#pragma once
// Number formatting for UART text without printf (newlib-nano's printf is banned from firmware
// images and has no float support anyway). Each function writes into a caller's buffer and
// returns the number of characters written; none writes a terminating NUL.
#include <cstddef>
#include <cstdint>

namespace protocol {

/// Longest decimal text of a uint64_t ("18446744073709551615").
inline constexpr std::size_t kMaxDecDigits = 20;

/// Writes `value` in decimal. `out` must hold kMaxDecDigits characters.
constexpr std::size_t format_u64(char* out, std::uint64_t value) {
    char reversed[kMaxDecDigits] = {};
    std::size_t n = 0;
    do {
        reversed[n++] = static_cast<char>('0' + static_cast<int>(value % 10U));
        value /= 10U;
    } while (value != 0U);
    for (std::size_t i = 0; i < n; ++i) {
        out[i] = reversed[n - 1 - i];
    }
    return n;
}

/// Writes `value` in decimal with a leading '-' when negative (INT64_MIN included).
constexpr std::size_t format_i64(char* out, std::int64_t value) {
    if (value >= 0) {
        return format_u64(out, static_cast<std::uint64_t>(value));
    }
    out[0] = '-';
    // Negate in unsigned arithmetic so INT64_MIN does not overflow.
    const std::uint64_t magnitude = ~static_cast<std::uint64_t>(value) + 1U;
    return 1 + format_u64(out + 1, magnitude);
}

/// Writes `value` as "0x" and exactly `digits` upper-case hex digits (1..16).
constexpr std::size_t format_hex(char* out, std::uint64_t value, std::size_t digits) {
    constexpr char kHex[] = "0123456789ABCDEF";
    out[0] = '0';
    out[1] = 'x';
    for (std::size_t i = 0; i < digits; ++i) {
        const std::size_t shift = 4U * (digits - 1U - i);
        out[2 + i] = kHex[(value >> shift) & 0xFU];
    }
    return 2 + digits;
}

} // namespace protocol
