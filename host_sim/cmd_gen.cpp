// imu-sim gen: a synthetic motion scenario through the MPU-6050 sensor model, written as a
// register trace (or a sample CSV) plus the ground-truth orientation.
#include <array>
#include <cstdio>
#include <string>
#include <vector>

#include "host_sim/lib/cli.hpp"
#include "host_sim/lib/command.hpp"
#include "host_sim/lib/estimate_csv.hpp"
#include "host_sim/lib/generate.hpp"
#include "host_sim/lib/import_csv.hpp"
#include "host_sim/lib/sample_csv_writer.hpp"
#include "host_sim/lib/trace_format.hpp"

namespace {

/// A register trace is built in memory (about 350 bytes per sample); CSV outputs stream.
constexpr std::size_t kMaxTraceSamples = 2'000'000;

bool ends_with(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() &&
           s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string description() {
    std::string text =
        "Synthetic motion through an MPU-6050 sensor model (docs/simulation.md). An\n"
        "output ending in .csv or .csv.gz is a sample CSV (the tests/data/broad\n"
        "format), anything else a register trace (docs/trace-format.md). --truth\n"
        "writes t_s,qw,qx,qy,qz,moving (moving = 1 after the initial rest) and the\n"
        "model's true gyro bias gyro_bias_x_rad_s,gyro_bias_y_rad_s,gyro_bias_z_rad_s,\n"
        "with the true sensor errors in `# true_accel_offset_g:`, `# true_accel_matrix:`\n"
        "(reading = matrix * f + offset, g) and `# true_gyro_matrix:` lines\n"
        "(reading = matrix * w + bias; row-major).\n"
        "scenarios:\n";
    for (const auto& s : imu_sim::scenarios()) {
        text += "  " + std::string(s.name) + std::string(12 - std::string(s.name).size(), ' ') +
                s.summary + "\n";
    }
    return text;
}

std::array<double, 3> bias_array(const imu_sim::Generator& generator) {
    const fusion::Vec3<double> b = generator.gyro_bias_rad_s();
    return {b.x, b.y, b.z};
}

/// The sensor model's true errors, for the truth file: accelerometer reading = matrix * f +
/// offset (g), gyro reading = matrix * w + bias (row-major), what `imu-sim calibrate` should
/// find.
imu_sim::Comments sensor_truth(const imu_sim::Generator& generator) {
    const fusion::Vec3<double> b = generator.model().accel_offset_g();
    char offset[128];
    std::snprintf(offset, sizeof offset, "%.9g %.9g %.9g", b.x, b.y, b.z);
    const auto text = [](const double(&m)[3][3]) {
        std::string out;
        for (const auto& row : m) {
            for (const double v : row) {
                char number[32];
                std::snprintf(number, sizeof number, "%s%.9g", out.empty() ? "" : " ", v);
                out += number;
            }
        }
        return out;
    };
    return {{"true_accel_offset_g", offset},
            {"true_accel_matrix", text(generator.model().accel_matrix())},
            {"true_gyro_matrix", text(generator.model().gyro_matrix())}};
}

imu_sim::Comments truth_comments(const imu_sim::Generator& generator) {
    imu_sim::Comments c{{"source", "imu-sim gen truth"}};
    for (auto& kv : sensor_truth(generator)) {
        c.push_back(std::move(kv));
    }
    return c;
}

/// Streams the rows to a sample CSV and the truth CSV.
bool write_csv(imu_sim::Generator& generator, const std::string& output,
               const std::optional<std::string>& truth_path, std::string& error) {
    auto samples = imu_sim::SampleCsvWriter::open(output, generator.header(), error);
    if (!samples) {
        return false;
    }
    std::optional<imu_sim::EstimateWriter> truth =
        truth_path ? imu_sim::EstimateWriter::open(*truth_path, error, truth_comments(generator),
                                                   true, true)
                   : std::nullopt;
    if (truth_path && !truth) {
        return false;
    }
    imu_sim::SamplesDigest digest;
    imu_sim::SampleRow row{};
    while (generator.next(row)) {
        samples->add(row);
        digest.add(row);
        if (truth) {
            truth->add({row.t_s, row.qw, row.qx, row.qy, row.qz}, row.moving,
                       bias_array(generator));
        }
    }
    if (!samples->commit(error)) {
        return false;
    }
    if (truth) {
        // The digest is known only at the end; readers take the line wherever it is.
        truth->add_comment("samples_digest", digest.text());
        return truth->commit(error);
    }
    return true;
}

/// Builds the rows in memory and writes the trace the driver would record reading them.
bool write_trace(imu_sim::Generator& generator, const std::string& output,
                 const std::optional<std::string>& truth_path, std::string& error) {
    imu_sim::SampleFile file = generator.header();
    file.rows.reserve(generator.count());
    std::vector<imu_sim::TruthRow> truth_rows;
    imu_sim::SampleRow row{};
    while (generator.next(row)) {
        file.rows.push_back(row);
        if (truth_path) {
            truth_rows.push_back(
                {{row.t_s, row.qw, row.qx, row.qy, row.qz}, row.moving, bias_array(generator)});
        }
    }
    auto imported = imu_sim::import_samples(file, "imu-sim gen");
    if (!imported.trace) {
        error = imported.error;
        return false;
    }
    if (!imu_sim::save_trace(output, *imported.trace, error)) {
        return false;
    }
    if (!truth_path) {
        return true;
    }
    imu_sim::Comments comments = truth_comments(generator);
    comments.emplace_back("samples_digest", imu_sim::samples_digest(file));
    return imu_sim::write_truth_csv(*truth_path, truth_rows, error, comments);
}

int run(const std::vector<std::string>& args) {
    imu_sim::cli::Parser parser(
        "gen", "gen --scenario NAME -o TRACE|CSV [--truth TRUTH.csv] [options]",
        {{"scenario", '\0', "NAME", "motion scenario (required; listed above)"},
         {"output", 'o', "FILE", "trace, or sample CSV if it ends in .csv[.gz] (required)"},
         {"truth", '\0', "FILE", "also write the true orientation (t_s,qw,qx,qy,qz,moving)"},
         {"duration", '\0', "S", "seconds to generate (default 30, at most 86400)"},
         {"seed", '\0', "N", "random seed, 0..2^64-1 (default 1)"},
         {"sensor-seed", '\0', "N",
          "the sensor model's own seed (default: from --seed); the same sensor in other "
          "motions"},
         {"rest", '\0', "S",
          "initial rest in seconds (default 10: the board kept still at "
          "power-up, long enough for the gyro bias to be learned)"},
         {"rate", '\0', "HZ", "sample rate, 1..8000 (default 200)"},
         {"accel-fs", '\0', "G", "accelerometer range 2|4|8|16 (default 4)"},
         {"gyro-fs", '\0', "DPS", "gyro range 250|500|1000|2000 (default 500)"},
         {"rate-dps", '\0', "DPS", "rotate-x/y/z: the rotation rate (default 90)"},
         {"roll", '\0', "DEG", "static/shake: tilt about x (default: random from the seed)"},
         {"pitch", '\0', "DEG", "static/shake: tilt about y (default: random from the seed)"},
         {"ideal", '\0', "", "ideal sensor: only quantisation and saturation"},
         {"no-gyro-bias", '\0', "",
          "no gyro bias (offset, drift, temperature term); all else and every random draw "
          "as with it"}},
        description());
    int exit_code = 0;
    const auto parsed = parser.parse_or_exit(args, exit_code);
    if (!parsed) {
        return exit_code;
    }
    const auto scenario_name = parsed->get("scenario");
    const auto output = parsed->get("output");
    if (!scenario_name || !output || !parsed->positionals().empty()) {
        return parser.usage_error("--scenario and -o are required, and nothing else is expected");
    }
    imu_sim::ScenarioOptions scenario;
    imu_sim::SensorModelConfig sensor;
    scenario.name = *scenario_name;
    scenario.rest_s = 10.0;
    long long accel_fs = sensor.accel_fs_g;
    long long gyro_fs = sensor.gyro_fs_dps;
    std::string error;
    std::uint64_t sensor_seed = 0;
    if (!imu_sim::cli::get_number(*parsed, "duration", scenario.duration_s, error, 1e-6, 86400.0) ||
        !imu_sim::cli::get_u64(*parsed, "seed", scenario.seed, error) ||
        !imu_sim::cli::get_u64(*parsed, "sensor-seed", sensor_seed, error) ||
        !imu_sim::cli::get_number(*parsed, "rate", sensor.sample_rate_hz, error, 1.0, 8000.0) ||
        !imu_sim::cli::get_integer(*parsed, "accel-fs", accel_fs, error, 2, 16) ||
        !imu_sim::cli::get_integer(*parsed, "gyro-fs", gyro_fs, error, 250, 2000) ||
        !imu_sim::cli::get_number(*parsed, "rate-dps", scenario.rate_dps, error, -1e4, 1e4) ||
        !imu_sim::cli::get_number(*parsed, "roll", scenario.roll_deg, error, -360.0, 360.0) ||
        !imu_sim::cli::get_number(*parsed, "pitch", scenario.pitch_deg, error, -360.0, 360.0) ||
        !imu_sim::cli::get_number(*parsed, "rest", scenario.rest_s, error, 0.0, 86400.0)) {
        return parser.usage_error(error);
    }
    scenario.tilt_given = parsed->has("roll") || parsed->has("pitch");
    if (accel_fs != 2 && accel_fs != 4 && accel_fs != 8 && accel_fs != 16) {
        return parser.usage_error("--accel-fs: expected 2, 4, 8 or 16, got '" +
                                  *parsed->get("accel-fs") + "'");
    }
    if (gyro_fs != 250 && gyro_fs != 500 && gyro_fs != 1000 && gyro_fs != 2000) {
        return parser.usage_error("--gyro-fs: expected 250, 500, 1000 or 2000, got '" +
                                  *parsed->get("gyro-fs") + "'");
    }
    sensor.accel_fs_g = static_cast<int>(accel_fs);
    sensor.gyro_fs_dps = static_cast<int>(gyro_fs);
    sensor.ideal = parsed->has("ideal");
    sensor.gyro_bias = !parsed->has("no-gyro-bias");
    if (parsed->has("sensor-seed")) {
        sensor.seed = sensor_seed;
    }
    const auto truth = parsed->get("truth");
    if (!imu_sim::io::check_distinct({}, {*output, truth.value_or("")}, error)) {
        return parser.failure(error);
    }
    auto generator = imu_sim::Generator::create(scenario, sensor, error);
    if (!generator) {
        return parser.usage_error(error);
    }
    const bool csv = ends_with(*output, ".csv") || ends_with(*output, ".csv.gz") ||
                     imu_sim::io::is_stdout(*output);
    if (!csv && generator->count() > kMaxTraceSamples) {
        return parser.usage_error(
            "a register trace is built in memory: at most " + std::to_string(kMaxTraceSamples) +
            " samples, and --duration x --rate gives " + std::to_string(generator->count()) +
            "; write a .csv output instead (streamed, any length)");
    }
    if (!(csv ? write_csv(*generator, *output, truth, error)
              : write_trace(*generator, *output, truth, error))) {
        return parser.failure(error);
    }
    std::fprintf(stderr, "imu-sim gen: %s, %zu samples at %g Hz -> %s\n", scenario.name.c_str(),
                 generator->count(), sensor.sample_rate_hz, output->c_str());
    return 0;
}

const bool registered = imu_sim::register_command(
    {"gen", "synthetic motion through an MPU-6050 model -> trace + truth", &run});

} // namespace
