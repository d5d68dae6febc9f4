// COBS (firmware/protocol/cobs.hpp) against the worked examples of the Wikipedia article
// "Consistent Overhead Byte Stuffing" (examples 1-11, which include the 254/255-byte block
// boundaries) and the paper's bound of one overhead byte per 254, plus seeded round trips.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "firmware/protocol/cobs.hpp"

namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes encode(const Bytes& in) {
    Bytes out(protocol::cobs_max_encoded_size(in.size()));
    const std::size_t n = protocol::cobs_encode(in.data(), in.size(), out.data(), out.size());
    out.resize(n);
    return out;
}

Bytes decode(const Bytes& in) {
    Bytes out(in.size() + 1);
    const auto r = protocol::cobs_decode(in.data(), in.size(), out.data(), out.size());
    EXPECT_TRUE(r.ok());
    out.resize(r.ok() ? r.value() : 0);
    return out;
}

Bytes range(int first, int last) { // inclusive
    Bytes b;
    for (int v = first; v <= last; ++v) {
        b.push_back(static_cast<std::uint8_t>(v));
    }
    return b;
}

Bytes cat(Bytes a, const Bytes& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

struct Example {
    Bytes plain;
    Bytes encoded; // without the 0x00 delimiter
};

std::vector<Example> wikipedia_examples() {
    return {
        {{0x00}, {0x01, 0x01}},
        {{0x00, 0x00}, {0x01, 0x01, 0x01}},
        {{0x00, 0x11, 0x00}, {0x01, 0x02, 0x11, 0x01}},
        {{0x11, 0x22, 0x00, 0x33}, {0x03, 0x11, 0x22, 0x02, 0x33}},
        {{0x11, 0x22, 0x33, 0x44}, {0x05, 0x11, 0x22, 0x33, 0x44}},
        {{0x11, 0x00, 0x00, 0x00}, {0x02, 0x11, 0x01, 0x01, 0x01}},
        // 254 non-zero bytes: one full block, no trailing code.
        {range(0x01, 0xFE), cat({0xFF}, range(0x01, 0xFE))},
        // 255 bytes starting with a zero.
        {range(0x00, 0xFE), cat({0x01, 0xFF}, range(0x01, 0xFE))},
        // 255 non-zero bytes: a full block, then a block of one.
        {range(0x01, 0xFF), cat(cat({0xFF}, range(0x01, 0xFE)), {0x02, 0xFF})},
        // 254 non-zero bytes then a zero.
        {cat(range(0x02, 0xFF), {0x00}), cat(cat({0xFF}, range(0x02, 0xFF)), {0x01, 0x01})},
        // 253 non-zero, a zero, one more.
        {cat(range(0x03, 0xFF), {0x00, 0x01}), cat(cat({0xFE}, range(0x03, 0xFF)), {0x02, 0x01})},
    };
}

TEST(Cobs, EncodesTheWikipediaExamplesExactly) {
    int index = 1;
    for (const auto& e : wikipedia_examples()) {
        EXPECT_EQ(encode(e.plain), e.encoded) << "example " << index;
        ++index;
    }
}

TEST(Cobs, DecodesTheWikipediaExamplesExactly) {
    int index = 1;
    for (const auto& e : wikipedia_examples()) {
        EXPECT_EQ(decode(e.encoded), e.plain) << "example " << index;
        ++index;
    }
}

TEST(Cobs, EncodesTheEmptyInputAsOneCodeByte) {
    EXPECT_EQ(encode({}), Bytes{0x01});
}

TEST(Cobs, RoundTripsRandomDataAcrossBlockBoundariesWithinTheOverheadBound) {
    const unsigned seed = 99U;
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 rng{seed};
    std::uniform_int_distribution<int> byte{0, 255};
    std::bernoulli_distribution sparse_zero{0.01};
    for (std::size_t n = 0; n <= 1100; ++n) {
        Bytes in(n);
        const bool mostly_nonzero = n % 2 == 0; // long zero-free runs hit the 0xFF code
        for (auto& b : in) {
            const int v = mostly_nonzero ? (sparse_zero(rng) ? 0 : 1 + byte(rng) % 255) : byte(rng);
            b = static_cast<std::uint8_t>(v);
        }
        const Bytes enc = encode(in);
        ASSERT_FALSE(enc.empty());
        ASSERT_LE(enc.size(), n + n / 254 + 1) << "n " << n;
        for (auto b : enc) {
            ASSERT_NE(b, 0U) << "n " << n;
        }
        ASSERT_EQ(decode(enc), in) << "n " << n;
    }
}

TEST(Cobs, EncodeRefusesABufferBelowTheWorstCaseSize) {
    const Bytes in(10, 0x55);
    Bytes out(10);
    EXPECT_EQ(protocol::cobs_encode(in.data(), in.size(), out.data(), out.size()), 0U);
}

TEST(Cobs, DecodeRejectsTruncatedZeroContainingAndOversizeInput) {
    std::uint8_t out[8] = {};
    const std::uint8_t truncated[] = {0x05, 0x11, 0x22};
    auto r = protocol::cobs_decode(truncated, sizeof truncated, out, sizeof out);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error(), protocol::CobsError::Truncated);

    const std::uint8_t with_zero[] = {0x03, 0x11, 0x00};
    r = protocol::cobs_decode(with_zero, sizeof with_zero, out, sizeof out);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error(), protocol::CobsError::ZeroInInput);

    const std::uint8_t zero_code[] = {0x00};
    r = protocol::cobs_decode(zero_code, sizeof zero_code, out, sizeof out);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error(), protocol::CobsError::ZeroInInput);

    r = protocol::cobs_decode(zero_code, 0, out, sizeof out);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error(), protocol::CobsError::Truncated);

    const std::uint8_t long_frame[] = {0x0A, 1, 2, 3, 4, 5, 6, 7, 8, 9};
    r = protocol::cobs_decode(long_frame, sizeof long_frame, out, sizeof out);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error(), protocol::CobsError::OutputTooSmall);
}

} // namespace
