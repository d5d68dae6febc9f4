// imu-sim decode: reads the firmware's UART output (binary COBS frames or text lines) from a
// file, a FIFO or pipe, stdin or a serial port and writes the estimate CSV `t_s,qw,qx,qy,qz`
// row by row as the samples are decoded; reports frames, CRC errors, malformed frames, garbage
// bytes, sequence gaps, time jumps and invalid samples at the end (docs/protocol.md).
// Ctrl-C (SIGINT), SIGTERM and SIGHUP end the run like the end of the input: every row decoded
// so far is kept, the summary is printed, and the exit status is 0.
#include <atomic>
#include <cstdio>
#include <string>
#include <vector>

#include "host_sim/lib/cli.hpp"
#include "host_sim/lib/command.hpp"
#include "host_sim/lib/decode_session.hpp"
#include "host_sim/lib/estimate_csv.hpp"
#include "host_sim/lib/file_io.hpp"
#include "host_sim/lib/serial_port.hpp"
#include "host_sim/lib/stop_signals.hpp"

namespace {

int run(const std::vector<std::string>& args) {
    imu_sim::cli::Parser parser(
        "decode", "decode INPUT -o ESTIMATE.csv [--mode binary|text] [options]",
        {{"output", 'o', "FILE", "estimate CSV to write (t_s,qw,qx,qy,qz); '-' = stdout"},
         {"mode", '\0', "MODE", "binary (COBS frames, default) or text (CSV lines)"},
         {"baud", '\0', "B", "serial baud rate (default 115200)"},
         {"count", '\0', "N", "stop after N valid samples"},
         {"seconds", '\0', "S", "stop after S seconds of reading"}},
        "INPUT: a file, a FIFO, '-' for stdin, or a serial port (/dev/tty*, /dev/pts/*) read\n"
        "raw 8N1. Rows are written as they are decoded (flushed per row to a terminal or pipe,\n"
        "at least every 100 ms to a file). Stops at the end of the input, --count, --seconds or\n"
        "Ctrl-C (exit status 0, all rows kept), then prints the counters.");
    int exit_code = 0;
    const auto parsed = parser.parse_or_exit(args, exit_code);
    if (!parsed) {
        return exit_code;
    }
    if (parsed->positionals().size() != 1) {
        return parser.usage_error("expected one INPUT");
    }
    if (!parsed->has("output")) {
        return parser.usage_error("missing -o ESTIMATE.csv");
    }
    imu_sim::decode::DecodeOptions options;
    options.input = parsed->positionals()[0];
    std::string error;
    std::string mode = "binary";
    long long baud = options.baud;
    long long count = 0;
    double seconds = 0.0;
    if (!imu_sim::cli::get_choice(*parsed, "mode", mode, {"binary", "text"}, error) ||
        !imu_sim::cli::get_integer(*parsed, "baud", baud, error, 1, 4'000'000) ||
        !imu_sim::cli::get_integer(*parsed, "count", count, error, 1, 1LL << 62) ||
        !imu_sim::cli::get_number(*parsed, "seconds", seconds, error, 1e-3, 1e9)) {
        return parser.usage_error(error);
    }
    if (!imu_sim::is_supported_baud(static_cast<unsigned>(baud))) {
        return parser.usage_error("--baud: expected a standard rate (9600, 115200, 921600, "
                                  "...), got '" +
                                  std::to_string(baud) + "'");
    }
    options.mode =
        mode == "text" ? imu_sim::decode::StreamMode::Text : imu_sim::decode::StreamMode::Binary;
    options.baud = static_cast<unsigned>(baud);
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
    auto writer = imu_sim::EstimateWriter::open(output, error);
    if (!writer) {
        return parser.failure(error);
    }
    std::FILE* report = writer->to_stdout() ? stderr : stdout;
    std::atomic<bool>& stop = imu_sim::install_stop_signals();
    options.on_message = [](const std::string& text) {
        std::fprintf(stderr, "device: %s\n", text.c_str());
    };
    // A failed write stops the run (commit() then reports it): a full disk does not silently
    // drop rows while a live stream goes on.
    options.on_row = [&](const imu_sim::EstimateRow& row) {
        if (!writer->add(row)) {
            stop.store(true);
        }
    };
    options.on_idle = [&]() {
        if (!writer->flush_if_due()) {
            stop.store(true);
        }
    };
    options.stop = &stop;

    const auto result = imu_sim::decode::run_decode(options);
    if (!result.error.empty()) {
        // Whatever was decoded before the input failed is kept.
        std::string commit_error;
        if (writer->rows() > 0 && !writer->commit(commit_error)) {
            std::fprintf(stderr, "imu-sim decode: %s\n", commit_error.c_str());
        }
        return parser.failure(result.error);
    }
    if (result.stats.frames == 0) {
        std::fprintf(report, "decode: %s\n%s", options.input.c_str(),
                     imu_sim::decode::format_summary(result).c_str());
        return parser.failure(options.input + ": no valid " + mode + " samples found" +
                              (result.stop_reason == "interrupted" ? "" : " (wrong --mode?)"));
    }
    if (!writer->commit(error)) {
        return parser.failure(error);
    }
    std::fprintf(report, "decode: %s (%s%s)\n%s", options.input.c_str(), mode.c_str(),
                 result.serial ? (", serial " + std::to_string(options.baud) + " baud").c_str()
                               : "",
                 imu_sim::decode::format_summary(result).c_str());
    return 0;
}

const bool registered = imu_sim::register_command(
    {"decode", "decode UART output (binary/text) from a file or serial port to an estimate CSV",
     &run});

} // namespace
