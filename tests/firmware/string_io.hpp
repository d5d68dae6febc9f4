#pragma once
// A UART for the application tests: what the firmware writes collects in a string, and the
// commands it reads come from one.
#include <cstddef>
#include <cstdint>
#include <string>

namespace firmware_test {

struct StringSink {
    std::string bytes;
    void write(const std::uint8_t* data, std::size_t n) {
        bytes.append(reinterpret_cast<const char*>(data), n);
    }
};

struct StringSource {
    std::string bytes;
    std::size_t at = 0;
    bool read(std::uint8_t& b) {
        if (at >= bytes.size()) {
            return false;
        }
        b = static_cast<std::uint8_t>(bytes[at++]);
        return true;
    }
};

} // namespace firmware_test
