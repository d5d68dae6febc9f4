// hal/linux over the i2c-dev seam: how transactions become I2C_RDWR messages, how the kernel's
// fault codes become I2cError values, that recovery is never reported done, and the driver on
// top against the MPU-6050 register model (bring-up, samples, faults).
#include <gtest/gtest.h>

#include <cerrno>
#include <cstring>

#include "drivers/mpu6050/mpu6050.hpp"
#include "hal/linux/errno_map.hpp"
#include "hal/linux/kernel_io.hpp"
#include "tests/hal/linux/model_io.hpp"

namespace {

using hal::I2cError;
using hal::linux_os::I2cDev;
using test_support::ModelIo;

struct Rig {
    hal::host::SimClock clock;
    mpu6050::sim::Model model{clock};
    ModelIo io{model, clock};
    I2cDev bus{io};
};

TEST(I2cDevMessages, RegisterReadIsOneRdwrWithWriteThenRepeatedStartRead) {
    Rig rig;
    const std::uint8_t reg[1] = {0x75}; // WHO_AM_I
    std::uint8_t rx[1] = {};
    ASSERT_TRUE(rig.bus.write_read(0x68, reg, 1, rx, 1).ok());
    ASSERT_EQ(rig.io.calls().size(), 1U);
    const auto& call = rig.io.calls()[0];
    ASSERT_EQ(call.size(), 2U);
    EXPECT_EQ(call[0].addr, 0x68);
    EXPECT_EQ(call[0].flags, 0);
    EXPECT_EQ(call[0].bytes, std::vector<std::uint8_t>{0x75});
    EXPECT_EQ(call[1].addr, 0x68);
    EXPECT_EQ(call[1].flags, I2C_M_RD);
    EXPECT_EQ(call[1].bytes.size(), 1U);
    EXPECT_EQ(rx[0], 0x68);
}

TEST(I2cDevMessages, WriteIsOneMessageWithoutReadFlag) {
    Rig rig;
    const std::uint8_t tx[2] = {0x6B, 0x00}; // PWR_MGMT_1: wake
    ASSERT_TRUE(rig.bus.write(0x68, tx, 2).ok());
    ASSERT_EQ(rig.io.calls().size(), 1U);
    ASSERT_EQ(rig.io.calls()[0].size(), 1U);
    EXPECT_EQ(rig.io.calls()[0][0].flags, 0);
    EXPECT_EQ(rig.io.calls()[0][0].bytes, (std::vector<std::uint8_t>{0x6B, 0x00}));
    EXPECT_FALSE(rig.model.asleep());
}

TEST(I2cDevMessages, BurstReadOfFourteenBytesIsOneReadMessage) {
    Rig rig;
    const std::uint8_t reg[1] = {0x3B};
    std::uint8_t rx[14] = {};
    ASSERT_TRUE(rig.bus.write_read(0x68, reg, 1, rx, 14).ok());
    EXPECT_EQ(rig.io.calls()[0][1].bytes.size(), 14U);
}

TEST(I2cDevMessages, TransfersTooLongForI2cDevAreRefusedBeforeTheCall) {
    Rig rig;
    std::vector<std::uint8_t> big(hal::linux_os::kI2cDevMaxMessage + 1);
    EXPECT_EQ(rig.bus.write(0x68, big.data(), big.size()).error(), I2cError::Unsupported);
    const std::uint8_t reg[1] = {0x3B};
    EXPECT_EQ(rig.bus.write_read(0x68, reg, 1, big.data(), big.size()).error(),
              I2cError::Unsupported);
    EXPECT_EQ(rig.bus.write(0x80, reg, 1).error(), I2cError::AddressNack);
    EXPECT_TRUE(rig.io.calls().empty());
}

TEST(I2cDevRecover, IsUnsupportedAndTouchesNothing) {
    Rig rig;
    const hal::I2cStatus s = rig.bus.recover();
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error(), I2cError::Unsupported);
    EXPECT_STREQ(hal::to_string(s.error()), "unsupported");
    EXPECT_TRUE(rig.io.calls().empty());
}

struct ErrnoCase {
    int error;
    I2cError expected;
};

class I2cDevErrno : public ::testing::TestWithParam<ErrnoCase> {};

TEST_P(I2cDevErrno, MapsToTheClosedSetAndKeepsTheErrno) {
    Rig rig;
    rig.io.fail_at(0, GetParam().error);
    const std::uint8_t reg[1] = {0x75};
    std::uint8_t rx[1] = {};
    const hal::I2cStatus s = rig.bus.write_read(0x68, reg, 1, rx, 1);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error(), GetParam().expected) << std::strerror(GetParam().error);
    EXPECT_EQ(rig.bus.last_errno(), GetParam().error);
    // A success after it keeps the errno for the message.
    ASSERT_TRUE(rig.bus.write_read(0x68, reg, 1, rx, 1).ok());
    EXPECT_EQ(rig.bus.last_errno(), GetParam().error);
}

INSTANTIATE_TEST_SUITE_P(
    FaultCodes, I2cDevErrno,
    ::testing::Values(
        ErrnoCase{ENXIO, I2cError::AddressNack}, ErrnoCase{ENODEV, I2cError::AddressNack},
        ErrnoCase{EREMOTEIO, I2cError::AddressNack}, ErrnoCase{ETIMEDOUT, I2cError::Timeout},
        ErrnoCase{EIO, I2cError::Timeout}, ErrnoCase{EAGAIN, I2cError::ArbitrationLost},
        ErrnoCase{EBUSY, I2cError::BusBusy}, ErrnoCase{EOPNOTSUPP, I2cError::Unsupported},
        ErrnoCase{EAFNOSUPPORT, I2cError::Unsupported}, ErrnoCase{EINVAL, I2cError::Unsupported},
        ErrnoCase{ESHUTDOWN, I2cError::Unsupported}, ErrnoCase{EPROTO, I2cError::Timeout},
        ErrnoCase{ENOMEM, I2cError::Timeout}));

TEST(I2cDevErrnoTable, IsAConstantExpression) {
    static_assert(hal::linux_os::from_errno(ENXIO) == I2cError::AddressNack);
    static_assert(hal::linux_os::from_errno(EAGAIN) == I2cError::ArbitrationLost);
    SUCCEED();
}

/// An io that transfers fewer messages than asked, without an errno.
class ShortIo final : public hal::linux_os::I2cDevIo {
  public:
    int rdwr(i2c_rdwr_ioctl_data& /*data*/) override { return 1; }
};

TEST(I2cDevShortTransfer, IsADataNackWithoutErrno) {
    ShortIo io;
    I2cDev bus{io};
    const std::uint8_t reg[1] = {0x75};
    std::uint8_t rx[1] = {};
    EXPECT_EQ(bus.write_read(0x68, reg, 1, rx, 1).error(), I2cError::DataNack);
    EXPECT_EQ(bus.last_errno(), 0);
}

TEST(I2cDevTimeout, IsSetInTensOfMillisecondsRoundedUp) {
    EXPECT_EQ(hal::linux_os::timeout_ticks(0), 1UL);
    EXPECT_EQ(hal::linux_os::timeout_ticks(10), 1UL);
    EXPECT_EQ(hal::linux_os::timeout_ticks(11), 2UL);
    EXPECT_EQ(hal::linux_os::timeout_ticks(100), 10UL);
    EXPECT_EQ(hal::linux_os::timeout_ticks(60'000), 6000UL);
}

TEST(I2cDevTiming, TransfersTakeTheirTimeOnTheBus) {
    Rig rig;
    const std::uint8_t reg[1] = {0x3B};
    std::uint8_t rx[14] = {};
    const std::uint64_t before = rig.clock.now_us();
    ASSERT_TRUE(rig.bus.write_read(0x68, reg, 1, rx, 14).ok());
    // 0x68+W, 0x3B, 0x68+R and 14 bytes with their ACK bits, START and STOP: 2 + 9 * 17 = 155
    // bits at 400 kHz, 387.5 us (the model's clock counts whole microseconds).
    EXPECT_EQ(rig.clock.now_us() - before, 387U);
}

TEST(I2cDevOpen, NonexistentDeviceNamesTheStepAndErrno) {
    const auto fd = hal::linux_os::KernelIo::open("/dev/i2c-99", 100);
    ASSERT_FALSE(fd.ok());
    EXPECT_EQ(fd.error().step, hal::linux_os::OpenStep::Open);
    EXPECT_EQ(fd.error().errno_value, ENOENT);
}

TEST(I2cDevOpen, AFileThatIsNoI2cAdapterFailsTheFunctionsQuery) {
    const auto fd = hal::linux_os::KernelIo::open("/dev/null", 100);
    ASSERT_FALSE(fd.ok());
    EXPECT_EQ(fd.error().step, hal::linux_os::OpenStep::Funcs);
    EXPECT_NE(fd.error().errno_value, 0);
}

// --- the driver over i2c-dev ------------------------------------------------------------------

using Driver = mpu6050::Mpu6050<I2cDev, hal::host::SimClock>;

TEST(I2cDevDriver, BringsUpAndReadsSamplesFromTheModel) {
    Rig rig;
    mpu6050::sim::PhysicalState still;
    rig.model.set_physical(still);
    Driver driver{rig.bus, rig.clock};
    ASSERT_TRUE(driver.init().ok());
    rig.clock.advance_us(5000);
    const auto sample = driver.read();
    ASSERT_TRUE(sample.ok());
    EXPECT_NEAR(sample.value().accel<float>().z, 1.0F, 1e-3F);
    // Every transaction was one I2C_RDWR: writes of one message, reads of two.
    for (const auto& call : rig.io.calls()) {
        ASSERT_TRUE(call.size() == 1 || call.size() == 2);
        EXPECT_EQ(call.back().flags, call.size() == 2 ? I2C_M_RD : 0);
    }
}

TEST(I2cDevDriver, AbsentSensorFailsBringUpWithAnAddressNack) {
    Rig rig;
    rig.model.set_present(false);
    Driver driver{rig.bus, rig.clock};
    const mpu6050::Status s = driver.init();
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().code, mpu6050::ErrorCode::Bus);
    EXPECT_EQ(s.error().bus, I2cError::AddressNack);
    EXPECT_EQ(rig.bus.last_errno(), EREMOTEIO);
}

TEST(I2cDevDriver, TransientTimeoutAndArbitrationLossCostOneReadEach) {
    Rig rig;
    rig.model.set_physical(mpu6050::sim::PhysicalState{});
    Driver driver{rig.bus, rig.clock};
    ASSERT_TRUE(driver.init().ok());
    const std::size_t next = rig.io.calls().size();
    rig.io.fail_at(next + 1, ETIMEDOUT);
    rig.io.fail_at(next + 3, EAGAIN);
    int ok = 0;
    int failed = 0;
    for (int i = 0; i < 6; ++i) {
        rig.clock.advance_us(5000);
        const auto s = driver.read();
        (s.ok() ? ok : failed) += 1;
    }
    EXPECT_EQ(failed, 2);
    EXPECT_EQ(ok, 4);
    EXPECT_FALSE(driver.health().fatal);
}

TEST(I2cDevDriver, BusyBusThatCannotBeRecoveredIsFatalNotRecovered) {
    Rig rig;
    rig.model.set_physical(mpu6050::sim::PhysicalState{});
    Driver driver{rig.bus, rig.clock};
    ASSERT_TRUE(driver.init().ok());
    rig.io.fail_at(rig.io.calls().size(), EBUSY);
    rig.clock.advance_us(5000);
    const auto s = driver.read();
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().code, mpu6050::ErrorCode::BusStuck);
    EXPECT_TRUE(driver.health().fatal);
    EXPECT_EQ(driver.health().bus_recoveries, 1U);
}

} // namespace
