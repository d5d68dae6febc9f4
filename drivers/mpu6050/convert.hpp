#pragma once
// Pure raw -> SI conversions for the MPU-6050 family. Every function is constexpr and total over
// the whole int16 range (no saturation is needed: |raw| <= 32768 stays finite in float).
// Sources: PS-MPU-6000A-00 rev 3.4 §6.1 (gyro sensitivity 131 / 65.5 / 32.8 / 16.4 LSB/(deg/s)),
// §6.2 (accel sensitivity 16384 / 8192 / 4096 / 2048 LSB/g), RM-MPU-6000A-00 rev 4.2 §4.18
// (temperature = TEMP_OUT / 340 + 36.53 degC); MPU-6500 register map rev 2.1 §4.23
// (temperature = TEMP_OUT / 333.87 + 21 degC, RoomTemp_Offset 0 at 21 degC).
#include <cstdint>

#include "hal/result.hpp"

namespace mpu6050 {

/// Gyro full-scale range; the enumerator value is GYRO_CONFIG.FS_SEL.
enum class GyroRange : std::uint8_t { Dps250 = 0, Dps500 = 1, Dps1000 = 2, Dps2000 = 3 };
/// Accelerometer full-scale range; the enumerator value is ACCEL_CONFIG.AFS_SEL.
enum class AccelRange : std::uint8_t { G2 = 0, G4 = 1, G8 = 2, G16 = 3 };

/// Why a number is not a valid full-scale range.
enum class RangeError : std::uint8_t { NotAFullScaleValue };

inline constexpr float PI_F = 3.14159265358979323846f;

/// LSB per deg/s by FS_SEL (PS §6.1 table, exactly as printed) and LSB per g by AFS_SEL (§6.2).
inline constexpr float GYRO_LSB_PER_DPS[4] = {131.0f, 65.5f, 32.8f, 16.4f};
inline constexpr float ACCEL_LSB_PER_G[4] = {16384.0f, 8192.0f, 4096.0f, 2048.0f};

/// LSB per deg/s at a gyro range.
constexpr float gyro_lsb_per_dps(GyroRange range) {
    return GYRO_LSB_PER_DPS[static_cast<std::uint8_t>(range) & 3u];
}
/// LSB per g at an accel range.
constexpr float accel_lsb_per_g(AccelRange range) {
    return ACCEL_LSB_PER_G[static_cast<std::uint8_t>(range) & 3u];
}

/// Nominal full scale in deg/s (250, 500, 1000, 2000).
constexpr int gyro_full_scale_dps(GyroRange range) {
    return 250 << static_cast<int>(range);
}
/// Nominal full scale in g (2, 4, 8, 16).
constexpr int accel_full_scale_g(AccelRange range) {
    return 2 << static_cast<int>(range);
}

/// The range whose full scale is `dps` (250/500/1000/2000), or an error.
constexpr hal::Result<GyroRange, RangeError> gyro_range_from_dps(int dps) {
    for (std::uint8_t fs = 0; fs < 4; ++fs) {
        if (gyro_full_scale_dps(static_cast<GyroRange>(fs)) == dps) {
            return static_cast<GyroRange>(fs);
        }
    }
    return hal::Err{RangeError::NotAFullScaleValue};
}
/// The range whose full scale is `g` (2/4/8/16), or an error.
constexpr hal::Result<AccelRange, RangeError> accel_range_from_g(int g) {
    for (std::uint8_t fs = 0; fs < 4; ++fs) {
        if (accel_full_scale_g(static_cast<AccelRange>(fs)) == g) {
            return static_cast<AccelRange>(fs);
        }
    }
    return hal::Err{RangeError::NotAFullScaleValue};
}

/// Angular rate in deg/s from a raw GYRO_xOUT value.
constexpr float gyro_dps(std::int16_t raw, GyroRange range) {
    return static_cast<float>(raw) / gyro_lsb_per_dps(range);
}
/// Angular rate in rad/s from a raw GYRO_xOUT value (deg/s * pi / 180).
constexpr float gyro_rad_s(std::int16_t raw, GyroRange range) {
    return gyro_dps(raw, range) * (PI_F / 180.0f);
}
/// Specific force in g from a raw ACCEL_xOUT value.
constexpr float accel_g(std::int16_t raw, AccelRange range) {
    return static_cast<float>(raw) / accel_lsb_per_g(range);
}
/// Die temperature in degC, MPU-6000/6050 formula (RM §4.18).
constexpr float temperature_c_mpu6050(std::int16_t raw) {
    return static_cast<float>(raw) / 340.0f + 36.53f;
}
/// Die temperature in degC, MPU-6500-class formula (MPU-6500 RM §4.23).
constexpr float temperature_c_mpu6500(std::int16_t raw) {
    return static_cast<float>(raw) / 333.87f + 21.0f;
}

} // namespace mpu6050
