#pragma once
// An I2C master over Linux's i2c-dev (/dev/i2c-N): every transaction is one I2C_RDWR ioctl, so a
// register read is a write message and a read message with a repeated START between them, in
// one call that no other process on the bus can split. A failure is the I2cError of the errno
// (errno_map.hpp); the errno is kept for messages. recover() is Unsupported: i2c-dev has no
// recovery request (an adapter with recovery GPIOs recovers inside the kernel on its own).
// Linux hosts only (hal/linux/CMakeLists.txt); not firmware-linked.
//
// The one system call is a seam, I2cDevIo: kernel_io.hpp's calls ioctl on an open device; the
// tests answer from the MPU-6050 register model, so all of this code runs without a Pi.
#include <linux/i2c-dev.h>
#include <linux/i2c.h>

#include <cstddef>
#include <cstdint>

#include "hal/i2c.hpp"

namespace hal::linux_os {

/// What the bus asks of the kernel.
class I2cDevIo {
  public:
    virtual ~I2cDevIo() = default;
    /// As `ioctl(fd, I2C_RDWR, &data)`: the number of messages transferred, or -1 with errno
    /// set.
    virtual int rdwr(i2c_rdwr_ioctl_data& data) = 0;

  protected:
    I2cDevIo() = default;
    I2cDevIo(const I2cDevIo&) = default;
    I2cDevIo& operator=(const I2cDevIo&) = default;
};

/// Longest message i2c-dev accepts (drivers/i2c/i2c-dev.c refuses longer ones with EINVAL).
inline constexpr std::size_t kI2cDevMaxMessage = 8192;

class I2cDev {
  public:
    /// The bus over `io` (held by reference: it must outlive the bus).
    explicit I2cDev(I2cDevIo& io) : io_{io} {}

    /// S addr+W tx[0..n) P: one message (n == 0: an address-only probe).
    I2cStatus write(std::uint8_t address, const std::uint8_t* tx, std::size_t n);
    /// S addr+W tx Sr addr+R rx P: one I2C_RDWR with two messages, the second I2C_M_RD.
    I2cStatus write_read(std::uint8_t address, const std::uint8_t* tx, std::size_t ntx,
                         std::uint8_t* rx, std::size_t nrx);
    /// Unsupported, and nothing is done: i2c-dev offers no bus recovery.
    I2cStatus recover();

    /// The errno of the latest transfer that failed with one (0 while none has): for messages.
    /// Failures without an errno (refused before the call, fewer messages done than asked)
    /// leave it as it was.
    [[nodiscard]] int last_errno() const { return last_errno_; }

  private:
    I2cStatus transfer(i2c_msg* messages, std::uint32_t count);

    I2cDevIo& io_;
    int last_errno_ = 0;
};

static_assert(is_i2c_bus_v<I2cDev>);

} // namespace hal::linux_os
