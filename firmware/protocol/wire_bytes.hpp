#pragma once
// Fixed-width integers to and from wire bytes with explicit shifts (house style: never
// reinterpret_cast or packed-struct punning), independent of the CPU's byte order.
#include <cstdint>

namespace protocol {

constexpr void store_be16(std::uint8_t* out, std::uint16_t v) {
    out[0] = static_cast<std::uint8_t>((v >> 8U) & 0xFFU);
    out[1] = static_cast<std::uint8_t>(v & 0xFFU);
}

constexpr void store_le16(std::uint8_t* out, std::uint16_t v) {
    out[0] = static_cast<std::uint8_t>(v & 0xFFU);
    out[1] = static_cast<std::uint8_t>((v >> 8U) & 0xFFU);
}

constexpr void store_le32(std::uint8_t* out, std::uint32_t v) {
    for (unsigned i = 0; i < 4U; ++i) {
        out[i] = static_cast<std::uint8_t>((v >> (8U * i)) & 0xFFU);
    }
}

/// Two's complement int32 as four little-endian bytes.
constexpr void store_le32(std::uint8_t* out, std::int32_t v) {
    store_le32(out, static_cast<std::uint32_t>(v));
}

constexpr std::uint32_t load_le32(const std::uint8_t* in) {
    std::uint32_t v = 0;
    for (unsigned i = 0; i < 4U; ++i) {
        v |= static_cast<std::uint32_t>(in[i]) << (8U * i);
    }
    return v;
}

/// Two little-endian bytes as a two's complement int16.
constexpr std::int16_t load_le16_signed(const std::uint8_t* in) {
    const auto u = static_cast<std::int32_t>(in[0] | (in[1] << 8U));
    return static_cast<std::int16_t>(u < 0x8000 ? u : u - 0x10000);
}

/// Four little-endian bytes as a two's complement int32 (no implementation-defined conversion).
constexpr std::int32_t load_le32_signed(const std::uint8_t* in) {
    const std::uint32_t u = load_le32(in);
    if (u < 0x80000000U) {
        return static_cast<std::int32_t>(u);
    }
    return static_cast<std::int32_t>(static_cast<std::int64_t>(u) - 0x100000000LL);
}

} // namespace protocol
