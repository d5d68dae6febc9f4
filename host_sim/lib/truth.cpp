#include "host_sim/lib/truth.hpp"

#include <zlib.h>

#include "host_sim/lib/filter_replay.hpp"

namespace imu_sim {
namespace {
/// True when the first non-comment line holds the orientation CSV's columns.
bool is_orientation_csv(const std::string& path) {
    gzFile in = gzopen(path.c_str(), "rb");
    if (in == nullptr) {
        return false;
    }
    char line[4096];
    bool found = false;
    while (gzgets(in, line, sizeof line) != nullptr) {
        const std::string text = line;
        if (text.empty() || text[0] == '#') {
            continue;
        }
        found = text.find("qw") != std::string::npos && text.find("ax") == std::string::npos;
        break;
    }
    gzclose(in);
    return found;
}
} // namespace

bool load_truth(const std::string& path, SampleFile& out, std::string& error) {
    if (is_orientation_csv(path)) {
        std::vector<EstimateRow> rows;
        if (!read_estimate_csv(path, rows, error)) {
            return false;
        }
        out = SampleFile{};
        out.rows.reserve(rows.size());
        for (const auto& r : rows) {
            out.rows.push_back(SampleRow{r.t_s, 0, 0, 0, 0, 0, 0, 0, r.qw, r.qx, r.qy, r.qz, true});
        }
        return true;
    }
    LoadResult loaded = load_sample_csv(path);
    if (!loaded.file) {
        error = loaded.error;
        return false;
    }
    out = std::move(*loaded.file);
    return true;
}

} // namespace imu_sim
