#pragma once
// The host form of the firmware's replay: the application loop of firmware/app/application.hpp,
// the same template the emulated replay image runs, over the strict replay bus of hal/host with
// the trace's own times as the clock. The UART bytes it produces are what the emulated image
// sends for the same trace and filter, byte for byte (the ctest `e2e.qemu_matches_host_*`).
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "drivers/mpu6050/sensor_calibration.hpp"
#include "firmware/app/application.hpp"
#include "hal/host/trace_record.hpp"
#include "host_sim/lib/filter_replay.hpp"

namespace imu_sim {

struct AppReplayOptions {
    std::string filter = "robust"; ///< classic, robust, classic-fixed, robust-fixed
    std::optional<float> beta;     ///< float filters only
    protocol::OutputMode mode = protocol::OutputMode::Binary;
    bool sensor_values = false; ///< the sensor values with each sample (as `raw on`)
    /// Applied to every sample before the filter (drivers/mpu6050/sensor_calibration.hpp);
    /// none: the raw conversion, bit for bit the firmware's output.
    std::optional<mpu6050::SensorCalibration> calibration;
    /// Called now and then with (records replayed, records in the trace); may be empty.
    std::function<void(std::size_t, std::size_t)> progress;
};

struct AppReplayResult {
    std::string uart;              ///< every byte the application wrote
    std::vector<EstimateRow> rows; ///< the estimates decoded from those bytes
    app::AppCounters counters{};
    mpu6050::Health health{};
    std::size_t records = 0; ///< trace records replayed
    std::string error;       ///< non-empty: the replay failed (mismatch, bad trace, ...)
};

/// The application's filter of a name (classic, robust, classic-fixed, robust-fixed); nullopt
/// and `error` set for any other name. Shared with `imu-sim live`.
std::optional<app::FilterChoice> app_filter(const std::string& name, std::string& error);
/// True for the filters of the Q7.24 bank.
bool is_fixed(app::FilterChoice choice);

/// A byte sink collecting the application's UART output.
struct UartString {
    std::string bytes;
    void write(const std::uint8_t* data, std::size_t n) {
        bytes.append(reinterpret_cast<const char*>(data), n);
    }
};

/// Replays `trace` through the application. `name` prefixes messages (the trace's path).
AppReplayResult replay_through_app(const hal::host::Trace& trace, const std::string& name,
                                   const AppReplayOptions& options);

} // namespace imu_sim
