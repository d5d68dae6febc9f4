#pragma once
// Input of `imu-sim replay` and `imu-sim qemu`: a register trace (docs/trace-format.md), or a
// sample CSV of the ../shared/data format, which is imported into the trace the driver would
// produce reading it (host_sim/lib/import_csv.hpp).
#include <optional>
#include <string>

#include "hal/host/trace_record.hpp"

namespace imu_sim {

struct ReplayInput {
    std::optional<hal::host::Trace> trace;
    bool from_csv = false;
    std::string error; ///< `file:line: what` on failure
};

/// A file whose first line is `imu-trace N` is a trace; anything else is read as a sample CSV.
ReplayInput load_replay_input(const std::string& path);

} // namespace imu_sim
