#pragma once
// Synthetic recordings for `imu-sim gen`: a motion scenario sampled through the MPU-6050 sensor
// model into sample rows (raw registers + the true orientation in the qw..qz columns). The
// Generator makes one row at a time, so a long recording streams to a file in constant memory;
// generate() collects them all (tests, and the register-trace output, which is built in memory).
#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include "host_sim/lib/motion.hpp"
#include "host_sim/lib/sample_csv.hpp"
#include "host_sim/lib/sensor_model.hpp"

namespace imu_sim {

class Generator {
  public:
    /// The scenario's generator, or nullopt with `error` (bad duration, rate or scenario name).
    static std::optional<Generator> create(const ScenarioOptions& scenario,
                                           const SensorModelConfig& sensor, std::string& error);

    /// The file's header, rates and ranges (no rows).
    [[nodiscard]] const SampleFile& header() const { return header_; }
    /// Rows in all: floor(duration * rate) + 1.
    [[nodiscard]] std::size_t count() const { return count_; }
    /// The next row; false after the last.
    bool next(SampleRow& row);
    /// The sensor model's true gyro bias at the row next() returned last, rad/s.
    [[nodiscard]] fusion::Vec3<double> gyro_bias_rad_s() const { return model_.gyro_bias_rad_s(); }

    /// The sensor model (its true errors, for the truth file).
    [[nodiscard]] const SensorModel& model() const { return model_; }

  private:
    Generator(const ScenarioOptions& scenario, const SensorModelConfig& sensor,
              std::unique_ptr<Motion> motion);

    ScenarioOptions scenario_;
    double rate_hz_;
    std::unique_ptr<Motion> motion_;
    SensorModel model_;
    SampleFile header_;
    std::size_t count_ = 0;
    std::size_t index_ = 0;
    double last_t_read_ = -1.0;
};

struct GenerateResult {
    SampleFile file;
    std::string error; ///< non-empty on failure
};

/// Every row of the scenario in memory.
GenerateResult generate(const ScenarioOptions& scenario, const SensorModelConfig& sensor);

} // namespace imu_sim
