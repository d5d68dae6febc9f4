// imu-sim decode: reads the firmware's UART output (binary COBS frames or text lines) from a
// file, stdin or a serial port and writes the estimate CSV `t_s,qw,qx,qy,qz`; reports frames,
// CRC errors, malformed frames, garbage bytes and sequence gaps at the end (docs/protocol.md).
#include <atomic>
#include <csignal>
#include <cstdio>
#include <string>
#include <vector>

#include "host_sim/lib/cli.hpp"
#include "host_sim/lib/command.hpp"
#include "host_sim/lib/decode_session.hpp"
#include "host_sim/lib/filter_replay.hpp"
#include "host_sim/lib/serial_port.hpp"

namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_sigint(int /*signal*/) {
    g_stop.store(true);
}

/// SIGINT stops reading (no SA_RESTART: a blocked poll() returns at once).
void install_sigint() {
    struct sigaction sa {};
    sa.sa_handler = on_sigint;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0;
    sigaction(SIGINT, &sa, nullptr);
}

int fail_usage(const imu_sim::cli::Parser& parser, const std::string& what) {
    std::fprintf(stderr, "imu-sim decode: %s\n%s", what.c_str(), parser.help_text().c_str());
    return 2;
}

int run(const std::vector<std::string>& args) {
    imu_sim::cli::Parser parser(
        "imu-sim decode INPUT [--mode binary|text] [--baud B] [--count N] [--seconds S] "
        "-o ESTIMATE.csv\n"
        "  INPUT: a file, '-' for stdin, or a serial port (/dev/tty*, /dev/pts/*) read raw 8N1;\n"
        "  stops at end of file, --count, --seconds or Ctrl-C, then prints the counters",
        {{"mode", '\0', true, "MODE      binary (COBS frames, default) or text (CSV lines)"},
         {"baud", '\0', true, "B         serial baud rate (default 115200)"},
         {"count", '\0', true, "N        stop after N valid frames"},
         {"seconds", '\0', true, "S      stop after S seconds of reading"},
         {"output", 'o', true, "FILE    estimate CSV to write (t_s,qw,qx,qy,qz); '-' = stdout"}});
    const auto parsed = parser.parse(args);
    if (!parsed) {
        return fail_usage(parser, parser.error());
    }
    if (parser.help_requested()) {
        std::printf("%s", parser.help_text().c_str());
        return 0;
    }
    if (parsed->positionals().size() != 1) {
        return fail_usage(parser, "expected one INPUT");
    }
    if (!parsed->has("output")) {
        return fail_usage(parser, "missing -o ESTIMATE.csv");
    }
    imu_sim::decode::DecodeOptions options;
    options.input = parsed->positionals()[0];
    if (const auto mode = parsed->get("mode")) {
        if (*mode == "binary") {
            options.mode = imu_sim::decode::StreamMode::binary;
        } else if (*mode == "text") {
            options.mode = imu_sim::decode::StreamMode::text;
        } else {
            return fail_usage(parser, "--mode expects binary or text, got '" + *mode + "'");
        }
    }
    if (const auto baud = parsed->get("baud")) {
        const auto v = imu_sim::cli::parse_int(*baud);
        if (!v || *v <= 0 || !imu_sim::is_supported_baud(static_cast<unsigned>(*v))) {
            return fail_usage(parser, "--baud expects a standard rate (9600, 115200, 921600, "
                                      "...), got '" +
                                          *baud + "'");
        }
        options.baud = static_cast<unsigned>(*v);
    }
    if (const auto count = parsed->get("count")) {
        const auto v = imu_sim::cli::parse_int(*count);
        if (!v || *v <= 0) {
            return fail_usage(parser, "--count expects a positive integer, got '" + *count + "'");
        }
        options.max_frames = static_cast<std::uint64_t>(*v);
    }
    if (const auto seconds = parsed->get("seconds")) {
        const auto v = imu_sim::cli::parse_double(*seconds);
        if (!v || *v <= 0.0) {
            return fail_usage(parser,
                              "--seconds expects a positive number, got '" + *seconds + "'");
        }
        options.max_seconds = *v;
    }
    std::string output = *parsed->get("output");
    const bool csv_to_stdout = output == "-";
    if (csv_to_stdout) {
        output = "/dev/stdout";
    }
    std::FILE* report = csv_to_stdout ? stderr : stdout;
    options.on_message = [](const std::string& text) {
        std::fprintf(stderr, "device: %s\n", text.c_str());
    };
    g_stop.store(false);
    options.stop = &g_stop;
    install_sigint();

    const auto result = imu_sim::decode::run_decode(options);
    if (!result.error.empty()) {
        std::fprintf(stderr, "imu-sim decode: %s\n", result.error.c_str());
        return 1;
    }
    std::string error;
    if (!imu_sim::write_estimate_csv(output, result.rows, error)) {
        std::fprintf(stderr, "imu-sim decode: %s\n", error.c_str());
        return 1;
    }
    std::fprintf(report, "decode: %s (%s%s)\n%s", options.input.c_str(),
                 options.mode == imu_sim::decode::StreamMode::binary ? "binary" : "text",
                 result.serial ? (", serial " + std::to_string(options.baud) + " baud").c_str()
                               : "",
                 imu_sim::decode::format_summary(result).c_str());
    if (result.stats.frames == 0) {
        std::fprintf(stderr, "imu-sim decode: %s: no valid %s frames found (wrong --mode?)\n",
                     options.input.c_str(),
                     options.mode == imu_sim::decode::StreamMode::binary ? "binary" : "text");
        return 1;
    }
    return 0;
}

const bool registered = imu_sim::register_command(
    {"decode", "decode UART output (binary/text) from a file or serial port to an estimate CSV",
     &run});

} // namespace
