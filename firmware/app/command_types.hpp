#pragma once
// The UART command set (docs/protocol.md, "Commands"): what a parsed line means, and what was
// wrong with a line that did not parse. Plain values, no heap; names for replies.
#include <cstdint>

#include "firmware/app/command_number.hpp"
#include "firmware/protocol/output_mode.hpp"
#include "fusion/euler.hpp"

namespace app {

enum class CommandKind : std::uint8_t {
    Help,       ///< `help`: list the commands
    Status,     ///< `status`: report the filter, the counters and the divider
    Reset,      ///< `reset`: restart the filter (the counters keep counting)
    Calibrate,  ///< `cal [SAMPLES]`: gyro bias at rest (count 0 = the default length)
    CalSix,     ///< `cal six`: start the six-position accelerometer calibration
    CalStop,    ///< `cal stop`: end the six-position session
    CalShow,    ///< `cal show`: the calibration in use
    CalSave,    ///< `cal save`: the calibration into the board's flash record
    CalErase,   ///< `cal erase`: the flash record erased, no calibration in use
    CalChip,    ///< `cal chip`: the offsets into the sensor's offset registers
    CalSet,     ///< `cal KEY Q24`: one value of the calibration in use (imu-sim calibrate --board)
    SetMode,    ///< `mode text|binary`
    SetRateHz,  ///< `rate HZ`: output rate in Hz (decimal); the app derives the divider
    SetDivider, ///< `div N`: send every N-th sample (1..65535)
    SetFilter,  ///< `filter classic|robust|classic-fixed|robust-fixed`
    SetBeta,    ///< `beta B`: filter gain (decimal >= 0; the filter validates its own range)
    SetEuler,   ///< `euler off|SEQ`: Euler columns in text mode, SEQ e.g. ZYX or zyx
    SetValues,  ///< `raw on|off`: the sensor values (gyro, accel, temperature) with each sample
};

/// Longest gyro calibration `cal N` accepts (25 s at 200 Hz; the driver counts in 16 bits).
inline constexpr std::uint32_t kMaxCalibrationSamples = 5000;

enum class FilterChoice : std::uint8_t { Classic, Robust, ClassicFixed, RobustFixed };

/// A parsed command; only the fields named by `kind` are meaningful (others are zero).
struct Command {
    CommandKind kind;
    protocol::OutputMode mode; ///< SetMode
    FilterChoice filter;       ///< SetFilter
    Decimal number;            ///< SetRateHz (Hz), SetBeta, CalSet (an integer: Q7.24)
    std::uint32_t count;       ///< SetDivider (divider), Calibrate (samples, 0 = default),
                               ///< CalSet (the value's index in the record, 0..23)
    bool euler_enabled;        ///< SetEuler
    /// SetEuler when enabled: any of the 12 sequences of fusion/euler.hpp, spelt as SciPy does:
    /// upper case intrinsic ("ZYX" = yaw, pitch, roll), lower case extrinsic ("xyz").
    fusion::EulerSequence euler_sequence;
    fusion::EulerConvention euler_convention;
    bool values_enabled; ///< SetValues
};

enum class CommandError : std::uint8_t {
    UnknownCommand,
    MissingArgument,
    TooManyArguments,
    InvalidNumber,           ///< not a number of the expected form
    NumberOutOfRange,        ///< too many digits, zero rate or divider, negative gain, ...
    UnknownMode,             ///< not text|binary
    UnknownFilter,           ///< not classic|robust|classic-fixed|robust-fixed
    InvalidEulerSequence,    ///< not off or one of the 12 sequences (all upper or all lower case)
    ExpectedOnOff,           ///< not on|off
    LineTooLong,             ///< the line overflowed the buffer; discarded up to its newline
    NonPrintable,            ///< a control or non-ASCII byte in the line
    UnknownCalibrationValue, ///< `cal KEY VALUE` with a KEY that names no value
};

/// One-line reply text for an error (ASCII, no newline).
constexpr const char* to_string(CommandError e) {
    switch (e) {
    case CommandError::UnknownCommand: return "unknown command (try: help)";
    case CommandError::MissingArgument: return "missing argument";
    case CommandError::TooManyArguments: return "too many arguments";
    case CommandError::InvalidNumber: return "invalid number";
    case CommandError::NumberOutOfRange: return "number out of range";
    case CommandError::UnknownMode: return "unknown mode (text|binary)";
    case CommandError::UnknownFilter: return "unknown filter (see help)";
    case CommandError::InvalidEulerSequence: return "invalid euler sequence (see help)";
    case CommandError::ExpectedOnOff: return "expected on or off";
    case CommandError::LineTooLong: return "line too long";
    case CommandError::NonPrintable: return "non-printable byte in line";
    case CommandError::UnknownCalibrationValue: return "unknown calibration value (see help)";
    }
    return "error";
}

constexpr const char* to_string(FilterChoice f) {
    switch (f) {
    case FilterChoice::Classic: return "classic";
    case FilterChoice::Robust: return "robust";
    case FilterChoice::ClassicFixed: return "classic-fixed";
    case FilterChoice::RobustFixed: return "robust-fixed";
    }
    return "?";
}

/// The `help` reply, one line per entry: the command words and their arguments (docs/protocol.md
/// describes each). Terse: every byte here is flash on every image.
inline constexpr const char* kCommandHelp[] = {
    "commands: help status reset mode text|binary rate HZ div N divider N beta B",
    "cal [N] calibrate [N] cal six cal stop cal show cal save cal erase cal chip",
    "cal ao0..2|ag00..22|go0..2|gg00..22 Q24 (accel/gyro offset/gain, from imu-sim)",
    "filter classic|robust|classic-fixed|robust-fixed raw on|off",
    "euler off|ZYX|zyx|... (upper intrinsic, lower extrinsic)",
};

} // namespace app
