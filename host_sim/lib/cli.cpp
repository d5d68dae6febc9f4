#include "host_sim/lib/cli.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace imu_sim::cli {
namespace {

/// True when the whole text is a number strtod reads, infinities and nan included: such an
/// argument is a value ("-5", "-inf", "-.5e3"), never an option.
bool looks_like_number(const std::string& text) {
    if (text.size() < 2) {
        return false;
    }
    char* end = nullptr;
    (void)std::strtod(text.c_str(), &end);
    return end == text.c_str() + text.size();
}

std::string format_range(double min, double max) {
    char text[96];
    std::snprintf(text, sizeof text, "a number in [%g, %g]", min, max);
    return text;
}

} // namespace

bool Parsed::has(const std::string& name) const {
    return std::any_of(values_.begin(), values_.end(),
                       [&](const auto& entry) { return entry.first == name; });
}

std::vector<std::string> Parsed::get_all(const std::string& name) const {
    std::vector<std::string> all;
    for (const auto& [key, value] : values_) {
        if (key == name) {
            all.push_back(value);
        }
    }
    return all;
}

std::optional<std::string> Parsed::get(const std::string& name) const {
    std::optional<std::string> found;
    for (const auto& [key, value] : values_) {
        if (key == name) {
            found = value;
        }
    }
    return found;
}

Parser::Parser(std::string command, std::string usage, std::vector<OptionSpec> options,
               std::string description)
    : command_{std::move(command)}, usage_{std::move(usage)}, options_{std::move(options)},
      description_{std::move(description)} {}

const OptionSpec* Parser::find_long(const std::string& name) const {
    for (const auto& option : options_) {
        if (option.name == name) {
            return &option;
        }
    }
    return nullptr;
}

const OptionSpec* Parser::find_short(char c) const {
    for (const auto& option : options_) {
        if (option.short_name != '\0' && option.short_name == c) {
            return &option;
        }
    }
    return nullptr;
}

std::optional<Parsed> Parser::parse(const std::vector<std::string>& args) {
    Parsed parsed;
    help_ = false;
    error_.clear();
    bool only_positionals = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        if (only_positionals || arg.size() < 2 || arg[0] != '-' || looks_like_number(arg)) {
            parsed.positionals_.push_back(arg); // includes "-" (stdin) and negative numbers
            continue;
        }
        if (arg == "--") {
            only_positionals = true;
            continue;
        }
        if (arg == "--help" || arg == "-h") {
            help_ = true;
            continue;
        }
        const OptionSpec* spec = nullptr;
        std::string inline_value;
        bool has_inline = false;
        std::string shown = arg;
        if (arg[1] == '-') {
            std::string name = arg.substr(2);
            const auto eq = name.find('=');
            if (eq != std::string::npos) {
                inline_value = name.substr(eq + 1);
                has_inline = true;
                name.resize(eq);
                shown = "--" + name;
            }
            spec = find_long(name);
        } else {
            spec = find_short(arg[1]);
            shown = arg.substr(0, 2);
            if (arg.size() > 2) { // -oFILE
                inline_value = arg.substr(2);
                has_inline = true;
            }
        }
        if (spec == nullptr) {
            error_ = "unknown option '" + shown + "'";
            return std::nullopt;
        }
        if (spec->value_name.empty()) {
            if (has_inline) {
                error_ = "option '" + shown + "' takes no value";
                return std::nullopt;
            }
            parsed.values_.emplace_back(spec->name, "");
            continue;
        }
        if (has_inline) {
            parsed.values_.emplace_back(spec->name, inline_value);
        } else if (i + 1 < args.size()) {
            parsed.values_.emplace_back(spec->name, args[++i]);
        } else {
            error_ = "option '" + shown + "' needs a value (" + spec->value_name + ")";
            return std::nullopt;
        }
    }
    return parsed;
}

std::string Parser::help_text() const {
    std::string text = "usage: imu-sim " + usage_ + "\n";
    if (!description_.empty()) {
        text += description_;
        if (text.back() != '\n') {
            text += '\n';
        }
    }
    std::vector<std::pair<std::string, std::string>> rows;
    for (const auto& option : options_) {
        std::string left = option.short_name != '\0'
                               ? std::string{"  -"} + option.short_name + ", --" + option.name
                               : "      --" + option.name;
        if (!option.value_name.empty()) {
            left += " " + option.value_name;
        }
        rows.emplace_back(left, option.help);
    }
    rows.emplace_back("  -h, --help", "show this help");
    std::size_t width = 0;
    for (const auto& row : rows) {
        width = std::max(width, row.first.size());
    }
    text += "options:\n";
    for (const auto& [left, help] : rows) {
        text.append(left).append(width + 2 - left.size(), ' ').append(help).append("\n");
    }
    return text;
}

std::optional<Parsed> Parser::parse_or_exit(const std::vector<std::string>& args, int& exit_code) {
    auto parsed = parse(args);
    if (!parsed) {
        exit_code = usage_error(error_);
        return std::nullopt;
    }
    if (help_) {
        std::fputs(help_text().c_str(), stdout);
        exit_code = kExitOk;
        return std::nullopt;
    }
    return parsed;
}

int Parser::usage_error(const std::string& message) const {
    const std::string first_line = usage_.substr(0, usage_.find('\n'));
    std::fprintf(stderr, "imu-sim %s: %s\nusage: imu-sim %s\n(imu-sim help %s for the options)\n",
                 command_.c_str(), message.c_str(), first_line.c_str(), command_.c_str());
    return kExitUsage;
}

int Parser::failure(const std::string& message) const {
    std::fprintf(stderr, "imu-sim %s: %s\n", command_.c_str(), message.c_str());
    return kExitFailed;
}

std::optional<double> parse_double(const std::string& text) {
    if (text.empty() || std::isspace(static_cast<unsigned char>(text.front())) != 0) {
        return std::nullopt;
    }
    errno = 0;
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value)) {
        return std::nullopt;
    }
    return value;
}

std::optional<float> to_float(double v) {
    if (!(std::fabs(v) <= static_cast<double>(FLT_MAX))) {
        return std::nullopt;
    }
    return static_cast<float>(v);
}

std::optional<long long> parse_int(const std::string& text) {
    if (text.empty() || std::isspace(static_cast<unsigned char>(text.front())) != 0) {
        return std::nullopt;
    }
    errno = 0;
    char* end = nullptr;
    // Decimal, or hex after 0x (7-bit addresses); never octal: "010" is ten, as a user means it.
    const std::size_t digits = text.front() == '-' || text.front() == '+' ? 1 : 0;
    const bool hex = text.size() > digits + 2 && text[digits] == '0' &&
                     (text[digits + 1] == 'x' || text[digits + 1] == 'X');
    const long long value = std::strtoll(text.c_str(), &end, hex ? 16 : 10);
    if (end != text.c_str() + text.size() || errno == ERANGE) {
        return std::nullopt;
    }
    return value;
}

std::optional<std::uint64_t> parse_u64(const std::string& text) {
    if (text.empty() || std::isdigit(static_cast<unsigned char>(text.front())) == 0) {
        return std::nullopt; // no sign, no blanks: strtoull would wrap "-1" to 2^64 - 1
    }
    errno = 0;
    char* end = nullptr;
    const bool hex = text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X');
    const unsigned long long value = std::strtoull(text.c_str(), &end, hex ? 16 : 10);
    if (end != text.c_str() + text.size() || errno == ERANGE) {
        return std::nullopt;
    }
    return static_cast<std::uint64_t>(value);
}

bool get_number(const Parsed& parsed, const std::string& name, double& out, std::string& error,
                double min, double max) {
    const auto text = parsed.get(name);
    if (!text) {
        return true;
    }
    const auto v = parse_double(*text);
    if (!v || *v < min || *v > max) {
        error = "--" + name + ": expected " + format_range(min, max) + ", got '" + *text + "'";
        return false;
    }
    out = *v;
    return true;
}

bool get_integer(const Parsed& parsed, const std::string& name, long long& out, std::string& error,
                 long long min, long long max) {
    const auto text = parsed.get(name);
    if (!text) {
        return true;
    }
    const auto v = parse_int(*text);
    if (!v || *v < min || *v > max) {
        error = "--" + name + ": expected a whole number in [" + std::to_string(min) + ", " +
                std::to_string(max) + "], got '" + *text + "'";
        return false;
    }
    out = *v;
    return true;
}

bool get_u64(const Parsed& parsed, const std::string& name, std::uint64_t& out,
             std::string& error) {
    const auto text = parsed.get(name);
    if (!text) {
        return true;
    }
    const auto v = parse_u64(*text);
    if (!v) {
        error = "--" + name + ": expected a whole number in [0, 18446744073709551615], got '" +
                *text + "'";
        return false;
    }
    out = *v;
    return true;
}

bool get_choice(const Parsed& parsed, const std::string& name, std::string& out,
                const std::vector<std::string>& choices, std::string& error) {
    const auto text = parsed.get(name);
    if (!text) {
        return true;
    }
    if (std::find(choices.begin(), choices.end(), *text) == choices.end()) {
        std::string list;
        for (const auto& c : choices) {
            list += (list.empty() ? "" : ", ") + c;
        }
        error = "--" + name + ": expected one of " + list + ", got '" + *text + "'";
        return false;
    }
    out = *text;
    return true;
}

} // namespace imu_sim::cli
