#include "host_sim/lib/cli.hpp"

#include <cctype>
#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdlib>

namespace imu_sim::cli {

bool Parsed::has(const std::string& name) const {
    for (const auto& [key, value] : values_) {
        if (key == name) {
            return true;
        }
    }
    return false;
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

Parser::Parser(std::string usage, std::vector<OptionSpec> options)
    : usage_{std::move(usage)}, options_{std::move(options)} {}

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
        if (only_positionals || arg.size() < 2 || arg[0] != '-' ||
            (arg[1] != '-' &&
             (std::isdigit(static_cast<unsigned char>(arg[1])) != 0 || arg[1] == '.'))) {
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
        } else if (arg.size() == 2) {
            spec = find_short(arg[1]);
        }
        if (spec == nullptr) {
            error_ = "unknown option '" + shown + "' (see --help)";
            return std::nullopt;
        }
        if (!spec->takes_value) {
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
            error_ = "option '" + shown + "' needs a value";
            return std::nullopt;
        }
    }
    return parsed;
}

std::string Parser::help_text() const {
    std::string text = "usage: " + usage_ + "\n";
    if (!options_.empty()) {
        text += "options:\n";
    }
    for (const auto& option : options_) {
        std::string left = "  ";
        left += option.short_name != '\0' ? std::string{"-"} + option.short_name + ", " : "    ";
        left += "--" + option.name;
        text += left + " " + option.help + "\n";
    }
    text += "  -h, --help    show this help\n";
    return text;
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

} // namespace imu_sim::cli
