#pragma once
// MPU-6050 register map, names exactly as InvenSense RM-MPU-6000A-00 rev 4.2 prints them.
// Register addresses are a scoped enum; the bits of each register are constants in a namespace
// named after the register (lower case), e.g. `pwr_mgmt_1::DEVICE_RESET`.
// Reset values (RM §3): 0x00 everywhere except PWR_MGMT_1 = 0x40 and WHO_AM_I = 0x68.
#include <cstdint>

namespace mpu6050 {

/// 7-bit I2C addresses (PS §9.2): AD0 low or high.
inline constexpr std::uint8_t kI2cAddressAd0Low = 0x68;
inline constexpr std::uint8_t kI2cAddressAd0High = 0x69;

enum class Reg : std::uint8_t {
    XA_OFFS_H = 0x06, // factory accel offsets (undocumented in RM 4.2; LSB at +-16 g, bit 0 kept)
    XA_OFFS_L = 0x07,
    YA_OFFS_H = 0x08,
    YA_OFFS_L = 0x09,
    ZA_OFFS_H = 0x0A,
    ZA_OFFS_L = 0x0B,
    SELF_TEST_X = 0x0D,
    SELF_TEST_Y = 0x0E,
    SELF_TEST_Z = 0x0F,
    SELF_TEST_A = 0x10,
    XG_OFFS_USRH = 0x13, // gyro user offsets, int16 big-endian, LSB at +-1000 dps
    XG_OFFS_USRL = 0x14,
    YG_OFFS_USRH = 0x15,
    YG_OFFS_USRL = 0x16,
    ZG_OFFS_USRH = 0x17,
    ZG_OFFS_USRL = 0x18,
    SMPLRT_DIV = 0x19,
    CONFIG = 0x1A,
    GYRO_CONFIG = 0x1B,
    ACCEL_CONFIG = 0x1C,
    FIFO_EN = 0x23,
    INT_PIN_CFG = 0x37,
    INT_ENABLE = 0x38,
    INT_STATUS = 0x3A,
    ACCEL_XOUT_H = 0x3B,
    ACCEL_XOUT_L = 0x3C,
    ACCEL_YOUT_H = 0x3D,
    ACCEL_YOUT_L = 0x3E,
    ACCEL_ZOUT_H = 0x3F,
    ACCEL_ZOUT_L = 0x40,
    TEMP_OUT_H = 0x41,
    TEMP_OUT_L = 0x42,
    GYRO_XOUT_H = 0x43,
    GYRO_XOUT_L = 0x44,
    GYRO_YOUT_H = 0x45,
    GYRO_YOUT_L = 0x46,
    GYRO_ZOUT_H = 0x47,
    GYRO_ZOUT_L = 0x48,
    SIGNAL_PATH_RESET = 0x68,
    USER_CTRL = 0x6A,
    PWR_MGMT_1 = 0x6B,
    PWR_MGMT_2 = 0x6C,
    FIFO_COUNTH = 0x72,
    FIFO_COUNTL = 0x73,
    FIFO_R_W = 0x74,
    WHO_AM_I = 0x75,
    // The 6500 class (MPU-6500 register map rev 2.1 §4.30-4.32; also MPU-9250, ICM-20689): the
    // accelerometer offsets here instead of 0x06-0x0B, same format (+-16 g LSB, bit 0 kept).
    XA_OFFSET_H_6500 = 0x77,
    YA_OFFSET_H_6500 = 0x7A,
    ZA_OFFSET_H_6500 = 0x7D,
};

/// The register address as the byte sent on the bus.
constexpr std::uint8_t addr(Reg reg) {
    return static_cast<std::uint8_t>(reg);
}

/// The 14-byte sample block ACCEL_XOUT_H..GYRO_ZOUT_L, read as one burst.
inline constexpr std::uint8_t kSampleBlockBytes = 14;
static_assert(addr(Reg::GYRO_ZOUT_L) - addr(Reg::ACCEL_XOUT_H) + 1 == kSampleBlockBytes);

/// FIFO size of the MPU-6050 (PS §7.17); 6500-class dies have 512 bytes.
inline constexpr std::uint16_t kFifoSizeBytes = 1024;

inline constexpr std::uint8_t kPwrMgmt1ResetValue = 0x40;
inline constexpr std::uint8_t kWhoAmIResetValue = 0x68;

namespace self_test { // SELF_TEST_X/Y/Z: [7:5] xA_TEST[4:2], [4:0] xG_TEST; SELF_TEST_A: [5:0]
inline constexpr std::uint8_t XG_TEST_MASK = 0x1F;
inline constexpr unsigned A_TEST_HI_SHIFT = 5; // bits [7:5] of SELF_TEST_X/Y/Z = xA_TEST[4:2]
} // namespace self_test

namespace config {
inline constexpr std::uint8_t EXT_SYNC_SET_MASK = 0x38;
inline constexpr std::uint8_t DLPF_CFG_MASK = 0x07;
} // namespace config

namespace gyro_config {
inline constexpr std::uint8_t XG_ST = 0x80;
inline constexpr std::uint8_t YG_ST = 0x40;
inline constexpr std::uint8_t ZG_ST = 0x20;
inline constexpr std::uint8_t FS_SEL_MASK = 0x18;
inline constexpr unsigned FS_SEL_SHIFT = 3;
} // namespace gyro_config

namespace accel_config {
inline constexpr std::uint8_t XA_ST = 0x80;
inline constexpr std::uint8_t YA_ST = 0x40;
inline constexpr std::uint8_t ZA_ST = 0x20;
inline constexpr std::uint8_t AFS_SEL_MASK = 0x18;
inline constexpr unsigned AFS_SEL_SHIFT = 3;
} // namespace accel_config

namespace fifo_en {
inline constexpr std::uint8_t TEMP_FIFO_EN = 0x80;
inline constexpr std::uint8_t XG_FIFO_EN = 0x40;
inline constexpr std::uint8_t YG_FIFO_EN = 0x20;
inline constexpr std::uint8_t ZG_FIFO_EN = 0x10;
inline constexpr std::uint8_t ACCEL_FIFO_EN = 0x08;
inline constexpr std::uint8_t SLV2_FIFO_EN = 0x04;
inline constexpr std::uint8_t SLV1_FIFO_EN = 0x02;
inline constexpr std::uint8_t SLV0_FIFO_EN = 0x01;
} // namespace fifo_en

namespace int_pin_cfg {
inline constexpr std::uint8_t INT_LEVEL = 0x80;    // 1 = active low
inline constexpr std::uint8_t INT_OPEN = 0x40;     // 1 = open drain
inline constexpr std::uint8_t LATCH_INT_EN = 0x20; // 1 = held until cleared, else 50 us pulse
inline constexpr std::uint8_t INT_RD_CLEAR = 0x10; // 1 = any read clears
inline constexpr std::uint8_t FSYNC_INT_LEVEL = 0x08;
inline constexpr std::uint8_t FSYNC_INT_EN = 0x04;
inline constexpr std::uint8_t I2C_BYPASS_EN = 0x02;
} // namespace int_pin_cfg

namespace int_enable { // INT_STATUS has the same layout (..._INT instead of ..._EN)
inline constexpr std::uint8_t MOT_EN = 0x40;
inline constexpr std::uint8_t FIFO_OFLOW_EN = 0x10;
inline constexpr std::uint8_t I2C_MST_INT_EN = 0x08;
inline constexpr std::uint8_t DATA_RDY_EN = 0x01;
} // namespace int_enable

namespace int_status {
inline constexpr std::uint8_t MOT_INT = 0x40;
inline constexpr std::uint8_t FIFO_OFLOW_INT = 0x10;
inline constexpr std::uint8_t I2C_MST_INT = 0x08;
inline constexpr std::uint8_t DATA_RDY_INT = 0x01;
} // namespace int_status

namespace signal_path_reset {
inline constexpr std::uint8_t GYRO_RESET = 0x04;
inline constexpr std::uint8_t ACCEL_RESET = 0x02;
inline constexpr std::uint8_t TEMP_RESET = 0x01;
} // namespace signal_path_reset

namespace user_ctrl {
inline constexpr std::uint8_t FIFO_EN = 0x40;
inline constexpr std::uint8_t I2C_MST_EN = 0x20;
inline constexpr std::uint8_t I2C_IF_DIS = 0x10;
inline constexpr std::uint8_t FIFO_RESET = 0x04;
inline constexpr std::uint8_t I2C_MST_RESET = 0x02;
inline constexpr std::uint8_t SIG_COND_RESET = 0x01;
} // namespace user_ctrl

namespace pwr_mgmt_1 {
inline constexpr std::uint8_t DEVICE_RESET = 0x80;
inline constexpr std::uint8_t SLEEP = 0x40;
inline constexpr std::uint8_t CYCLE = 0x20;
inline constexpr std::uint8_t TEMP_DIS = 0x08;
inline constexpr std::uint8_t CLKSEL_MASK = 0x07;
inline constexpr std::uint8_t CLKSEL_INTERNAL_8MHZ = 0x00;
inline constexpr std::uint8_t CLKSEL_PLL_XGYRO = 0x01;
inline constexpr std::uint8_t CLKSEL_PLL_YGYRO = 0x02;
inline constexpr std::uint8_t CLKSEL_PLL_ZGYRO = 0x03;
inline constexpr std::uint8_t CLKSEL_STOP = 0x07;
} // namespace pwr_mgmt_1

namespace pwr_mgmt_2 {
inline constexpr std::uint8_t LP_WAKE_CTRL_MASK = 0xC0;
inline constexpr std::uint8_t STBY_XA = 0x20;
inline constexpr std::uint8_t STBY_YA = 0x10;
inline constexpr std::uint8_t STBY_ZA = 0x08;
inline constexpr std::uint8_t STBY_XG = 0x04;
inline constexpr std::uint8_t STBY_YG = 0x02;
inline constexpr std::uint8_t STBY_ZG = 0x01;
} // namespace pwr_mgmt_2

/// Reset value of a register (RM §3: 0x00 except PWR_MGMT_1 and WHO_AM_I).
constexpr std::uint8_t reset_value(std::uint8_t reg) {
    if (reg == addr(Reg::PWR_MGMT_1)) {
        return kPwrMgmt1ResetValue;
    }
    if (reg == addr(Reg::WHO_AM_I)) {
        return kWhoAmIResetValue;
    }
    return 0x00;
}

} // namespace mpu6050
