#pragma once
// Synthetic recordings for `imu-sim gen`: a motion scenario sampled through the MPU-6050 sensor
// model into a sample file (raw registers + the true orientation in the qw..qz columns).
#include <string>

#include "host_sim/lib/motion.hpp"
#include "host_sim/lib/sample_csv.hpp"
#include "host_sim/lib/sensor_model.hpp"

namespace imu_sim {

struct GenerateResult {
    SampleFile file;
    std::string error; ///< non-empty on failure
};

GenerateResult generate(const ScenarioOptions& scenario, const SensorModelConfig& sensor);

} // namespace imu_sim
