#pragma once
// Text output mode: one CSV line per sample, readable in a serial terminal and by serial
// plotters, no printf (firmware/protocol/format.hpp):
//   sequence,time_us,qw,qx,qy,qz[,e1_deg,e2_deg,e3_deg],flags[,gx,gy,gz,ax,ay,az,temp_c]\r\n
// e.g. "42,420000,0.9999997,-0.0001234,0.0007000,0.0000000,0\r\n". Quaternion components are
// written from the same Q30 values binary mode sends, with a fixed number of decimals; flags in
// decimal. Euler angles are optional and passed in by the caller in fixed-point degrees
// (EulerDeg), in whatever sequence it chose; this encoder does no rotation maths. Both the
// quaternion and the angles are written exactly rounded (ties to even) from their fixed-point
// values; so are the optional sensor values (rad/s, g, degC). Lines that are not samples (replies
// and status, encode_text_message) start with '#'.
#include <cstddef>
#include <cstdint>

#include "firmware/protocol/format.hpp"
#include "firmware/protocol/sample.hpp"

namespace protocol {

struct TextOptions {
    std::uint8_t quat_decimals = 7;  ///< 1..9 (clamped); 7 resolves 1e-7, about a float's ulp at 1
    std::uint8_t euler_decimals = 2; ///< 0..3 (clamped)
};

/// Three Euler angles in degrees as fixed point, value / 2^kEulerDegBits (2.4e-7 degree), in
/// the order of the caller's rotation sequence (fusion::fixed::to_euler_q30 and degrees_q22 give
/// them from the line's own quaternion). kEulerNone is written "nan".
inline constexpr int kEulerDegBits = 22;
inline constexpr std::int32_t kEulerNone = INT32_MIN;
struct EulerDeg {
    std::int32_t first;
    std::int32_t second;
    std::int32_t third;
};

/// Angles beyond +-kMaxEulerDeg are written "nan" too: angles from a quaternion never are, and
/// the bound keeps the line length bounded.
inline constexpr std::int32_t kMaxEulerDeg = 360 << kEulerDegBits;

namespace detail {
constexpr unsigned clamp_quat_decimals(unsigned d) {
    return d < 1U ? 1U : (d > 9U ? 9U : d);
}
constexpr unsigned clamp_euler_decimals(unsigned d) {
    return d > 3U ? 3U : d;
}
} // namespace detail

/// Decimals of the sensor values in text mode: rad/s and g with 5 (1e-5 rad/s = 0.0006 deg/s,
/// 10 micro-g, finer than the sensor's noise), degC with 2.
inline constexpr unsigned kValueDecimals = 5;
/// ",-128.00000" six times and ",-327.68".
inline constexpr std::size_t kSensorValuesChars = 6U * (1U + 4U + 1U + kValueDecimals) + 8U;

/// Longest line encode_text_line can write with these options (CRLF included): 10-digit sequence
/// and time, "-2." + decimals per component, "-360." + decimals per angle, 3-digit flags, and
/// the sensor values.
constexpr std::size_t max_text_line_length(const TextOptions& options, bool with_euler,
                                           bool with_values = false) {
    const std::size_t quat = 3U + detail::clamp_quat_decimals(options.quat_decimals);
    const unsigned ed = detail::clamp_euler_decimals(options.euler_decimals);
    const std::size_t angle = 4U + (ed > 0U ? 1U + ed : 0U);
    std::size_t n = 10U + 1U + 10U + 1U + 4U * (quat + 1U) + 3U + 2U;
    if (with_euler) {
        n += 3U * (angle + 1U);
    }
    if (with_values) {
        n += kSensorValuesChars;
    }
    return n;
}

/// Buffer size that holds any text line (largest options, Euler angles and values included).
inline constexpr std::size_t kMaxTextLine = max_text_line_length(TextOptions{9, 3}, true, true);

namespace detail {
/// A Q7.24 value with kValueDecimals places.
constexpr std::size_t format_q24(char* out, std::int32_t q24) {
    const bool negative = q24 < 0;
    const std::uint64_t magnitude =
        negative ? (~static_cast<std::uint64_t>(static_cast<std::int64_t>(q24)) + 1U)
                 : static_cast<std::uint64_t>(q24);
    return format_binary_decimal(out, negative, magnitude, -24, kValueDecimals);
}
/// ",gx,gy,gz,ax,ay,az,temp": the sensor values after the flags.
constexpr std::size_t format_sensor_values(char* out, const SensorValues& v) {
    std::size_t n = 0;
    for (const std::int32_t g : v.gyro_q24) {
        out[n++] = ',';
        n += format_q24(out + n, g);
    }
    for (const std::int32_t a : v.accel_q24) {
        out[n++] = ',';
        n += format_q24(out + n, a);
    }
    out[n++] = ',';
    const std::int32_t t = v.temp_cdeg;
    if (t < 0) {
        out[n++] = '-';
    }
    const auto magnitude = static_cast<std::uint32_t>(t < 0 ? -t : t);
    n += format_u64(out + n, magnitude / 100U);
    out[n++] = '.';
    out[n++] = static_cast<char>('0' + (magnitude / 10U) % 10U);
    out[n++] = static_cast<char>('0' + magnitude % 10U);
    return n;
}
} // namespace detail

/// Writes one sample line. `euler` may be nullptr (no angle columns), `values` too (no sensor
/// value columns). Returns the length.
constexpr std::size_t encode_text_line(const Sample& s, const TextOptions& options,
                                       const EulerDeg* euler, char (&out)[kMaxTextLine],
                                       const SensorValues* values = nullptr) {
    const unsigned qd = detail::clamp_quat_decimals(options.quat_decimals);
    std::size_t n = format_u64(out, s.sequence);
    out[n++] = ',';
    n += format_u64(out + n, s.time_us);
    for (std::size_t i = 0; i < 4U; ++i) {
        out[n++] = ',';
        n += format_q30(out + n, s.quat_q30[i], qd);
    }
    if (euler != nullptr) {
        const unsigned ed = detail::clamp_euler_decimals(options.euler_decimals);
        const std::int32_t angles[3] = {euler->first, euler->second, euler->third};
        for (const std::int32_t a : angles) {
            out[n++] = ',';
            if (a >= -kMaxEulerDeg && a <= kMaxEulerDeg) { // false for kEulerNone
                const bool negative = a < 0;
                const auto magnitude = static_cast<std::uint32_t>(negative ? -a : a);
                n +=
                    detail::format_binary_decimal(out + n, negative, magnitude, -kEulerDegBits, ed);
            } else {
                n += detail::copy_text(out + n, "nan");
            }
        }
    }
    out[n++] = ',';
    n += format_u64(out + n, s.flags);
    if (values != nullptr) {
        n += detail::format_sensor_values(out + n, *values);
    }
    out[n++] = '\r';
    out[n++] = '\n';
    return n;
}

/// Writes "# " + text + "\r\n" (replies and status in text mode). Control characters in `text`
/// become spaces, so a message can never be mistaken for a sample line; text is truncated to
/// fit kMaxTextLine. Returns the length.
constexpr std::size_t encode_text_message(const char* text, std::size_t n,
                                          char (&out)[kMaxTextLine]) {
    std::size_t len = 0;
    out[len++] = '#';
    out[len++] = ' ';
    for (std::size_t i = 0; i < n && len < kMaxTextLine - 2U; ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        out[len++] = (c < 0x20U || c >= 0x7FU) ? ' ' : text[i];
    }
    out[len++] = '\r';
    out[len++] = '\n';
    return len;
}

} // namespace protocol
