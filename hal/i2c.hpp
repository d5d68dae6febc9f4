#pragma once
// I2C bus interface: transaction level, 7-bit addresses (never 8-bit pre-shifted).
//   write(addr7, tx, n)                 S addr+W tx[0..n) P
//   write_read(addr7, tx, ntx, rx, nrx) S addr+W tx[0..ntx) Sr addr+R rx[0..nrx) (last NACKed) P
//   recover()                           free a stuck bus (SCL pulses until SDA is released, STOP,
//                                       peripheral re-init); Unsupported where the bus cannot
//                                       (Linux i2c-dev), never a success that did not happen
// Every call returns within a bounded time; every failure is one value of the closed I2cError.
// Implemented by hal/stm32f4/i2c.hpp, hal/stm32f1/i2c.hpp, hal/linux/i2c_dev.hpp and the host
// buses in hal/host.
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "hal/result.hpp"

namespace hal {

enum class I2cError : std::uint8_t {
    AddressNack,     ///< no device acknowledged the address
    DataNack,        ///< the device refused a written byte
    Timeout,         ///< an event did not come within its bound (clock stretching too long, ...)
    BusBusy,         ///< the bus is busy or stuck (SDA or SCL held low) before or during a transfer
    ArbitrationLost, ///< another master won the bus
    Unsupported,     ///< the bus cannot do this (recovery over Linux i2c-dev, a transfer the
                     ///< adapter refuses); nothing was done on the wire
};

inline constexpr std::size_t kI2cErrorCount = 6;

/// Short stable name for messages and trace files: "addr_nack", "data_nack", "timeout",
/// "bus_busy", "arb_lost", "unsupported".
constexpr const char* to_string(I2cError e) {
    switch (e) {
    case I2cError::AddressNack: return "addr_nack";
    case I2cError::DataNack: return "data_nack";
    case I2cError::Timeout: return "timeout";
    case I2cError::BusBusy: return "bus_busy";
    case I2cError::ArbitrationLost: return "arb_lost";
    case I2cError::Unsupported: return "unsupported";
    }
    return "unknown";
}

using I2cStatus = Status<I2cError>;

/// Highest valid 7-bit address.
inline constexpr std::uint8_t kI2cAddressMax = 0x7F;

template <class B, class = void> struct is_i2c_bus : std::false_type {};

/// An I2C bus offers
///   `Status<I2cError> write(uint8_t addr7, const uint8_t* tx, size_t n)`,
///   `Status<I2cError> write_read(uint8_t addr7, const uint8_t* tx, size_t ntx, uint8_t* rx,
///                                size_t nrx)` and
///   `Status<I2cError> recover()`.
template <class B>
struct is_i2c_bus<
    B, std::void_t<decltype(std::declval<B&>().write(
                       std::uint8_t{}, std::declval<const std::uint8_t*>(), std::size_t{})),
                   decltype(std::declval<B&>().write_read(
                       std::uint8_t{}, std::declval<const std::uint8_t*>(), std::size_t{},
                       std::declval<std::uint8_t*>(), std::size_t{})),
                   decltype(std::declval<B&>().recover())>>
    : std::bool_constant<
          std::is_same_v<decltype(std::declval<B&>().write(
                             std::uint8_t{}, std::declval<const std::uint8_t*>(), std::size_t{})),
                         I2cStatus> &&
          std::is_same_v<decltype(std::declval<B&>().write_read(
                             std::uint8_t{}, std::declval<const std::uint8_t*>(), std::size_t{},
                             std::declval<std::uint8_t*>(), std::size_t{})),
                         I2cStatus> &&
          std::is_same_v<decltype(std::declval<B&>().recover()), I2cStatus>> {};

template <class B> inline constexpr bool is_i2c_bus_v = is_i2c_bus<B>::value;

} // namespace hal
