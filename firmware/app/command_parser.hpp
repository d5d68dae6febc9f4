#pragma once
// Line-based command interface on UART RX, fed one byte at a time. A line ends at CR or LF
// (CRLF gives one line: the empty line between is ignored). Bytes are bounded by a fixed
// buffer: an over-long line is discarded up to its newline and reported once as LineTooLong.
// Backspace/DEL erase, TAB is a space, words are case-insensitive (except Euler sequences, where
// case chooses intrinsic or extrinsic as in fusion/euler.hpp); any other control or
// non-ASCII byte makes the line fail with NonPrintable. Every line produces at most one event,
// and the parser is ready for the next line after any input (no state survives a newline).
#include <cstddef>
#include <cstdint>

#include "firmware/app/command_types.hpp"
#include "hal/result.hpp"

namespace app {

inline constexpr std::size_t kCommandLineCapacity = 64;

namespace detail {

struct Token {
    const char* text;
    std::size_t n;
};

constexpr char to_lower(char c) {
    return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
}
constexpr char to_upper(char c) {
    return c >= 'a' && c <= 'z' ? static_cast<char>(c - 'a' + 'A') : c;
}

/// Case-insensitive match of a token against a lower-case word.
constexpr bool token_is(const Token& t, const char* word) {
    std::size_t i = 0;
    for (; i < t.n; ++i) {
        if (word[i] == '\0' || word[i] != to_lower(t.text[i])) {
            return false;
        }
    }
    return word[i] == '\0';
}

constexpr CommandError number_error(NumberError e) {
    return e == NumberError::OutOfRange ? CommandError::NumberOutOfRange
                                        : CommandError::InvalidNumber;
}

/// One of the 12 sequence names, all upper case (intrinsic) or all lower case (extrinsic).
constexpr bool parse_euler(const Token& t, Command& c) {
    if (t.n != 3U) {
        return false;
    }
    bool upper = true;
    bool lower = true;
    for (std::size_t i = 0; i < 3U; ++i) {
        upper = upper && t.text[i] >= 'A' && t.text[i] <= 'Z';
        lower = lower && t.text[i] >= 'a' && t.text[i] <= 'z';
    }
    if (!upper && !lower) {
        return false;
    }
    // Matched against the axes table, whose axis 0, 1, 2 is X, Y, Z (no names table in flash).
    const auto axis = [&t](std::size_t i) { return to_upper(t.text[i]) - 'X'; };
    for (int k = 0; k < fusion::euler_sequence_count; ++k) {
        const auto seq = static_cast<fusion::EulerSequence>(k);
        const fusion::EulerAxes ax = fusion::euler_axes(seq);
        if (axis(0) == ax.first && axis(1) == ax.second && axis(2) == ax.third) {
            c.euler_sequence = seq;
            c.euler_convention =
                upper ? fusion::EulerConvention::Intrinsic : fusion::EulerConvention::Extrinsic;
            return true;
        }
    }
    return false;
}

} // namespace detail

namespace detail {
/// The command words; `cal` and `div` have long forms. Matched case-insensitively.
struct CommandWord {
    char name[10]; // in the table itself: no pointer per word, and no pointer table in flash
    CommandKind kind;
};
inline constexpr CommandWord kCommandWords[] = {
    {"help", CommandKind::Help},        {"?", CommandKind::Help},
    {"status", CommandKind::Status},    {"reset", CommandKind::Reset},
    {"cal", CommandKind::Calibrate},    {"calibrate", CommandKind::Calibrate},
    {"mode", CommandKind::SetMode},     {"rate", CommandKind::SetRateHz},
    {"div", CommandKind::SetDivider},   {"divider", CommandKind::SetDivider},
    {"filter", CommandKind::SetFilter}, {"beta", CommandKind::SetBeta},
    {"euler", CommandKind::SetEuler},   {"raw", CommandKind::SetValues},
};

/// The words after `cal` that are not a sample count.
inline constexpr CommandWord kCalibrateWords[] = {
    {"six", CommandKind::CalSix},     {"stop", CommandKind::CalStop},
    {"show", CommandKind::CalShow},   {"save", CommandKind::CalSave},
    {"erase", CommandKind::CalErase}, {"chip", CommandKind::CalChip},
};

/// Commands that take no argument.
constexpr bool is_plain(CommandKind k) {
    return k == CommandKind::Help || k == CommandKind::Status || k == CommandKind::Reset;
}
} // namespace detail

namespace detail {
constexpr bool fail(CommandError& out, CommandError e) {
    out = e;
    return false;
}

/// `cal KEY VALUE`: KEY names one of the calibration record's 24 values, in its order
/// (calibration_record.hpp): `ao0..ao2` accel offset, `ag00..ag22` accel gain (row, column),
/// `go0..go2` gyro offset, `gg00..gg22` gyro gain; VALUE is an integer in Q7.24.
constexpr bool parse_cal_set(const Token& key, const Token& value, Command& c,
                             CommandError& error) {
    const auto digit = [&key](std::size_t i) { return key.text[i] - '0'; };
    const char part = to_lower(key.text[0]);
    const char kind = key.n >= 2U ? to_lower(key.text[1]) : '\0';
    const bool offset = key.n == 3U && kind == 'o' && digit(2) >= 0 && digit(2) <= 2;
    const bool gain = key.n == 4U && kind == 'g' && digit(2) >= 0 && digit(2) <= 2 &&
                      digit(3) >= 0 && digit(3) <= 2;
    if ((part != 'a' && part != 'g') || (!offset && !gain)) {
        return fail(error, CommandError::UnknownCalibrationValue);
    }
    const int base = part == 'a' ? 0 : 12;
    c.count =
        static_cast<std::uint32_t>(offset ? base + digit(2) : base + 3 + 3 * digit(2) + digit(3));
    const DecimalParse d = parse_decimal(value.text, value.n);
    if (!d.ok) {
        return fail(error, number_error(d.error));
    }
    if (d.value.decimals != 0U) {
        return fail(error, CommandError::InvalidNumber); // Q7.24 integers only
    }
    c.kind = CommandKind::CalSet;
    c.number = d.value;
    return true;
}

/// parse_command_line's work on plain values: fills `c` and returns true, or sets `error` and
/// returns false. The caller builds the one Result (returned through memory) once, not once per
/// outcome.
constexpr bool parse_into(const char* line, std::size_t n, Command& c, CommandError& error) {
    Token tokens[3] = {};
    std::size_t count = 0;
    std::size_t i = 0;
    while (i < n) {
        if (line[i] == ' ') {
            ++i;
            continue;
        }
        const std::size_t start = i;
        while (i < n && line[i] != ' ') {
            ++i;
        }
        if (count == 3U) {
            return fail(error, CommandError::TooManyArguments);
        }
        tokens[count++] = {line + start, i - start};
    }
    if (count == 0U) {
        return fail(error, CommandError::UnknownCommand);
    }
    bool known = false;
    for (const CommandWord& w : kCommandWords) {
        if (token_is(tokens[0], w.name)) {
            c.kind = w.kind;
            known = true;
            break;
        }
    }
    const Token& arg = tokens[1];
    const bool has_arg = count >= 2U;
    if (known && is_plain(c.kind)) {
        if (has_arg) {
            return fail(error, CommandError::TooManyArguments);
        }
        return true;
    }
    if (known && c.kind == CommandKind::Calibrate && count == 3U) {
        return parse_cal_set(tokens[1], tokens[2], c, error);
    }
    if (count > 2U) {
        return fail(error, CommandError::TooManyArguments);
    }
    if (!known) {
        return fail(error, CommandError::UnknownCommand);
    }
    if (!has_arg) {
        if (c.kind == CommandKind::Calibrate) {
            return true; // count 0: the default length
        }
        return fail(error, CommandError::MissingArgument);
    }
    if (c.kind == CommandKind::Calibrate) {
        for (const CommandWord& w : kCalibrateWords) {
            if (token_is(arg, w.name)) {
                c.kind = w.kind;
                return true;
            }
        }
    }
    switch (c.kind) {
    case CommandKind::Calibrate:
    case CommandKind::SetDivider: {
        const bool cal = c.kind == CommandKind::Calibrate;
        // A calibration needs two samples at least (drivers/mpu6050/calibration.hpp).
        const UintParse u =
            parse_uint(arg.text, arg.n, cal ? 2U : 1U, cal ? kMaxCalibrationSamples : 65535U);
        if (!u.ok) {
            return fail(error, number_error(u.error));
        }
        c.count = u.value;
        return true;
    }
    case CommandKind::SetMode:
        if (token_is(arg, "text")) {
            c.mode = protocol::OutputMode::Text;
        } else if (token_is(arg, "binary")) {
            c.mode = protocol::OutputMode::Binary;
        } else {
            return fail(error, CommandError::UnknownMode);
        }
        return true;
    case CommandKind::SetFilter:
        for (int f = 0; f < 4; ++f) {
            c.filter = static_cast<FilterChoice>(f);
            if (token_is(arg, to_string(c.filter))) {
                return true;
            }
        }
        return fail(error, CommandError::UnknownFilter);
    case CommandKind::SetEuler:
        if (token_is(arg, "off")) {
            return true;
        }
        if (!parse_euler(arg, c)) {
            return fail(error, CommandError::InvalidEulerSequence);
        }
        c.euler_enabled = true;
        return true;
    case CommandKind::SetValues:
        if (token_is(arg, "on") || token_is(arg, "off")) {
            c.values_enabled = token_is(arg, "on");
            return true;
        }
        return fail(error, CommandError::ExpectedOnOff);
    default: break; // rate / beta: decimal numbers
    }
    const DecimalParse d = parse_decimal(arg.text, arg.n);
    if (!d.ok) {
        return fail(error, number_error(d.error));
    }
    c.number = d.value;
    // A rate below 0.5 mHz rounds to 0: no usable rate. A gain must not be negative.
    if (c.kind == CommandKind::SetRateHz ? d.value.to_milli() <= 0 : d.value.mantissa < 0) {
        return fail(error, CommandError::NumberOutOfRange);
    }
    return true;
}

} // namespace detail

/// Parses one complete line (no terminator; printable ASCII, spaces between words).
/// Error precedence: more than three words, no word, an argument to a plain command, more than
/// two words, an unknown word, a missing argument, then the argument's own error.
constexpr hal::Result<Command, CommandError> parse_command_line(const char* line, std::size_t n) {
    Command c{CommandKind::Help,
              protocol::OutputMode::Text,
              FilterChoice::Classic,
              {0, 0},
              0,
              false,
              fusion::EulerSequence::ZYX,
              fusion::EulerConvention::Intrinsic,
              false};
    CommandError error = CommandError::UnknownCommand;
    if (!detail::parse_into(line, n, c, error)) {
        return hal::Err{error};
    }
    return c;
}

/// What one fed byte produced: nothing yet, a command, or an error for the finished line.
struct ParseEvent {
    enum class Kind : std::uint8_t { None, Command, Error };
    Kind kind;
    Command command;    ///< when kind == Command
    CommandError error; ///< when kind == Error
};

class CommandParser {
  public:
    /// Feeds one received byte; returns an event when the byte ended a non-empty line.
    constexpr ParseEvent feed(std::uint8_t byte) {
        if (byte == '\r' || byte == '\n') {
            return end_line();
        }
        add(byte);
        return none();
    }

    /// Drops any partial line (e.g. on a mode change or a UART error).
    constexpr void clear() {
        len_ = 0;
        overflow_ = false;
        bad_byte_ = false;
    }

  private:
    static constexpr ParseEvent none() {
        return ParseEvent{ParseEvent::Kind::None, {}, CommandError::UnknownCommand};
    }

    /// A byte of the line (not its end).
    constexpr void add(std::uint8_t byte) {
        if (overflow_) {
            return;
        }
        if (byte == 0x08U || byte == 0x7FU) { // backspace / DEL: erase the last character
            if (len_ > 0U) {
                --len_;
            }
            return;
        }
        char c = static_cast<char>(byte);
        if (byte == '\t') {
            c = ' ';
        } else if (byte < 0x20U || byte > 0x7EU) {
            bad_byte_ = true;
            return;
        }
        if (len_ == kCommandLineCapacity) {
            overflow_ = true;
            return;
        }
        line_[len_++] = c;
    }

    /// The event of a finished line. One ParseEvent is built and returned (it is returned
    /// through memory: one construction rather than one per outcome).
    constexpr ParseEvent end_line() {
        ParseEvent e = none();
        const bool overflow = overflow_;
        const bool bad = bad_byte_;
        const std::size_t n = len_;
        clear();
        std::size_t first = 0;
        while (first < n && line_[first] == ' ') {
            ++first;
        }
        if (overflow || bad) {
            e.kind = ParseEvent::Kind::Error;
            e.error = overflow ? CommandError::LineTooLong : CommandError::NonPrintable;
        } else if (first < n) { // else an empty or blank line (also the LF of a CRLF): none
            const auto r = parse_command_line(line_ + first, n - first);
            e.kind = r.ok() ? ParseEvent::Kind::Command : ParseEvent::Kind::Error;
            if (r.ok()) {
                e.command = r.value();
            } else {
                e.error = r.error();
            }
        }
        return e;
    }

    char line_[kCommandLineCapacity] = {};
    std::size_t len_ = 0;
    bool overflow_ = false;
    bool bad_byte_ = false;
};

} // namespace app
