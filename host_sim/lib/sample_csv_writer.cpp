#include "host_sim/lib/sample_csv_writer.hpp"

#include <zlib.h>

#include <cmath>
#include <cstdio>

namespace imu_sim {
namespace {
bool ends_with(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() &&
           s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

void append_quat_field(std::string& line, double v) {
    char buffer[32];
    if (std::isnan(v)) {
        line += "nan";
        return;
    }
    std::snprintf(buffer, sizeof buffer, "%.9f", v);
    line += buffer;
}
} // namespace

bool write_sample_csv(const std::string& path, const SampleFile& file, std::string& error) {
    std::string text;
    text.reserve(file.rows.size() * 80 + 1024);
    for (const auto& [key, value] : file.header) {
        text.append("# ").append(key).append(": ").append(value).append("\n");
    }
    text += SAMPLE_CSV_COLUMNS;
    text += "\n";
    char buffer[160];
    for (const SampleRow& r : file.rows) {
        std::snprintf(buffer, sizeof buffer, "%.6f,%d,%d,%d,%d,%d,%d,%d,", r.t_s, r.ax, r.ay, r.az,
                      r.temp, r.gx, r.gy, r.gz);
        text += buffer;
        append_quat_field(text, r.qw);
        text += ',';
        append_quat_field(text, r.qx);
        text += ',';
        append_quat_field(text, r.qy);
        text += ',';
        append_quat_field(text, r.qz);
        text += r.moving ? ",1\n" : ",0\n";
    }

    if (ends_with(path, ".gz")) {
        gzFile out = gzopen(path.c_str(), "wb9");
        if (out == nullptr) {
            error = path + ": cannot open for writing";
            return false;
        }
        const int written = gzwrite(out, text.data(), static_cast<unsigned>(text.size()));
        const bool closed = gzclose(out) == Z_OK;
        if (written != static_cast<int>(text.size()) || !closed) {
            error = path + ": write failed";
            return false;
        }
        return true;
    }
    std::FILE* out = std::fopen(path.c_str(), "wb");
    if (out == nullptr) {
        error = path + ": cannot open for writing";
        return false;
    }
    const bool ok = std::fwrite(text.data(), 1, text.size(), out) == text.size();
    if (std::fclose(out) != 0 || !ok) {
        error = path + ": write failed";
        return false;
    }
    return true;
}

} // namespace imu_sim
