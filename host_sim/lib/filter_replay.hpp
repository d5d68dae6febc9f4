#pragma once
// Runs a filter over a sample file (tests/data/broad, mpu6050_real format): raw registers ->
// SI through drivers/mpu6050/convert.hpp at the header's full scales, dt = 1 / sample_rate_hz,
// one estimate per input row. The reusable part of `imu-sim replay` and `imu-sim eval --filter`.
#include <array>
#include <string>
#include <vector>

#include "host_sim/lib/estimate_csv.hpp"
#include "host_sim/lib/filter_registry.hpp"
#include "host_sim/lib/sample_csv.hpp"

namespace imu_sim {

struct ReplayResult {
    std::vector<EstimateRow> rows; ///< one per input row (rejected rows repeat the last estimate)
    std::uint32_t rejected = 0;
    /// The filter's gyro bias estimate after each row, rad/s (one per row, as `rows`).
    std::vector<std::array<double, 3>> bias_rad_s;
    std::array<double, 3> final_bias_rad_s{};
    std::string error; ///< non-empty on failure
};

/// Replays every row in order. `options.gyro_range_dps` 0 means: use the file's gyro_fs_dps.
ReplayResult replay_samples(const SampleFile& file, FilterOptions options);

} // namespace imu_sim
