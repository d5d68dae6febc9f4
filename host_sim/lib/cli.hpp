#pragma once
// Command-line parsing shared by every imu-sim subcommand: `--name value`, `--name=value`,
// boolean `--flag`, short options `-o FILE` and `-oFILE`, `--` and positionals (a lone "-" and
// any number, "-5" or "-inf", are positionals). Unknown options and missing or bad values are
// errors with a message naming the option; nothing here exits or throws.
// Exit codes of every command: 0 success, 1 the work failed (bad input data, I/O), 2 usage.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace imu_sim::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;
inline constexpr int kExitUsage = 2;

struct OptionSpec {
    std::string name;       ///< long name without dashes, e.g. "filter"
    char short_name = '\0'; ///< e.g. 'o' for -o; '\0' for none
    std::string value_name; ///< e.g. "FILE"; empty for a boolean flag
    std::string help;       ///< one line for --help, with the default where there is one
};

class Parsed {
  public:
    [[nodiscard]] bool has(const std::string& name) const;
    /// The option's last value, if given.
    [[nodiscard]] std::optional<std::string> get(const std::string& name) const;
    /// Every value of an option given more than once, in order (`--command a --command b`).
    [[nodiscard]] std::vector<std::string> get_all(const std::string& name) const;
    [[nodiscard]] const std::vector<std::string>& positionals() const { return positionals_; }

  private:
    friend class Parser;
    std::vector<std::pair<std::string, std::string>> values_;
    std::vector<std::string> positionals_;
};

class Parser {
  public:
    /// `command` is the subcommand's name; `usage` what follows `imu-sim ` on the usage line(s);
    /// `description` free text printed between the usage and the options.
    Parser(std::string command, std::string usage, std::vector<OptionSpec> options,
           std::string description = {});

    /// Parses args. On error returns nullopt and sets error(). `--help`/`-h` is always known:
    /// check help_requested() after a successful parse.
    std::optional<Parsed> parse(const std::vector<std::string>& args);
    [[nodiscard]] const std::string& error() const { return error_; }
    [[nodiscard]] bool help_requested() const { return help_; }
    /// Usage, description and one aligned line per option.
    [[nodiscard]] std::string help_text() const;
    [[nodiscard]] const std::string& command() const { return command_; }

    /// Parses and handles the two common outcomes: on --help prints the help to stdout and sets
    /// `exit_code` to 0; on an error prints it with the usage to stderr and sets 2. Returns the
    /// options only when the command should go on.
    std::optional<Parsed> parse_or_exit(const std::vector<std::string>& args, int& exit_code);
    /// Prints `imu-sim COMMAND: message` and the usage line to stderr; returns kExitUsage.
    int usage_error(const std::string& message) const;
    /// Prints `imu-sim COMMAND: message` to stderr; returns kExitFailed.
    int failure(const std::string& message) const;

  private:
    const OptionSpec* find_long(const std::string& name) const;
    const OptionSpec* find_short(char c) const;

    std::string command_;
    std::string usage_;
    std::vector<OptionSpec> options_;
    std::string description_;
    std::string error_;
    bool help_ = false;
};

/// Parses a whole decimal/float number; nullopt when text is not exactly one finite number.
std::optional<double> parse_double(const std::string& text);
/// v as a float when it is within the float range (the conversion of a larger double is
/// undefined behaviour); nullopt otherwise, e.g. for a gain of 1e300.
std::optional<float> to_float(double v);
/// Parses a whole decimal integer (optionally 0x-prefixed hex; a leading 0 is still decimal);
/// nullopt when not exactly one.
std::optional<long long> parse_int(const std::string& text);
/// The same for the whole unsigned 64-bit range (no sign allowed).
std::optional<std::uint64_t> parse_u64(const std::string& text);

/// Typed option values. Each leaves `out` unchanged when the option is absent, and returns false
/// with `error` = "--NAME: expected ..., got 'VALUE'" when its value is not valid.
bool get_number(const Parsed& parsed, const std::string& name, double& out, std::string& error,
                double min, double max);
bool get_integer(const Parsed& parsed, const std::string& name, long long& out, std::string& error,
                 long long min, long long max);
bool get_u64(const Parsed& parsed, const std::string& name, std::uint64_t& out, std::string& error);
/// One of `choices`.
bool get_choice(const Parsed& parsed, const std::string& name, std::string& out,
                const std::vector<std::string>& choices, std::string& error);

} // namespace imu_sim::cli
