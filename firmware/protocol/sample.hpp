#pragma once
// One output sample as it goes on the wire (both modes): sequence number, timestamp, Q30
// quaternion (scalar first: w, x, y, z, the convention of fusion/quaternion.hpp) and status
// flags. docs/protocol.md is the reference for the byte layout and the flag bits.
#include <cstdint>

#include "firmware/protocol/q30.hpp"

namespace protocol {

/// Status flag bits (one byte on the wire; bits 6 and 7 are reserved and sent as 0).
namespace status {
inline constexpr std::uint8_t kCalibrating = 1U << 0U;   ///< gyro calibration in progress
inline constexpr std::uint8_t kSensorError = 1U << 1U;   ///< last sensor read failed; q held
inline constexpr std::uint8_t kSamplesMissed = 1U << 2U; ///< samples lost since last output
inline constexpr std::uint8_t kAccelIgnored = 1U << 3U;  ///< filter ignored the accelerometer
inline constexpr std::uint8_t kStartup = 1U << 4U;       ///< filter in its start-up phase
/// Set by make_sample, not the application: a component was NaN/inf or beyond +-1 (clamped).
inline constexpr std::uint8_t kQuatOutOfRange = 1U << 5U;
inline constexpr std::uint8_t kReservedMask = 0xC0U;
} // namespace status

struct Sample {
    std::uint32_t sequence;   ///< +1 per output sample, wraps 2^32 -> 0
    std::uint32_t time_us;    ///< sample time, microseconds since start, wraps after ~71.6 min
    std::int32_t quat_q30[4]; ///< w, x, y, z in Q30 (1.0 = 2^30), each within [-2^30, 2^30]
    std::uint8_t flags;       ///< status:: bits
};

/// The sensor's values sent with a sample in the sensor-values output (`raw on`): angular rate in
/// rad/s and specific force in g, as the driver converts them (after the chip's own offset
/// registers), in Q7.24 (value / 2^24: range +-128, resolution 6e-8), and the die temperature in
/// hundredths of a degree Celsius.
struct SensorValues {
    std::int32_t gyro_q24[3] = {0, 0, 0};  ///< x, y, z, rad/s
    std::int32_t accel_q24[3] = {0, 0, 0}; ///< x, y, z, g
    std::int16_t temp_cdeg = 0;            ///< degC * 100
};

/// Builds a Sample from a quaternion in float or in Q7.24 (the one conversion for both filter
/// cores): each component through to_q30 (rounded, clamped to +-1); kQuatOutOfRange is added to
/// `flags` when any component was out of range or not finite.
template <class T>
constexpr Sample make_sample(std::uint32_t sequence, std::uint32_t time_us, T w, T x, T y, T z,
                             std::uint8_t flags) {
    const T in[4] = {w, x, y, z};
    Sample s{sequence, time_us, {0, 0, 0, 0}, flags};
    for (unsigned i = 0; i < 4U; ++i) {
        const Q30Conversion c = to_q30(in[i]);
        s.quat_q30[i] = c.value;
        if (c.out_of_range) {
            s.flags = static_cast<std::uint8_t>(s.flags | status::kQuatOutOfRange);
        }
    }
    return s;
}

} // namespace protocol
