#pragma once
// The calibration file of `imu-sim calibrate -o CAL.json` and `imu-sim replay --calibration`:
// a small JSON object in natural units, chip axes,
//   {"format": "imu-sim calibration", "version": 1, "method": "six-position",
//    "accel_offset_g": [x, y, z], "accel_scale": [x, y, z],
//    "accel_gain": [[...], [...], [...]], "gyro_offset_dps": [x, y, z],
//    "gyro_gain": [[...], [...], [...]]}
// corrected accel = accel_gain * (accel - accel_offset_g), corrected gyro = gyro_gain * (gyro -
// gyro_offset_dps) (drivers/mpu6050/sensor_calibration.hpp). accel_scale (the sensitivity's
// diagonal) is for the reader; gyro_gain is optional (the identity when absent).
#include <optional>
#include <string>

#include "drivers/mpu6050/sensor_calibration.hpp"
#include "host_sim/lib/calibration_solve.hpp"

namespace imu_sim::calibration {

/// The file's text for a solution.
std::string to_json(const Solution& solution, Method method);

/// Reads `path`; nullopt and `error` = `path:line: what was expected` on any fault.
std::optional<mpu6050::SensorCalibration> read_calibration_file(const std::string& path,
                                                                std::string& error);
/// The same from text (`name` prefixes messages).
std::optional<mpu6050::SensorCalibration>
parse_calibration(const std::string& text, const std::string& name, std::string& error);

} // namespace imu_sim::calibration
