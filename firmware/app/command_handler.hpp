#pragma once
// The command side of the application: executes the UART commands (docs/protocol.md,
// "Commands") on the sample loop and the output stage, and replies. The line parser is in
// command_parser.hpp; this file is what each command does.
#include <cstdint>

#include "firmware/app/calibration_control.hpp"
#include "firmware/app/command_parser.hpp"
#include "firmware/app/output_stage.hpp"
#include "firmware/protocol/format.hpp"

namespace app {

/// `Flash`: the image's flash region for the calibration record, or NoFlash.
template <class Loop, class Output, class Flash = NoFlash> class CommandHandler {
    using Filters = std::remove_reference_t<decltype(std::declval<Loop&>().filters())>;

  public:
    using Calibration = CalibrationControl<Loop, Output, Flash>;

    CommandHandler(Loop& loop, Output& output)
        : loop_{loop}, output_{output}, calibration_{loop, output} {}

    /// Feeds received bytes to the parser and executes finished lines (at most 64 bytes a call).
    template <class Source> void poll(Source& rx) {
        static_assert(hal::is_byte_source_v<Source>, "rx must be a byte source (hal/uart.hpp)");
        std::uint8_t byte = 0;
        for (int i = 0; i < 64 && rx.read(byte); ++i) {
            const ParseEvent e = parser_.feed(byte);
            if (e.kind == ParseEvent::Kind::Command) {
                execute(e.command);
            } else if (e.kind == ParseEvent::Kind::Error) {
                ++errors_;
                output_.message("error: ", to_string(e.error));
            }
        }
    }

    void execute(const Command& c) {
        ++commands_;
        switch (c.kind) {
        case CommandKind::Help:
            for (const char* line : kCommandHelp) {
                output_.message(line, "");
            }
            break;
        case CommandKind::Status: report_status(); break;
        case CommandKind::Reset:
            loop_.filters().reset();
            loop_.restart();
            output_.message("ok: filter reset", "");
            break;
        case CommandKind::Calibrate: count(calibration_.gyro(c.count)); break;
        case CommandKind::CalSix: count(calibration_.six()); break;
        case CommandKind::CalStop: count(calibration_.stop()); break;
        case CommandKind::CalShow: count(calibration_.show()); break;
        case CommandKind::CalSave: count(calibration_.save()); break;
        case CommandKind::CalErase: count(calibration_.erase()); break;
        case CommandKind::CalChip: count(calibration_.chip()); break;
        case CommandKind::CalSet: count(calibration_.set(c.count, c.number)); break;
        case CommandKind::SetMode:
            output_.set_mode(c.mode);
            output_.message("ok: mode ",
                            c.mode == protocol::OutputMode::Binary ? "binary" : "text");
            break;
        case CommandKind::SetDivider:
            output_.set_divider(c.count);
            report_divider();
            break;
        case CommandKind::SetRateHz:
            output_.set_rate_mhz(static_cast<std::uint64_t>(c.number.to_milli()));
            report_divider();
            break;
        case CommandKind::SetFilter:
            if (loop_.filters().select(c.filter)) {
                loop_.restart();
                output_.message("ok: filter ", to_string(c.filter));
            } else {
                ++errors_;
                output_.message("error: filter not in this build: ", to_string(c.filter));
            }
            break;
        case CommandKind::SetBeta:
            if (set_beta(c.number)) {
                output_.message("ok: beta set", "");
            } else {
                ++errors_;
                output_.message("error: ", Filters::kFloat ? "beta out of range (0 to 10)"
                                                           : "beta is fixed in fixed-point builds");
            }
            break;
        case CommandKind::SetValues:
            output_.set_values(c.values_enabled);
            output_.message(c.values_enabled ? "ok: raw on" : "ok: raw off", "");
            break;
        case CommandKind::SetEuler:
            output_.set_euler(c.euler_enabled, c.euler_sequence, c.euler_convention);
            output_.message(c.euler_enabled ? "ok: euler columns on" : "ok: euler columns off", "");
            break;
        }
    }

    [[nodiscard]] Calibration& calibration() { return calibration_; }
    [[nodiscard]] std::uint32_t commands() const { return commands_; }
    [[nodiscard]] std::uint32_t errors() const { return errors_; }

  private:
    void count(bool ok) {
        if (!ok) {
            ++errors_;
        }
    }

    bool set_beta(const Decimal& beta) {
        if constexpr (Filters::kFloat) {
            return loop_.set_beta(beta.to_float());
        } else {
            (void)beta; // the fixed-point coefficients are compile-time constants
            return false;
        }
    }

    /// The divider in force, which the baud rate may have raised above the one asked for.
    void report_divider() { output_.reply(Reply{} << "ok: divider " << output_.divider()); }

    void report_status() {
        output_.reply(Reply{} << "status: filter " << to_string(loop_.filters().selected())
                              << " samples " << loop_.samples() << " errors " << loop_.read_errors()
                              << " missed " << loop_.missed() << " div " << output_.divider());
    }

    Loop& loop_;
    Output& output_;
    Calibration calibration_;
    CommandParser parser_{};
    std::uint32_t commands_ = 0;
    std::uint32_t errors_ = 0;
};

} // namespace app
