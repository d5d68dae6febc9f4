#pragma once
// Where `imu-sim gen` writes: a sample CSV when the path ends in .csv or .csv.gz, otherwise a
// register trace of the samples as the driver would read them.
#include <string>

#include "host_sim/lib/sample_csv.hpp"

namespace imu_sim {

bool write_generated(const std::string& path, const SampleFile& file, std::string& error);

} // namespace imu_sim
