// imu-sim: the host-side tool. Each subcommand lives in its own host_sim/cmd_*.cpp and registers
// itself (host_sim/lib/command.hpp); this file dispatches, and checks that what a command wrote
// to standard output really got there (a full disk or /dev/full is an error, exit status 1).
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "host_sim/lib/cli.hpp"
#include "host_sim/lib/command.hpp"
#include "host_sim/lib/file_io.hpp"
#include "imu_sim_version.hpp"

namespace {
void print_usage(std::FILE* out) {
    std::fprintf(out, "usage: imu-sim COMMAND [ARGS...]\n"
                      "       imu-sim --version\n"
                      "commands:\n");
    // The names in a column wide enough for the longest and two spaces after it.
    int width = 4; // "help"
    for (const auto& command : imu_sim::commands()) {
        width = std::max(width, static_cast<int>(std::strlen(command.name)));
    }
    for (const auto& command : imu_sim::commands()) {
        std::fprintf(out, "  %-*s  %s\n", width, command.name, command.summary);
    }
    std::fprintf(out, "  %-*s  %s\n", width, "help", "help COMMAND: the options of one command");
    std::fprintf(out, "exit status: 0 success, 1 the work failed (bad data, I/O), 2 usage error\n");
}

std::optional<imu_sim::Command> find(const std::string& name) {
    for (const auto& command : imu_sim::commands()) {
        if (name == command.name) {
            return command; // a copy: commands() returns a temporary table
        }
    }
    return std::nullopt;
}

int unknown(const std::string& name) {
    std::fprintf(stderr, "imu-sim: unknown command '%s'\n", name.c_str());
    print_usage(stderr);
    return imu_sim::cli::kExitUsage;
}
} // namespace

int main(int argc, char** argv) {
    imu_sim::io::install_signal_cleanup();
    if (argc < 2) {
        print_usage(stderr);
        return imu_sim::cli::kExitUsage;
    }
    std::string name = argv[1];
    std::vector<std::string> args(argv + 2, argv + argc);
    if (name == "--version" || name == "-V") {
        std::printf("imu-sim %s\n", IMU_SIM_VERSION);
        return imu_sim::io::finish_stdout("--version") ? 0 : imu_sim::cli::kExitFailed;
    }
    if (name == "--help" || name == "-h" || (name == "help" && args.empty())) {
        print_usage(stdout);
        return imu_sim::io::finish_stdout("help") ? 0 : imu_sim::cli::kExitFailed;
    }
    if (name == "help") { // `imu-sim help CMD` is `imu-sim CMD --help`
        if (args.size() != 1) {
            std::fprintf(stderr, "imu-sim help: expected one COMMAND\n");
            return imu_sim::cli::kExitUsage;
        }
        name = args[0];
        args = {"--help"};
    }
    const std::optional<imu_sim::Command> command = find(name);
    if (!command) {
        return unknown(name);
    }
    const int rc = command->run(args);
    if (!imu_sim::io::finish_stdout(name)) {
        return imu_sim::cli::kExitFailed;
    }
    return rc;
}
