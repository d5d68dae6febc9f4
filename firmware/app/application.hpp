#pragma once
// The application every target runs: the boards' mains, the QEMU replay image and the host
// replay (imu-sim replay) instantiate this one template over their bus, clock, UART and filter
// bank. It wires three parts a reader can take one at a time:
//   SampleLoop      (sample_loop.hpp)      bring-up with back-off, read, dt, missed samples,
//                                          filter update;
//   OutputStage     (output_stage.hpp)     mode, divider, Euler columns, encoding, replies;
//   CommandHandler  (command_handler.hpp)  the UART commands and their replies.
// Per sample: read (one 14-byte burst), filter update with the measured dt, and every N-th
// sample encode and send.
#include <cstdint>

#include "firmware/app/app_settings.hpp"
#include "firmware/app/command_handler.hpp"
#include "firmware/app/output_stage.hpp"
#include "firmware/app/sample_loop.hpp"
#include "firmware/protocol/format.hpp"

namespace app {

/// `Calibration`: see SampleLoop (the default adds no code and changes no output). `Flash`: the
/// flash region holding the calibration record (hal/flash.hpp), or NoFlash.
template <class Bus, class Clock, class Uart, class Filters,
          class Calibration = mpu6050::NoCalibration, class Flash = NoFlash>
class Application {
    using Loop = SampleLoop<Bus, Clock, Filters, Calibration>;
    using Output = OutputStage<Uart>;
    using Commands = CommandHandler<Loop, Output, Flash>;

  public:
    /// `coefficients`: Filters::coefficients(settings.filters); a board computes them in a
    /// constant expression (for a fixed-point bank that is what keeps float maths off the core).
    Application(Bus& bus, Clock& clock, Uart& uart, const AppSettings& settings,
                const typename Filters::Coefficients& coefficients)
        : loop_{bus, clock, settings, coefficients}, output_{uart, settings, loop_.period_us()},
          commands_{loop_, output_} {}

    /// The flash region of the calibration record: loaded at the first bring-up, written by
    /// `cal save`.
    void attach_storage(Flash& flash) { commands_.calibration().attach(flash); }

    /// Brings the sensor up (SampleLoop::bring_up) and says how it went on the UART; at the
    /// first success the stored calibration is loaded (when a region is attached).
    mpu6050::Status bring_up() {
        const mpu6050::Status status = loop_.bring_up([this](const mpu6050::Status& s) {
            if (s.ok()) {
                report_sensor();
            } else {
                output_.message("sensor bring-up failed: ", mpu6050::to_string(s.error().code));
            }
        });
        if (status.ok()) {
            commands_.calibration().load();
        }
        return status;
    }

    /// One sample: read, update, and every divider-th sample encode and send. A failed read
    /// gives no sample and no output; the next output carries kSensorError.
    mpu6050::Status step() {
        const mpu6050::Status s = loop_.step();
        if (s.ok()) {
            commands_.calibration().on_sample(loop_.last_sample());
        }
        if (s.ok() && output_.due()) {
            output_.send(loop_.output(sequence_++), [this] { return loop_.sensor_values(); });
        }
        return s;
    }

    /// The calibration applied to every later sample (before the filter).
    void set_calibration(const Calibration& calibration) { loop_.set_calibration(calibration); }

    /// Feeds received bytes to the command parser and executes finished lines.
    template <class Source> void poll_commands(Source& rx) { commands_.poll(rx); }
    /// Runs a parsed command (also the entry point for tests).
    void execute(const Command& c) { commands_.execute(c); }

    [[nodiscard]] AppCounters counters() const {
        return AppCounters{loop_.samples(),   loop_.read_errors(),  loop_.missed(),
                           output_.outputs(), commands_.commands(), commands_.errors()};
    }
    [[nodiscard]] const mpu6050::Health& health() const { return loop_.sensor().health(); }
    [[nodiscard]] Filters& filters() { return loop_.filters(); }
    /// The last sample read (board axes, raw register values).
    [[nodiscard]] const mpu6050::Sample& last_sample() const { return loop_.last_sample(); }
    [[nodiscard]] typename Commands::Calibration& calibration() { return commands_.calibration(); }
    [[nodiscard]] std::uint32_t divider() const { return output_.divider(); }
    [[nodiscard]] std::uint32_t period_us() const { return loop_.period_us(); }

  private:
    void report_sensor() {
        char hex[5];
        hex[protocol::format_hex(hex, loop_.sensor().device().who_am_i, 2)] = '\0';
        output_.message("sensor ready, WHO_AM_I ", hex);
    }

    Loop loop_;
    Output output_;
    Commands commands_;
    std::uint32_t sequence_ = 0;
};

} // namespace app
