#pragma once
// One entry point for the application: encode a sample in the current mode into one byte buffer
// (the UART write is separate: the caller hands the bytes to its byte sink).
#include <cstddef>
#include <cstdint>

#include "firmware/protocol/binary_frame.hpp"
#include "firmware/protocol/output_mode.hpp"
#include "firmware/protocol/text_line.hpp"

namespace protocol {

/// Buffer size for any output of encode_output / encode_message.
inline constexpr std::size_t kMaxOutputBytes =
    kMaxTextLine > kMaxMessageFrameSize ? kMaxTextLine : kMaxMessageFrameSize;

namespace detail {
template <std::size_t N>
constexpr std::size_t copy_out(const char (&text)[N], std::size_t n,
                               std::uint8_t (&out)[kMaxOutputBytes]) {
    static_assert(N <= kMaxOutputBytes, "output buffer too small");
    for (std::size_t i = 0; i < n; ++i) {
        out[i] = static_cast<std::uint8_t>(text[i]);
    }
    return n;
}
template <std::size_t N>
constexpr std::size_t copy_out(const std::uint8_t (&bytes)[N], std::size_t n,
                               std::uint8_t (&out)[kMaxOutputBytes]) {
    static_assert(N <= kMaxOutputBytes, "output buffer too small");
    for (std::size_t i = 0; i < n; ++i) {
        out[i] = bytes[i];
    }
    return n;
}
} // namespace detail

/// Encodes one sample for the wire in `mode`; `euler` (text mode only) may be nullptr, and
/// `values` (nullptr: none; else a type 3 frame or the value columns). Returns the number of
/// bytes written to `out`.
constexpr std::size_t encode_output(OutputMode mode, const Sample& s, const TextOptions& text,
                                    const EulerDeg* euler, std::uint8_t (&out)[kMaxOutputBytes],
                                    const SensorValues* values = nullptr) {
    if (mode == OutputMode::Binary) {
        static_assert(kSampleValuesFrameSize <= kMaxOutputBytes, "output buffer too small");
        return values != nullptr ? detail::encode_sample_values_frame_to(s, *values, out)
                                 : detail::encode_sample_frame_to(s, out);
    }
    char line[kMaxTextLine] = {};
    return detail::copy_out(line, encode_text_line(s, text, euler, line, values), out);
}

/// Encodes a reply or status text in `mode`: a message frame (binary) or a '#' line (text).
constexpr std::size_t encode_message(OutputMode mode, const char* text, std::size_t n,
                                     std::uint8_t (&out)[kMaxOutputBytes]) {
    if (mode == OutputMode::Binary) {
        std::uint8_t frame[kMaxMessageFrameSize] = {};
        return detail::copy_out(frame, encode_message_frame(text, n, frame), out);
    }
    char line[kMaxTextLine] = {};
    return detail::copy_out(line, encode_text_message(text, n, line), out);
}

} // namespace protocol
