#include "host_sim/lib/live.hpp"

#include <cstdio>
#include <cstring>

#include "drivers/mpu6050/convert.hpp"
#include "firmware/app/application.hpp"
#include "firmware/app/filter_bank.hpp"
#include "firmware/images/replay_settings.hpp"
#include "hal/host/recorder_bus.hpp"
#include "host_sim/lib/app_replay.hpp"

namespace imu_sim {
namespace {

/// LiveTime as a hal clock, for the recorder's time stamps and the application's real waits.
class TimeClock {
  public:
    explicit TimeClock(LiveTime& time) : time_{time} {}
    [[nodiscard]] std::uint64_t now_us() const { return time_.now_us(); }
    void delay_us(std::uint32_t us) const { time_.sleep_until_us(time_.now_us() + us); }

  private:
    LiveTime& time_;
};

using Recorder = hal::host::RecorderBus<hal::linux_os::I2cDev, TimeClock>;

/// The application's clock: the start time of the transaction recorded last, as the replay's
/// RecordClock gives the time of the record replayed last; waits are real (the trace's times
/// then hold them, as a replay expects), and cut short once a stop is requested, so that Ctrl-C
/// during a bring-up's back-off ends the run at once.
class AppClock {
  public:
    AppClock(const Recorder& recorder, const TimeClock& time, const std::atomic<bool>* stop)
        : recorder_{recorder}, time_{time}, stop_{stop} {}
    [[nodiscard]] std::uint64_t now_us() const {
        const auto& records = recorder_.records();
        return records.empty() ? 0 : records.back().t_us;
    }
    void delay_us(std::uint32_t us) const {
        if (stop_ == nullptr || !stop_->load()) {
            time_.delay_us(us);
        }
    }

  private:
    const Recorder& recorder_;
    const TimeClock& time_;
    const std::atomic<bool>* stop_;
};

std::string hex_address(std::uint8_t address) {
    char text[8];
    std::snprintf(text, sizeof text, "0x%02X", address);
    return text;
}

/// The trace's metadata: what `imu-sim replay` reads back (`@config:`, `@address:`) and where
/// the recording came from.
void describe(hal::host::Trace& trace, const app::AppSettings& s, const LiveOptions& options) {
    trace.metadata = {
        {"device", "mpu6050"},
        {"address", hex_address(s.sensor.address)},
        {"config",
         "gyro_fs_dps=" + std::to_string(mpu6050::gyro_full_scale_dps(s.sensor.gyro_range)) +
             " accel_fs_g=" + std::to_string(mpu6050::accel_full_scale_g(s.sensor.accel_range)) +
             " sample_rate_hz=" + std::to_string(s.sensor.sample_rate_hz)},
        {"source", "imu-sim live on " + options.device + ", filter " + options.filter},
    };
}

/// Why the run should stop now, or nullptr to go on.
const char* stop_check(const LiveOptions& o, std::uint64_t estimates, std::uint64_t elapsed_us) {
    if (o.stop != nullptr && o.stop->load()) {
        return "interrupted";
    }
    if (o.max_samples && estimates >= *o.max_samples) {
        return "--samples reached";
    }
    if (o.max_seconds && static_cast<double>(elapsed_us) >= *o.max_seconds * 1e6) {
        return "--duration reached";
    }
    return nullptr;
}

template <class Filters>
void run(hal::linux_os::I2cDevIo& io, LiveTime& time, const app::AppSettings& settings,
         app::FilterChoice choice, const LiveOptions& options, LiveRun& out) {
    hal::linux_os::I2cDev i2c{io};
    TimeClock time_clock{time};
    Recorder bus{i2c, time_clock};
    AppClock clock{bus, time_clock, options.stop};
    UartString uart;
    using Calibration = mpu6050::CalibrationModel<typename Filters::Scalar>;
    app::Application<Recorder, AppClock, UartString, Filters, Calibration> application{
        bus, clock, uart, settings, Filters::coefficients(settings.filters)};
    application.set_calibration(
        Calibration::from(options.calibration.value_or(mpu6050::SensorCalibration{})));
    (void)application.filters().select(choice);

    decode::DecodeRun decoded;
    decode::DecodeOptions sinks;
    sinks.on_row = options.on_row;
    sinks.on_sample = options.on_sample;
    sinks.on_message = options.on_message;
    decode::StreamDecoder decoder{settings.mode == protocol::OutputMode::Binary
                                      ? decode::StreamMode::Binary
                                      : decode::StreamMode::Text,
                                  decoded, sinks};
    std::size_t fed = 0;
    const auto feed = [&]() {
        decoder.feed(reinterpret_cast<const std::uint8_t*>(uart.bytes.data()) + fed,
                     uart.bytes.size() - fed);
        fed = uart.bytes.size();
    };

    const std::uint64_t start_us = time.now_us();
    if (!application.bring_up().ok()) {
        out.error = options.device + ": sensor bring-up failed at address " +
                    hex_address(settings.sensor.address);
    }
    feed();
    // The boards' timer-paced loop (firmware/app/board_main.cpp): one read per period, and a
    // loop far behind (a re-initialisation stalled) starts the time line again.
    const std::uint32_t period = application.period_us();
    std::uint64_t deadline = time.now_us();
    while (out.error.empty()) {
        if (const char* why =
                stop_check(options, decoder.stats().frames, time.now_us() - start_us)) {
            out.stop_reason = why;
            break;
        }
        deadline += period;
        time.sleep_until_us(deadline);
        if (time.now_us() > deadline + std::uint64_t{4} * period) {
            deadline = time.now_us();
            continue;
        }
        (void)application.step();
        feed();
        if (options.on_idle) {
            options.on_idle();
        }
        if (application.health().fatal) {
            out.error = options.device + ": the driver gave up (bus busy, and i2c-dev cannot "
                                         "recover a bus)";
        }
    }
    decoder.finish();
    out.trace.records = bus.take();
    out.uart = std::move(uart.bytes);
    out.rows = std::move(decoded.rows);
    out.stats = decoder.stats();
    out.counters = application.counters();
    out.health = application.health();
    out.period_us = period;
    out.last_errno = i2c.last_errno();
}

} // namespace

app::AppSettings live_settings(const LiveOptions& options, std::string& error) {
    const mpu6050::Config defaults{};
    auto r = app::replay_settings(
        static_cast<std::uint32_t>(mpu6050::gyro_full_scale_dps(defaults.gyro_range)),
        static_cast<std::uint32_t>(mpu6050::accel_full_scale_g(defaults.accel_range)),
        options.rate_hz);
    r.settings.sensor.address = options.address;
    r.settings.mode = options.mode;
    if (!r.ok || !app::is_valid(r.settings) ||
        r.settings.sensor.sample_rate_hz != options.rate_hz) {
        error = "the sensor cannot run at --rate " + std::to_string(options.rate_hz) + " Hz";
    }
    return r.settings;
}

LiveRun run_live(hal::linux_os::I2cDevIo& io, LiveTime& time, const LiveOptions& options) {
    LiveRun out;
    const app::AppSettings settings = live_settings(options, out.error);
    const auto choice = app_filter(options.filter, out.error);
    if (!out.error.empty() || !choice) {
        return out;
    }
    describe(out.trace, settings, options);
    if (is_fixed(*choice)) {
        run<app::FilterBank<fusion::fixed::Q24>>(io, time, settings, *choice, options, out);
    } else {
        run<app::FilterBank<float>>(io, time, settings, *choice, options, out);
    }
    return out;
}

std::string format_live_summary(const LiveRun& run) {
    std::size_t bus_errors = 0;
    for (const auto& r : run.trace.records) {
        bus_errors += r.status.is_ok() ? 0U : 1U;
    }
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "samples:           %u (period %u us)\n"
                  "read errors:       %u\n"
                  "samples missed:    %u\n"
                  "transactions:      %zu (%zu failed)\n",
                  run.counters.samples, run.period_us, run.counters.read_errors,
                  run.counters.missed, run.trace.records.size(), bus_errors);
    std::string text = buf;
    if (run.last_errno != 0) {
        text += "last bus errno:    " + std::string(std::strerror(run.last_errno)) + "\n";
    }
    decode::DecodeRun decoded;
    decoded.stats = run.stats;
    decoded.stop_reason = run.stop_reason;
    return text + decode::format_summary(decoded);
}

} // namespace imu_sim
