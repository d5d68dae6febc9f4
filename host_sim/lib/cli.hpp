#pragma once
// Command-line parsing shared by every imu-sim subcommand: `--name value`, `--name=value`,
// boolean `--flag`, `-o FILE` style short options and positionals. Unknown options and missing
// values are errors with a message naming the option; nothing here exits or throws.
#include <optional>
#include <string>
#include <vector>

namespace imu_sim::cli {

struct OptionSpec {
    std::string name;        ///< long name without dashes, e.g. "filter"
    char short_name = '\0';  ///< e.g. 'o' for -o; '\0' for none
    bool takes_value = true; ///< false: a boolean flag
    std::string help;        ///< one line for --help, e.g. "FILE  write the estimate CSV"
};

class Parsed {
  public:
    [[nodiscard]] bool has(const std::string& name) const;
    /// The option's last value, if given.
    [[nodiscard]] std::optional<std::string> get(const std::string& name) const;
    [[nodiscard]] const std::vector<std::string>& positionals() const { return positionals_; }

  private:
    friend class Parser;
    std::vector<std::pair<std::string, std::string>> values_;
    std::vector<std::string> positionals_;
};

class Parser {
  public:
    Parser(std::string usage, std::vector<OptionSpec> options);

    /// Parses args. On error returns nullopt and sets error(). `--help`/`-h` is always known:
    /// check help_requested() after a successful parse.
    std::optional<Parsed> parse(const std::vector<std::string>& args);
    [[nodiscard]] const std::string& error() const { return error_; }
    [[nodiscard]] bool help_requested() const { return help_; }
    /// Usage line plus one line per option.
    [[nodiscard]] std::string help_text() const;

  private:
    const OptionSpec* find_long(const std::string& name) const;
    const OptionSpec* find_short(char c) const;

    std::string usage_;
    std::vector<OptionSpec> options_;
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

} // namespace imu_sim::cli
