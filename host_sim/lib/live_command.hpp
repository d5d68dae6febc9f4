#pragma once
// The command line of `imu-sim live` (host_sim/cmd_live.cpp registers it): options, the outputs
// (estimate CSV as `imu-sim decode` writes it, the --record trace, --uart-out), the summary and
// the exit status. The bus and the time come from a LiveDevice, so the tests run the whole
// command over the register model; the real one opens /dev/i2c-N (hal/linux/kernel_io.hpp).
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hal/linux/i2c_dev.hpp"
#include "host_sim/lib/live.hpp"

namespace imu_sim {

struct LiveDevice {
    /// Opens the bus at `path` with a per-transfer timeout; nullptr and `error` (naming the
    /// path and the reason) when it cannot.
    std::function<std::unique_ptr<hal::linux_os::I2cDevIo>(
        const std::string& path, std::uint32_t timeout_ms, std::string& error)>
        open;
    LiveTime* time = nullptr;
};

/// The real device: i2c-dev through hal::linux_os::KernelIo, the monotonic clock.
LiveDevice kernel_device();

/// `imu-sim live ARGS...`: the exit status (0 done, 1 failed, 2 usage).
int live_command(const std::vector<std::string>& args, const LiveDevice& device);

} // namespace imu_sim
