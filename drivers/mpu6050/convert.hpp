#pragma once
// Raw register values -> physical units for the MPU-6050 family, from one sensitivity table:
// in float (rad/s, g, degC) and in fixed point Q7.24 (fusion::fixed::Q24; integer multiplies
// only, so a core without an FPU converts without soft-float). Every function is constexpr and
// total over the whole int16 range (|raw| <= 32768 stays finite in float and within Q7.24).
// Sources: PS-MPU-6000A-00 rev 3.4 §6.1 (gyro sensitivity 131 / 65.5 / 32.8 / 16.4 LSB/(deg/s)),
// §6.2 (accel sensitivity 16384 / 8192 / 4096 / 2048 LSB/g), RM-MPU-6000A-00 rev 4.2 §4.18
// (temperature = TEMP_OUT / 340 + 36.53 degC); MPU-6500 register map rev 2.1 §4.23
// (temperature = TEMP_OUT / 333.87 + 21 degC, RoomTemp_Offset 0 at 21 degC).
#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>

#include "fusion/fixed/q.hpp"
#include "fusion/scalar.hpp"
#include "hal/result.hpp"

namespace mpu6050 {

/// Gyro full-scale range; the enumerator value is GYRO_CONFIG.FS_SEL.
enum class GyroRange : std::uint8_t { Dps250 = 0, Dps500 = 1, Dps1000 = 2, Dps2000 = 3 };
/// Accelerometer full-scale range; the enumerator value is ACCEL_CONFIG.AFS_SEL.
enum class AccelRange : std::uint8_t { G2 = 0, G4 = 1, G8 = 2, G16 = 3 };

/// Why a number is not a valid full-scale range.
enum class RangeError : std::uint8_t { NotAFullScaleValue };

/// The sensitivity table: LSB per deg/s by FS_SEL (PS §6.1 table, exactly as printed) and LSB
/// per g by AFS_SEL (§6.2). Every conversion below is derived from it.
inline constexpr double kGyroLsbPerDps[4] = {131.0, 65.5, 32.8, 16.4};
inline constexpr double kAccelLsbPerG[4] = {16384.0, 8192.0, 4096.0, 2048.0};

namespace detail {
/// The table rounded to float at compile time (no double arithmetic at run time).
template <std::size_t... I>
constexpr std::array<float, 4> to_float(const double (&t)[4], std::index_sequence<I...>) {
    return {static_cast<float>(t[I])...};
}
inline constexpr std::array<float, 4> kGyroLsbPerDpsFloat =
    to_float(kGyroLsbPerDps, std::make_index_sequence<4>{});
inline constexpr std::array<float, 4> kAccelLsbPerGFloat =
    to_float(kAccelLsbPerG, std::make_index_sequence<4>{});
} // namespace detail

/// LSB per deg/s at a gyro range (the table's value, rounded to float).
constexpr float gyro_lsb_per_dps(GyroRange range) {
    return detail::kGyroLsbPerDpsFloat[static_cast<std::uint8_t>(range) & 3U];
}
/// LSB per g at an accel range.
constexpr float accel_lsb_per_g(AccelRange range) {
    return detail::kAccelLsbPerGFloat[static_cast<std::uint8_t>(range) & 3U];
}

/// Raw value -> Q7.24 by one 32 x 32 -> 64-bit multiply and a rounding shift:
/// q24 = (raw * mul + 2^15) >> 16 with mul = round(2^40 * units per LSB), made at compile time.
struct Q24Scale {
    std::int64_t mul;
    static constexpr Q24Scale of(double units_per_lsb) {
        // units_per_lsb > 0: +0.5 and truncation round to nearest (std::llround is not
        // constexpr).
        // NOLINTNEXTLINE(bugprone-incorrect-roundings)
        return Q24Scale{static_cast<std::int64_t>(units_per_lsb * 1099511627776.0 + 0.5)};
    }
    [[nodiscard]] constexpr fusion::fixed::Q24 apply(std::int16_t raw) const {
        const std::int64_t p = static_cast<std::int64_t>(raw) * mul;
        return fusion::fixed::Q24::from_raw(
            static_cast<std::int32_t>((p + (std::int64_t{1} << 15)) >> 16));
    }
};
inline constexpr double kRadPerDeg = fusion::pi_v<double> / 180.0;
inline constexpr Q24Scale kGyroQ24[4] = {
    Q24Scale::of(kRadPerDeg / kGyroLsbPerDps[0]), Q24Scale::of(kRadPerDeg / kGyroLsbPerDps[1]),
    Q24Scale::of(kRadPerDeg / kGyroLsbPerDps[2]), Q24Scale::of(kRadPerDeg / kGyroLsbPerDps[3])};
inline constexpr Q24Scale kAccelQ24[4] = {
    Q24Scale::of(1.0 / kAccelLsbPerG[0]), Q24Scale::of(1.0 / kAccelLsbPerG[1]),
    Q24Scale::of(1.0 / kAccelLsbPerG[2]), Q24Scale::of(1.0 / kAccelLsbPerG[3])};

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
    return gyro_dps(raw, range) * (fusion::pi_v<float> / 180.0f);
}
/// Specific force in g from a raw ACCEL_xOUT value.
constexpr float accel_g(std::int16_t raw, AccelRange range) {
    return static_cast<float>(raw) / accel_lsb_per_g(range);
}
/// Angular rate in rad/s, Q7.24.
constexpr fusion::fixed::Q24 gyro_rad_s_q24(std::int16_t raw, GyroRange range) {
    return kGyroQ24[static_cast<std::uint8_t>(range) & 3U].apply(raw);
}
/// Specific force in g, Q7.24.
constexpr fusion::fixed::Q24 accel_g_q24(std::int16_t raw, AccelRange range) {
    return kAccelQ24[static_cast<std::uint8_t>(range) & 3U].apply(raw);
}
/// Die temperature in degC, MPU-6000/6050 formula (RM §4.18).
constexpr float temperature_c_mpu6050(std::int16_t raw) {
    return static_cast<float>(raw) / 340.0f + 36.53f;
}
/// Die temperature in degC, MPU-6500-class formula (MPU-6500 RM §4.23).
constexpr float temperature_c_mpu6500(std::int16_t raw) {
    return static_cast<float>(raw) / 333.87f + 21.0f;
}

/// Die temperature in hundredths of a degree Celsius, rounded, in integers (no float on a core
/// without an FPU): raw * 100 / 340 + 3653 (MPU-6050), raw * 10000 / 33387 + 2100 (MPU-6500).
/// The quotient is taken of the magnitude (half away from zero), an unsigned division: the
/// ARMv6-M images then need no signed-division routine.
constexpr std::int16_t temperature_cdeg(std::int16_t raw, bool mpu6500) {
    const std::uint32_t magnitude =
        static_cast<std::uint32_t>(raw < 0 ? -static_cast<std::int32_t>(raw) : raw);
    const std::uint32_t num = mpu6500 ? 10000U * magnitude : 100U * magnitude;
    const std::uint32_t den = mpu6500 ? 33387U : 340U;
    const auto q = static_cast<std::int32_t>((num + den / 2U) / den);
    return static_cast<std::int16_t>((raw < 0 ? -q : q) + (mpu6500 ? 2100 : 3653));
}

} // namespace mpu6050
