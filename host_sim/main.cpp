// imu-sim: the host-side tool. Each subcommand lives in its own host_sim/cmd_*.cpp and registers
// itself (host_sim/lib/command.hpp); this file only dispatches.
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "host_sim/lib/command.hpp"

namespace {
void print_usage(std::FILE* out) {
    std::fprintf(out, "usage: imu-sim COMMAND [ARGS...]   (imu-sim COMMAND --help for details)\n"
                      "commands:\n");
    for (const auto& command : imu_sim::commands()) {
        std::fprintf(out, "  %-10s %s\n", command.name, command.summary);
    }
}
} // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        print_usage(stderr);
        return 2;
    }
    const std::string name = argv[1];
    if (name == "--help" || name == "-h" || name == "help") {
        print_usage(stdout);
        return 0;
    }
    for (const auto& command : imu_sim::commands()) {
        if (name == command.name) {
            return command.run(std::vector<std::string>(argv + 2, argv + argc));
        }
    }
    std::fprintf(stderr, "imu-sim: unknown command '%s'\n", name.c_str());
    print_usage(stderr);
    return 2;
}
