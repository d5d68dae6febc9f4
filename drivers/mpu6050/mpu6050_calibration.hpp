#pragma once
// Mpu6050::measure_still() and calibrate_gyro_bias(): the stillness check of calibration.hpp
// over `options.samples` reads, and the gyro bias at rest into the offset registers.
#include "drivers/mpu6050/mpu6050.hpp"

namespace mpu6050 {

template <class Bus, class Clock>
Result<StillWindow> Mpu6050<Bus, Clock>::measure_still(const CalibrationOptions& options,
                                                       Axes axes) {
    if (const Status s = service(); !s.ok()) {
        return hal::Err<Error>{s.error()};
    }
    if (options.samples < 2) {
        return fail(ErrorCode::InvalidConfig);
    }
    StillWindow w;
    for (std::uint16_t k = 0; k < options.samples; ++k) {
        clock_.delay_us(sample_period_us());
        const auto s = read_chip();
        if (!s.ok()) {
            return hal::Err<Error>{s.error()};
        }
        w.add(axes == Axes::Board ? config().remap.apply(s.value()) : s.value());
    }
    const StillWindow::Verdict v = w.check(options, config().gyro_range, config().accel_range);
    if (!v.still) {
        const Reg reg = v.reason == MotionReason::GyroSpread ? Reg::GYRO_XOUT_H : Reg::ACCEL_XOUT_H;
        return fail(ErrorCode::Moving, static_cast<std::uint8_t>(addr(reg) + 2 * v.axis),
                    static_cast<std::uint8_t>(v.reason));
    }
    return w;
}

template <class Bus, class Clock>
Result<GyroCalibration>
Mpu6050<Bus, Clock>::calibrate_gyro_bias(const CalibrationOptions& options) {
    const auto still = measure_still(options, Axes::Chip);
    if (!still.ok()) {
        return hal::Err<Error>{still.error()};
    }
    GyroCalibration c{};
    const std::int16_t(&old)[3] = gyro_offsets();
    for (unsigned i = 0; i < 3; ++i) {
        c.bias_rad_s[i] = still.value().gyro_mean(i, config().gyro_range);
        const std::int32_t v = old[i] + still.value().offset_units(i, config().gyro_range);
        c.offsets[i] =
            static_cast<std::int16_t>(v > INT16_MAX ? INT16_MAX : (v < INT16_MIN ? INT16_MIN : v));
    }
    if (const Status s = set_gyro_offsets(c.offsets); !s.ok()) {
        return hal::Err<Error>{s.error()};
    }
    return c;
}

} // namespace mpu6050
