#pragma once
// Strict-replay I2C bus for the emulated boards: reads a register trace from the host through
// semihosting (docs/trace-format.md) and answers each transaction with the recorded status and
// bytes, exactly as the host's hal/host/replay_bus.hpp does, so the same application runs the
// whole stack in QEMU. The first mismatch is kept (line, what) and every later call fails with
// BusBusy. TraceClock gives the time of the record being replayed, so sample times, and hence
// every filter dt, are the trace's on the host and in the emulator alike.
#include <cstddef>
#include <cstdint>

#include "hal/i2c.hpp"
#include "hal/semihosting/semihosting.hpp"
#include "hal/semihosting/trace_line.hpp"

namespace hal::semihosting {

class TraceBus {
  public:
    static constexpr std::uint8_t POISON = 0xEE; ///< rx bytes of a recorded failure
    static constexpr std::size_t kLineMax = 160; ///< a 14-byte burst line is about 50 characters

    /// Opens the trace on the host; false when the file cannot be opened.
    bool open(const char* path) {
        std::size_t n = 0;
        while (path[n] != '\0') {
            ++n;
        }
        handle_ = semihosting::open(path, n, 1 /* "rb" */);
        return handle_ >= 0;
    }

    I2cStatus write(std::uint8_t address, const std::uint8_t* tx, std::size_t n) {
        return replay(TraceOp::Write, address, tx, n, nullptr, 0);
    }
    I2cStatus write_read(std::uint8_t address, const std::uint8_t* tx, std::size_t ntx,
                         std::uint8_t* rx, std::size_t nrx) {
        return replay(TraceOp::WriteRead, address, tx, ntx, rx, nrx);
    }
    I2cStatus recover() { return replay(TraceOp::Recover, 0, nullptr, 0, nullptr, 0); }

    /// Reads up to the first record, so config() holds the trace's `@config:` line. False
    /// when the trace has no record or cannot be read.
    bool read_header() { return peek(); }
    [[nodiscard]] const TraceConfig& config() const { return config_; }

    /// True once every record has been replayed (end of file reached with no mismatch).
    [[nodiscard]] bool at_end() { return !failed_ && !peek(); }
    [[nodiscard]] bool failed() const { return failed_; }
    /// The first mismatch or read error: trace line and what was expected there.
    [[nodiscard]] std::uint32_t error_line() const { return error_line_; }
    [[nodiscard]] const char* error_what() const { return error_what_; }
    /// Time of the record replayed last, microseconds from the trace's origin.
    [[nodiscard]] std::uint64_t time_us() const { return time_us_; }
    [[nodiscard]] std::uint32_t records() const { return records_; }

  private:
    I2cStatus replay(TraceOp op, std::uint8_t address, const std::uint8_t* tx, std::size_t ntx,
                     std::uint8_t* rx, std::size_t nrx) {
        if (failed_) {
            return Err<I2cError>{I2cError::BusBusy};
        }
        if (!peek()) {
            return fail("a transaction, but the trace has ended", I2cError::BusBusy);
        }
        const TraceLineRecord& r = record_;
        have_record_ = false;
        bool same =
            r.op == op && r.address == address && r.ntx == ntx && (r.ok ? r.nrx == nrx : true);
        for (std::size_t i = 0; same && i < ntx; ++i) {
            same = r.tx[i] == tx[i];
        }
        if (!same) {
            error_line_ = line_;
            return fail("the recorded transaction on this line, the driver issued another",
                        I2cError::BusBusy);
        }
        ++records_;
        time_us_ = r.t_us;
        if (!r.ok) {
            for (std::size_t i = 0; i < nrx; ++i) {
                rx[i] = POISON;
            }
            return Err<I2cError>{r.malformed ? I2cError::BusBusy : r.error};
        }
        for (std::size_t i = 0; i < nrx; ++i) {
            rx[i] = r.rx[i];
        }
        return {};
    }

    I2cStatus fail(const char* what, I2cError error) {
        if (!failed_) {
            failed_ = true;
            error_what_ = what;
            if (error_line_ == 0) {
                error_line_ = line_;
            }
        }
        return Err<I2cError>{error};
    }

    /// Makes record_ the next record of the file; false at the end or on an error.
    bool peek() {
        while (!have_record_ && !failed_) {
            std::size_t n = 0;
            bool truncated = false;
            if (!next_line(n, truncated)) {
                return false;
            }
            if (truncated) {
                // Long metadata and comments (sources, licences) are fine; a long record is not.
                std::size_t first = 0;
                while (first < n && (line_buffer_[first] == ' ' || line_buffer_[first] == '\t')) {
                    ++first;
                }
                if (first < n && (line_buffer_[first] == '#' || line_buffer_[first] == '@') &&
                    !parse_trace_config(line_buffer_, n, config_)) {
                    continue;
                }
                (void)fail("a record line of at most 160 characters", I2cError::BusBusy);
                return false;
            }
            (void)parse_trace_config(line_buffer_, n, config_);
            const TraceLineResult result = parse_trace_line(line_buffer_, n, record_);
            if (result.kind == TraceLineKind::Record) {
                have_record_ = true;
            } else if (result.kind == TraceLineKind::Invalid) {
                (void)fail(result.what, I2cError::BusBusy);
            }
        }
        return have_record_;
    }

    /// Next line into line_buffer_ (without the newline; only its first kLineMax characters
    /// when `truncated`); false at the end of the file.
    bool next_line(std::size_t& n, bool& truncated) {
        n = 0;
        truncated = false;
        bool any = false;
        for (;;) {
            if (chunk_pos_ == chunk_len_) {
                if (eof_ || handle_ < 0) {
                    break;
                }
                const std::int32_t not_read = semihosting::read(handle_, chunk_, sizeof chunk_);
                chunk_len_ = not_read < 0 || static_cast<std::size_t>(not_read) > sizeof chunk_
                                 ? 0U
                                 : sizeof chunk_ - static_cast<std::size_t>(not_read);
                chunk_pos_ = 0;
                if (chunk_len_ == 0) {
                    eof_ = true;
                    break;
                }
            }
            const char c = static_cast<char>(chunk_[chunk_pos_++]);
            any = true;
            if (c == '\n') {
                ++line_;
                return true;
            }
            if (n < kLineMax) {
                line_buffer_[n++] = c;
            } else {
                truncated = true;
            }
        }
        if (any) {
            ++line_; // last line without a newline
        }
        return any;
    }

    std::int32_t handle_ = -1;
    std::uint8_t chunk_[1024] = {};
    std::size_t chunk_len_ = 0;
    std::size_t chunk_pos_ = 0;
    bool eof_ = false;
    char line_buffer_[kLineMax] = {};
    std::uint32_t line_ = 0;
    TraceLineRecord record_{};
    TraceConfig config_{};
    bool have_record_ = false;
    bool failed_ = false;
    std::uint32_t error_line_ = 0;
    const char* error_what_ = "";
    std::uint64_t time_us_ = 0;
    std::uint32_t records_ = 0;
};

static_assert(is_i2c_bus_v<TraceBus>);

/// Clock of a replay: the time of the record replayed last; waits take no time (the trace's
/// times already contain them). Satisfies hal::is_clock.
class TraceClock {
  public:
    explicit TraceClock(const TraceBus& bus) : bus_{bus} {}
    [[nodiscard]] std::uint64_t now_us() const { return bus_.time_us(); }
    void delay_us(std::uint32_t /*us*/) const {}

  private:
    const TraceBus& bus_;
};

} // namespace hal::semihosting
