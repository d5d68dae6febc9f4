#include "host_sim/lib/sensor_model.hpp"

#include <algorithm>
#include <cmath>

namespace imu_sim {
namespace {
constexpr double kG = 9.81; // the g of tests/data/broad (BROAD's conversion)

std::int16_t quantise(double value_lsb) {
    const double r = std::round(value_lsb);
    return static_cast<std::int16_t>(std::clamp(r, -32768.0, 32767.0));
}

double gyro_lsb_per_dps(int fs_dps) {
    switch (fs_dps) {
    case 250: return 131.0;
    case 500: return 65.5;
    case 1000: return 32.8;
    default: return 16.4;
    }
}
} // namespace

fusion::Vec3<double> SensorModel::Matrix::apply(const fusion::Vec3<double>& v) const {
    return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
            m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
            m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
}

SensorModel::SensorModel(const SensorModelConfig& config, std::uint64_t seed)
    : config_{config}, rng_{seed} {
    const bool ideal = config.ideal;
    gyro_matrix_ =
        draw_misalignment(ideal ? 0.0 : config.scale_sigma, ideal ? 0.0 : config.cross_axis_sigma);
    accel_matrix_ =
        draw_misalignment(ideal ? 0.0 : config.scale_sigma, ideal ? 0.0 : config.cross_axis_sigma);
    gyro_bias_dps_ = normal3(ideal ? 0.0 : config.gyro_bias_sigma_dps);
    accel_bias_g_ = normal3(ideal ? 0.0 : config.accel_bias_sigma_mg * 1e-3);
}

SensorModel::Matrix SensorModel::draw_misalignment(double scale_sigma, double cross_sigma) {
    Matrix m{};
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) {
            m.m[r][c] = r == c ? 1.0 + scale_sigma * unit_(rng_) : cross_sigma * unit_(rng_);
        }
    }
    return m;
}

fusion::Vec3<double> SensorModel::normal3(double sigma) {
    const double x = sigma * unit_(rng_);
    const double y = sigma * unit_(rng_);
    return {x, y, sigma * unit_(rng_)};
}

double SensorModel::jitter_s() {
    return config_.ideal ? 0.0 : config_.jitter_us * 1e-6 * unit_(rng_);
}

RawSample SensorModel::sample(const MotionState& state, double t_s) {
    const SensorModelConfig& c = config_;
    const double dt = std::max(0.0, t_s - last_t_s_);
    last_t_s_ = t_s;
    // White noise: sigma per sample = density * sqrt(bandwidth), bandwidth = rate / 2.
    const double bandwidth = std::sqrt(c.sample_rate_hz / 2.0);
    const double gyro_sigma_dps = c.ideal ? 0.0 : c.gyro_noise_dps_rthz * bandwidth;
    const double accel_sigma_g = c.ideal ? 0.0 : c.accel_noise_ug_rthz * 1e-6 * bandwidth;
    const double temp_c = c.temp_start_c + (c.ideal ? 0.0 : c.temp_drift_c_per_min * t_s / 60.0);

    if (!c.ideal) {
        gyro_bias_dps_ = gyro_bias_dps_ + normal3(c.gyro_bias_walk_dps_rts * std::sqrt(dt));
    }
    const double temp_offset_dps = c.ideal ? 0.0 : c.gyro_bias_tempco_dps_c * (temp_c - 25.0);
    const fusion::Vec3<double> bias_dps =
        (gyro_bias_dps_ + fusion::Vec3<double>{temp_offset_dps, temp_offset_dps, temp_offset_dps}) *
        (c.gyro_bias ? 1.0 : 0.0);
    last_bias_dps_ = bias_dps;

    const fusion::Vec3<double> gyro_dps =
        gyro_matrix_.apply(state.gyro_rad_s * (1.0 / kRad)) + bias_dps + normal3(gyro_sigma_dps);

    // Specific force in the sensor frame: f = R^T (a_lin + g z_up), in g.
    const fusion::Vec3<double> f_earth_g =
        (state.accel_lin_mps2 + fusion::Vec3<double>{0.0, 0.0, kG}) * (1.0 / kG);
    const fusion::Vec3<double> accel_g = accel_matrix_.apply(state.q.rotate_inverse(f_earth_g)) +
                                         accel_bias_g_ + normal3(accel_sigma_g);

    const double g_lsb = gyro_lsb_per_dps(c.gyro_fs_dps);
    const double a_lsb = 32768.0 / c.accel_fs_g;
    return RawSample{quantise(accel_g.x * a_lsb),        quantise(accel_g.y * a_lsb),
                     quantise(accel_g.z * a_lsb),
                     quantise((temp_c - 36.53) * 340.0), // PS §6.3, RM §4.18: T = raw / 340 + 36.53
                     quantise(gyro_dps.x * g_lsb),       quantise(gyro_dps.y * g_lsb),
                     quantise(gyro_dps.z * g_lsb)};
}

} // namespace imu_sim
