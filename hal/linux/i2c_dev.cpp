#include "hal/linux/i2c_dev.hpp"

#include <cerrno>

#include "hal/linux/errno_map.hpp"

namespace hal::linux_os {
namespace {

i2c_msg message(std::uint8_t address, std::uint16_t flags, std::size_t n, std::uint8_t* bytes) {
    i2c_msg m{};
    m.addr = address;
    m.flags = flags;
    m.len = static_cast<std::uint16_t>(n);
    m.buf = bytes;
    return m;
}

/// A transfer i2c-dev would refuse anyway, caught before the call: an address beyond 7 bits
/// (never acknowledged) or a message longer than i2c-dev takes.
bool refused(std::uint8_t address, std::size_t n, I2cError& why) {
    if (address > kI2cAddressMax) {
        why = I2cError::AddressNack;
        return true;
    }
    if (n > kI2cDevMaxMessage) {
        why = I2cError::Unsupported;
        return true;
    }
    return false;
}

} // namespace

I2cStatus I2cDev::write(std::uint8_t address, const std::uint8_t* tx, std::size_t n) {
    I2cError why{};
    if (refused(address, n, why)) {
        return Err{why};
    }
    // i2c_msg has one non-const buffer for both directions; a write message is only read from.
    i2c_msg m = message(address, 0, n, const_cast<std::uint8_t*>(tx));
    return transfer(&m, 1);
}

I2cStatus I2cDev::write_read(std::uint8_t address, const std::uint8_t* tx, std::size_t ntx,
                             std::uint8_t* rx, std::size_t nrx) {
    I2cError why{};
    if (refused(address, ntx, why) || refused(address, nrx, why)) {
        return Err{why};
    }
    i2c_msg m[2] = {message(address, 0, ntx, const_cast<std::uint8_t*>(tx)),
                    message(address, I2C_M_RD, nrx, rx)};
    return transfer(m, 2);
}

I2cStatus I2cDev::recover() {
    return Err{I2cError::Unsupported};
}

I2cStatus I2cDev::transfer(i2c_msg* messages, std::uint32_t count) {
    i2c_rdwr_ioctl_data data{};
    data.msgs = messages;
    data.nmsgs = count;
    errno = 0;
    const int done = io_.rdwr(data);
    if (done == static_cast<int>(count)) {
        return {};
    }
    if (done < 0) {
        last_errno_ = errno;
        return Err{from_errno(last_errno_)};
    }
    // Fewer messages than asked for and no errno (no mainline adapter does this): the read
    // after the repeated START did not happen.
    return Err{I2cError::DataNack};
}

} // namespace hal::linux_os
