// The board's calibration on the host (calibration_solve.hpp, Method::Board): the firmware's
// six-position session and gyro bias at rest (drivers/mpu6050/six_position.hpp,
// calibration.hpp) run on a capture's register values, and the `cal KEY VALUE` lines that give a
// board any calibration (firmware/app/command_parser.hpp).
#include <algorithm>
#include <string>

#include "drivers/mpu6050/calibration.hpp"
#include "drivers/mpu6050/six_position.hpp"
#include "fusion/fixed/q.hpp"
#include "host_sim/lib/calibration_math.hpp"
#include "host_sim/lib/calibration_solve.hpp"

namespace imu_sim::calibration {

Solution solve_board(const Capture& capture, const std::vector<Pose>& poses,
                     mpu6050::CalibrationQ24* board_values) {
    Solution s;
    const double rate = std::max(capture.sample_rate_hz, 2.0);
    // One second of samples per window, as the board's `cal six` and `cal` (200 at 200 Hz).
    const auto window = static_cast<std::uint16_t>(std::min(rate, 2000.0));
    mpu6050::SixPosition six{window};
    mpu6050::StillWindow still;
    const mpu6050::CalibrationOptions options;
    bool have_gyro = false;
    mpu6050::CalibrationQ24 values;
    for (const mpu6050::RawSample& r : capture.raw) {
        mpu6050::Sample sample{r, 0, capture.accel_range, capture.gyro_range, false};
        if (!six.done()) {
            (void)six.add(sample);
        }
        if (!have_gyro) {
            still.add(r);
            if (still.count() == options.samples) {
                if (still.check(options, capture.gyro_range, capture.accel_range).still) {
                    for (unsigned i = 0; i < 3; ++i) {
                        values.gyro_offset[i] = still.gyro_mean(i, capture.gyro_range).raw();
                    }
                    have_gyro = true;
                }
                still.clear();
            }
        }
    }
    constexpr double kQ24 = 16777216.0;
    constexpr double kDeg = 180.0 / 3.14159265358979323846;
    for (std::size_t i = 0; i < 3; ++i) {
        s.gyro_bias_dps[i] = values.gyro_offset[i] / kQ24 * kDeg;
    }
    if (!have_gyro) {
        s.gyro_note = "no still second for the gyro bias";
    }
    for (int f = 0; f < 6; ++f) {
        if ((six.captured() & (1U << static_cast<unsigned>(f))) == 0U) {
            s.missing.push_back(f);
        }
    }
    if (!s.missing.empty()) {
        s.error = missing_faces(s.missing);
        return s;
    }
    values = six.result(values);
    for (std::size_t i = 0; i < 3; ++i) {
        s.offset_g[i] = values.accel_offset[i] / kQ24;
        s.gain[i][i] = values.accel_gain[i][i] / kQ24;
        s.sensitivity[i][i] = 1.0 / s.gain[i][i];
    }
    s.residual_mg = residuals_mg(poses, s.gain, s.offset_g);
    s.gyro_note = "board method: gyro gain not measured (the identity)";
    if (board_values != nullptr) {
        *board_values = values;
    }
    s.ok = true;
    return s;
}

mpu6050::CalibrationQ24 Solution::to_board() const {
    constexpr double kRad = 3.14159265358979323846 / 180.0;
    const auto q24 = [](double v) { return fusion::fixed::Q24::from_double(v).raw(); };
    mpu6050::CalibrationQ24 c;
    for (std::size_t i = 0; i < 3; ++i) {
        c.accel_offset[i] = q24(offset_g[i]);
        c.gyro_offset[i] = q24(gyro_bias_dps[i] * kRad);
        for (std::size_t j = 0; j < 3; ++j) {
            c.accel_gain[i][j] = q24(gain[i][j]);
            c.gyro_gain[i][j] = q24(gyro_gain[i][j]);
        }
    }
    return c;
}

std::string board_commands(const mpu6050::CalibrationQ24& values) {
    std::string out;
    const auto line = [&out](const std::string& key, std::int32_t v) {
        out += "cal " + key + " " + std::to_string(v) + "\n";
    };
    for (std::size_t part = 0; part < 2; ++part) {
        const char p = part == 0 ? 'a' : 'g';
        const std::int32_t* offset = part == 0 ? values.accel_offset : values.gyro_offset;
        const auto& gain = part == 0 ? values.accel_gain : values.gyro_gain;
        for (std::size_t i = 0; i < 3; ++i) {
            line(std::string{p} + "o" + std::to_string(i), offset[i]);
        }
        for (std::size_t i = 0; i < 3; ++i) {
            for (std::size_t j = 0; j < 3; ++j) {
                line(std::string{p} + "g" + std::to_string(i) + std::to_string(j), gain[i][j]);
            }
        }
    }
    return out;
}

} // namespace imu_sim::calibration
