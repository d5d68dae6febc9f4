#include "host_sim/lib/estimate_csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace imu_sim {
namespace {

constexpr const char* kColumns[5] = {"t_s", "qw", "qx", "qy", "qz"};

std::vector<std::string> split_fields(const std::string& line) {
    std::vector<std::string> fields;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = line.find(',', start);
        fields.push_back(
            line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        if (comma == std::string::npos) {
            return fields;
        }
        start = comma + 1;
    }
}

std::string shown(const std::string& text) {
    std::string out = text.size() > 40 ? text.substr(0, 40) + "..." : text;
    return "'" + io::printable(out) + "'";
}

bool parse_finite(const std::string& text, double& v) {
    if (text.empty()) {
        return false;
    }
    char* end = nullptr;
    v = std::strtod(text.c_str(), &end);
    return end == text.c_str() + text.size() && std::isfinite(v);
}

/// Scales q to unit norm without overflow or underflow for components anywhere in the double
/// range (divided by the largest first); false for (0, 0, 0, 0).
bool normalise(double q[4]) {
    double largest = 0.0;
    for (int i = 0; i < 4; ++i) {
        largest = std::max(largest, std::fabs(q[i]));
    }
    if (!(largest > 0.0)) {
        return false;
    }
    double sum = 0.0;
    for (int i = 0; i < 4; ++i) {
        q[i] /= largest;
        sum += q[i] * q[i];
    }
    const double norm = std::sqrt(sum);
    for (int i = 0; i < 4; ++i) {
        q[i] /= norm;
    }
    return true;
}

} // namespace

void append_estimate_row(std::string& text, const EstimateRow& r) {
    char line[160];
    char* const end = line + sizeof line;
    auto put = std::to_chars(line, end, r.t_s, std::chars_format::fixed, 6);
    for (const double v : {r.qw, r.qx, r.qy, r.qz}) {
        if (put.ec != std::errc{} || put.ptr == end) {
            break;
        }
        *put.ptr = ',';
        put = std::to_chars(put.ptr + 1, end, v, std::chars_format::general, 17);
    }
    if (put.ec != std::errc{} || put.ptr == end) { // a huge time: printf's text, any length
        char big[512];
        const int n = std::snprintf(big, sizeof big, "%.6f,%.17g,%.17g,%.17g,%.17g", r.t_s, r.qw,
                                    r.qx, r.qy, r.qz);
        text.append(big, n > 0 ? std::min(static_cast<std::size_t>(n), sizeof big - 1) : 0U);
        return;
    }
    text.append(line, static_cast<std::size_t>(put.ptr - line));
}

bool read_estimate_csv(const std::string& path, EstimateFile& out, std::string& error) {
    out = EstimateFile{};
    std::string text;
    if (!io::read_text(path, text, error)) {
        return false;
    }
    const std::string name = path == "-" ? "<stdin>" : path;
    const std::vector<std::string> lines = io::split_lines(text);
    int index[5] = {-1, -1, -1, -1, -1};
    int moving_index = -1;
    std::size_t width = 0;
    bool have_header = false;
    for (std::size_t ln = 0; ln < lines.size(); ++ln) {
        const std::string& line = lines[ln];
        const std::string where = name + ":" + std::to_string(ln + 1) + ": ";
        if (line.empty()) {
            continue;
        }
        if (line[0] == '#') {
            const std::string key = "# samples_digest: ";
            if (line.compare(0, key.size(), key) == 0) {
                out.samples_digest = line.substr(key.size());
            }
            continue;
        }
        const auto fields = split_fields(line);
        if (!have_header) {
            for (std::size_t i = 0; i < fields.size(); ++i) {
                for (int k = 0; k < 5; ++k) {
                    if (fields[i] == kColumns[k]) {
                        index[k] = static_cast<int>(i);
                    }
                }
                if (fields[i] == "moving") {
                    moving_index = static_cast<int>(i);
                }
            }
            for (int k = 0; k < 5; ++k) {
                if (index[k] < 0) {
                    error = where + "expected a header with the columns t_s,qw,qx,qy,qz, found " +
                            shown(line) + " (no " + kColumns[k] + ")";
                    return false;
                }
            }
            width = fields.size();
            have_header = true;
            continue;
        }
        if (fields.size() != width) {
            error = where + "expected " + std::to_string(width) +
                    " comma-separated fields, found " + std::to_string(fields.size());
            return false;
        }
        double v[5];
        for (int k = 0; k < 5; ++k) {
            const std::string& field = fields[static_cast<std::size_t>(index[k])];
            if (!parse_finite(field, v[k])) {
                error = where + "column " + kColumns[k] + ": expected a finite number, found " +
                        shown(field);
                return false;
            }
        }
        if (!normalise(v + 1)) {
            error = where + "expected a quaternion, found (0, 0, 0, 0)";
            return false;
        }
        if (!out.rows.empty() && !(v[0] > out.rows.back().t_s)) {
            error = where + "column t_s: expected a time after the previous row's (" +
                    std::to_string(out.rows.back().t_s) + " s), found " + shown(fields[0]);
            return false;
        }
        if (moving_index >= 0) {
            const std::string& flag = fields[static_cast<std::size_t>(moving_index)];
            if (flag != "0" && flag != "1") {
                error = where + "column moving: expected 0 or 1, found " + shown(flag);
                return false;
            }
            out.moving.push_back(flag == "1");
        }
        out.rows.push_back({v[0], v[1], v[2], v[3], v[4]});
    }
    if (!have_header) {
        error = name + ": expected a header t_s,qw,qx,qy,qz, found " +
                (lines.empty() ? "an empty file" : "only comments");
        return false;
    }
    return true;
}

std::optional<EstimateWriter>
EstimateWriter::open(const std::string& path, std::string& error,
                     const std::vector<std::pair<std::string, std::string>>& comments,
                     bool with_moving, bool with_gyro_bias) {
    auto out = io::Output::open(path, error);
    if (!out) {
        return std::nullopt;
    }
    EstimateWriter writer{std::move(*out)};
    for (const auto& [key, value] : comments) {
        writer.add_comment(key, value);
    }
    writer.with_moving_ = with_moving;
    writer.with_gyro_bias_ = with_gyro_bias;
    std::string header = with_moving ? "t_s,qw,qx,qy,qz,moving" : "t_s,qw,qx,qy,qz";
    header += with_gyro_bias ? ",gyro_bias_x_rad_s,gyro_bias_y_rad_s,gyro_bias_z_rad_s\n" : "\n";
    writer.out_.add(header);
    return writer;
}

bool EstimateWriter::add(const EstimateRow& row, bool moving,
                         const std::array<double, 3>& gyro_bias_rad_s) {
    std::string line;
    append_estimate_row(line, row);
    if (with_moving_) {
        line += moving ? ",1" : ",0";
    }
    if (with_gyro_bias_) {
        for (const double b : gyro_bias_rad_s) {
            char field[40];
            const int n = std::snprintf(field, sizeof field, ",%.17g", b);
            line.append(field,
                        n > 0 ? std::min(static_cast<std::size_t>(n), sizeof field - 1) : 0U);
        }
    }
    line += '\n';
    ++rows_;
    return out_.add(line);
}

void EstimateWriter::add_comment(const std::string& key, const std::string& value) {
    std::string line = "# " + key + ": " + value;
    std::replace_if(
        line.begin(), line.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
    out_.add(line + "\n");
}

bool EstimateWriter::flush_if_due() {
    return out_.flush_if_due();
}

bool EstimateWriter::commit(std::string& error) {
    return out_.commit(error);
}

bool write_estimate_csv(const std::string& path, const std::vector<EstimateRow>& rows,
                        std::string& error, const Comments& comments) {
    auto writer = EstimateWriter::open(path, error, comments);
    if (!writer) {
        return false;
    }
    for (const EstimateRow& row : rows) {
        writer->add(row);
    }
    return writer->commit(error);
}

bool write_truth_csv(const std::string& path, const std::vector<TruthRow>& rows, std::string& error,
                     const Comments& comments) {
    auto writer = EstimateWriter::open(path, error, comments, true, true);
    if (!writer) {
        return false;
    }
    for (const TruthRow& row : rows) {
        writer->add(row.estimate, row.moving, row.gyro_bias_rad_s);
    }
    return writer->commit(error);
}

} // namespace imu_sim
