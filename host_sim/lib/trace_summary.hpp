#pragma once
// Summary of a register trace for `imu-sim check`: transactions per device and operation, the
// errors recorded, the time span, and the samples it carries.
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "hal/host/trace_record.hpp"

namespace imu_sim {

struct DeviceCounts {
    std::size_t writes = 0, write_reads = 0, reads = 0;
    std::size_t errors = 0; ///< records with a non-ok status
};

struct TraceSummary {
    std::size_t transactions = 0;
    std::size_t recoveries = 0;
    std::map<std::uint8_t, DeviceCounts> devices; ///< by 7-bit address (malformed excluded)
    std::map<std::string, std::size_t> errors;    ///< by status name (addr_nack, ..., malformed)
    std::vector<long> malformed_lines;
    std::uint64_t first_us = 0, last_us = 0;
    std::size_t sample_bursts = 0; ///< successful 14-byte reads from ACCEL_XOUT_H (0x3B)
    std::size_t fifo_packets = 0;  ///< whole 14-byte packets read from FIFO_R_W (0x74)
};

TraceSummary summarize(const hal::host::Trace& trace);

/// Human-readable report (several lines, each ending in '\n').
std::string format_summary(const TraceSummary& s, const hal::host::Trace& trace,
                           const std::string& name);

} // namespace imu_sim
