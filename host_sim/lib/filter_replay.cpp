#include "host_sim/lib/filter_replay.hpp"

#include <zlib.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "drivers/mpu6050/convert.hpp"

namespace imu_sim {

ReplayResult replay_samples(const SampleFile& file, FilterOptions options) {
    ReplayResult out;
    const auto gr = mpu6050::gyro_range_from_dps(file.gyro_fs_dps);
    const auto ar = mpu6050::accel_range_from_g(file.accel_fs_g);
    if (!gr.ok() || !ar.ok()) {
        out.error = "header: gyro_fs_dps must be 250/500/1000/2000 and accel_fs_g 2/4/8/16 (got " +
                    std::to_string(file.gyro_fs_dps) + ", " + std::to_string(file.accel_fs_g) + ")";
        return out;
    }
    if (!(file.sample_rate_hz > 0.0) || !std::isfinite(file.sample_rate_hz)) {
        out.error = "header: sample_rate_hz must be a positive number";
        return out;
    }
    if (options.gyro_range_dps <= 0.0) {
        options.gyro_range_dps = file.gyro_fs_dps;
    }
    auto filter = make_filter(options, out.error);
    if (!filter) {
        return out;
    }
    const double dt = 1.0 / file.sample_rate_hz;
    out.rows.reserve(file.rows.size());
    for (const SampleRow& r : file.rows) {
        const std::array<double, 3> g{mpu6050::gyro_rad_s(r.gx, gr.value()),
                                      mpu6050::gyro_rad_s(r.gy, gr.value()),
                                      mpu6050::gyro_rad_s(r.gz, gr.value())};
        const std::array<double, 3> a{mpu6050::accel_g(r.ax, ar.value()),
                                      mpu6050::accel_g(r.ay, ar.value()),
                                      mpu6050::accel_g(r.az, ar.value())};
        filter->update(g, a, dt);
        const auto q = filter->quaternion();
        out.rows.push_back({r.t_s, q[0], q[1], q[2], q[3]});
    }
    out.rejected = filter->rejected_count();
    out.final_bias_rad_s = filter->bias_rad_s();
    return out;
}

bool write_estimate_csv(const std::string& path, const std::vector<EstimateRow>& rows,
                        std::string& error) {
    std::FILE* f = std::fopen(path.c_str(), "w");
    if (f == nullptr) {
        error = path + ": cannot open for writing";
        return false;
    }
    // std::to_chars with a precision gives exactly printf's "%.6f" / "%.17g" text (C++17
    // [charconv.to.chars]) without printf's per-call format parsing.
    std::string text = "t_s,qw,qx,qy,qz\n";
    text.reserve(text.size() + rows.size() * 96U);
    char line[160];
    for (const EstimateRow& r : rows) {
        char* p = line;
        char* const end = line + sizeof line - 1; // room for the '\n'
        auto put = std::to_chars(p, end, r.t_s, std::chars_format::fixed, 6);
        for (const double v : {r.qw, r.qx, r.qy, r.qz}) {
            if (put.ec != std::errc{} || put.ptr == end) {
                break;
            }
            *put.ptr = ',';
            put = std::to_chars(put.ptr + 1, end, v, std::chars_format::general, 17);
        }
        if (put.ec != std::errc{}) { // a huge time: printf's text, whatever its length
            char big[512];
            const int n = std::snprintf(big, sizeof big, "%.6f,%.17g,%.17g,%.17g,%.17g\n", r.t_s,
                                        r.qw, r.qx, r.qy, r.qz);
            text.append(big, n > 0 ? std::min(static_cast<std::size_t>(n), sizeof big - 1) : 0U);
            continue;
        }
        *put.ptr = '\n';
        text.append(line, static_cast<std::size_t>(put.ptr + 1 - line));
    }
    const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
    if (std::fclose(f) != 0 || !written) {
        error = path + ": write failed";
        return false;
    }
    return true;
}

namespace {

bool read_lines(const std::string& path, std::vector<std::string>& lines, std::string& error) {
    gzFile gz = gzopen(path.c_str(), "rb");
    if (gz == nullptr) {
        error = path + ": cannot open";
        return false;
    }
    std::string cur;
    char buf[65536];
    int n = 0;
    while ((n = gzread(gz, buf, sizeof buf)) > 0) {
        for (int i = 0; i < n; ++i) {
            if (buf[i] == '\n') {
                lines.push_back(cur);
                cur.clear();
            } else if (buf[i] != '\r') {
                cur.push_back(buf[i]);
            }
        }
    }
    const bool failed = n < 0;
    gzclose(gz);
    if (failed) {
        error = path + ": read error (corrupt gzip?)";
        return false;
    }
    if (!cur.empty()) {
        lines.push_back(cur);
    }
    return true;
}

std::vector<std::string> split(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream ss(s);
    std::string field;
    while (std::getline(ss, field, ',')) {
        out.push_back(field);
    }
    if (!s.empty() && s.back() == ',') {
        out.emplace_back();
    }
    return out;
}

bool parse_number(const std::string& s, double& v) {
    if (s.empty()) {
        return false;
    }
    char* end = nullptr;
    v = std::strtod(s.c_str(), &end);
    return end == s.c_str() + s.size();
}

} // namespace

bool read_estimate_csv(const std::string& path, std::vector<EstimateRow>& rows,
                       std::string& error) {
    std::vector<std::string> lines;
    if (!read_lines(path, lines, error)) {
        return false;
    }
    const char* names[5] = {"t_s", "qw", "qx", "qy", "qz"};
    int idx[5] = {-1, -1, -1, -1, -1};
    std::size_t width = 0;
    bool have_header = false;
    for (std::size_t ln = 0; ln < lines.size(); ++ln) {
        const std::string& line = lines[ln];
        const std::string where = path + ":" + std::to_string(ln + 1) + ": ";
        if (line.empty() || line[0] == '#') {
            continue;
        }
        const auto fields = split(line);
        if (!have_header) {
            for (std::size_t i = 0; i < fields.size(); ++i) {
                for (int k = 0; k < 5; ++k) {
                    if (fields[i] == names[k]) {
                        idx[k] = static_cast<int>(i);
                    }
                }
            }
            for (int k = 0; k < 5; ++k) {
                if (idx[k] < 0) {
                    error = where + "expected a header with columns t_s,qw,qx,qy,qz (missing " +
                            names[k] + ")";
                    return false;
                }
            }
            width = fields.size();
            have_header = true;
            continue;
        }
        if (fields.size() != width) {
            error = where + "expected " + std::to_string(width) + " fields, got " +
                    std::to_string(fields.size());
            return false;
        }
        double v[5];
        for (int k = 0; k < 5; ++k) {
            if (!parse_number(fields[static_cast<std::size_t>(idx[k])], v[k])) {
                error = where + "expected a number in column " + names[k] + ", got '" +
                        fields[static_cast<std::size_t>(idx[k])] + "'";
                return false;
            }
        }
        rows.push_back({v[0], v[1], v[2], v[3], v[4]});
    }
    if (!have_header) {
        error = path + ": empty file (expected a header t_s,qw,qx,qy,qz)";
        return false;
    }
    return true;
}

} // namespace imu_sim
