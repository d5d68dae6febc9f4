#include "host_sim/lib/filter_replay.hpp"

#include <algorithm>
#include <cmath>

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
    out.bias_rad_s.reserve(file.rows.size());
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
        out.bias_rad_s.push_back(filter->bias_rad_s());
    }
    out.rejected = filter->rejected_count();
    out.final_bias_rad_s = filter->bias_rad_s();
    return out;
}

} // namespace imu_sim
