#pragma once
// An MPU-6050 sensor model for `imu-sim gen`: ideal body rate and specific force in, raw int16
// registers out, with the error sources of the product specification (PS-MPU-6000A-00 rev 3.4,
// Tables 6.1 and 6.2): white noise at the spectral densities given there, a random initial bias
// with a random-walk instability and a temperature coefficient, scale-factor and cross-axis
// errors, quantisation to the full-scale LSB and saturation at int16, the die temperature in
// TEMP_OUT, and read-time jitter.
#include <cstdint>
#include <optional>
#include <random>

#include "fusion/scalar.hpp"
#include "fusion/vector3.hpp"
#include "host_sim/lib/motion.hpp"

namespace imu_sim {

struct SensorModelConfig {
    double sample_rate_hz = 200.0;
    int accel_fs_g = 4;
    int gyro_fs_dps = 500;
    double gyro_noise_dps_rthz = 0.005;    ///< PS Table 6.1: rate noise spectral density
    double accel_noise_ug_rthz = 400.0;    ///< PS Table 6.2: power spectral density
    double gyro_bias_sigma_dps = 2.0;      ///< initial zero-rate offset, 1 sigma (spec: +-20 max)
    double gyro_bias_walk_dps_rts = 0.002; ///< bias instability as a random walk, dps/sqrt(s)
    double gyro_bias_tempco_dps_c = 0.02;  ///< ZRO change per degree (spec: +-20 dps over 125 C)
    double accel_bias_sigma_mg = 20.0;     ///< zero-g offset, 1 sigma (spec: +-50 mg x/y)
    double scale_sigma = 0.01;             ///< sensitivity error, 1 sigma (spec: +-3 %)
    double cross_axis_sigma = 0.005;       ///< cross-axis sensitivity, 1 sigma (spec: +-2 %)
    double temp_start_c = 25.0;
    double temp_drift_c_per_min = 0.5; ///< slow warm-up of the die
    double jitter_us = 20.0;           ///< read-time jitter, 1 sigma (the host's timestamps)
    bool ideal = false;                ///< no errors at all but quantisation and saturation
    /// false: no gyro bias (initial offset, random walk and temperature term all zero), with
    /// every other error and every random draw unchanged, so that a seed with and without bias
    /// differs in the bias alone
    bool gyro_bias = true;
    /// The seed of the sensor's own draws (its errors and noise); none: derived from the
    /// scenario's seed. The same sensor seed in two scenarios is the same sensor.
    std::optional<std::uint64_t> seed;
};

struct RawSample {
    std::int16_t ax, ay, az, temp, gx, gy, gz;
};

class SensorModel {
  public:
    SensorModel(const SensorModelConfig& config, std::uint64_t seed);

    /// One sample at sensor time t_s (seconds since the start, advancing by 1/rate).
    RawSample sample(const MotionState& state, double t_s);

    /// The read-time jitter to add to the sample's timestamp, in seconds.
    double jitter_s();

    /// The true gyro bias of the last sample (offset, random walk and temperature term), rad/s:
    /// what a bias estimator should find (gen --truth writes it).
    [[nodiscard]] fusion::Vec3<double> gyro_bias_rad_s() const { return last_bias_dps_ * kRad; }

    /// The accelerometer's true errors: reading = matrix * f + offset_g (g), row-major, plus
    /// noise; what a calibration should find (gen --truth writes them).
    [[nodiscard]] const double (&accel_matrix() const)[3][3] { return accel_matrix_.m; }
    [[nodiscard]] fusion::Vec3<double> accel_offset_g() const { return accel_bias_g_; }
    /// The gyro's sensitivity matrix: reading = matrix * w + bias (deg/s), row-major.
    [[nodiscard]] const double (&gyro_matrix() const)[3][3] { return gyro_matrix_.m; }

  private:
    static constexpr double kRad = fusion::pi_v<double> / 180.0;
    struct Matrix {
        double m[3][3];
        fusion::Vec3<double> apply(const fusion::Vec3<double>& v) const;
    };
    Matrix draw_misalignment(double scale_sigma, double cross_sigma);
    fusion::Vec3<double> normal3(double sigma);

    SensorModelConfig config_;
    std::mt19937_64 rng_;
    std::normal_distribution<double> unit_{0.0, 1.0};
    Matrix gyro_matrix_{};
    Matrix accel_matrix_{};
    fusion::Vec3<double> gyro_bias_dps_{0, 0, 0};
    fusion::Vec3<double> accel_bias_g_{0, 0, 0};
    fusion::Vec3<double> last_bias_dps_{0, 0, 0};
    double last_t_s_ = 0.0;
};

} // namespace imu_sim
