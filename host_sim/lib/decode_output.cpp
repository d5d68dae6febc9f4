#include "host_sim/lib/decode_output.hpp"

#include <cmath>
#include <cstdio>

#include "fusion/angles.hpp"
#include "fusion/euler.hpp"
#include "host_sim/lib/estimate_csv.hpp"

namespace imu_sim::decode {

std::string plotter_line(const DecodedSample& s) {
    const fusion::Quaternion<double> q{s.q[0], s.q[1], s.q[2], s.q[3]};
    const auto e =
        fusion::to_euler(fusion::EulerSequence::ZYX, fusion::EulerConvention::Intrinsic, q);
    // The angle between the sensor's z axis and the vertical: R(q)_zz = 1 - 2 (x^2 + y^2).
    const double n2 = s.q[0] * s.q[0] + s.q[1] * s.q[1] + s.q[2] * s.q[2] + s.q[3] * s.q[3];
    const double zz = 1.0 - 2.0 * (s.q[1] * s.q[1] + s.q[2] * s.q[2]) / n2;
    const double incl = std::acos(std::fmax(-1.0, std::fmin(1.0, zz)));
    char line[160];
    const int n =
        std::snprintf(line, sizeof line, "roll:%.3f,pitch:%.3f,yaw:%.3f,incl:%.3f",
                      fusion::rad_to_deg(e.angles.third), fusion::rad_to_deg(e.angles.second),
                      fusion::rad_to_deg(e.angles.first), fusion::rad_to_deg(incl));
    return std::string(line, n > 0 ? static_cast<std::size_t>(n) : 0U);
}

std::optional<RowWriter> RowWriter::open(const std::string& path, RowFormat format,
                                         std::string& error) {
    auto out = io::Output::open(path, error);
    if (!out) {
        return std::nullopt;
    }
    return RowWriter{std::move(*out), format};
}

bool RowWriter::add(const DecodedSample& s) {
    std::string line;
    if (format_ == RowFormat::Csv) {
        if (rows_ == 0) {
            // The columns follow the first sample: with the sensor values when it has them.
            values_ = s.values.has_value();
            line = values_ ? "t_s,qw,qx,qy,qz,seq,flags,gx_rad_s,gy_rad_s,gz_rad_s,ax_g,ay_g,az_g,"
                             "temp_c\n"
                           : "t_s,qw,qx,qy,qz,seq,flags\n";
        }
        append_estimate_row(line, EstimateRow{static_cast<double>(s.time_us) / 1e6, s.q[0], s.q[1],
                                              s.q[2], s.q[3]});
        line += ',' + std::to_string(s.sequence) + ',' + std::to_string(s.flags);
        if (values_) {
            char v[256] = ",,,,,,,"; // a sample without values: empty cells
            if (s.values) {
                const SampleValues& x = *s.values;
                std::snprintf(v, sizeof v, ",%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.2f", x.gyro_rad_s[0],
                              x.gyro_rad_s[1], x.gyro_rad_s[2], x.accel_g[0], x.accel_g[1],
                              x.accel_g[2], x.temp_c);
            }
            line += v;
        }
    } else {
        line = plotter_line(s);
    }
    line += '\n';
    ++rows_;
    return out_.add(line);
}

} // namespace imu_sim::decode
