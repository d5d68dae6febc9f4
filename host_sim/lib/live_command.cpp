#include "host_sim/lib/live_command.hpp"

#include <cstdio>
#include <cstring>
#include <optional>

#include "hal/linux/kernel_io.hpp"
#include "hal/linux/monotonic_clock.hpp"
#include "host_sim/lib/app_replay.hpp"
#include "host_sim/lib/calibration_file.hpp"
#include "host_sim/lib/cli.hpp"
#include "host_sim/lib/decode_output.hpp"
#include "host_sim/lib/estimate_csv.hpp"
#include "host_sim/lib/file_io.hpp"
#include "host_sim/lib/stop_signals.hpp"
#include "host_sim/lib/trace_format.hpp"

namespace imu_sim {
namespace {

class MonotonicTime final : public LiveTime {
  public:
    std::uint64_t now_us() override { return clock_.now_us(); }
    void sleep_until_us(std::uint64_t t_us) override { clock_.sleep_until_us(t_us); }

  private:
    hal::linux_os::MonotonicClock clock_;
};

std::unique_ptr<hal::linux_os::I2cDevIo> open_kernel(const std::string& path,
                                                     std::uint32_t timeout_ms, std::string& error) {
    const auto fd = hal::linux_os::KernelIo::open(path.c_str(), timeout_ms);
    if (!fd.ok()) {
        const hal::linux_os::OpenError e = fd.error();
        error = path + ": " + hal::linux_os::to_string(e.step);
        if (e.errno_value != 0) {
            error += std::string(": ") + std::strerror(e.errno_value);
        }
        return nullptr;
    }
    return std::make_unique<hal::linux_os::KernelIo>(fd.value());
}

/// 0x68 or 0x69 (the MPU-6050's two addresses, AD0 low or high).
std::optional<std::uint8_t> parse_address(const std::string& text) {
    if (text == "0x68" || text == "0x69") {
        return static_cast<std::uint8_t>(text == "0x68" ? 0x68 : 0x69);
    }
    return std::nullopt;
}

} // namespace

LiveDevice kernel_device() {
    static MonotonicTime time;
    return LiveDevice{&open_kernel, &time};
}

int live_command(const std::vector<std::string>& args, const LiveDevice& device) {
    std::string names;
    for (const auto& n : filter_names()) {
        names += (names.empty() ? "" : ", ") + n;
    }
    cli::Parser parser(
        "live", "live --i2c /dev/i2c-N -o ESTIMATE.csv [--record TRACE] [options]",
        {{"i2c", '\0', "DEV", "the I2C bus's i2c-dev device, e.g. /dev/i2c-1"},
         {"output", 'o', "FILE", "where the rows go, as decode writes them; '-' = stdout"},
         {"format", '\0', "F",
          "csv (default: t_s,qw,qx,qy,qz,seq,flags) or plotter (roll:..,pitch:..,yaw:..,incl:..)"},
         {"address", '\0', "A", "the sensor's address: 0x68 (AD0 low, default) or 0x69"},
         {"rate", '\0', "HZ", "sample rate (default 200)"},
         {"filter", '\0', "NAME", names + " (default robust)"},
         {"mode", '\0', "MODE",
          "protocol between application and decoder: binary (default) or "
          "text"},
         {"record", '\0', "TRACE", "save the bus traffic as a register trace (imu-sim replay)"},
         {"calibration", '\0', "CAL.json",
          "correct every sample before the filter (imu-sim calibrate -o CAL.json)"},
         {"uart-out", '\0', "FILE", "also keep the application's UART bytes"},
         {"timeout", '\0', "MS", "per-transfer timeout, in 10 ms steps (default 100)"},
         {"duration", '\0', "S", "stop after S seconds"},
         {"samples", '\0', "N", "stop after N estimates"}},
        "Runs the firmware application (driver, filter, protocol) on a Linux I2C bus, paced by\n"
        "the monotonic clock, and writes the estimates as `imu-sim decode` does (flushed per row\n"
        "to a terminal or pipe, at least every 100 ms to a file). Stops at --duration, --samples\n"
        "or Ctrl-C (exit status 0, all rows kept), then prints the counters. A --record trace\n"
        "replays on any PC: `imu-sim replay TRACE` gives the same rows.");
    int exit_code = 0;
    const auto parsed = parser.parse_or_exit(args, exit_code);
    if (!parsed) {
        return exit_code;
    }
    if (!parsed->positionals().empty()) {
        return parser.usage_error("unexpected argument '" + parsed->positionals()[0] + "'");
    }
    if (!parsed->has("i2c") || !parsed->has("output")) {
        return parser.usage_error("expected --i2c /dev/i2c-N and -o ESTIMATE.csv");
    }
    LiveOptions options;
    options.device = *parsed->get("i2c");
    std::string error;
    long long rate = options.rate_hz;
    long long timeout_ms = 100;
    long long samples = 0;
    double duration = 0.0;
    std::string mode = "binary";
    std::string format = "csv";
    if (!cli::get_choice(*parsed, "format", format, {"csv", "plotter"}, error) ||
        !cli::get_integer(*parsed, "rate", rate, error, 1, 1000) ||
        !cli::get_integer(*parsed, "timeout", timeout_ms, error, 10, 60'000) ||
        !cli::get_integer(*parsed, "samples", samples, error, 1, 1LL << 62) ||
        !cli::get_number(*parsed, "duration", duration, error, 1e-3, 1e9) ||
        !cli::get_choice(*parsed, "mode", mode, {"binary", "text"}, error)) {
        return parser.usage_error(error);
    }
    options.rate_hz = static_cast<std::uint32_t>(rate);
    options.mode = mode == "text" ? protocol::OutputMode::Text : protocol::OutputMode::Binary;
    if (const auto a = parsed->get("address")) {
        const auto address = parse_address(*a);
        if (!address) {
            return parser.usage_error("--address: expected 0x68 or 0x69, got '" + *a + "'");
        }
        options.address = *address;
    }
    if (const auto f = parsed->get("filter")) {
        options.filter = *f;
    }
    if (!app_filter(options.filter, error)) {
        return parser.usage_error(error);
    }
    (void)live_settings(options, error);
    if (!error.empty()) {
        return parser.usage_error(error);
    }
    if (parsed->has("samples")) {
        options.max_samples = static_cast<std::uint64_t>(samples);
    }
    if (parsed->has("duration")) {
        options.max_seconds = duration;
    }
    const std::string output = *parsed->get("output");
    const auto record = parsed->get("record");
    const auto uart_out = parsed->get("uart-out");
    const auto calibration = parsed->get("calibration");
    if (!io::check_distinct({options.device, calibration.value_or("")},
                            {output, record.value_or(""), uart_out.value_or("")}, error)) {
        return parser.failure(error);
    }
    if (calibration) {
        options.calibration = calibration::read_calibration_file(*calibration, error);
        if (!options.calibration) {
            return parser.failure(error);
        }
    }

    const auto bus = device.open(options.device, static_cast<std::uint32_t>(timeout_ms), error);
    if (!bus) {
        return parser.failure(error);
    }
    auto writer = decode::RowWriter::open(
        output, format == "plotter" ? decode::RowFormat::Plotter : decode::RowFormat::Csv, error);
    if (!writer) {
        return parser.failure(error);
    }
    std::FILE* report = writer->to_stdout() ? stderr : stdout;
    std::atomic<bool>& stop = install_stop_signals();
    options.stop = &stop;
    options.on_message = [](const std::string& text) {
        std::fprintf(stderr, "device: %s\n", text.c_str());
    };
    // A failed write stops the run (commit() then reports it), as in decode.
    options.on_sample = [&](const decode::DecodedSample& sample, const decode::DecodeStats&) {
        if (!writer->add(sample)) {
            stop.store(true);
        }
    };
    options.on_idle = [&]() {
        if (!writer->flush_if_due()) {
            stop.store(true);
        }
    };

    const LiveRun run = run_live(*bus, *device.time, options);
    // The rows and the recording are kept whatever ended the run: a failed run's trace is the
    // record of what went wrong.
    std::string commit_error;
    bool written = writer->commit(commit_error);
    if (written && record && !save_trace(*record, run.trace, commit_error)) {
        written = false;
    }
    if (written && uart_out && !io::write_file(*uart_out, run.uart, commit_error)) {
        written = false;
    }
    std::fprintf(report, "live: %s at 0x%02X, filter %s\n%s", options.device.c_str(),
                 options.address, options.filter.c_str(), format_live_summary(run).c_str());
    if (!run.error.empty()) {
        std::string reason = run.error;
        if (run.last_errno != 0) {
            reason += std::string(" (last bus error: ") + std::strerror(run.last_errno) + ")";
        }
        return parser.failure(reason);
    }
    if (!written) {
        return parser.failure(commit_error);
    }
    return cli::kExitOk;
}

} // namespace imu_sim
