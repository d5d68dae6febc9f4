#include "host_sim/lib/trace_summary.hpp"

#include <cinttypes>
#include <cstdio>

namespace imu_sim {

using hal::host::TraceOp;
using hal::host::TraceStatus;

TraceSummary summarize(const hal::host::Trace& trace) {
    TraceSummary s;
    for (const auto& r : trace.records) {
        if (s.transactions == 0 && s.recoveries == 0) {
            s.first_us = r.t_us;
        }
        s.last_us = r.t_us;
        if (r.op == TraceOp::Recover) {
            ++s.recoveries;
            if (!r.status.is_ok()) {
                ++s.errors[hal::host::to_string(r.status)];
            }
            continue;
        }
        ++s.transactions;
        if (r.status.kind == TraceStatus::Kind::Malformed) {
            ++s.errors["malformed"];
            s.malformed_lines.push_back(r.line);
            continue;
        }
        DeviceCounts& d = s.devices[r.address];
        (r.op == TraceOp::Write       ? d.writes
         : r.op == TraceOp::WriteRead ? d.write_reads
                                      : d.reads)++;
        if (!r.status.is_ok()) {
            ++d.errors;
            ++s.errors[hal::host::to_string(r.status)];
            continue;
        }
        if (r.op == TraceOp::WriteRead && r.tx.size() == 1) {
            if (r.tx[0] == 0x3B && r.rx.size() == 14) {
                ++s.sample_bursts;
            } else if (r.tx[0] == 0x74 && r.rx.size() % 14 == 0) {
                s.fifo_packets += r.rx.size() / 14;
            }
        }
    }
    return s;
}

namespace {
std::string seconds(std::uint64_t us) {
    char b[40];
    std::snprintf(b, sizeof b, "%" PRIu64 ".%06" PRIu64, us / 1'000'000u, us % 1'000'000u);
    return b;
}
} // namespace

std::string format_summary(const TraceSummary& s, const hal::host::Trace& trace,
                           const std::string& name) {
    std::string out = "trace: " + name + " (imu-trace " + std::to_string(trace.version) + ")\n";
    for (const auto& [k, v] : trace.metadata) {
        out.append("  ").append(k).append(": ").append(v).append("\n");
    }
    out += "transactions: " + std::to_string(s.transactions) +
           ", recoveries: " + std::to_string(s.recoveries) + "\n";
    out += "time span: " + seconds(s.first_us) + " .. " + seconds(s.last_us) + " s (" +
           seconds(s.last_us - s.first_us) + " s)\n";
    out += "by device:\n";
    for (const auto& [addr, d] : s.devices) {
        char line[160];
        std::snprintf(line, sizeof line, "  0x%02X  w %zu  wr %zu  r %zu  errors %zu\n",
                      static_cast<unsigned>(addr), d.writes, d.write_reads, d.reads, d.errors);
        out += line;
    }
    out += "errors recorded:";
    if (s.errors.empty()) {
        out += " none";
    }
    bool first = true;
    for (const auto& [k, n] : s.errors) {
        out += std::string(first ? " " : ", ") + k + " " + std::to_string(n);
        first = false;
    }
    out += "\n";
    if (!s.malformed_lines.empty()) {
        out += "malformed transactions at lines:";
        for (const long l : s.malformed_lines) {
            out += " " + std::to_string(l);
        }
        out += "\n";
    }
    out += "samples: " + std::to_string(s.sample_bursts) +
           " sample-block reads (0x3B, 14 bytes), " + std::to_string(s.fifo_packets) +
           " FIFO packets\n";
    return out;
}

} // namespace imu_sim
