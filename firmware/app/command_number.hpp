#pragma once
// Numbers for UART commands, parsed without strtod/strtol (freestanding). A decimal number is
// kept exact as mantissa / 10^decimals; conversions to float or millis are explicit.
#include <cstddef>
#include <cstdint>

namespace app {

/// Exact decimal value mantissa / 10^decimals, e.g. "0.041" = {41, 3}.
struct Decimal {
    std::int32_t mantissa;
    std::uint8_t decimals; ///< 0..kMaxCommandDecimals

    /// Nearest float within about one ulp (two roundings: mantissa, then the division).
    [[nodiscard]] constexpr float to_float() const {
        float scale = 1.0f;
        for (unsigned i = 0; i < decimals; ++i) {
            scale *= 10.0f;
        }
        return static_cast<float>(mantissa) / scale;
    }

    /// The value times 1000, rounded half away from zero (e.g. Hz -> mHz). The division is 32-bit
    /// (|mantissa| <= 2^31 and the divisor <= 10^9), so no 64-bit library division is linked.
    [[nodiscard]] constexpr std::int64_t to_milli() const {
        if (decimals <= 3U) {
            std::int64_t v = std::int64_t{mantissa};
            for (unsigned i = decimals; i < 3U; ++i) {
                v *= 10;
            }
            return v;
        }
        if (decimals > 12U) {
            return 0; // |mantissa| < 2^31 < 10^10 / 2: below half a milli
        }
        std::uint32_t div = 1; // 10^(decimals - 3) <= 10^9
        for (unsigned i = 3U; i < decimals; ++i) {
            div *= 10U;
        }
        // The magnitude in unsigned arithmetic (INT32_MIN included); + div / 2 stays below 2^32.
        const std::uint32_t magnitude = mantissa < 0 ? 0U - static_cast<std::uint32_t>(mantissa)
                                                     : static_cast<std::uint32_t>(mantissa);
        const auto rounded = static_cast<std::int64_t>((magnitude + div / 2U) / div);
        return mantissa < 0 ? -rounded : rounded;
    }
};

/// At most this many significant digits (fits int32) and this many decimals.
inline constexpr unsigned kMaxCommandDigits = 9;
inline constexpr unsigned kMaxCommandDecimals = 9;

enum class NumberError : std::uint8_t {
    Invalid,    ///< not [-+]digits[.digits]
    OutOfRange, ///< too many digits, or outside the allowed range
};

/// Result of parsing one number: ok, or the error.
struct DecimalParse {
    bool ok;
    NumberError error;
    Decimal value;
};

/// Parses "[+-]digits[.digits]" or "[+-].digits" exactly (no exponent, no spaces).
constexpr DecimalParse parse_decimal(const char* text, std::size_t n) {
    DecimalParse r{false, NumberError::Invalid, {0, 0}};
    std::size_t i = 0;
    bool negative = false;
    if (i < n && (text[i] == '+' || text[i] == '-')) {
        negative = text[i] == '-';
        ++i;
    }
    std::uint32_t mantissa = 0;
    unsigned significant = 0;
    unsigned decimals = 0;
    unsigned digits = 0;
    bool point = false;
    for (; i < n; ++i) {
        const char c = text[i];
        if (c == '.') {
            if (point) {
                return r;
            }
            point = true;
            continue;
        }
        if (c < '0' || c > '9') {
            return r;
        }
        ++digits;
        if (point) {
            ++decimals;
        }
        if (significant > 0U || c != '0') {
            ++significant;
        }
        if (significant > kMaxCommandDigits || decimals > kMaxCommandDecimals) {
            r.error = NumberError::OutOfRange;
            continue; // keep scanning: a syntax error later still wins
        }
        mantissa = mantissa * 10U + static_cast<std::uint32_t>(c - '0');
    }
    if (digits == 0U) {
        return r;
    }
    if (r.error == NumberError::OutOfRange) {
        return r;
    }
    const auto m = static_cast<std::int32_t>(mantissa); // < 10^9 fits
    r.ok = true;
    r.value = Decimal{negative ? -m : m, static_cast<std::uint8_t>(decimals)};
    return r;
}

/// Parses an unsigned decimal integer in [min, max] ("[+]digits", no sign, no point).
struct UintParse {
    bool ok;
    NumberError error;
    std::uint32_t value;
};

constexpr UintParse parse_uint(const char* text, std::size_t n, std::uint32_t min,
                               std::uint32_t max) {
    UintParse r{false, NumberError::Invalid, 0};
    if (n == 0U) {
        return r;
    }
    std::uint32_t v = 0;
    bool over = false; // above 2^32 - 1: out of any range
    for (std::size_t i = 0; i < n; ++i) {
        if (text[i] < '0' || text[i] > '9') {
            return r;
        }
        const auto digit = static_cast<std::uint32_t>(text[i] - '0');
        over = over || v > (0xFFFFFFFFU - digit) / 10U;
        v = v * 10U + digit;
    }
    if (over || v < min || v > max) {
        r.error = NumberError::OutOfRange;
        return r;
    }
    r.ok = true;
    r.value = v;
    return r;
}

} // namespace app
