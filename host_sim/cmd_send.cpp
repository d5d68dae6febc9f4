// imu-sim send: sends the board's commands over its serial port, one line each, and prints what
// the board answers: each command as `> LINE`, then the board's messages read while waiting for
// its reply (a message starting with "ok", "error" or "status"), in either output mode.
#include <cstdio>
#include <string>
#include <vector>

#include "host_sim/lib/cli.hpp"
#include "host_sim/lib/command.hpp"
#include "host_sim/lib/decode_session.hpp"
#include "host_sim/lib/file_io.hpp"
#include "host_sim/lib/serial_port.hpp"
#include "host_sim/lib/stop_signals.hpp"

namespace {

int run(const std::vector<std::string>& args) {
    imu_sim::cli::Parser parser(
        "send", "send PORT COMMAND... [--baud B] [--timeout S]",
        {{"baud", '\0', "B", "serial baud rate (default 115200; up to 4000000)"},
         {"timeout", '\0', "S", "seconds to wait for each reply (default 2)"}},
        "PORT: the board's serial port (/dev/ttyUSB0, /dev/ttyACM0, a pty). Each COMMAND is\n"
        "one line, e.g. \"status\" \"mode binary\" \"rate 100\" \"beta 0.05\" (send PORT help\n"
        "lists them). Exit status 1 when a command is refused or gets no reply.");
    int exit_code = 0;
    const auto parsed = parser.parse_or_exit(args, exit_code);
    if (!parsed) {
        return exit_code;
    }
    if (parsed->positionals().size() < 2) {
        return parser.usage_error("expected PORT and at least one COMMAND");
    }
    imu_sim::decode::DecodeOptions options;
    options.input = parsed->positionals()[0];
    options.commands.assign(parsed->positionals().begin() + 1, parsed->positionals().end());
    std::string error;
    long long baud = options.baud;
    if (!imu_sim::cli::get_integer(*parsed, "baud", baud, error, 1, 4'000'000) ||
        !imu_sim::cli::get_number(*parsed, "timeout", options.command_timeout_s, error, 0.01,
                                  3600.0)) {
        return parser.usage_error(error);
    }
    if (const auto why = imu_sim::baud_error(baud)) {
        return parser.usage_error(*why);
    }
    options.baud = static_cast<unsigned>(baud);
    if (!imu_sim::is_serial_path(options.input)) {
        return parser.failure(options.input + ": not a serial port");
    }
    options.commands_only = true;
    options.stop = &imu_sim::install_stop_signals();
    const auto result = imu_sim::decode::run_decode(options);
    int status = 0;
    for (const auto& c : result.commands) {
        std::printf("> %s\n", c.command.c_str());
        for (const std::string& reply : c.replies) {
            std::printf("%s\n", reply.c_str());
        }
        if (!c.answered) {
            std::fprintf(stderr, "imu-sim send: %s: no reply to '%s' within %g s\n",
                         options.input.c_str(), c.command.c_str(), options.command_timeout_s);
            status = imu_sim::cli::kExitFailed;
        } else if (c.refused) {
            status = imu_sim::cli::kExitFailed;
        }
    }
    if (!result.error.empty()) {
        return parser.failure(result.error);
    }
    if (!imu_sim::io::finish_stdout("send")) {
        return imu_sim::cli::kExitFailed;
    }
    return status;
}

const bool registered = imu_sim::register_command(
    {"send", "send commands to a board over its serial port and print its replies", &run});

} // namespace
