#include "host_sim/lib/replay_input.hpp"

#include <zlib.h>

#include "host_sim/lib/import_csv.hpp"
#include "host_sim/lib/sample_csv.hpp"
#include "host_sim/lib/trace_format.hpp"

namespace imu_sim {
namespace {
bool starts_as_trace(const std::string& path) {
    gzFile in = gzopen(path.c_str(), "rb");
    if (in == nullptr) {
        return false;
    }
    char head[16] = {};
    const int n = gzread(in, head, sizeof head - 1);
    gzclose(in);
    return n >= 9 && std::string(head, 9) == "imu-trace";
}
} // namespace

ReplayInput load_replay_input(const std::string& path) {
    ReplayInput in;
    if (starts_as_trace(path)) {
        auto parsed = load_trace(path);
        in.trace = std::move(parsed.trace);
        in.error = parsed.error;
        return in;
    }
    const LoadResult loaded = load_sample_csv(path);
    in.from_csv = true;
    if (!loaded.file) {
        in.error = loaded.error;
        return in;
    }
    auto imported = import_samples(*loaded.file, path);
    in.trace = std::move(imported.trace);
    in.error = imported.error;
    in.row_times_s.reserve(loaded.file->rows.size());
    for (const auto& row : loaded.file->rows) {
        in.row_times_s.push_back(row.t_s);
    }
    return in;
}

} // namespace imu_sim
