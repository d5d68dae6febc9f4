#pragma once
// Linux I2C fault codes -> the HAL's closed error set. The kernel's meanings are those of
// Documentation/i2c/fault-codes.rst; where an adapter driver uses a code more narrowly, the
// adapter is named. The table with its reasons is in docs/linux.md.
#include <cerrno>

#include "hal/i2c.hpp"

namespace hal::linux_os {

/// The I2cError for the errno a failed I2C_RDWR left. Every errno maps to one value; codes the
/// table does not name are Timeout (the transfer did not complete), and the caller keeps the
/// errno itself for its message.
constexpr I2cError from_errno(int error) {
    switch (error) {
    case ENXIO:     // fault-codes: the address phase got no ACK
    case ENODEV:    // fault-codes: no (matching) device at that address
    case EREMOTEIO: // i2c-bcm2835 (the Pi), i2c-designware, i2c-omap: the slave did not ACK
        return I2cError::AddressNack;
    case ETIMEDOUT: // fault-codes: the operation took too long and was aborted
    case EIO:       // i2c-bcm2835: clock stretching beyond the BSC's CLKT limit
        return I2cError::Timeout;
    case EAGAIN: // fault-codes: arbitration lost in master transmit mode
        return I2cError::ArbitrationLost;
    case EBUSY: // fault-codes: the bus was busy for longer than allowed
        return I2cError::BusBusy;
    case EOPNOTSUPP:   // fault-codes: a transfer the adapter cannot do (a zero-length write, ...)
    case EAFNOSUPPORT: // fault-codes: a 10-bit address on an adapter without them
    case EINVAL:       // fault-codes: refused before any I/O (i2c-dev: a message over 8192 bytes)
    case ESHUTDOWN:    // fault-codes: the adapter is suspended
        return I2cError::Unsupported;
    default: return I2cError::Timeout;
    }
}

} // namespace hal::linux_os
