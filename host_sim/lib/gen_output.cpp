#include "host_sim/lib/gen_output.hpp"

#include "host_sim/lib/sample_csv_writer.hpp"

namespace imu_sim {
namespace {
bool ends_with(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() &&
           s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
} // namespace

bool write_generated(const std::string& path, const SampleFile& file, std::string& error) {
    if (ends_with(path, ".csv") || ends_with(path, ".csv.gz")) {
        return write_sample_csv(path, file, error);
    }
    error = path + ": register-trace output needs the CSV importer (not built yet); use a "
                   ".csv output";
    return false;
}

} // namespace imu_sim
