#pragma once
// Small helpers for writing text and numbers to any byte sink (hal/uart.hpp), without printf.
#include <cstddef>
#include <cstdint>

#include "firmware/protocol/format.hpp"
#include "hal/uart.hpp"

namespace app {

template <class Sink> void put(Sink& sink, const char* text) {
    static_assert(hal::is_byte_sink_v<Sink>, "Sink must offer write(const uint8_t*, size_t)");
    std::size_t n = 0;
    while (text[n] != '\0') {
        ++n;
    }
    sink.write(reinterpret_cast<const std::uint8_t*>(text), n);
}

template <class Sink> void put_u64(Sink& sink, std::uint64_t value) {
    char text[protocol::kMaxDecDigits]; // format_u64 writes the n characters sent
    const std::size_t n = protocol::format_u64(text, value);
    sink.write(reinterpret_cast<const std::uint8_t*>(text), n);
}

} // namespace app
