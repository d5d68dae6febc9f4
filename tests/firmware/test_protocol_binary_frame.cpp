// Binary sample and message frames (firmware/protocol/binary_frame.hpp), byte-exact against
// frames written out by hand from the layout in docs/protocol.md, and against the golden files
// in tests/data/protocol written by an independent Python implementation (make_golden.py).
#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "firmware/protocol/binary_frame.hpp"

namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes read_golden(const std::string& name) {
    std::ifstream in(std::string(TEST_DATA_DIR) + "/protocol/" + name, std::ios::binary);
    EXPECT_TRUE(in.good()) << name;
    return Bytes(std::istreambuf_iterator<char>(in), {});
}

Bytes wire(const protocol::Sample& s) {
    std::uint8_t out[protocol::kSampleFrameSize] = {};
    const std::size_t n = protocol::encode_sample_frame(s, out);
    return Bytes(out, out + n);
}

TEST(SampleFrame, SerialisesTheDocumentedLayoutByteForByte) {
    // seq 1, t 1000 us (0x3E8), q = identity, flags 0. CRC-16/CCITT-FALSE of bytes 0..25 = 0x24FC.
    const Bytes expected = {
        0x11,                   // version 1, type 1 (sample)
        0x01, 0x00, 0x00, 0x00, // sequence, little-endian
        0xE8, 0x03, 0x00, 0x00, // time_us
        0x00, 0x00, 0x00, 0x40, // qw = 2^30
        0x00, 0x00, 0x00, 0x00, // qx
        0x00, 0x00, 0x00, 0x00, // qy
        0x00, 0x00, 0x00, 0x00, // qz
        0x00,                   // flags
        0x24, 0xFC,             // CRC, most significant byte first
    };
    std::uint8_t payload[protocol::kSamplePayloadSize] = {};
    protocol::serialize_sample({1, 1000, {protocol::kQ30One, 0, 0, 0}, 0}, payload);
    EXPECT_EQ(Bytes(payload, payload + sizeof payload), expected);
}

TEST(SampleFrame, CobsEncodesTheIdentityFrameAsWrittenByHand) {
    // Each 0x00 becomes the distance to the next one; the last code points past the end.
    const Bytes expected = {0x03, 0x11, 0x01, 0x01, 0x01, 0x03, 0xE8, 0x03, 0x01, 0x01,
                            0x01, 0x01, 0x02, 0x40, 0x01, 0x01, 0x01, 0x01, 0x01, 0x01,
                            0x01, 0x01, 0x01, 0x01, 0x01, 0x01, 0x03, 0x24, 0xFC, 0x00};
    const Bytes frame = wire({1, 1000, {protocol::kQ30One, 0, 0, 0}, 0});
    EXPECT_EQ(frame, expected);
    EXPECT_EQ(frame, read_golden("sample_identity.bin"));
}

TEST(SampleFrame, EncodesSignedQ30AndWideFieldsLittleEndian) {
    // seq 0x12345678, t 0x89ABCDEF, q30 (2^29, -2^29, 1, -2^30), flags 5; CRC 0xE22B.
    const Bytes expected = {0x0A, 0x11, 0x78, 0x56, 0x34, 0x12, 0xEF, 0xCD, 0xAB, 0x89,
                            0x01, 0x01, 0x02, 0x20, 0x01, 0x01, 0x03, 0xE0, 0x01, 0x01,
                            0x01, 0x01, 0x01, 0x01, 0x05, 0xC0, 0x05, 0xE2, 0x2B, 0x00};
    const Bytes frame = wire({0x12345678U, 0x89ABCDEFU, {1 << 29, -(1 << 29), 1, -(1 << 30)}, 5});
    EXPECT_EQ(frame, expected);
    EXPECT_EQ(frame, read_golden("sample_mixed.bin"));
}

TEST(SampleFrame, IsAlwaysThirtyBytesWithOnlyTheFinalZero) {
    const protocol::Sample worst{0, 0, {0, 0, 0, 0}, 0}; // all zeros: every byte is stuffed
    const Bytes frame = wire(worst);
    ASSERT_EQ(frame.size(), 30U);
    for (std::size_t i = 0; i + 1 < frame.size(); ++i) {
        EXPECT_NE(frame[i], 0U) << i;
    }
    EXPECT_EQ(frame.back(), 0U);
}

TEST(SampleFrame, HasZeroCrcResidueOverTheWholePayload) {
    std::uint8_t payload[protocol::kSamplePayloadSize] = {};
    protocol::serialize_sample({42, 4200, {123456789, -987654321, 5, -5}, 0x3F}, payload);
    EXPECT_EQ(protocol::crc16_ccitt_false(payload, sizeof payload), 0U);
}

TEST(MessageFrame, CarriesTheTextWithItsOwnTypeAndCrc) {
    std::uint8_t out[protocol::kMaxMessageFrameSize] = {};
    const std::size_t n = protocol::encode_message_frame("ok", 2, out);
    // 0x12 'o' 'k' + CRC 0x2746, COBS: no zeros -> one block of 5.
    const Bytes expected = {0x06, 0x12, 0x6F, 0x6B, 0x27, 0x46, 0x00};
    EXPECT_EQ(Bytes(out, out + n), expected);
    EXPECT_EQ(Bytes(out, out + n), read_golden("message_ok.bin"));
}

TEST(MessageFrame, TruncatesLongTextAndFitsItsBuffer) {
    const std::string text(500, 'a');
    std::uint8_t out[protocol::kMaxMessageFrameSize] = {};
    const std::size_t n = protocol::encode_message_frame(text.data(), text.size(), out);
    // 1 header + 200 text + 2 CRC = 203 bytes, no zeros: one COBS block of 203 + code + delimiter.
    EXPECT_EQ(n, 205U);
    EXPECT_LE(n, sizeof out);
    EXPECT_EQ(out[0], 204U);
}

} // namespace

namespace {
// Decoded bytes of a sample frame with sensor values, from the layout in docs/protocol.md.
TEST(SampleValuesFrame, SerialisesTheDocumentedLayoutByteForByte) {
    const protocol::Sample s{0x01020304U, 0x0A0B0C0DU, {1 << 30, -1, 0, 0x12345678}, 0x11};
    const protocol::SensorValues v{{1 << 24, -(1 << 24), 0x7FFFFFFF}, {0, 1, INT32_MIN}, -2};
    std::uint8_t payload[protocol::kSampleValuesPayloadSize] = {};
    protocol::serialize_sample_values(s, v, payload);
    EXPECT_EQ(payload[0], 0x13); // version 1, type 3
    std::uint8_t plain[protocol::kSamplePayloadSize] = {};
    protocol::serialize_sample(s, plain);
    for (std::size_t i = 1; i < 26; ++i) {
        EXPECT_EQ(payload[i], plain[i]) << i; // the sample's fields as in type 1
    }
    const std::uint8_t values[26] = {0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0xFF, 0xFF,
                                     0xFF, 0xFF, 0x7F, 0x00, 0x00, 0x00, 0x00, 0x01, 0x00,
                                     0x00, 0x00, 0x00, 0x00, 0x00, 0x80, 0xFE, 0xFF};
    for (std::size_t i = 0; i < 26; ++i) {
        EXPECT_EQ(payload[26 + i], values[i]) << 26 + i;
    }
    EXPECT_EQ(protocol::crc16_ccitt_false(payload, protocol::kSampleValuesPayloadSize), 0U);
    std::uint8_t wire[protocol::kSampleValuesFrameSize] = {};
    EXPECT_EQ(protocol::detail::encode_sample_values_frame_to(s, v, wire), 56U);
    EXPECT_EQ(wire[55], 0x00);
}
} // namespace
