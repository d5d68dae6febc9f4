#include "host_sim/lib/serial_port.hpp"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

namespace imu_sim {

namespace {

struct BaudEntry {
    unsigned baud;
    speed_t constant;
};

constexpr BaudEntry kBauds[] = {
    {1200, B1200},       {2400, B2400},       {4800, B4800},       {9600, B9600},
    {19200, B19200},     {38400, B38400},     {57600, B57600},     {115200, B115200},
    {230400, B230400},   {460800, B460800},   {500000, B500000},   {576000, B576000},
    {921600, B921600},   {1000000, B1000000}, {1500000, B1500000}, {2000000, B2000000},
    {3000000, B3000000}, {4000000, B4000000},
};

std::optional<speed_t> baud_constant(unsigned baud) {
    for (const auto& e : kBauds) {
        if (e.baud == baud) {
            return e.constant;
        }
    }
    return std::nullopt;
}

std::string errno_text() {
    return std::strerror(errno);
}

} // namespace

bool is_serial_path(const std::string& path) {
    if (path.rfind("/dev/tty", 0) == 0 || path.rfind("/dev/pts/", 0) == 0) {
        return true;
    }
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0 || !S_ISCHR(st.st_mode)) {
        return false;
    }
    const int fd = ::open(path.c_str(), O_RDONLY | O_NOCTTY | O_NONBLOCK);
    if (fd < 0) {
        return false;
    }
    const bool tty = ::isatty(fd) == 1;
    ::close(fd);
    return tty;
}

bool is_supported_baud(unsigned baud) {
    return baud_constant(baud).has_value();
}

std::optional<std::string> baud_error(long long baud) {
    if (baud > 0 && baud <= 0xFFFFFFFFLL && is_supported_baud(static_cast<unsigned>(baud))) {
        return std::nullopt;
    }
    return "--baud: expected a standard rate (9600, 115200, 921600, ...), got '" +
           std::to_string(baud) + "'";
}

std::optional<SerialPort> SerialPort::open(const std::string& path, unsigned baud,
                                           std::string& error) {
    const auto speed = baud_constant(baud);
    if (!speed) {
        error = "unsupported baud rate " + std::to_string(baud);
        return std::nullopt;
    }
    // Read-write: the device's commands go out on the same port.
    const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) {
        error = path + ": cannot open for reading and writing: " + errno_text();
        return std::nullopt;
    }
    SerialPort port{fd};
    termios tio{};
    if (::tcgetattr(fd, &tio) != 0) {
        error = path + ": not a terminal device: " + errno_text();
        return std::nullopt;
    }
    ::cfmakeraw(&tio);             // no echo, no canonical mode, 8 bits, no parity
    tio.c_cflag |= CLOCAL | CREAD; // ignore modem lines, enable the receiver
    tio.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | CRTSCTS); // 1 stop bit, no flow control
    tio.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
    tio.c_cc[VMIN] = 0; // read() returns what is there; poll() does the waiting
    tio.c_cc[VTIME] = 0;
    if (::cfsetispeed(&tio, *speed) != 0 || ::cfsetospeed(&tio, *speed) != 0 ||
        ::tcsetattr(fd, TCSANOW, &tio) != 0) {
        error =
            path + ": cannot set raw mode at " + std::to_string(baud) + " baud: " + errno_text();
        return std::nullopt;
    }
    return port;
}

SerialPort::SerialPort(SerialPort&& other) noexcept : fd_{other.fd_} {
    other.fd_ = -1;
}

SerialPort& SerialPort::operator=(SerialPort&& other) noexcept {
    if (this != &other) {
        if (fd_ >= 0) {
            ::close(fd_);
        }
        fd_ = other.fd_;
        other.fd_ = -1;
    }
    return *this;
}

SerialPort::~SerialPort() {
    if (fd_ >= 0) {
        ::close(fd_);
    }
}

PolledRead poll_read(int fd, std::uint8_t* data, std::size_t n, int timeout_ms) {
    pollfd p{fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, timeout_ms);
    if (ready < 0) {
        return errno == EINTR ? PolledRead{} : PolledRead{PolledRead::Kind::Error, 0, errno};
    }
    if (ready == 0) {
        return {};
    }
    if ((p.revents & POLLIN) == 0 && (p.revents & POLLHUP) != 0) {
        return {PolledRead::Kind::End, 0, 0};
    }
    if ((p.revents & POLLIN) == 0 && (p.revents & (POLLERR | POLLNVAL)) != 0) {
        return {PolledRead::Kind::Error, 0, EIO};
    }
    const ssize_t got = ::read(fd, data, n);
    if (got < 0) {
        return errno == EINTR || errno == EAGAIN ? PolledRead{}
                                                 : PolledRead{PolledRead::Kind::Error, 0, errno};
    }
    if (got == 0) {
        return {PolledRead::Kind::End, 0, 0};
    }
    return {PolledRead::Kind::Data, static_cast<std::size_t>(got), 0};
}

std::optional<std::size_t> SerialPort::read(std::uint8_t* data, std::size_t n, int timeout_ms,
                                            std::string& error) {
    const PolledRead r = poll_read(fd_, data, n, timeout_ms);
    switch (r.kind) {
    case PolledRead::Kind::Data: return r.bytes;
    case PolledRead::Kind::Idle: return std::size_t{0};
    case PolledRead::Kind::End: break; // a tty reads 0 bytes after a hang-up
    case PolledRead::Kind::Error:
        if (r.error != EIO) {
            error = std::string("read failed: ") + std::strerror(r.error);
            return std::nullopt;
        }
        break;
    }
    error = "serial port closed (hang-up)";
    return std::nullopt;
}

bool SerialPort::write(const std::uint8_t* data, std::size_t n, int timeout_ms,
                       std::string& error) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    std::size_t done = 0;
    while (done < n) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                              deadline - std::chrono::steady_clock::now())
                              .count();
        if (left <= 0) {
            error = "write timed out after " + std::to_string(timeout_ms) + " ms (" +
                    std::to_string(done) + " of " + std::to_string(n) + " bytes sent)";
            return false;
        }
        pollfd p{fd_, POLLOUT, 0};
        const int ready = ::poll(&p, 1, static_cast<int>(left));
        if (ready < 0 && errno != EINTR) {
            error = "write failed: " + errno_text();
            return false;
        }
        if (ready <= 0) {
            continue;
        }
        if ((p.revents & (POLLHUP | POLLERR | POLLNVAL)) != 0 && (p.revents & POLLOUT) == 0) {
            error = "serial port closed (hang-up)";
            return false;
        }
        const ssize_t put = ::write(fd_, data + done, n - done);
        if (put < 0 && errno != EINTR && errno != EAGAIN) {
            error = "write failed: " + errno_text();
            return false;
        }
        done += put > 0 ? static_cast<std::size_t>(put) : 0U;
    }
    return true;
}

} // namespace imu_sim
