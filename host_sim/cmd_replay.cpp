// imu-sim replay: runs a Madgwick variant over a sample CSV (gzip'd or plain) and writes the
// estimate CSV `t_s,qw,qx,qy,qz`, one row per input sample, at full precision (the filter run
// directly: host_sim/lib/filter_replay.hpp). With --uart-out the input (sample CSV or register
// trace) instead goes through the whole firmware application over the host HAL
// (host_sim/lib/app_replay.hpp): driver, filter bank, protocol; the UART bytes are written to
// FILE and the estimate CSV holds what the protocol carried, as `imu-sim qemu` decodes it.
#include <cstdio>
#include <string>
#include <vector>

#include <fstream>

#include "host_sim/lib/app_replay.hpp"
#include "host_sim/lib/cli.hpp"
#include "host_sim/lib/command.hpp"
#include "host_sim/lib/filter_replay.hpp"
#include "host_sim/lib/replay_input.hpp"

namespace {

/// --uart-out: the application path (driver + filter bank + protocol over the host HAL).
int run_through_app(const std::string& in, const imu_sim::FilterOptions& options,
                    const std::string& output, const std::string& uart_out) {
    const auto loaded = imu_sim::load_replay_input(in);
    if (!loaded.trace) {
        std::fprintf(stderr, "imu-sim replay: %s\n", loaded.error.c_str());
        return 1;
    }
    imu_sim::AppReplayOptions app;
    app.filter = imu_sim::filter_name(options.kind);
    if (options.beta) {
        app.beta = static_cast<float>(*options.beta);
    }
    const auto result = imu_sim::replay_through_app(*loaded.trace, in, app);
    if (!result.error.empty()) {
        std::fprintf(stderr, "imu-sim replay: %s\n", result.error.c_str());
        return 1;
    }
    std::ofstream uart(uart_out, std::ios::binary);
    uart << result.uart;
    if (!uart) {
        std::fprintf(stderr, "imu-sim replay: %s: cannot write\n", uart_out.c_str());
        return 1;
    }
    std::string error;
    if (!imu_sim::write_estimate_csv(output, result.rows, error)) {
        std::fprintf(stderr, "imu-sim replay: %s\n", error.c_str());
        return 1;
    }
    std::fprintf(stderr, "replay (application): %zu records, %zu estimates, filter %s\n",
                 result.records, result.rows.size(), app.filter.c_str());
    return 0;
}

int run(const std::vector<std::string>& args) {
    std::string names;
    for (const auto& n : imu_sim::filter_names()) {
        names += (names.empty() ? "" : ", ") + n;
    }
    imu_sim::cli::Parser parser(
        "imu-sim replay SAMPLES.csv[.gz] [--filter NAME] [--beta B] -o ESTIMATE.csv",
        {{"filter", '\0', true, "NAME  " + names + " (default robust)"},
         {"beta", '\0', true, "B     gradient gain in rad/s (default: the variant's)"},
         {"set", '\0', true, "K=V[,K=V] override settings (fields of fusion/filter/settings.hpp)"},
         {"output", 'o', true, "FILE  estimate CSV to write (t_s,qw,qx,qy,qz)"},
         {"uart-out", '\0', true, "FILE  run the firmware application instead; keep its UART bytes"}});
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
    if (const auto set = parsed->get("set")) {
        std::string error;
        if (!imu_sim::parse_settings_overrides(*set, options, error)) {
            std::fprintf(stderr, "imu-sim replay: %s\n", error.c_str());
            return 2;
        }
    }
    const std::string& in = parsed->positionals()[0];
    if (const auto uart_out = parsed->get("uart-out")) {
        return run_through_app(in, options, *parsed->get("output"), *uart_out);
    }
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
