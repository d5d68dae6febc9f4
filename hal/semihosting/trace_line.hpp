#pragma once
// Freestanding parser of one register-trace line (docs/trace-format.md, version 1) for the
// emulated boards, which replay a trace through semihosting. It accepts exactly what the host
// parser (host_sim/lib/trace_format.cpp) accepts for records, with fixed-size buffers: a record
// whose byte fields exceed them is an error here (the firmware replay does not do FIFO drains).
//   <t_s> <0xAA|-> <w|wr|r|recover> <tx hex|-> <rx hex|-> <status> [# comment]
#include <cstddef>
#include <cstdint>

#include "hal/i2c.hpp"

namespace hal::semihosting {

inline constexpr std::size_t kTraceMaxTx = 16;
inline constexpr std::size_t kTraceMaxRx = 32;

enum class TraceOp : std::uint8_t { Write, WriteRead, Read, Recover };

struct TraceLineRecord {
    std::uint64_t t_us = 0;
    std::uint8_t address = 0;
    TraceOp op = TraceOp::Write;
    std::uint8_t tx[kTraceMaxTx] = {};
    std::size_t ntx = 0;
    std::uint8_t rx[kTraceMaxRx] = {};
    std::size_t nrx = 0;
    bool ok = true;                         ///< status "ok"
    bool malformed = false;                 ///< status "malformed"
    I2cError error = I2cError::AddressNack; ///< when neither ok nor malformed
};

enum class TraceLineKind : std::uint8_t {
    Record,  ///< `record` holds the line
    Skip,    ///< blank, comment, `@key: value` metadata or the `imu-trace 1` header
    Invalid, ///< `what` names what was expected
};

struct TraceLineResult {
    TraceLineKind kind;
    const char* what; ///< for Invalid: e.g. "a time in seconds with at most 6 decimals"
};

namespace detail {
constexpr bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\r';
}
constexpr int hex_digit(char c) {
    return c >= '0' && c <= '9'   ? c - '0'
           : c >= 'a' && c <= 'f' ? c - 'a' + 10
           : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                  : -1;
}
constexpr bool same(const char* s, std::size_t n, const char* word) {
    std::size_t i = 0;
    for (; i < n; ++i) {
        if (word[i] == '\0' || word[i] != s[i]) {
            return false;
        }
    }
    return word[i] == '\0';
}
/// Splits the next whitespace-separated field from [*pos, n).
struct Field {
    const char* s;
    std::size_t n;
};
constexpr Field next_field(const char* line, std::size_t n, std::size_t& pos) {
    while (pos < n && is_space(line[pos])) {
        ++pos;
    }
    const std::size_t start = pos;
    while (pos < n && !is_space(line[pos]) && line[pos] != '#') {
        ++pos;
    }
    return Field{line + start, pos - start};
}
constexpr bool parse_hex_bytes(Field f, std::uint8_t* out, std::size_t cap, std::size_t& count) {
    count = 0;
    if (f.n == 1 && f.s[0] == '-') {
        return true;
    }
    if (f.n == 0 || f.n % 2 != 0 || f.n / 2 > cap) {
        return false;
    }
    for (std::size_t i = 0; i < f.n; i += 2) {
        const int hi = hex_digit(f.s[i]);
        const int lo = hex_digit(f.s[i + 1]);
        if (hi < 0 || lo < 0) {
            return false;
        }
        out[count++] = static_cast<std::uint8_t>(hi * 16 + lo);
    }
    return true;
}
} // namespace detail

/// The recorded sensor configuration of a trace (its `@config:` metadata line), e.g.
/// `@config: gyro_fs_dps=500 accel_fs_g=4 sample_rate_hz=200 ...`; zero where not given.
struct TraceConfig {
    std::uint32_t gyro_fs_dps = 0;
    std::uint32_t accel_fs_g = 0;
    std::uint32_t sample_rate_hz = 0;
};

/// Reads `key=<digits>` from a `@config:` line into out; false when absent or not a number.
constexpr bool config_value(const char* line, std::size_t n, const char* key, std::uint32_t& out) {
    std::size_t k = 0;
    while (key[k] != '\0') {
        ++k;
    }
    for (std::size_t i = 0; i + k < n; ++i) {
        const bool word_start = i == 0 || detail::is_space(line[i - 1]);
        if (!word_start || !detail::same(line + i, k, key) || line[i + k] != '=') {
            continue;
        }
        std::uint32_t v = 0;
        std::size_t j = i + k + 1;
        const std::size_t first = j;
        for (; j < n && line[j] >= '0' && line[j] <= '9' && j - first < 9; ++j) {
            v = v * 10U + static_cast<std::uint32_t>(line[j] - '0');
        }
        if (j == first) {
            return false;
        }
        out = v;
        return true;
    }
    return false;
}

/// Fills `out` from a line when it is the `@config:` metadata line; false otherwise.
constexpr bool parse_trace_config(const char* line, std::size_t n, TraceConfig& out) {
    if (n < 8 || !detail::same(line, 8, "@config:")) {
        return false;
    }
    (void)config_value(line, n, "gyro_fs_dps", out.gyro_fs_dps);
    (void)config_value(line, n, "accel_fs_g", out.accel_fs_g);
    (void)config_value(line, n, "sample_rate_hz", out.sample_rate_hz);
    return true;
}

/// Parses one line (without its newline). Never reads past `n`.
constexpr TraceLineResult parse_trace_line(const char* line, std::size_t n, TraceLineRecord& out) {
    using namespace detail;
    std::size_t pos = 0;
    while (pos < n && is_space(line[pos])) {
        ++pos;
    }
    if (pos == n || line[pos] == '#' || line[pos] == '@' ||
        (n - pos >= 9 && same(line + pos, 9, "imu-trace"))) {
        return {TraceLineKind::Skip, nullptr};
    }
    out = TraceLineRecord{};
    // Time: up to 10 whole digits, optionally '.' and 1..6 decimals.
    const Field t = next_field(line, n, pos);
    std::uint64_t whole = 0;
    std::uint64_t frac = 0;
    std::size_t i = 0;
    std::size_t whole_digits = 0;
    for (; i < t.n && t.s[i] >= '0' && t.s[i] <= '9'; ++i, ++whole_digits) {
        whole = whole * 10U + static_cast<std::uint64_t>(t.s[i] - '0');
    }
    std::size_t frac_digits = 0;
    bool time_ok = whole_digits > 0 && whole_digits <= 10;
    if (time_ok && i < t.n) {
        time_ok = t.s[i] == '.';
        for (++i; time_ok && i < t.n; ++i, ++frac_digits) {
            time_ok = t.s[i] >= '0' && t.s[i] <= '9' && frac_digits < 6;
            frac = frac * 10U + static_cast<std::uint64_t>(t.s[i] - '0');
        }
        time_ok = time_ok && frac_digits > 0;
    }
    if (!time_ok) {
        return {TraceLineKind::Invalid, "a time in seconds with at most 6 decimals"};
    }
    for (; frac_digits < 6; ++frac_digits) {
        frac *= 10U;
    }
    out.t_us = whole * 1'000'000U + frac;

    const Field a = next_field(line, n, pos);
    const Field o = next_field(line, n, pos);
    if (same(o.s, o.n, "w")) {
        out.op = TraceOp::Write;
    } else if (same(o.s, o.n, "wr")) {
        out.op = TraceOp::WriteRead;
    } else if (same(o.s, o.n, "r")) {
        out.op = TraceOp::Read;
    } else if (same(o.s, o.n, "recover")) {
        out.op = TraceOp::Recover;
    } else {
        return {TraceLineKind::Invalid, "an operation w, wr, r or recover"};
    }
    if (out.op == TraceOp::Recover) {
        if (!(a.n == 1 && a.s[0] == '-')) {
            return {TraceLineKind::Invalid, "'-' as the address of a recover line"};
        }
    } else {
        int v = 0;
        bool ok = a.n >= 3 && a.n <= 4 && a.s[0] == '0' && (a.s[1] == 'x' || a.s[1] == 'X');
        for (std::size_t k = 2; ok && k < a.n; ++k) {
            const int h = hex_digit(a.s[k]);
            ok = h >= 0;
            v = v * 16 + h;
        }
        if (!ok || v > 0x7F) {
            return {TraceLineKind::Invalid, "a 7-bit address 0x00..0x7F"};
        }
        out.address = static_cast<std::uint8_t>(v);
    }
    if (!parse_hex_bytes(next_field(line, n, pos), out.tx, kTraceMaxTx, out.ntx)) {
        return {TraceLineKind::Invalid, "the bytes written as hex pairs or '-' (at most 16)"};
    }
    if (!parse_hex_bytes(next_field(line, n, pos), out.rx, kTraceMaxRx, out.nrx)) {
        return {TraceLineKind::Invalid, "the bytes read as hex pairs or '-' (at most 32)"};
    }
    const Field s = next_field(line, n, pos);
    if (same(s.s, s.n, "ok")) {
        out.ok = true;
    } else if (same(s.s, s.n, "malformed")) {
        out.ok = false;
        out.malformed = true;
    } else {
        bool found = false;
        for (std::size_t e = 0; e < I2C_ERROR_COUNT && !found; ++e) {
            const auto error = static_cast<I2cError>(e);
            if (same(s.s, s.n, to_string(error))) {
                out.ok = false;
                out.error = error;
                found = true;
            }
        }
        if (!found) {
            return {TraceLineKind::Invalid, "a status ok, addr_nack, data_nack, timeout, "
                                            "bus_busy, arb_lost or malformed"};
        }
    }
    while (pos < n && is_space(line[pos])) {
        ++pos;
    }
    if (pos < n && line[pos] != '#') {
        return {TraceLineKind::Invalid, "the end of the line or a '# comment'"};
    }
    return {TraceLineKind::Record, nullptr};
}

} // namespace hal::semihosting
