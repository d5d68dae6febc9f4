// The serial path of `imu-sim decode` (host_sim/lib/serial_port.hpp, decode_session.hpp) over a
// pseudo-terminal: posix_openpt gives a master we write the firmware's bytes into and a slave
// that the decoder opens exactly like /dev/ttyUSB0 (termios raw mode, baud set, poll + read).
#include <fcntl.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "host_sim/lib/decode_session.hpp"
#include "host_sim/lib/serial_port.hpp"
#include "test_decode_support.hpp"

namespace {

/// A pty pair; the slave is put in raw mode up front so no byte is cooked before the decoder
/// opens it, and kept open so the master's writes are not lost.
class Pty {
  public:
    Pty() {
        master_ = posix_openpt(O_RDWR | O_NOCTTY);
        if (master_ < 0 || grantpt(master_) != 0 || unlockpt(master_) != 0) {
            return;
        }
        slave_path_ = ptsname(master_);
        slave_ = ::open(slave_path_.c_str(), O_RDWR | O_NOCTTY);
        termios tio{};
        if (slave_ >= 0 && tcgetattr(slave_, &tio) == 0) {
            cfmakeraw(&tio);
            tcsetattr(slave_, TCSANOW, &tio);
        }
    }
    ~Pty() {
        close_master();
        if (slave_ >= 0) {
            ::close(slave_);
        }
    }
    [[nodiscard]] bool ok() const { return master_ >= 0 && slave_ >= 0; }
    [[nodiscard]] const std::string& slave_path() const { return slave_path_; }
    void write(const std::string& bytes) const {
        std::size_t done = 0;
        while (done < bytes.size()) {
            const ssize_t n = ::write(master_, bytes.data() + done, bytes.size() - done);
            ASSERT_GT(n, 0);
            done += static_cast<std::size_t>(n);
        }
    }
    void close_master() {
        if (master_ >= 0) {
            ::close(master_);
            master_ = -1;
        }
    }
    void close_slave() {
        if (slave_ >= 0) {
            ::close(slave_);
            slave_ = -1;
        }
    }

  private:
    int master_ = -1;
    int slave_ = -1;
    std::string slave_path_;
};

TEST(SerialPath, RecognisesTerminalsAndNothingElse) {
    Pty pty;
    ASSERT_TRUE(pty.ok());
    EXPECT_TRUE(imu_sim::is_serial_path(pty.slave_path()));
    EXPECT_TRUE(imu_sim::is_serial_path("/dev/ttyUSB0")); // by name, even if absent here
    EXPECT_FALSE(imu_sim::is_serial_path("/dev/null"));
    EXPECT_FALSE(imu_sim::is_serial_path(std::string(TEST_DATA_DIR) + "/protocol/README.md"));
}

TEST(SerialPort, RejectsUnsupportedBaudRatesAndMissingDevices) {
    std::string error;
    EXPECT_FALSE(imu_sim::SerialPort::open("/dev/null", 12345, error));
    EXPECT_NE(error.find("12345"), std::string::npos);
    EXPECT_FALSE(imu_sim::SerialPort::open("/dev/ttyDOES_NOT_EXIST", 115200, error));
    EXPECT_NE(error.find("ttyDOES_NOT_EXIST"), std::string::npos);
    EXPECT_FALSE(imu_sim::SerialPort::open("/dev/null", 115200, error)); // not a terminal
    EXPECT_TRUE(imu_sim::is_supported_baud(921600));
}

TEST(SerialDecode, ReadsFramesFromAPseudoTerminalUntilCount) {
    Pty pty;
    ASSERT_TRUE(pty.ok());
    imu_sim::decode::DecodeOptions options;
    options.input = pty.slave_path();
    options.baud = 921600;
    options.max_frames = 5;
    options.max_seconds = 20.0; // a safety net: the test must not hang
    std::string bytes = "\x13\x37 boot noise ";
    for (std::uint32_t k = 0; k < 8; ++k) {
        bytes += decode_test::binary_frame(decode_test::sample(100, k));
    }
    std::thread writer([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        // Includes 0x00 and 0xFF..., bytes a cooked terminal would mangle.
        pty.write(bytes.substr(0, 40));
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        pty.write(bytes.substr(40));
    });
    const auto run = imu_sim::decode::run_decode(options);
    writer.join();
    EXPECT_TRUE(run.error.empty()) << run.error;
    EXPECT_TRUE(run.serial);
    EXPECT_EQ(run.stop_reason, "--count reached");
    ASSERT_EQ(run.rows.size(), 5U);
    EXPECT_EQ(run.stats.frames, 5U);
    EXPECT_DOUBLE_EQ(run.rows[4].t_s, (5000.0 + 40000.0) / 1e6);
    EXPECT_EQ(run.stats.crc_errors + run.stats.malformed, 0U);
}

TEST(SerialDecode, StopsAtTheDeadlineOnASilentPort) {
    Pty pty;
    ASSERT_TRUE(pty.ok());
    imu_sim::decode::DecodeOptions options;
    options.input = pty.slave_path();
    options.max_seconds = 0.3;
    const auto start = std::chrono::steady_clock::now();
    const auto run = imu_sim::decode::run_decode(options);
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(run.stop_reason, "--seconds reached");
    EXPECT_GE(elapsed, 0.3);
    EXPECT_LT(elapsed, 2.0);
    EXPECT_EQ(run.stats.frames, 0U);
}

TEST(SerialDecode, StopsWhenAskedToAndWhenTheOtherSideHangsUp) {
    Pty pty;
    ASSERT_TRUE(pty.ok());
    std::atomic<bool> stop{false};
    imu_sim::decode::DecodeOptions options;
    options.input = pty.slave_path();
    options.max_seconds = 20.0;
    options.stop = &stop;
    std::thread stopper([&] {
        pty.write(decode_test::binary_frame(decode_test::sample(0, 0)));
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
        stop.store(true); // what the SIGINT handler does
    });
    auto run = imu_sim::decode::run_decode(options);
    stopper.join();
    EXPECT_EQ(run.stop_reason, "interrupted");
    EXPECT_EQ(run.stats.frames, 1U);

    // Hang-up: the master closes (like a USB adapter being unplugged).
    options.stop = nullptr;
    pty.close_slave();
    std::thread closer([&] {
        pty.write(decode_test::binary_frame(decode_test::sample(0, 1)));
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
        pty.close_master();
    });
    run = imu_sim::decode::run_decode(options);
    closer.join();
    EXPECT_NE(run.stop_reason.find("hang-up"), std::string::npos) << run.stop_reason;
}

} // namespace
