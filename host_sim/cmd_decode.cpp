// imu-sim decode: reads the firmware's UART output (binary COBS frames or text lines, told apart
// from the stream itself unless --mode says) from a file, a FIFO or pipe, stdin or a serial port
// and writes each decoded sample as it comes: the estimate CSV `t_s,qw,qx,qy,qz,seq,flags`, or
// `label:value` lines for serial plotters. On a serial port it can first send the board's
// commands (--command). Reports frames, CRC errors, malformed frames, garbage bytes, sequence
// gaps, time jumps and invalid samples at the end (docs/protocol.md); on a terminal, a status
// line on stderr while it runs.
// Ctrl-C (SIGINT), SIGTERM and SIGHUP end the run like the end of the input: every row decoded
// so far is kept, the summary is printed, and the exit status is 0.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "host_sim/lib/cli.hpp"
#include "host_sim/lib/command.hpp"
#include "host_sim/lib/decode_output.hpp"
#include "host_sim/lib/decode_session.hpp"
#include "host_sim/lib/file_io.hpp"
#include "host_sim/lib/serial_port.hpp"
#include "host_sim/lib/stop_signals.hpp"

namespace {

using imu_sim::decode::DecodeStats;

/// The one-line status on a terminal: rows, rows per second over the last half second, CRC
/// errors, gaps and the last sample's flags; refreshed at most twice a second.
class StatusLine {
  public:
    explicit StatusLine(bool enabled) : enabled_{enabled}, last_{Clock::now()} {}

    void sample(std::uint8_t flags, const DecodeStats& stats) {
        flags_ = flags;
        stats_ = &stats;
        ++rows_;
    }
    void refresh() {
        const auto now = Clock::now();
        const double dt = std::chrono::duration<double>(now - last_).count();
        if (!enabled_ || dt < 0.5) {
            return;
        }
        const double rate = static_cast<double>(rows_ - rows_at_last_) / dt;
        std::fprintf(stderr, "\r%llu rows  %.1f rows/s  crc errors %llu  gaps %llu  flags 0x%02X ",
                     static_cast<unsigned long long>(rows_), rate,
                     static_cast<unsigned long long>(stats_ != nullptr ? stats_->crc_errors : 0),
                     static_cast<unsigned long long>(stats_ != nullptr ? stats_->gaps : 0), flags_);
        std::fflush(stderr);
        shown_ = true;
        last_ = now;
        rows_at_last_ = rows_;
    }
    /// Ends the line before the summary is printed.
    void end() const {
        if (shown_) {
            std::fprintf(stderr, "\n");
        }
    }

  private:
    using Clock = std::chrono::steady_clock;
    bool enabled_;
    bool shown_ = false;
    Clock::time_point last_;
    std::uint64_t rows_ = 0;
    std::uint64_t rows_at_last_ = 0;
    std::uint8_t flags_ = 0;
    const DecodeStats* stats_ = nullptr; ///< the live decoder's counters
};

int run(const std::vector<std::string>& args) {
    imu_sim::cli::Parser parser(
        "decode",
        "decode INPUT -o OUT [--mode auto|binary|text] [--format csv|plotter]\n"
        "                     [--command LINE]... [options]",
        {{"output", 'o', "FILE", "where the rows go; '-' = stdout"},
         {"mode", '\0', "MODE", "auto (default: told from the stream), binary or text"},
         {"format", '\0', "F",
          "csv (default: t_s,qw,qx,qy,qz,seq,flags) or plotter (roll:..,pitch:..,yaw:..,incl:..)"},
         {"command", '\0', "LINE",
          "serial port: send LINE (e.g. \"mode binary\") and wait for the reply first; repeatable"},
         {"baud", '\0', "B", "serial baud rate (default 115200; up to 4000000)"},
         {"count", '\0', "N", "stop after N valid samples"},
         {"seconds", '\0', "S", "stop after S seconds of reading"},
         {"quiet", 'q', "", "no status line on the terminal"}},
        "INPUT: a file, a FIFO, '-' for stdin, or a serial port (/dev/tty*, /dev/pts/*) opened\n"
        "read-write, raw 8N1. Rows are written as they are decoded (flushed per row to a\n"
        "terminal or pipe, at least every 100 ms to a file). Stops at the end of the input,\n"
        "--count, --seconds or Ctrl-C (exit status 0, all rows kept), then prints the counters.");
    int exit_code = 0;
    const auto parsed = parser.parse_or_exit(args, exit_code);
    if (!parsed) {
        return exit_code;
    }
    if (parsed->positionals().size() != 1) {
        return parser.usage_error("expected one INPUT");
    }
    if (!parsed->has("output")) {
        return parser.usage_error("missing -o OUT");
    }
    imu_sim::decode::DecodeOptions options;
    options.input = parsed->positionals()[0];
    std::string error;
    std::string mode = "auto";
    std::string format = "csv";
    long long baud = options.baud;
    long long count = 0;
    double seconds = 0.0;
    if (!imu_sim::cli::get_choice(*parsed, "mode", mode, {"auto", "binary", "text"}, error) ||
        !imu_sim::cli::get_choice(*parsed, "format", format, {"csv", "plotter"}, error) ||
        !imu_sim::cli::get_integer(*parsed, "baud", baud, error, 1, 4'000'000) ||
        !imu_sim::cli::get_integer(*parsed, "count", count, error, 1, 1LL << 62) ||
        !imu_sim::cli::get_number(*parsed, "seconds", seconds, error, 1e-3, 1e9)) {
        return parser.usage_error(error);
    }
    if (const auto why = imu_sim::baud_error(baud)) {
        return parser.usage_error(*why);
    }
    options.mode = imu_sim::decode::stream_mode(mode);
    options.baud = static_cast<unsigned>(baud);
    options.commands = parsed->get_all("command");
    if (parsed->has("count")) {
        options.max_frames = static_cast<std::uint64_t>(count);
    }
    if (parsed->has("seconds")) {
        options.max_seconds = seconds;
    }
    const std::string output = *parsed->get("output");
    if (!imu_sim::io::check_distinct({options.input}, {output}, error)) {
        return parser.failure(error);
    }
    auto writer = imu_sim::decode::RowWriter::open(
        output,
        format == "plotter" ? imu_sim::decode::RowFormat::Plotter : imu_sim::decode::RowFormat::Csv,
        error);
    if (!writer) {
        return parser.failure(error);
    }
    std::FILE* report = writer->to_stdout() ? stderr : stdout;
    // The status line shares no terminal with the rows.
    StatusLine status(!parsed->has("quiet") && ::isatty(STDERR_FILENO) == 1 &&
                      !(writer->to_stdout() && ::isatty(STDOUT_FILENO) == 1));
    options.on_message = [](const std::string& text) {
        std::fprintf(stderr, "device: %s\n", text.c_str());
    };
    std::atomic<bool>& stop = imu_sim::install_stop_signals();
    // A failed write stops the run (commit() then reports it): a full disk does not silently
    // drop rows while a live stream goes on.
    options.on_sample = [&](const imu_sim::decode::DecodedSample& s, const DecodeStats& stats) {
        status.sample(s.flags, stats);
        if (!writer->add(s)) {
            stop.store(true);
        }
    };
    options.on_idle = [&]() {
        status.refresh();
        if (!writer->flush_if_due()) {
            stop.store(true);
        }
    };
    options.stop = &stop;

    const auto result = imu_sim::decode::run_decode(options);
    status.end();
    for (const auto& c : result.commands) {
        if (!c.answered || c.refused) {
            std::string commit_error;
            if (writer->rows() > 0 && !writer->commit(commit_error)) {
                std::fprintf(stderr, "imu-sim decode: %s\n", commit_error.c_str());
            }
            return parser.failure(options.input + ": '" + c.command + "' " +
                                  (c.refused ? "was refused" : "got no reply"));
        }
    }
    if (!result.error.empty()) {
        // Whatever was decoded before the input failed is kept.
        std::string commit_error;
        if (writer->rows() > 0 && !writer->commit(commit_error)) {
            std::fprintf(stderr, "imu-sim decode: %s\n", commit_error.c_str());
        }
        return parser.failure(result.error);
    }
    const std::string decoded = to_string(result.mode);
    if (result.stats.frames == 0) {
        std::fprintf(report, "decode: %s\n%s", options.input.c_str(),
                     imu_sim::decode::format_summary(result).c_str());
        const std::string what = mode == "auto" ? "binary or text" : mode;
        return parser.failure(
            options.input + ": no valid " + what + " samples found" +
            (result.stop_reason == "interrupted" || mode == "auto" ? "" : " (wrong --mode?)"));
    }
    if (!writer->commit(error)) {
        return parser.failure(error);
    }
    std::fprintf(report, "decode: %s (%s%s)\n%s", options.input.c_str(), decoded.c_str(),
                 result.serial ? (", serial " + std::to_string(options.baud) + " baud").c_str()
                               : "",
                 imu_sim::decode::format_summary(result).c_str());
    return 0;
}

const bool registered = imu_sim::register_command(
    {"decode", "decode UART output (binary/text) from a file or serial port, live", &run});

} // namespace
