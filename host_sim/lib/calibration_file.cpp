#include "host_sim/lib/calibration_file.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <vector>

#include "host_sim/lib/file_io.hpp"

namespace imu_sim::calibration {
namespace {

constexpr const char* kFormat = "imu-sim calibration";
constexpr double kRad = 3.14159265358979323846 / 180.0;

std::string number(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", v);
    return text;
}

std::string array(const Vec& v) {
    return "[" + number(v[0]) + ", " + number(v[1]) + ", " + number(v[2]) + "]";
}

/// A JSON value, as much of JSON as the file uses: objects, arrays, numbers, strings,
/// true/false/null.
struct Value {
    enum class Kind { Null, Bool, Number, String, Array, Object } kind = Kind::Null;
    double number = 0.0;
    std::string text;
    std::vector<Value> items;
    std::map<std::string, Value> members;
    long line = 1;
};

class Parser {
  public:
    Parser(const std::string& text, const std::string& name) : s_{text}, name_{name} {}

    bool document(Value& out, std::string& error) {
        if (!value(out, 0, error)) {
            return false;
        }
        skip();
        if (i_ != s_.size()) {
            return fail("end of the file after the object", error);
        }
        return true;
    }

  private:
    void skip() {
        while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_])) != 0) {
            line_ += s_[i_] == '\n' ? 1 : 0;
            ++i_;
        }
    }
    bool fail(const std::string& expected, std::string& error) const {
        const std::string found =
            i_ < s_.size() ? "'" + io::printable(s_.substr(i_, 12)) + "'" : "the end of the file";
        error = name_ + ":" + std::to_string(line_) + ": expected " + expected + ", found " + found;
        return false;
    }
    bool literal(const char* word) {
        const std::string w = word;
        if (s_.compare(i_, w.size(), w) == 0) {
            i_ += w.size();
            return true;
        }
        return false;
    }
    bool string(std::string& out, std::string& error) {
        ++i_; // the opening quote
        while (i_ < s_.size() && s_[i_] != '"') {
            if (s_[i_] == '\\' || s_[i_] == '\n') {
                return fail("a plain string (no escapes or line breaks)", error);
            }
            out += s_[i_++];
        }
        if (i_ >= s_.size()) {
            return fail("'\"' closing the string", error);
        }
        ++i_;
        return true;
    }
    bool value(Value& out, int depth, std::string& error) {
        skip();
        out.line = line_;
        if (depth > 8) {
            return fail("at most 8 levels of nesting", error);
        }
        if (i_ >= s_.size()) {
            return fail("a value", error);
        }
        const char c = s_[i_];
        if (c == '{') {
            out.kind = Value::Kind::Object;
            ++i_;
            skip();
            if (i_ < s_.size() && s_[i_] == '}') {
                ++i_;
                return true;
            }
            for (;;) {
                skip();
                if (i_ >= s_.size() || s_[i_] != '"') {
                    return fail("a member name in quotes", error);
                }
                std::string key;
                if (!string(key, error)) {
                    return false;
                }
                skip();
                if (i_ >= s_.size() || s_[i_] != ':') {
                    return fail("':' after \"" + key + "\"", error);
                }
                ++i_;
                Value v;
                if (!value(v, depth + 1, error)) {
                    return false;
                }
                if (out.members.count(key) != 0) {
                    return fail("\"" + key + "\" only once", error);
                }
                out.members.emplace(key, std::move(v));
                skip();
                if (i_ < s_.size() && s_[i_] == ',') {
                    ++i_;
                    continue;
                }
                if (i_ < s_.size() && s_[i_] == '}') {
                    ++i_;
                    return true;
                }
                return fail("',' or '}'", error);
            }
        }
        if (c == '[') {
            out.kind = Value::Kind::Array;
            ++i_;
            skip();
            if (i_ < s_.size() && s_[i_] == ']') {
                ++i_;
                return true;
            }
            for (;;) {
                Value v;
                if (!value(v, depth + 1, error)) {
                    return false;
                }
                out.items.push_back(std::move(v));
                skip();
                if (i_ < s_.size() && s_[i_] == ',') {
                    ++i_;
                    continue;
                }
                if (i_ < s_.size() && s_[i_] == ']') {
                    ++i_;
                    return true;
                }
                return fail("',' or ']'", error);
            }
        }
        if (c == '"') {
            out.kind = Value::Kind::String;
            return string(out.text, error);
        }
        if (literal("true") || literal("false")) {
            out.kind = Value::Kind::Bool;
            return true;
        }
        if (literal("null")) {
            return true;
        }
        const char* begin = s_.c_str() + i_;
        char* end = nullptr;
        const double v = std::strtod(begin, &end);
        if (end == begin || (c != '-' && std::isdigit(static_cast<unsigned char>(c)) == 0)) {
            return fail("a value (number, string, array or object)", error);
        }
        i_ += static_cast<std::size_t>(end - begin);
        out.kind = Value::Kind::Number;
        out.number = v;
        return true;
    }

    const std::string& s_;
    const std::string& name_;
    std::size_t i_ = 0;
    long line_ = 1;
};

bool numbers(const Value& v, const std::string& name, const std::string& key, float (&out)[3],
             std::string& error) {
    bool ok = v.kind == Value::Kind::Array && v.items.size() == 3;
    for (std::size_t i = 0; ok && i < 3; ++i) {
        ok = v.items[i].kind == Value::Kind::Number && std::isfinite(v.items[i].number) &&
             std::fabs(v.items[i].number) < 1e6;
        if (ok) {
            out[i] = static_cast<float>(v.items[i].number);
        }
    }
    if (!ok) {
        error = name + ":" + std::to_string(v.line) + ": \"" + key +
                "\": expected an array of 3 finite numbers";
    }
    return ok;
}

bool matrix(const Value& v, const std::string& name, const std::string& key, float (&out)[3][3],
            std::string& error) {
    if (v.kind != Value::Kind::Array || v.items.size() != 3) {
        error =
            name + ":" + std::to_string(v.line) + ": \"" + key + "\": expected 3 rows of 3 numbers";
        return false;
    }
    for (std::size_t i = 0; i < 3; ++i) {
        if (!numbers(v.items[i], name, key, out[i], error)) {
            return false;
        }
    }
    return true;
}

} // namespace

std::string to_json(const Solution& s, Method method) {
    std::string out = "{\n";
    out += "  \"format\": \"" + std::string(kFormat) + "\",\n";
    out += "  \"version\": 1,\n";
    out += std::string("  \"method\": \"") + method_name(method) + "\",\n";
    out += "  \"accel_offset_g\": " + array(s.offset_g) + ",\n";
    out += "  \"accel_scale\": " + array(s.scale()) + ",\n";
    out += "  \"accel_gain\": [" + array(s.gain[0]) + ", " + array(s.gain[1]) + ", " +
           array(s.gain[2]) + "],\n";
    out += "  \"gyro_offset_dps\": " + array(s.gyro_bias_dps) + ",\n";
    out += "  \"gyro_gain\": [" + array(s.gyro_gain[0]) + ", " + array(s.gyro_gain[1]) + ", " +
           array(s.gyro_gain[2]) + "]\n";
    out += "}\n";
    return out;
}

std::optional<mpu6050::SensorCalibration>
parse_calibration(const std::string& text, const std::string& name, std::string& error) {
    Value doc;
    Parser parser{text, name};
    if (!parser.document(doc, error)) {
        return std::nullopt;
    }
    if (doc.kind != Value::Kind::Object) {
        error = name + ":" + std::to_string(doc.line) + ": expected a JSON object";
        return std::nullopt;
    }
    const auto member = [&](const char* key) -> const Value* {
        const auto it = doc.members.find(key);
        if (it == doc.members.end()) {
            error = name + ": expected a member \"" + key + "\"";
            return nullptr;
        }
        return &it->second;
    };
    const Value* format = member("format");
    if (format == nullptr) {
        return std::nullopt;
    }
    if (format->kind != Value::Kind::String || format->text != kFormat) {
        error = name + ":" + std::to_string(format->line) + ": expected \"format\": \"" + kFormat +
                "\"";
        return std::nullopt;
    }
    mpu6050::SensorCalibration c;
    // Each member checked as it is found, so the first fault in reading order is reported.
    const Value* offset = member("accel_offset_g");
    if (offset == nullptr || !numbers(*offset, name, "accel_offset_g", c.accel_offset_g, error)) {
        return std::nullopt;
    }
    const Value* gain = member("accel_gain");
    if (gain == nullptr) {
        return std::nullopt;
    }
    if (!matrix(*gain, name, "accel_gain", c.accel_gain, error)) {
        return std::nullopt;
    }
    const Value* gyro = member("gyro_offset_dps");
    if (gyro == nullptr || !numbers(*gyro, name, "gyro_offset_dps", c.gyro_offset_rad_s, error)) {
        return std::nullopt;
    }
    // The gyro gain is optional (a file of the accelerometer alone): the identity.
    if (const auto it = doc.members.find("gyro_gain");
        it != doc.members.end() && !matrix(it->second, name, "gyro_gain", c.gyro_gain, error)) {
        return std::nullopt;
    }
    for (float& v : c.gyro_offset_rad_s) {
        v = static_cast<float>(static_cast<double>(v) * kRad);
    }
    return c;
}

std::optional<mpu6050::SensorCalibration> read_calibration_file(const std::string& path,
                                                                std::string& error) {
    std::string text;
    if (!io::read_text(path, text, error, std::size_t{1} << 20)) {
        return std::nullopt;
    }
    return parse_calibration(text, path, error);
}

} // namespace imu_sim::calibration
