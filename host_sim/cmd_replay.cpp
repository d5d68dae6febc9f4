// imu-sim replay: runs the firmware application over the host HAL (host_sim/lib/app_replay.hpp)
// on a register trace or a sample CSV (gzip'd or plain; imported into the trace the driver would
// produce): driver, filter bank, protocol, then the decoder. Writes the estimate CSV
// `t_s,qw,qx,qy,qz`, one row per sample, as the protocol carried it (and `imu-sim qemu`
// decodes it), at the source rows' times, and with --uart-out the UART bytes. --direct instead
// runs the filter alone on a sample CSV at full precision (host_sim/lib/filter_replay.hpp), with
// --set overrides, and with --bias the filter's gyro bias estimate per row in the columns that
// `gen --truth` uses for the sensor model's true bias, so that the two files compare row by row.
#include <unistd.h>

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "host_sim/lib/app_replay.hpp"
#include "host_sim/lib/calibration_file.hpp"
#include "host_sim/lib/cli.hpp"
#include "host_sim/lib/command.hpp"
#include "host_sim/lib/file_io.hpp"
#include "host_sim/lib/filter_replay.hpp"
#include "host_sim/lib/replay_input.hpp"

namespace {

using imu_sim::cli::Parser;

/// The application path (driver + filter bank + protocol over the host HAL).
int run_through_app(const Parser& parser, const std::string& in,
                    const imu_sim::FilterOptions& options, protocol::OutputMode mode,
                    bool sensor_values, const std::string& output,
                    const std::optional<std::string>& uart_out,
                    const std::optional<std::string>& calibration) {
    const auto loaded = imu_sim::load_replay_input(in);
    if (!loaded.trace) {
        return parser.failure(loaded.error);
    }
    imu_sim::AppReplayOptions app;
    app.filter = imu_sim::filter_name(options.kind);
    app.mode = mode;
    app.sensor_values = sensor_values;
    if (calibration) {
        std::string error;
        app.calibration = imu_sim::calibration::read_calibration_file(*calibration, error);
        if (!app.calibration) {
            return parser.failure(error);
        }
    }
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
            char text[64];
            std::snprintf(text, sizeof text, "--beta %g: out of the float range", *options.beta);
            return parser.usage_error(text);
        }
    }
    auto result = imu_sim::replay_through_app(*loaded.trace, in, app);
    if (!result.error.empty()) {
        return parser.failure(result.error);
    }
    imu_sim::to_source_times(loaded, result.rows);
    std::string error;
    if (uart_out && !imu_sim::io::write_file(*uart_out, result.uart, error)) {
        return parser.failure(error);
    }
    if (!imu_sim::write_estimate_csv(output, result.rows, error,
                                     imu_sim::estimate_comments(loaded, in))) {
        return parser.failure(error);
    }
    std::fprintf(stderr,
                 "replay: %zu transactions, %zu estimates, filter %s; %u read errors, %llu "
                 "samples missed\n",
                 result.records, result.rows.size(), app.filter.c_str(),
                 result.counters.read_errors,
                 static_cast<unsigned long long>(result.counters.missed));
    return 0;
}

/// The estimates, with the filter's bias estimate per row when `with_bias`.
bool write_direct(const std::string& output, const imu_sim::ReplayResult& result, bool with_bias,
                  const imu_sim::Comments& comments, std::string& error) {
    if (!with_bias) {
        return imu_sim::write_estimate_csv(output, result.rows, error, comments);
    }
    auto writer = imu_sim::EstimateWriter::open(output, error, comments, false, true);
    if (!writer) {
        return false;
    }
    for (std::size_t i = 0; i < result.rows.size(); ++i) {
        writer->add(result.rows[i], true, result.bias_rad_s[i]);
    }
    return writer->commit(error);
}

int run(const std::vector<std::string>& args) {
    std::string names;
    for (const auto& n : imu_sim::filter_names()) {
        names += (names.empty() ? "" : ", ") + n;
    }
    Parser parser(
        "replay", "replay TRACE|SAMPLES.csv[.gz] -o ESTIMATE.csv [options]",
        {{"output", 'o', "FILE", "estimate CSV to write (t_s,qw,qx,qy,qz); '-' = stdout"},
         {"filter", '\0', "NAME", names + " (default robust)"},
         {"beta", '\0', "B", "gradient gain in rad/s (default: the variant's)"},
         {"mode", '\0', "MODE", "UART protocol: binary (default) or text"},
         {"uart-out", '\0', "FILE", "also keep the application's UART bytes"},
         {"raw", '\0', "", "the application's sensor-value output on (as `raw on`)"},
         {"calibration", '\0', "CAL.json",
          "correct every sample before the filter (imu-sim calibrate -o CAL.json)"},
         {"direct", '\0', "", "the filter alone on a sample CSV (full precision)"},
         {"set", '\0', "K=V[,K=V]",
          "with --direct: override settings (fusion/filter/settings.hpp)"},
         {"bias", '\0', "",
          "with --direct: add the filter's gyro bias estimate (gyro_bias_*_rad_s)"}},
        "Runs the firmware application (driver, filter, protocol) over the host HAL on a register\n"
        "trace or a sample CSV, and writes the decoded estimates at the input rows' times.");
    int exit_code = 0;
    const auto parsed = parser.parse_or_exit(args, exit_code);
    if (!parsed) {
        return exit_code;
    }
    if (parsed->positionals().size() != 1 || !parsed->has("output")) {
        return parser.usage_error("expected one TRACE or SAMPLES file and -o ESTIMATE");
    }
    imu_sim::FilterOptions options;
    if (const auto name = parsed->get("filter")) {
        const auto kind = imu_sim::filter_from_name(*name);
        if (!kind) {
            return parser.usage_error("unknown filter '" + *name + "' (expected one of " + names +
                                      ")");
        }
        options.kind = *kind;
    }
    std::string error;
    double beta = 0.0;
    if (!imu_sim::cli::get_number(*parsed, "beta", beta, error, 0.0, 1e300)) {
        return parser.usage_error(error);
    }
    if (parsed->has("beta")) {
        options.beta = beta;
    }
    if (const auto set = parsed->get("set")) {
        if (!imu_sim::parse_settings_overrides(*set, options, error)) {
            return parser.usage_error(error);
        }
    }
    const std::string& in = parsed->positionals()[0];
    const std::string output = *parsed->get("output");
    const auto uart_out = parsed->get("uart-out");
    if (!imu_sim::io::check_distinct({in, parsed->get("calibration").value_or("")},
                                     {output, uart_out.value_or("")}, error)) {
        return parser.failure(error);
    }
    if (!parsed->has("direct")) {
        if (parsed->has("set")) {
            return parser.usage_error("--set needs --direct (the application uses the settings "
                                      "compiled into the firmware)");
        }
        if (parsed->has("bias")) {
            return parser.usage_error("--bias needs --direct (the application's output carries "
                                      "no bias estimate)");
        }
        std::string mode_name = "binary";
        if (!imu_sim::cli::get_choice(*parsed, "mode", mode_name, {"binary", "text"}, error)) {
            return parser.usage_error(error);
        }
        const protocol::OutputMode mode =
            mode_name == "text" ? protocol::OutputMode::Text : protocol::OutputMode::Binary;
        return run_through_app(parser, in, options, mode, parsed->has("raw"), output, uart_out,
                               parsed->get("calibration"));
    }
    if (parsed->has("uart-out") || parsed->has("mode") || parsed->has("raw") ||
        parsed->has("calibration")) {
        return parser.usage_error("--uart-out, --mode, --raw and --calibration need the "
                                  "application path (drop --direct)");
    }
    const auto loaded = imu_sim::load_sample_csv(in);
    if (!loaded.file) {
        return parser.failure(loaded.error);
    }
    const auto result = imu_sim::replay_samples(*loaded.file, options);
    if (!result.error.empty()) {
        return parser.failure(in + ": " + result.error);
    }
    const imu_sim::Comments comments = {{"input", in},
                                        {"samples_digest", imu_sim::samples_digest(*loaded.file)}};
    if (!write_direct(output, result, parsed->has("bias"), comments, error)) {
        return parser.failure(error);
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
