#pragma once
// Binary output mode: CRC-protected frames, COBS-encoded, each ended by one 0x00 delimiter.
// Decoded frame (little-endian integers except the CRC; see docs/protocol.md):
//   [0]      header: protocol version (high nibble, = 1) | frame type (low nibble)
//   sample frame (type 1, 28 bytes):
//   [1..4]   sequence  uint32      [5..8]   time_us  uint32
//   [9..24]  qw qx qy qz int32 Q30 [25]     flags    uint8
//   [26..27] CRC-16/CCITT-FALSE of bytes 0..25, most significant byte first, so the CRC of all
//            28 bytes is 0 (the non-reflected CRC's zero residue)
//   message frame (type 2): [1..n] ASCII text (1..kMaxMessageText bytes), then the CRC.
//   sample frame with sensor values (type 3, 54 bytes): [0..25] as type 1, then
//   [26..37] gyro x y z int32 Q7.24 rad/s  [38..49] accel x y z int32 Q7.24 g
//   [50..51] temperature int16 centi-degC  [52..53] CRC of bytes 0..51
// The encoders are pure functions into a caller's fixed-size buffer; the UART write is separate.
#include <cstddef>
#include <cstdint>

#include "firmware/protocol/cobs.hpp"
#include "firmware/protocol/crc16.hpp"
#include "firmware/protocol/sample.hpp"
#include "firmware/protocol/wire_bytes.hpp"

namespace protocol {

inline constexpr std::uint8_t kProtocolVersion = 1;
inline constexpr std::uint8_t kFrameTypeSample = 1;
inline constexpr std::uint8_t kFrameTypeMessage = 2;
inline constexpr std::uint8_t kFrameTypeSampleValues = 3;

constexpr std::uint8_t frame_header(std::uint8_t type) {
    return static_cast<std::uint8_t>((kProtocolVersion << 4U) | (type & 0x0FU));
}

/// Decoded (pre-COBS) size of a sample frame, CRC included.
inline constexpr std::size_t kSamplePayloadSize = 28;
inline constexpr std::size_t kCrcSize = 2;
/// Bytes on the wire per sample frame: COBS adds one byte below 254, plus the 0x00 delimiter.
inline constexpr std::size_t kSampleFrameSize = cobs_max_encoded_size(kSamplePayloadSize) + 1U;
static_assert(kSampleFrameSize == 30, "docs/protocol.md documents a 30-byte sample frame");

/// The same with the sensor values (type 3).
inline constexpr std::size_t kSampleValuesPayloadSize = 54;
inline constexpr std::size_t kSampleValuesFrameSize =
    cobs_max_encoded_size(kSampleValuesPayloadSize) + 1U;
static_assert(kSampleValuesFrameSize == 56, "docs/protocol.md documents a 56-byte frame");

/// Longest message text carried by one message frame (longer text is truncated).
inline constexpr std::size_t kMaxMessageText = 200;
inline constexpr std::size_t kMaxMessagePayload = 1U + kMaxMessageText + kCrcSize;
inline constexpr std::size_t kMaxMessageFrameSize = cobs_max_encoded_size(kMaxMessagePayload) + 1U;
/// Largest decoded frame of any type (a receiver's buffer size).
inline constexpr std::size_t kMaxDecodedFrame = kMaxMessagePayload;

namespace detail {
/// Bytes 0..25 of either sample frame: the header of `type`, then the sample.
constexpr void serialize_sample_fields(const Sample& s, std::uint8_t type, std::uint8_t* out) {
    out[0] = frame_header(type);
    store_le32(out + 1, s.sequence);
    store_le32(out + 5, s.time_us);
    for (std::size_t i = 0; i < 4U; ++i) {
        store_le32(out + 9 + 4U * i, s.quat_q30[i]);
    }
    out[25] = s.flags;
}
} // namespace detail

/// The 28 decoded bytes of a sample frame, CRC included (before COBS).
constexpr void serialize_sample(const Sample& s, std::uint8_t (&out)[kSamplePayloadSize]) {
    detail::serialize_sample_fields(s, kFrameTypeSample, out);
    store_be16(out + 26, crc16_ccitt_false(out, 26));
}

/// The 54 decoded bytes of a sample frame with the sensor values, CRC included.
constexpr void serialize_sample_values(const Sample& s, const SensorValues& v,
                                       std::uint8_t (&out)[kSampleValuesPayloadSize]) {
    detail::serialize_sample_fields(s, kFrameTypeSampleValues, out);
    for (std::size_t i = 0; i < 3U; ++i) {
        store_le32(out + 26 + 4U * i, v.gyro_q24[i]);
        store_le32(out + 38 + 4U * i, v.accel_q24[i]);
    }
    store_le16(out + 50, static_cast<std::uint16_t>(v.temp_cdeg));
    store_be16(out + 52, crc16_ccitt_false(out, 52));
}

namespace detail {
/// COBS-encodes `payload` into `out` and appends the 0x00 delimiter; returns the wire length.
constexpr std::size_t frame_payload(const std::uint8_t* payload, std::size_t n, std::uint8_t* out,
                                    std::size_t capacity) {
    const std::size_t encoded = cobs_encode(payload, n, out, capacity - 1U);
    out[encoded] = 0x00U;
    return encoded + 1U;
}
} // namespace detail

namespace detail {
/// encode_sample_frame into any buffer of at least kSampleFrameSize bytes.
constexpr std::size_t encode_sample_frame_to(const Sample& s, std::uint8_t* out) {
    std::uint8_t payload[kSamplePayloadSize] = {};
    serialize_sample(s, payload);
    return frame_payload(payload, kSamplePayloadSize, out, kSampleFrameSize);
}
} // namespace detail

namespace detail {
/// The sample frame with sensor values into any buffer of at least kSampleValuesFrameSize.
constexpr std::size_t encode_sample_values_frame_to(const Sample& s, const SensorValues& v,
                                                    std::uint8_t* out) {
    std::uint8_t payload[kSampleValuesPayloadSize] = {};
    serialize_sample_values(s, v, payload);
    return frame_payload(payload, kSampleValuesPayloadSize, out, kSampleValuesFrameSize);
}
} // namespace detail

/// Encodes one sample frame as it goes on the wire (COBS + delimiter). Always kSampleFrameSize.
constexpr std::size_t encode_sample_frame(const Sample& s, std::uint8_t (&out)[kSampleFrameSize]) {
    return detail::encode_sample_frame_to(s, out);
}

/// Encodes a text message (command reply, status) as a message frame; text beyond
/// kMaxMessageText bytes is dropped; an empty text is sent as a single space.
constexpr std::size_t encode_message_frame(const char* text, std::size_t n,
                                           std::uint8_t (&out)[kMaxMessageFrameSize]) {
    std::uint8_t payload[kMaxMessagePayload] = {};
    payload[0] = frame_header(kFrameTypeMessage);
    if (n > kMaxMessageText) {
        n = kMaxMessageText;
    }
    std::size_t len = 1;
    for (std::size_t i = 0; i < n; ++i) {
        payload[len++] = static_cast<std::uint8_t>(text[i]);
    }
    if (n == 0U) {
        payload[len++] = static_cast<std::uint8_t>(' ');
    }
    store_be16(payload + len, crc16_ccitt_false(payload, len));
    len += kCrcSize;
    return detail::frame_payload(payload, len, out, kMaxMessageFrameSize);
}

} // namespace protocol
