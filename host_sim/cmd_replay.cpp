// imu-sim replay: runs a Madgwick variant over a sample CSV (gzip'd or plain) and writes the
// estimate CSV `t_s,qw,qx,qy,qz`, one row per input sample.
#include <cstdio>
#include <string>
#include <vector>

#include "host_sim/lib/cli.hpp"
#include "host_sim/lib/command.hpp"
#include "host_sim/lib/filter_replay.hpp"

namespace {

int run(const std::vector<std::string>& args) {
    std::string names;
    for (const auto& n : imu_sim::filter_names()) {
        names += (names.empty() ? "" : ", ") + n;
    }
    imu_sim::cli::Parser parser(
        "imu-sim replay SAMPLES.csv[.gz] [--filter NAME] [--beta B] -o ESTIMATE.csv",
        {{"filter", '\0', true, "NAME  " + names + " (default robust)"},
         {"beta", '\0', true, "B     gradient gain in rad/s (default: the variant's)"},
         {"output", 'o', true, "FILE  estimate CSV to write (t_s,qw,qx,qy,qz)"}});
    const auto parsed = parser.parse(args);
    if (!parsed) {
        std::fprintf(stderr, "imu-sim replay: %s\n%s", parser.error().c_str(),
                     parser.help_text().c_str());
        return 2;
    }
    if (parser.help_requested()) {
        std::printf("%s", parser.help_text().c_str());
        return 0;
    }
    if (parsed->positionals().size() != 1 || !parsed->has("output")) {
        std::fprintf(stderr, "imu-sim replay: expected one SAMPLES file and -o ESTIMATE\n%s",
                     parser.help_text().c_str());
        return 2;
    }
    imu_sim::FilterOptions options;
    if (const auto name = parsed->get("filter")) {
        const auto kind = imu_sim::filter_from_name(*name);
        if (!kind) {
            std::fprintf(stderr, "imu-sim replay: unknown filter '%s' (expected one of %s)\n",
                         name->c_str(), names.c_str());
            return 2;
        }
        options.kind = *kind;
    }
    if (const auto beta = parsed->get("beta")) {
        const auto v = imu_sim::cli::parse_double(*beta);
        if (!v) {
            std::fprintf(stderr, "imu-sim replay: --beta expects a number, got '%s'\n",
                         beta->c_str());
            return 2;
        }
        options.beta = *v;
    }
    const std::string& in = parsed->positionals()[0];
    const auto loaded = imu_sim::load_sample_csv(in);
    if (!loaded.file) {
        std::fprintf(stderr, "imu-sim replay: %s\n", loaded.error.c_str());
        return 1;
    }
    const auto result = imu_sim::replay_samples(*loaded.file, options);
    if (!result.error.empty()) {
        std::fprintf(stderr, "imu-sim replay: %s: %s\n", in.c_str(), result.error.c_str());
        return 1;
    }
    std::string error;
    if (!imu_sim::write_estimate_csv(*parsed->get("output"), result.rows, error)) {
        std::fprintf(stderr, "imu-sim replay: %s\n", error.c_str());
        return 1;
    }
    std::fprintf(stderr, "replay: %zu samples, filter %s, %u rejected\n", result.rows.size(),
                 imu_sim::filter_name(options.kind), result.rejected);
    return 0;
}

const bool registered =
    imu_sim::register_command({"replay", "run a filter over a sample CSV, write the estimate", &run});

} // namespace
