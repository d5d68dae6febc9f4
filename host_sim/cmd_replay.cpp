// imu-sim replay: runs the firmware application over the host HAL (host_sim/lib/app_replay.hpp)
// on a register trace or a sample CSV (gzip'd or plain; imported into the trace the driver would
// produce): driver, filter bank, protocol, then the decoder. Writes the estimate CSV
// `t_s,qw,qx,qy,qz`, one row per sample, as the protocol carried it (and `imu-sim qemu`
// decodes it), and with --uart-out the UART bytes. --direct instead runs the filter alone on a
// sample CSV at full precision (host_sim/lib/filter_replay.hpp), with --set overrides.
#include <unistd.h>

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <fstream>

#include "host_sim/lib/app_replay.hpp"
#include "host_sim/lib/cli.hpp"
#include "host_sim/lib/command.hpp"
#include "host_sim/lib/filter_replay.hpp"
#include "host_sim/lib/replay_input.hpp"

namespace {

/// The application path (driver + filter bank + protocol over the host HAL).
int run_through_app(const std::string& in, const imu_sim::FilterOptions& options,
                    protocol::OutputMode mode, const std::string& output,
                    const std::optional<std::string>& uart_out) {
    const auto loaded = imu_sim::load_replay_input(in);
    if (!loaded.trace) {
        std::fprintf(stderr, "imu-sim replay: %s\n", loaded.error.c_str());
        return 1;
    }
    imu_sim::AppReplayOptions app;
    app.filter = imu_sim::filter_name(options.kind);
    app.mode = mode;
    if (isatty(STDERR_FILENO) != 0 && loaded.trace->records.size() > 200'000) {
        app.progress = [](std::size_t done, std::size_t total) {
            const int percent =
                static_cast<int>(100.0 * static_cast<double>(done) / static_cast<double>(total));
            std::fprintf(stderr, "\rreplay: [%-50s] %3d%%",
                         std::string(static_cast<std::size_t>(percent / 2), '#').c_str(), percent);
            if (done == total) {
                std::fputc('\n', stderr);
            }
        };
    }
    if (options.beta) {
        app.beta = imu_sim::cli::to_float(*options.beta);
        if (!app.beta) {
            std::fprintf(stderr, "imu-sim replay: --beta %g: out of the float range\n",
                         *options.beta);
            return 2;
        }
    }
    auto result = imu_sim::replay_through_app(*loaded.trace, in, app);
    imu_sim::use_row_times(loaded, result.rows);
    if (!result.error.empty()) {
        std::fprintf(stderr, "imu-sim replay: %s\n", result.error.c_str());
        return 1;
    }
    if (uart_out) {
        std::ofstream uart(*uart_out, std::ios::binary);
        uart << result.uart;
        if (!uart) {
            std::fprintf(stderr, "imu-sim replay: %s: cannot write\n", uart_out->c_str());
            return 1;
        }
    }
    std::string error;
    if (!imu_sim::write_estimate_csv(output, result.rows, error)) {
        std::fprintf(stderr, "imu-sim replay: %s\n", error.c_str());
        return 1;
    }
    std::fprintf(stderr,
                 "replay: %zu transactions, %zu estimates, filter %s; %u read errors, %u "
                 "samples missed\n",
                 result.records, result.rows.size(), app.filter.c_str(),
                 result.counters.read_errors, result.counters.missed);
    return 0;
}

int run(const std::vector<std::string>& args) {
    std::string names;
    for (const auto& n : imu_sim::filter_names()) {
        names += (names.empty() ? "" : ", ") + n;
    }
    imu_sim::cli::Parser parser(
        "imu-sim replay TRACE|SAMPLES.csv[.gz] [--filter NAME] [--beta B] [--mode text|binary] "
        "-o ESTIMATE.csv [--uart-out BYTES]",
        {{"filter", '\0', true, "NAME  " + names + " (default robust)"},
         {"beta", '\0', true, "B     gradient gain in rad/s (default: the variant's)"},
         {"mode", '\0', true, "M     UART protocol: binary (default) or text"},
         {"output", 'o', true, "FILE  estimate CSV to write (t_s,qw,qx,qy,qz)"},
         {"uart-out", '\0', true, "FILE  keep the application's UART bytes"},
         {"direct", '\0', false, "      the filter alone on a sample CSV (full precision)"},
         {"set", '\0', true,
          "K=V[,K=V] with --direct: override settings (fusion/filter/settings.hpp)"}});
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
    if (!parsed->has("direct")) {
        if (parsed->has("set")) {
            std::fprintf(stderr, "imu-sim replay: --set needs --direct (the application uses "
                                 "the settings compiled into the firmware)\n");
            return 2;
        }
        protocol::OutputMode mode = protocol::OutputMode::Binary;
        const std::string mode_name = parsed->get("mode").value_or("binary");
        if (mode_name == "text") {
            mode = protocol::OutputMode::Text;
        } else if (mode_name != "binary") {
            std::fprintf(stderr, "imu-sim replay: --mode must be binary or text, got '%s'\n",
                         mode_name.c_str());
            return 2;
        }
        return run_through_app(in, options, mode, *parsed->get("output"), parsed->get("uart-out"));
    }
    if (parsed->has("uart-out") || parsed->has("mode")) {
        std::fprintf(stderr, "imu-sim replay: --uart-out and --mode need the application path "
                             "(drop --direct)\n");
        return 2;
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
    std::fprintf(stderr, "replay (direct): %zu samples, filter %s, %u rejected\n",
                 result.rows.size(), imu_sim::filter_name(options.kind), result.rejected);
    return 0;
}

const bool registered =
    imu_sim::register_command({"replay",
                               "run the firmware application over a trace or CSV, "
                               "write the estimate",
                               &run});

} // namespace
