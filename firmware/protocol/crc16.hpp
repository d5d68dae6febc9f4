#pragma once
// CRC-16/CCITT-FALSE (also catalogued as CRC-16/IBM-3740): width 16, poly 0x1021, init 0xFFFF,
// no input/output reflection, xorout 0x0000, check value 0x29B1 for the ASCII bytes "123456789"
// (Greg Cook, "Catalogue of parametrised CRC algorithms", reveng.sourceforge.io/crc-catalogue).
// Table-free, one byte per step: the 0x1021 polynomial's taps at bits 12, 5 and 0 let a byte be
// folded in with shifts and XORs (the well-known "crc_xmodem_update" form).
#include <cstddef>
#include <cstdint>

namespace protocol {

inline constexpr std::uint16_t kCrc16Init = 0xFFFFU;

/// Folds one byte into a running CRC-16/CCITT-FALSE.
constexpr std::uint16_t crc16_update(std::uint16_t crc, std::uint8_t byte) {
    std::uint32_t x = ((static_cast<std::uint32_t>(crc) >> 8U) ^ byte) & 0xFFU;
    x ^= x >> 4U;
    const std::uint32_t next = (static_cast<std::uint32_t>(crc) << 8U) ^ (x << 12U) ^ (x << 5U) ^ x;
    return static_cast<std::uint16_t>(next & 0xFFFFU);
}

/// CRC-16/CCITT-FALSE of `n` bytes, continuing from `crc` (kCrc16Init for a new message).
constexpr std::uint16_t crc16_ccitt_false(const std::uint8_t* data, std::size_t n,
                                          std::uint16_t crc = kCrc16Init) {
    for (std::size_t i = 0; i < n; ++i) {
        crc = crc16_update(crc, data[i]);
    }
    return crc;
}

} // namespace protocol
