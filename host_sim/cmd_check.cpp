// imu-sim check TRACE: validates a register trace (docs/trace-format.md) and prints a summary.
// A malformed trace exits 1 with `file:line: expected ...`.
#include <cstdio>
#include <string>
#include <vector>

#include "host_sim/lib/cli.hpp"
#include "host_sim/lib/command.hpp"
#include "host_sim/lib/trace_format.hpp"
#include "host_sim/lib/trace_summary.hpp"

namespace {

int run(const std::vector<std::string>& args) {
    imu_sim::cli::Parser parser{
        "usage: imu-sim check TRACE\n"
        "Validates a register trace (imu-trace v1, plain or gzip'd) and prints\n"
        "transactions per device and operation, errors recorded, time span and samples.",
        {}};
    const auto parsed = parser.parse(args);
    if (!parsed) {
        std::fprintf(stderr, "imu-sim check: %s\n", parser.error().c_str());
        return 2;
    }
    if (parser.help_requested()) {
        std::printf("%s", parser.help_text().c_str());
        return 0;
    }
    if (parsed->positionals().size() != 1) {
        std::fprintf(stderr, "imu-sim check: expected exactly one TRACE file\n%s",
                     parser.help_text().c_str());
        return 2;
    }
    const std::string& path = parsed->positionals()[0];
    const auto loaded = imu_sim::load_trace(path);
    if (!loaded.trace) {
        std::fprintf(stderr, "%s\n", loaded.error.c_str());
        return 1;
    }
    const auto summary = imu_sim::summarize(*loaded.trace);
    std::printf("%s", imu_sim::format_summary(summary, *loaded.trace, path).c_str());
    return 0;
}

const bool registered =
    imu_sim::register_command({"check", "validate a register trace and summarise it", &run});

} // namespace
