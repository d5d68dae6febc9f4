#pragma once
// imu-sim subcommands register themselves here (one file per subcommand, host_sim/cmd_*.cpp):
//   static const bool registered = imu_sim::register_command({"check", "validate a trace", &run});
#include <string>
#include <vector>

namespace imu_sim {

struct Command {
    const char* name;                                 ///< the word after `imu-sim`
    const char* summary;                              ///< one line for `imu-sim --help`
    int (*run)(const std::vector<std::string>& args); ///< args after the name; returns exit code
};

/// Adds a command to the table; returns true so it can initialise a static.
bool register_command(const Command& command);

/// Every registered command, sorted by name.
std::vector<Command> commands();

} // namespace imu_sim
