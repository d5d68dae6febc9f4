#include "hal/linux/kernel_io.hpp"

#include <fcntl.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cerrno>

namespace hal::linux_os {

Result<int, OpenError> KernelIo::open(const char* path, std::uint32_t timeout_ms) {
    const int fd = ::open(path, O_RDWR | O_CLOEXEC);
    if (fd < 0) {
        return Err{OpenError{OpenStep::Open, errno}};
    }
    OpenError failed{};
    unsigned long funcs = 0;
    if (::ioctl(fd, I2C_FUNCS, &funcs) < 0) {
        failed = OpenError{OpenStep::Funcs, errno};
    } else if ((funcs & I2C_FUNC_I2C) == 0) {
        failed = OpenError{OpenStep::NotI2c, 0};
    } else if (::ioctl(fd, I2C_TIMEOUT, timeout_ticks(timeout_ms)) < 0) {
        failed = OpenError{OpenStep::Timeout, errno};
    } else {
        return fd;
    }
    ::close(fd);
    return Err{failed};
}

KernelIo::~KernelIo() {
    if (fd_ >= 0) {
        ::close(fd_);
    }
}

int KernelIo::rdwr(i2c_rdwr_ioctl_data& data) {
    return ::ioctl(fd_, I2C_RDWR, &data);
}

} // namespace hal::linux_os
