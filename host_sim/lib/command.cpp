#include "host_sim/lib/command.hpp"

#include <algorithm>
#include <cstring>

namespace imu_sim {
namespace {
std::vector<Command>& table() {
    static std::vector<Command> commands;
    return commands;
}
} // namespace

bool register_command(const Command& command) {
    table().push_back(command);
    return true;
}

std::vector<Command> commands() {
    std::vector<Command> sorted = table();
    std::sort(sorted.begin(), sorted.end(),
              [](const Command& a, const Command& b) { return std::strcmp(a.name, b.name) < 0; });
    return sorted;
}

} // namespace imu_sim
