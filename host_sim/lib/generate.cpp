#include "host_sim/lib/generate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace imu_sim {

std::optional<Generator> Generator::create(const ScenarioOptions& scenario,
                                           const SensorModelConfig& sensor, std::string& error) {
    if (!(scenario.duration_s > 0.0) || scenario.duration_s > 24.0 * 3600.0) {
        error = "--duration must be in (0, 86400] seconds";
        return std::nullopt;
    }
    if (!(sensor.sample_rate_hz >= 1.0 && sensor.sample_rate_hz <= 8000.0)) {
        error = "--rate must be in [1, 8000] Hz (the MPU-6050's output rates)";
        return std::nullopt;
    }
    auto motion = make_motion(scenario, error);
    if (!motion) {
        return std::nullopt;
    }
    return Generator{scenario, sensor, std::move(motion)};
}

Generator::Generator(const ScenarioOptions& scenario, const SensorModelConfig& sensor,
                     std::unique_ptr<Motion> motion)
    : scenario_{scenario}, rate_hz_{sensor.sample_rate_hz}, motion_{std::move(motion)},
      model_{sensor, sensor.seed.value_or(scenario.seed) ^ 0x9E3779B97F4A7C15ULL} {
    header_.sample_rate_hz = sensor.sample_rate_hz;
    header_.accel_fs_g = sensor.accel_fs_g;
    header_.gyro_fs_dps = sensor.gyro_fs_dps;
    char text[256];
    std::snprintf(text, sizeof text, "%.17g", sensor.sample_rate_hz);
    header_.header = {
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
    if (sensor.seed) {
        header_.header.insert(header_.header.begin() + 3,
                              {"sensor_seed", std::to_string(*sensor.seed)});
    }
    count_ = static_cast<std::size_t>(std::floor(scenario.duration_s * sensor.sample_rate_hz)) + 1;
}

bool Generator::next(SampleRow& row) {
    if (index_ >= count_) {
        return false;
    }
    const double t = static_cast<double>(index_) / rate_hz_;
    ++index_;
    const MotionState state = motion_->at(t);
    const RawSample raw = model_.sample(state, t);
    const fusion::Quaternion<double> q = state.q.w < 0.0 ? -state.q : state.q;
    // The read time carries jitter; it never goes backwards.
    double t_read = std::max(t + model_.jitter_s(), 0.0);
    if (last_t_read_ >= 0.0 && t_read <= last_t_read_) {
        t_read = last_t_read_ + 1e-6;
    }
    last_t_read_ = t_read;
    row = SampleRow{t_read,
                    raw.ax,
                    raw.ay,
                    raw.az,
                    raw.temp,
                    raw.gx,
                    raw.gy,
                    raw.gz,
                    q.w,
                    q.x,
                    q.y,
                    q.z,
                    t >= scenario_.rest_s};
    return true;
}

GenerateResult generate(const ScenarioOptions& scenario, const SensorModelConfig& sensor) {
    GenerateResult result;
    auto generator = Generator::create(scenario, sensor, result.error);
    if (!generator) {
        return result;
    }
    result.file = generator->header();
    result.file.rows.reserve(generator->count());
    SampleRow row{};
    while (generator->next(row)) {
        result.file.rows.push_back(row);
    }
    return result;
}

} // namespace imu_sim
