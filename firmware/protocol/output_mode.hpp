#pragma once
// The two output modes of the UART protocol (docs/protocol.md).
#include <cstdint>

namespace protocol {

enum class OutputMode : std::uint8_t {
    Text,   ///< one CSV line per sample (text_line.hpp)
    Binary, ///< COBS-framed binary packets with CRC-16 (binary_frame.hpp)
};

} // namespace protocol
