#pragma once
// Consistent Overhead Byte Stuffing: S. Cheshire, M. Baker, "Consistent Overhead Byte Stuffing",
// IEEE/ACM Trans. Networking 7(2), 1999. The encoded bytes contain no 0x00, so 0x00 delimits
// frames on the wire and a receiver resynchronises at the next 0x00 after any corruption.
// Each block is a code byte c (1..255) followed by c-1 data bytes; c < 0xFF means "a zero follows
// unless this is the last block", 0xFF means 254 data bytes and no zero. Overhead: at most
// one byte per 254 bytes (plus one); the delimiter is added by the caller, not here.
#include <cstddef>
#include <cstdint>

#include "hal/result.hpp"

namespace protocol {

/// Largest COBS encoding of n bytes (without the 0x00 delimiter).
constexpr std::size_t cobs_max_encoded_size(std::size_t n) {
    return n + n / 254U + 1U;
}

/// COBS-encodes `n` bytes into `out` (no delimiter). Returns the encoded length, or 0 when
/// `capacity` < cobs_max_encoded_size(n) (nothing useful written).
constexpr std::size_t cobs_encode(const std::uint8_t* in, std::size_t n, std::uint8_t* out,
                                  std::size_t capacity) {
    if (capacity < cobs_max_encoded_size(n)) {
        return 0;
    }
    std::size_t code_at = 0; // where the current block's code byte goes
    std::size_t w = 1;
    std::uint8_t code = 1;
    for (std::size_t i = 0; i < n; ++i) {
        if (in[i] == 0U) {
            out[code_at] = code;
            code_at = w++;
            code = 1;
            continue;
        }
        out[w++] = in[i];
        ++code;
        // A full block (254 data bytes) ends without an implied zero; start a new block only
        // if more input follows, so 254 non-zero bytes encode as FF + 254 bytes.
        if (code == 0xFFU && i + 1U < n) {
            out[code_at] = code;
            code_at = w++;
            code = 1;
        }
    }
    out[code_at] = code;
    return w;
}

enum class CobsError : std::uint8_t {
    ZeroInInput,    ///< a 0x00 inside an encoded block (the delimiter must be stripped first)
    Truncated,      ///< a code byte promised more data bytes than the input holds
    OutputTooSmall, ///< the decoded frame does not fit the caller's buffer
};

/// Decodes one COBS frame of `n` bytes (delimiter already removed) into `out`.
/// Returns the decoded length. An empty input is an error (Truncated): every encoding has a code.
constexpr hal::Result<std::size_t, CobsError> cobs_decode(const std::uint8_t* in, std::size_t n,
                                                          std::uint8_t* out, std::size_t capacity) {
    if (n == 0U) {
        return hal::Err{CobsError::Truncated};
    }
    std::size_t r = 0;
    std::size_t w = 0;
    while (r < n) {
        const std::uint8_t code = in[r++];
        if (code == 0U) {
            return hal::Err{CobsError::ZeroInInput};
        }
        const std::size_t data_bytes = static_cast<std::size_t>(code) - 1U;
        if (data_bytes > n - r) {
            return hal::Err{CobsError::Truncated};
        }
        for (std::size_t k = 0; k < data_bytes; ++k) {
            const std::uint8_t b = in[r++];
            if (b == 0U) {
                return hal::Err{CobsError::ZeroInInput};
            }
            if (w == capacity) {
                return hal::Err{CobsError::OutputTooSmall};
            }
            out[w++] = b;
        }
        if (code != 0xFFU && r < n) {
            if (w == capacity) {
                return hal::Err{CobsError::OutputTooSmall};
            }
            out[w++] = 0U;
        }
    }
    return w;
}

} // namespace protocol
