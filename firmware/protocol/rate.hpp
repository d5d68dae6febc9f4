#pragma once
// Output rate decimation: send every N-th sample so the chosen mode fits the UART.
// A UART byte in 8N1 framing costs 10 bit times (start bit, 8 data bits, stop bit), so a link
// carries baud / 10 bytes per second and baud / (10 * bytes_per_frame) frames per second.
// Pure integer arithmetic (no float, no division by zero: zero inputs are treated as 1).
#include <cstdint>

#include "firmware/protocol/binary_frame.hpp"
#include "firmware/protocol/divide.hpp"
#include "firmware/protocol/output_mode.hpp"
#include "firmware/protocol/text_line.hpp"

namespace protocol {

inline constexpr std::uint32_t kBitsPerUartByte = 10;

/// Worst-case bytes per output sample in `mode` (binary frames are fixed, text lines bounded).
constexpr std::uint32_t bytes_per_sample(OutputMode mode, const TextOptions& text, bool with_euler,
                                         bool with_values = false) {
    if (mode == OutputMode::Binary) {
        return static_cast<std::uint32_t>(with_values ? kSampleValuesFrameSize : kSampleFrameSize);
    }
    return static_cast<std::uint32_t>(max_text_line_length(text, with_euler, with_values));
}

/// Whole frames per second the link carries: floor(baud / (10 * bytes_per_frame)).
constexpr std::uint32_t max_frames_per_second(std::uint32_t baud, std::uint32_t bytes_per_frame) {
    const std::uint32_t bytes = bytes_per_frame == 0U ? 1U : bytes_per_frame;
    if (bytes > 0xFFFFFFFFU / kBitsPerUartByte) {
        return 0; // more bits per frame than a uint32 baud rate carries in a second
    }
    return baud / (kBitsPerUartByte * bytes);
}

/// Smallest divider N >= 1 such that one frame every N samples (sample period `period_us`) fits
/// the link: 10 * bytes * 1e6 / (period_us * N) <= baud, i.e. N = ceil(10 * bytes * 1e6 /
/// (baud * period_us)), computed as ceil(ceil(10^7 bytes / baud) / period_us) (nested ceilings:
/// ceil(ceil(a / b) / c) = ceil(a / (b c)) for positive integers; Graham, Knuth, Patashnik,
/// "Concrete Mathematics", 2nd ed., eq. 3.11), so each division has a 32-bit divisor.
constexpr std::uint32_t min_divider(std::uint32_t period_us, std::uint32_t baud,
                                    std::uint32_t bytes_per_frame) {
    const std::uint64_t need = std::uint64_t{kBitsPerUartByte} * 1000000U * bytes_per_frame;
    const std::uint64_t per_baud = ceil_div_u64_u32(need, baud == 0U ? 1U : baud);
    const std::uint64_t n = ceil_div_u64_u32(per_baud, period_us == 0U ? 1U : period_us);
    if (n > 0xFFFFFFFFU) {
        return 0xFFFFFFFFU;
    }
    return n < 1U ? 1U : static_cast<std::uint32_t>(n);
}

/// Divider that gives the output rate nearest `output_mhz` (millihertz) from samples every
/// `period_us`: round(1e9 / (period_us * output_mhz)), at least 1. 32-bit division: a product
/// above 2e9 gives a quotient below 1, which rounds to 0 and is raised to 1.
constexpr std::uint32_t divider_for_rate(std::uint32_t period_us, std::uint64_t output_mhz) {
    constexpr std::uint32_t kTwiceMicrosPerMilliHz = 2000000000U; // 2 * 1e9
    const std::uint64_t denom =
        std::uint64_t{period_us == 0U ? 1U : period_us} * (output_mhz == 0U ? 1U : output_mhz);
    if (output_mhz > kTwiceMicrosPerMilliHz || denom > kTwiceMicrosPerMilliHz) {
        return 1U; // the first test keeps the product from wrapping
    }
    const std::uint32_t n = (kTwiceMicrosPerMilliHz / static_cast<std::uint32_t>(denom) + 1U) / 2U;
    return n < 1U ? 1U : n; // round half up; n <= 1e9
}

/// The divider to use: the requested one, raised to min_divider when the link cannot carry it.
constexpr std::uint32_t choose_divider(std::uint32_t requested, std::uint32_t period_us,
                                       std::uint32_t baud, std::uint32_t bytes_per_frame) {
    const std::uint32_t floor_div = min_divider(period_us, baud, bytes_per_frame);
    return requested < floor_div ? floor_div : requested;
}

} // namespace protocol
