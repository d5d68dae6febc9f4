#include "hal/host/trace_record.hpp"

#include <cinttypes>
#include <cstdio>

namespace hal::host {

const char* to_string(TraceOp op) {
    switch (op) {
    case TraceOp::Write: return "w";
    case TraceOp::WriteRead: return "wr";
    case TraceOp::Read: return "r";
    case TraceOp::Recover: return "recover";
    }
    return "?";
}

std::string to_string(const TraceStatus& status) {
    switch (status.kind) {
    case TraceStatus::Kind::Ok: return "ok";
    case TraceStatus::Kind::Malformed: return "malformed";
    case TraceStatus::Kind::Error: return hal::to_string(status.error);
    }
    return "?";
}

std::string hex_bytes(const std::vector<std::uint8_t>& bytes) {
    if (bytes.empty()) {
        return "-";
    }
    static constexpr char DIGITS[] = "0123456789ABCDEF";
    std::string out;
    out.reserve(bytes.size() * 2);
    for (const std::uint8_t b : bytes) {
        out.push_back(DIGITS[b >> 4]);
        out.push_back(DIGITS[b & 0x0F]);
    }
    return out;
}

std::string format_record(const TraceRecord& record, bool with_time) {
    std::string line;
    if (with_time) {
        char t[32];
        std::snprintf(t, sizeof t, "%" PRIu64 ".%06" PRIu64 " ", record.t_us / 1'000'000u,
                      record.t_us % 1'000'000u);
        line += t;
    }
    if (record.op == TraceOp::Recover) {
        line += "-";
    } else {
        char a[8];
        std::snprintf(a, sizeof a, "0x%02X", static_cast<unsigned>(record.address));
        line += a;
    }
    line += ' ';
    line += to_string(record.op);
    line += ' ';
    line += hex_bytes(record.tx);
    line += ' ';
    line += hex_bytes(record.rx);
    line += ' ';
    line += to_string(record.status);
    if (!record.comment.empty()) {
        line += " # ";
        line += record.comment;
    }
    return line;
}

} // namespace hal::host
