#pragma once
// `imu-sim gen --scenario six-position --duration D --seed SEED --sensor-seed SENSOR` in memory:
// its rows, its sensor model (the true errors) and the model's mean gyro bias over the run. For
// the calibration tests of the host solvers and of the board's workflow.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "host_sim/lib/generate.hpp"

namespace calibration_test {

struct Generated {
    imu_sim::SampleFile file;
    imu_sim::SensorModel model;
    double mean_gyro_bias_dps[3] = {0, 0, 0};
};

inline Generated generate_six_position(double duration_s, std::uint64_t seed,
                                       std::uint64_t sensor_seed) {
    imu_sim::ScenarioOptions o;
    o.name = "six-position";
    o.duration_s = duration_s;
    o.seed = seed;
    o.rest_s = 10.0;
    imu_sim::SensorModelConfig sensor;
    sensor.seed = sensor_seed;
    std::string error;
    auto g = imu_sim::Generator::create(o, sensor, error);
    EXPECT_TRUE(g) << error;
    imu_sim::SampleFile file = g->header();
    imu_sim::SampleRow row{};
    double bias[3] = {0, 0, 0};
    while (g->next(row)) {
        file.rows.push_back(row);
        const auto b = g->gyro_bias_rad_s() * (180.0 / 3.14159265358979323846);
        bias[0] += b.x;
        bias[1] += b.y;
        bias[2] += b.z;
    }
    Generated out{file, g->model()};
    for (int i = 0; i < 3; ++i) {
        out.mean_gyro_bias_dps[i] = bias[i] / static_cast<double>(file.rows.size());
    }
    return out;
}

} // namespace calibration_test
