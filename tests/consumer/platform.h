// The functions a typical MCU SDK offers for I2C and time (here: the consumer test's own); the
// example in attitude.cpp adapts them to the library's bus and clock interfaces.
#pragma once
#include <cstddef>
#include <cstdint>

// I2C master, 7-bit addresses. Return 0 on success, 1 when the address or a byte was not
// acknowledged, 2 on a timeout, any other value for a bus error.
extern "C" int platform_i2c_write(std::uint8_t addr7, const std::uint8_t* data, std::size_t n);
extern "C" int platform_i2c_write_read(std::uint8_t addr7, const std::uint8_t* tx, std::size_t ntx,
                                       std::uint8_t* rx, std::size_t nrx);
extern "C" std::uint64_t platform_micros();          // monotonic
extern "C" void platform_delay_us(std::uint32_t us); // waits at least `us`
