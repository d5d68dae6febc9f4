// libFuzzer harness: the sample-CSV reader (host_sim/lib/sample_csv.hpp) and the CSV importer
// that runs the driver over the register model on the rows (host_sim/lib/import_csv.hpp).
// load_sample_csv() reads a path (through zlib, plain or gzip), so each input is written to a
// per-process temporary file first. Invariants: no crash, hang or sanitizer report; a failure
// names `path:line: cause`; a success has a positive rate, a valid full scale, non-decreasing
// times; the importer (first 64 rows) either reads one sample per row or names the row.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "fuzz_check.hpp"
#include "host_sim/lib/import_csv.hpp"
#include "host_sim/lib/sample_csv.hpp"

namespace {

/// The per-process input file, removed again at exit.
struct TempFile {
    std::string path =
        "/tmp/fuzz_sample_csv_" + std::to_string(static_cast<long>(getpid())) + ".csv";
    TempFile() = default;
    TempFile(const TempFile&) = delete;
    TempFile& operator=(const TempFile&) = delete;
    ~TempFile() { std::remove(path.c_str()); }
};

const std::string& temp_path() {
    static const TempFile file;
    return file.path;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string& path = temp_path();
    std::FILE* f = std::fopen(path.c_str(), "wb");
    FUZZ_CHECK(f != nullptr, "cannot create " + path);
    FUZZ_CHECK(std::fwrite(data, 1, size, f) == size, "short write");
    std::fclose(f);

    const imu_sim::LoadResult r = imu_sim::load_sample_csv(path);
    if (!r.file) {
        FUZZ_CHECK(fuzz::names_line_and_cause(r.error, path), r.error);
        return 0;
    }
    const imu_sim::SampleFile& file = *r.file;
    FUZZ_CHECK(file.sample_rate_hz > 0.0 && std::isfinite(file.sample_rate_hz), "rate");
    FUZZ_CHECK(file.accel_fs_g == 2 || file.accel_fs_g == 4 || file.accel_fs_g == 8 ||
                   file.accel_fs_g == 16,
               "accel_fs_g");
    FUZZ_CHECK(file.gyro_fs_dps == 250 || file.gyro_fs_dps == 500 || file.gyro_fs_dps == 1000 ||
                   file.gyro_fs_dps == 2000,
               "gyro_fs_dps");
    for (std::size_t i = 1; i < file.rows.size(); ++i) {
        FUZZ_CHECK(!(file.rows[i].t_s < file.rows[i - 1].t_s), "times decrease");
    }
    imu_sim::CsvImportOptions options;
    options.max_rows = 64;
    const imu_sim::CsvImportResult imported = imu_sim::import_samples(file, "fuzz.csv", options);
    if (!imported.trace) {
        FUZZ_CHECK(imported.error.compare(0, 9, "fuzz.csv:") == 0, imported.error);
    } else {
        const std::size_t rows = file.rows.size() < 64 ? file.rows.size() : 64;
        FUZZ_CHECK(imported.samples == rows, "one driver read per row");
    }
    return 0;
}
