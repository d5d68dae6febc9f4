#pragma once
// The real I2cDevIo: an open /dev/i2c-N, checked to be a plain-I2C adapter (I2C_FUNCS has
// I2C_FUNC_I2C, so I2C_RDWR with repeated START works) and given the transfer timeout
// (I2C_TIMEOUT, in units of 10 ms; the adapter's, so it holds for every transfer after it).
// Errors are values naming the step that failed and its errno.
#include <cstdint>

#include "hal/linux/i2c_dev.hpp"
#include "hal/result.hpp"

namespace hal::linux_os {

/// Where opening failed.
enum class OpenStep : std::uint8_t {
    Open,    ///< open(2) of the device
    Funcs,   ///< the I2C_FUNCS query
    NotI2c,  ///< the adapter does no plain I2C (SMBus only): no I2C_RDWR
    Timeout, ///< setting I2C_TIMEOUT
};

struct OpenError {
    OpenStep step = OpenStep::Open;
    int errno_value = 0; ///< 0 for NotI2c
};

/// What the step was doing, for messages: "cannot open", "I2C_FUNCS failed", ...
constexpr const char* to_string(OpenStep step) {
    switch (step) {
    case OpenStep::Open: return "cannot open";
    case OpenStep::Funcs: return "I2C_FUNCS failed";
    case OpenStep::NotI2c: return "the adapter does not do plain I2C (I2C_FUNC_I2C), only SMBus";
    case OpenStep::Timeout: return "I2C_TIMEOUT failed";
    }
    return "?";
}

/// I2C_TIMEOUT's argument for a timeout: ceil(ms / 10), at least 1.
constexpr unsigned long timeout_ticks(std::uint32_t timeout_ms) {
    const unsigned long ticks = (static_cast<unsigned long>(timeout_ms) + 9UL) / 10UL;
    return ticks == 0 ? 1UL : ticks;
}

class KernelIo final : public I2cDevIo {
  public:
    /// Opens `path` (e.g. "/dev/i2c-1") read-write, checks it, sets the timeout.
    static Result<int, OpenError> open(const char* path, std::uint32_t timeout_ms);

    /// Takes ownership of a descriptor from open(); closes it when destroyed.
    explicit KernelIo(int fd) : fd_{fd} {}
    KernelIo(const KernelIo&) = delete;
    KernelIo& operator=(const KernelIo&) = delete;
    ~KernelIo() override;

    int rdwr(i2c_rdwr_ioctl_data& data) override;

  private:
    int fd_;
};

} // namespace hal::linux_os
