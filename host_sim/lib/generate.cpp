#include "host_sim/lib/generate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace imu_sim {

GenerateResult generate(const ScenarioOptions& scenario, const SensorModelConfig& sensor) {
    GenerateResult result;
    if (!(scenario.duration_s > 0.0) || scenario.duration_s > 24.0 * 3600.0) {
        result.error = "--duration must be in (0, 86400] seconds";
        return result;
    }
    if (!(sensor.sample_rate_hz >= 1.0 && sensor.sample_rate_hz <= 8000.0)) {
        result.error = "--rate must be in [1, 8000] Hz (the MPU-6050's output rates)";
        return result;
    }
    std::string error;
    const auto motion = make_motion(scenario, error);
    if (!motion) {
        result.error = error;
        return result;
    }
    SensorModel model(sensor, scenario.seed ^ 0x9E3779B97F4A7C15ULL);

    SampleFile& file = result.file;
    file.sample_rate_hz = sensor.sample_rate_hz;
    file.accel_fs_g = sensor.accel_fs_g;
    file.gyro_fs_dps = sensor.gyro_fs_dps;
    char text[256];
    std::snprintf(text, sizeof text, "%.17g", sensor.sample_rate_hz);
    file.header = {
        {"source", "imu-sim gen (synthetic; MPU-6050 sensor model of docs/simulation.md)"},
        {"scenario", scenario.name},
        {"seed", std::to_string(scenario.seed)},
        {"sample_rate_hz", text},
        {"accel_fs_g", std::to_string(sensor.accel_fs_g)},
        {"gyro_fs_dps", std::to_string(sensor.gyro_fs_dps)},
        {"sensor_model", sensor.ideal ? "ideal (quantisation and saturation only)" : "realistic"},
        {"frames", "truth quaternion sensor-to-earth, ENU, scalar first; accel +1 g on the axis "
                   "pointing up at rest"},
        {"license", "generated data, no licence restrictions"},
    };
    const auto count =
        static_cast<std::size_t>(std::floor(scenario.duration_s * sensor.sample_rate_hz)) + 1;
    file.rows.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
        const double t = static_cast<double>(i) / sensor.sample_rate_hz;
        const MotionState state = motion->at(t);
        const RawSample raw = model.sample(state, t);
        const fusion::Quaternion<double> q = state.q.w < 0.0 ? -state.q : state.q;
        // The read time carries jitter; it never goes backwards.
        double t_read = t + model.jitter_s();
        if (!file.rows.empty() && t_read <= file.rows.back().t_s) {
            t_read = file.rows.back().t_s + 1e-6;
        }
        t_read = std::max(t_read, 0.0);
        file.rows.push_back(SampleRow{t_read, raw.ax, raw.ay, raw.az, raw.temp, raw.gx, raw.gy,
                                      raw.gz, q.w, q.x, q.y, q.z, t >= scenario.rest_s});
    }
    return result;
}

} // namespace imu_sim
