#pragma once
// In-memory model of a register trace (docs/trace-format.md): one record per bus transaction.
// The text parser and writer live in host_sim/lib/trace_format.hpp; the host buses (replay,
// recorder) work on these records.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hal/i2c.hpp"

namespace hal::host {

enum class TraceOp : std::uint8_t {
    Write,     ///< `w`:  S addr+W tx P
    WriteRead, ///< `wr`: S addr+W tx Sr addr+R rx P
    Read,      ///< `r`:  S addr+R rx P (bare read, met in imported captures)
    Recover,   ///< `recover`: bus recovery (no address)
};

/// Outcome of a recorded transaction: ok, one bus error, or `malformed` (an imported capture whose
/// events do not form a valid transaction; kept and reported, never dropped).
struct TraceStatus {
    enum class Kind : std::uint8_t { Ok, Error, Malformed } kind = Kind::Ok;
    I2cError error = I2cError::AddressNack; ///< valid when kind == Error

    static TraceStatus ok() { return {}; }
    static TraceStatus failed(I2cError e) { return {Kind::Error, e}; }
    static TraceStatus malformed() { return {Kind::Malformed, I2cError::AddressNack}; }
    [[nodiscard]] bool is_ok() const { return kind == Kind::Ok; }
    friend bool operator==(const TraceStatus& a, const TraceStatus& b) {
        return a.kind == b.kind && (a.kind != Kind::Error || a.error == b.error);
    }
    friend bool operator!=(const TraceStatus& a, const TraceStatus& b) { return !(a == b); }
};

struct TraceRecord {
    std::uint64_t t_us = 0;   ///< start time, microseconds from the trace's origin
    std::uint8_t address = 0; ///< 7-bit address (0 for Recover)
    TraceOp op = TraceOp::Write;
    std::vector<std::uint8_t> tx; ///< bytes written after the address
    std::vector<std::uint8_t> rx; ///< bytes read (empty when the read did not happen)
    TraceStatus status;
    std::string comment; ///< text after `# ` on the line, trimmed
    long line = 0;       ///< source line in the trace file (0 when not from a file)
};

struct Trace {
    int version = 1;
    /// `@key: value` metadata in file order (device, config, source, licence, ...).
    std::vector<std::pair<std::string, std::string>> metadata;
    std::vector<TraceRecord> records;

    [[nodiscard]] std::optional<std::string> meta(const std::string& key) const {
        for (const auto& [k, v] : metadata) {
            if (k == key) {
                return v;
            }
        }
        return std::nullopt;
    }
};

/// Names as the trace text uses them: "w", "wr", "r", "recover"; "ok", "malformed" or
/// hal::to_string(error).
const char* to_string(TraceOp op);
std::string to_string(const TraceStatus& status);

/// The record as one trace line (docs/trace-format.md), e.g.
/// `0.100000 0x68 wr 75 68 ok # comment`; without the time when `with_time` is false.
std::string format_record(const TraceRecord& record, bool with_time = true);

/// Bytes as contiguous upper-case hex ("3B0A"), or "-" when empty.
std::string hex_bytes(const std::vector<std::uint8_t>& bytes);

} // namespace hal::host
