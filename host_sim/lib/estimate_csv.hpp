#pragma once
// The estimate CSV every imu-sim command writes and reads: optional `# key: value` lines, the
// header `t_s,qw,qx,qy,qz` (a reader accepts these columns in any order among others, and an
// optional `moving` column), one row per estimate: time in seconds, the unit quaternion
// sensor -> earth (w, x, y, z).
// One reader with one set of checks serves eval, plot and the truth loader; one writer serves
// replay, qemu, decode and gen --truth (through io::Output: "-" is standard output, files are
// replaced atomically).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "host_sim/lib/file_io.hpp"

namespace imu_sim {

struct EstimateRow {
    double t_s, qw, qx, qy, qz;
};

struct EstimateFile {
    std::vector<EstimateRow> rows;
    /// The `# samples_digest:` line, if any (anywhere in the file: a streamed writer knows it
    /// only at the end): the digest of the sensor samples the estimates
    /// were computed from (samples_digest() in sample_csv.hpp), so that eval can tell an
    /// estimate of another recording with the same times.
    std::optional<std::string> samples_digest;
    /// The optional `moving` column (0 or 1 per row; empty when the file has none): which rows
    /// a truth file marks for scoring, as in the sample CSV (`gen --truth` writes it).
    std::vector<bool> moving;
};

/// Reads an estimate CSV (plain or gzip'd, "-" = stdin). Every row must have finite numbers, a
/// quaternion of non-zero norm and a time after the previous row's; the first row that does not
/// is an error `path:line: what was expected, found ...`. Quaternions are returned normalised.
bool read_estimate_csv(const std::string& path, EstimateFile& out, std::string& error);

/// Writes estimate rows as they come (decode's live output): the header, then one line per
/// row; flushed per row to a terminal or pipe, and at least every 100 ms to a file.
class EstimateWriter {
  public:
    /// Opens `path` (io::Output) and writes the header, with `# key: value` lines first.
    /// with_gyro_bias (gen --truth) adds the columns gyro_bias_x_rad_s, _y_, _z_ after moving:
    /// the sensor model's true gyro bias at each row (readers ignore them).
    static std::optional<EstimateWriter>
    open(const std::string& path, std::string& error,
         const std::vector<std::pair<std::string, std::string>>& comments = {},
         bool with_moving = false, bool with_gyro_bias = false);

    /// Appends one row (t_s with 6 decimals, the quaternion with 17 significant digits; the
    /// moving flag only when the writer was opened with_moving, the gyro bias only when opened
    /// with_gyro_bias, 17 significant digits).
    bool add(const EstimateRow& row, bool moving = true,
             const std::array<double, 3>& gyro_bias_rad_s = {});
    /// Appends a `# key: value` line after the rows so far (a digest known only at the end).
    void add_comment(const std::string& key, const std::string& value);
    /// Flushes now when the output is interactive or 100 ms have passed since the last flush.
    bool flush_if_due();
    /// Completes the file (see io::Output::commit).
    bool commit(std::string& error);
    [[nodiscard]] std::uint64_t rows() const { return rows_; }
    [[nodiscard]] bool to_stdout() const { return out_.to_stdout(); }

  private:
    explicit EstimateWriter(io::Output out) : out_{std::move(out)} {}

    io::PacedOutput out_;
    std::uint64_t rows_ = 0;
    bool with_moving_ = false;
    bool with_gyro_bias_ = false;
};

/// One estimate row as the CSV writes it, `t_s,qw,qx,qy,qz` without the line end: t_s with 6
/// decimals and the quaternion with 17 significant digits (round-trips a double).
void append_estimate_row(std::string& text, const EstimateRow& row);

using Comments = std::vector<std::pair<std::string, std::string>>;

/// Writes all rows at once (replay, qemu). False with `error` on failure.
bool write_estimate_csv(const std::string& path, const std::vector<EstimateRow>& rows,
                        std::string& error, const Comments& comments = {});
/// One row of `gen --truth`: the true orientation, whether it is scored, the true gyro bias.
struct TruthRow {
    EstimateRow estimate{};
    bool moving = true;
    std::array<double, 3> gyro_bias_rad_s{};
};
/// The same with the `moving` and gyro bias columns (`gen --truth`).
bool write_truth_csv(const std::string& path, const std::vector<TruthRow>& rows, std::string& error,
                     const Comments& comments = {});

} // namespace imu_sim
