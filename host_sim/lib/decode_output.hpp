#pragma once
// What `imu-sim decode` (and the live commands) write for each decoded sample, as it comes:
//  - csv:     the estimate CSV (estimate_csv.hpp) with the sample's own fields after the
//             quaternion: `t_s,qw,qx,qy,qz,seq,flags` (flags in decimal, docs/protocol.md),
//             and when the first sample carries the sensor values (`raw on`) also
//             `gx_rad_s,gy_rad_s,gz_rad_s,ax_g,ay_g,az_g,temp_c` (9 significant digits: Q7.24
//             to 6e-8; empty cells for a later sample without them); eval and plot read it as
//             any estimate.
//  - plotter: `label:value` pairs, one line per sample, as the Arduino IDE's Serial Plotter and
//             SerialPlot read them: `roll:R,pitch:P,yaw:Y,incl:I` in degrees (intrinsic ZYX
//             angles, docs/conventions.md; incl the tilt of the sensor's z axis from vertical).
// Lines go out through io::PacedOutput: at once to a terminal or pipe, every 100 ms to a file.
#include <cstdint>
#include <optional>
#include <string>

#include "host_sim/lib/decode_types.hpp"
#include "host_sim/lib/file_io.hpp"

namespace imu_sim::decode {

enum class RowFormat { Csv, Plotter };

/// The plotter line of a sample, without the line end.
std::string plotter_line(const DecodedSample& sample);

class RowWriter {
  public:
    /// Opens `path` (io::Output: "-" is standard output); the CSV header goes out with the first
    /// row.
    static std::optional<RowWriter> open(const std::string& path, RowFormat format,
                                         std::string& error);

    /// One line for the sample; false once a write has failed.
    bool add(const DecodedSample& sample);
    bool flush_if_due() { return out_.flush_if_due(); }
    bool commit(std::string& error) { return out_.commit(error); }
    [[nodiscard]] std::uint64_t rows() const { return rows_; }
    [[nodiscard]] bool to_stdout() const { return out_.to_stdout(); }

  private:
    RowWriter(io::Output out, RowFormat format) : out_{std::move(out)}, format_{format} {}

    io::PacedOutput out_;
    RowFormat format_;
    std::uint64_t rows_ = 0;
    bool values_ = false; ///< the CSV has the sensor-value columns
};

} // namespace imu_sim::decode
