#include "host_sim/lib/app_replay.hpp"

#include "firmware/app/filter_bank.hpp"
#include "firmware/images/replay_settings.hpp"
#include "hal/host/replay_bus.hpp"
#include "hal/trace/config.hpp"
#include "hal/trace/record_clock.hpp"
#include "host_sim/lib/decode_session.hpp"

namespace imu_sim {
namespace {

/// The replay's clock: the time of the record replayed last, as in the emulated image.
using Clock = hal::trace::RecordClock<hal::host::ReplayBus>;

template <class Filters>
AppReplayResult run(const hal::host::Trace& trace, const std::string& name,
                    const app::AppSettings& settings, app::FilterChoice choice,
                    const AppReplayOptions& options) {
    AppReplayResult out;
    hal::host::ReplayBus bus{hal::host::ReplayBus::Borrow{}, trace.records, name};
    Clock clock{bus};
    UartString uart;
    app::AppSettings s = settings;
    s.mode = options.mode;
    s.sensor_values = options.sensor_values;
    if (options.beta) {
        // As the firmware's `beta` command: the float filters take a new gain, the fixed-point
        // ones run with compile-time coefficients.
        s.filters.classic.beta = *options.beta;
        s.filters.robust.beta = *options.beta;
        if (!Filters::kFloat || !app::is_valid(s)) {
            out.error = "--beta " + std::to_string(*options.beta) + " rejected by the " +
                        options.filter + " filter";
            return out;
        }
    }
    using Calibration = mpu6050::CalibrationModel<typename Filters::Scalar>;
    app::Application<hal::host::ReplayBus, Clock, UartString, Filters, Calibration> application{
        bus, clock, uart, s, Filters::coefficients(s.filters)};
    application.set_calibration(
        Calibration::from(options.calibration.value_or(mpu6050::SensorCalibration{})));
    if (!application.filters().select(choice)) {
        out.error = name + ": filter " + options.filter + " is not available";
        return out;
    }
    if (!application.bring_up().ok() && !bus.mismatch()) {
        out.error = name + ": sensor bring-up failed over the trace";
    }
    const std::size_t total = trace.records.size();
    // A driver that gave up (fatal: the bus stayed stuck after a recovery) no longer touches the
    // bus, so the rest of the trace would never be consumed: stop and say where.
    for (std::size_t steps = 0;
         out.error.empty() && !bus.mismatch() && !application.health().fatal && bus.remaining() > 0;
         ++steps) {
        (void)application.step();
        if (options.progress && steps % 20'000 == 0) {
            options.progress(bus.position(), total);
        }
    }
    if (options.progress) {
        options.progress(total, total);
    }
    if (bus.mismatch()) {
        out.error = *bus.mismatch();
    } else if (out.error.empty() && application.health().fatal && bus.remaining() > 0) {
        const hal::host::TraceRecord& next = trace.records[bus.position()];
        out.error = name + ":" + std::to_string(next.line) +
                    ": the driver gave up (bus stuck after a failed recovery); " +
                    std::to_string(bus.remaining()) + " records not replayed";
    }
    out.records = bus.position();
    out.counters = application.counters();
    out.health = application.health();
    out.uart = std::move(uart.bytes);
    return out;
}

/// The trace's `@config:` line, read as the emulated image reads it.
hal::trace::Config trace_config(const hal::host::Trace& trace) {
    const auto value = trace.meta("config");
    return value ? hal::trace::parse_config({value->data(), value->size()}) : hal::trace::Config{};
}

/// The trace's `@address:` (`0xNN`, 7 bits), if it says one: the sensor's address on the bus
/// (0x69 with AD0 high, as `imu-sim live --address` records it).
std::optional<std::uint8_t> trace_address(const hal::host::Trace& trace) {
    const auto value = trace.meta("address");
    if (!value || value->size() != 4 || value->compare(0, 2, "0x") != 0) {
        return std::nullopt;
    }
    const auto hex = [](char c) {
        return c >= '0' && c <= '9'   ? c - '0'
               : c >= 'a' && c <= 'f' ? c - 'a' + 10
               : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                      : -1;
    };
    const int hi = hex((*value)[2]);
    const int lo = hex((*value)[3]);
    if (hi < 0 || lo < 0 || hi * 16 + lo > hal::kI2cAddressMax) {
        return std::nullopt;
    }
    return static_cast<std::uint8_t>(hi * 16 + lo);
}

} // namespace

std::optional<app::FilterChoice> app_filter(const std::string& name, std::string& error) {
    for (auto c : {app::FilterChoice::Classic, app::FilterChoice::Robust,
                   app::FilterChoice::ClassicFixed, app::FilterChoice::RobustFixed}) {
        if (name == app::to_string(c)) {
            return c;
        }
    }
    error = "unknown filter '" + name + "' (classic, robust, classic-fixed, robust-fixed)";
    return std::nullopt;
}

bool is_fixed(app::FilterChoice choice) {
    return choice == app::FilterChoice::ClassicFixed || choice == app::FilterChoice::RobustFixed;
}

AppReplayResult replay_through_app(const hal::host::Trace& trace, const std::string& name,
                                   const AppReplayOptions& options) {
    const auto config = trace_config(trace);
    auto settings =
        app::replay_settings(config.gyro_fs_dps, config.accel_fs_g, config.sample_rate_hz);
    AppReplayResult out;
    if (!settings.ok) {
        out.error = name + ": " + settings.error;
        return out;
    }
    if (const auto address = trace_address(trace)) {
        settings.settings.sensor.address = *address;
    }
    const auto choice = app_filter(options.filter, out.error);
    if (!choice) {
        return out;
    }
    out = is_fixed(*choice)
              ? run<app::FilterBank<fusion::fixed::Q24>>(trace, name, settings.settings, *choice,
                                                         options)
              : run<app::FilterBank<float>>(trace, name, settings.settings, *choice, options);
    if (!out.error.empty()) {
        return out;
    }
    const auto decoded = decode::decode_bytes(out.uart, options.mode == protocol::OutputMode::Binary
                                                            ? decode::StreamMode::Binary
                                                            : decode::StreamMode::Text);
    out.rows = decoded.rows;
    return out;
}

} // namespace imu_sim
