#pragma once
// A serial port (or pseudo-terminal) opened for reading and writing in raw mode with POSIX termios:
// 8N1, no flow control, no echo, no line discipline, baud set. Reads wait at most a given time, so
// a caller can honour a deadline or a Ctrl-C flag. Linux / POSIX only (host tool).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace imu_sim {

/// What one bounded wait-and-read on a file descriptor gave.
struct PolledRead {
    enum class Kind { Data, Idle, End, Error } kind = Kind::Idle;
    std::size_t bytes = 0; ///< with Data
    int error = 0;         ///< errno with Error; POLLHUP/POLLERR without data give Error too
};

/// Waits at most `timeout_ms` for `fd` to be readable, then reads up to n bytes: Data, Idle (a
/// timeout or a wait interrupted by a signal), End (read gave 0 bytes: end of file, the last
/// writer of a pipe gone, a hung-up terminal) or Error.
PolledRead poll_read(int fd, std::uint8_t* data, std::size_t n, int timeout_ms);

/// True for terminal devices: a path under /dev/tty* or /dev/pts/*, or any character device
/// that is a terminal (isatty). /dev/null and regular files are not.
bool is_serial_path(const std::string& path);

/// The baud rates termios offers here (1200 .. 4000000); false for others.
bool is_supported_baud(unsigned baud);

/// The usage error of a --baud value termios does not offer, or nullopt when it does.
std::optional<std::string> baud_error(long long baud);

class SerialPort {
  public:
    /// Opens `path` for reading and writing, raw 8N1 at `baud`. nullopt with `error` set on
    /// failure.
    static std::optional<SerialPort> open(const std::string& path, unsigned baud,
                                          std::string& error);

    SerialPort(SerialPort&& other) noexcept;
    SerialPort& operator=(SerialPort&& other) noexcept;
    SerialPort(const SerialPort&) = delete;
    SerialPort& operator=(const SerialPort&) = delete;
    ~SerialPort();

    /// Reads up to n bytes, waiting at most timeout_ms. Returns the count (0 on timeout or when
    /// a signal interrupted the wait), or nullopt with `error` saying why the input ended
    /// (hang-up, e.g. a USB adapter unplugged or a pty's other side closed, or a read error).
    std::optional<std::size_t> read(std::uint8_t* data, std::size_t n, int timeout_ms,
                                    std::string& error);

    /// Writes all n bytes, waiting at most timeout_ms in all; false with `error` when the time
    /// ran out (the bytes sent so far are said) or the port failed.
    bool write(const std::uint8_t* data, std::size_t n, int timeout_ms, std::string& error);

  private:
    explicit SerialPort(int fd) : fd_{fd} {}
    int fd_ = -1;
};

} // namespace imu_sim
