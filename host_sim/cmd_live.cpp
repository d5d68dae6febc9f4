// imu-sim live: the firmware application on a Linux board's I2C bus (host_sim/lib/live.hpp),
// writing what `imu-sim decode` writes for a board's output, and with --record a trace that
// `imu-sim replay` turns into the same rows.
#include <string>
#include <vector>

#include "host_sim/lib/command.hpp"
#include "host_sim/lib/live_command.hpp"

namespace {

int run(const std::vector<std::string>& args) {
    return imu_sim::live_command(args, imu_sim::kernel_device());
}

const bool registered = imu_sim::register_command(
    {"live", "run driver, filter and protocol on a Linux I2C bus (/dev/i2c-N), write estimates",
     &run});

} // namespace
