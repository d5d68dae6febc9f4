#pragma once
// Settings of the Madgwick filters in natural units, validated once (x-io Fusion's shape).
// Every part of the robust variant is switched off by its zero value; docs/filters.md says what
// each part measured on the BROAD trials and why the defaults are what they are.
#include <cstdint>

#include "fusion/fixed/inline.hpp"

namespace fusion::filter {

enum class SettingsError : std::uint8_t {
    Ok,
    BetaOutOfRange,          ///< beta must be in [0, 10] rad/s
    MaxDtOutOfRange,         ///< max_dt_s must be in (0, 100] s
    AccelTauOutOfRange,      ///< accel_tau_s must be 0 (off) or in [0.01, 100] s
    StartupOutOfRange,       ///< startup_gain in [0, 10], startup_time_s in [0, 60] s
    ZetaOutOfRange,          ///< zeta must be in [0, 1] rad/s^2
    RestOutOfRange,          ///< rest thresholds > 0 and times in (0, 600] s
    GyroRangeOutOfRange,     ///< gyro_range_dps must be 0 (off) or in [100, 5000] deg/s
    AccelRejectOutOfRange,   ///< accel_reject_g must be 0 (off) or in (0, 16] g
    AccelRotationOutOfRange, ///< accel_rotation_rad must be 0 (off) or in [10, 10000] rad
};

/// Human-readable name of a settings error.
constexpr const char* to_string(SettingsError e) {
    switch (e) {
    case SettingsError::Ok: return "ok";
    case SettingsError::BetaOutOfRange: return "beta must be in [0, 10] rad/s";
    case SettingsError::MaxDtOutOfRange: return "max_dt_s must be in (0, 100] s";
    case SettingsError::AccelTauOutOfRange: return "accel_tau_s must be 0 or in [0.01, 100] s";
    case SettingsError::StartupOutOfRange:
        return "startup_gain in [0, 10], startup_time_s in [0, 60] s";
    case SettingsError::ZetaOutOfRange: return "zeta must be in [0, 1] rad/s^2";
    case SettingsError::RestOutOfRange: return "rest thresholds must be > 0, times in (0, 600] s";
    case SettingsError::GyroRangeOutOfRange: return "gyro_range_dps must be 0 or in [100, 5000]";
    case SettingsError::AccelRejectOutOfRange: return "accel_reject_g must be 0 or in (0, 16] g";
    case SettingsError::AccelRotationOutOfRange:
        return "accel_rotation_rad must be 0 or in [10, 10000] rad";
    }
    return "unknown";
}

/// Classic Madgwick (2010): the gain and the start.
struct ClassicSettings {
    float beta = 0.033f;         ///< gradient-descent gain beta (Madgwick's unit: rad/s)
    bool init_from_accel = true; ///< first sample with |a| > 0 sets the inclination (heading 0)
    float max_dt_s = 1.0f;       ///< samples with dt_s above this are rejected (and counted)
};

/// The robust variant: the classic core plus switchable parts (0 / false = off).
struct RobustSettings {
    float beta = 0.033f; ///< gain of the gradient step on the filtered reference, rad/s
    bool init_from_accel = true;
    float max_dt_s = 1.0f;
    /// Time constant of the accelerometer low-pass in the gyro-integrated (almost inertial) frame
    /// (VQF, Laidig & Seel 2023, sec. 3.2): the correction reference. 0 = raw accelerometer.
    float accel_tau_s = 3.0f;
    /// The reference low-pass's order: true = second-order Butterworth, H = 1 / (1 + s tau +
    /// s^2 tau^2 / 2) (VQF's accelerometer filter, cutoff sqrt(2) / (2 pi tau)), whose mean delay
    /// is still tau but which passes far less linear acceleration above the cutoff (1/(w tau)^2
    /// instead of 1/(w tau)); false = first order, 1 / (1 + s tau).
    bool accel_butterworth = true;
    /// The reference low-pass's memory in rotated angle (0 = off): its rate 1 / accel_tau_s is
    /// raised by w / accel_rotation_rad, w the body rate (|wx| + |wy| + |wz|, rad/s) averaged over
    /// accel_tau_s, so the reference forgets over accel_tau_s seconds and over about
    /// accel_rotation_rad radians of rotation, whichever comes first. A gyro's scale and axis
    /// errors grow with the angle turned, not with time (docs/filters.md, part 2).
    float accel_rotation_rad = 100.0f;
    /// Start-up ramp: gain falls linearly from startup_gain to beta over startup_time_s.
    float startup_gain = 2.0f;
    float startup_time_s = 3.0f;
    /// Madgwick's gyro bias drift gain zeta (report eq. 47-48), rad/s^2. 0 = off.
    float zeta = 0.0f;
    /// Rest detector: |w - w_lpf| < rest_gyro_dev_dps, |w_lpf - bias| < rest_gyro_max_dps and
    /// |a - a_lpf| < rest_accel_g for rest_time_s (w_lpf, a_lpf: low-pass with rest_lpf_tau_s);
    /// then bias -> w_lpf with time constant rest_bias_tau_s.
    bool rest_bias = true;
    float rest_gyro_dev_dps = 2.0f;
    float rest_gyro_max_dps = 10.0f;
    float rest_accel_g = 0.05f;
    float rest_time_s = 1.5f;
    float rest_lpf_tau_s = 0.5f;
    float rest_bias_tau_s = 2.0f;
    /// Acceleration rejection: a sample whose |a| differs from 1 g by more than this does not
    /// enter the reference low-pass (0 = off).
    float accel_reject_g = 0.0f;
    /// Gyro over-range recovery: when an axis exceeds 98 % of gyro_range_dps, the start-up gain
    /// is used for recovery_time_s (0 = off). Needs startup_gain > 0.
    float gyro_range_dps = 0.0f;
    float recovery_time_s = 1.0f;
};

constexpr bool in_range(float v, float lo, float hi) {
    return v >= lo && v <= hi;
}
/// Exactly zero (the 'off' value of a setting); false for NaN.
constexpr bool is_off(float v) {
    return v >= 0.0f && v <= 0.0f;
}

constexpr SettingsError validate(const ClassicSettings& s) {
    if (!in_range(s.beta, 0.0f, 10.0f)) {
        return SettingsError::BetaOutOfRange;
    }
    if (!(s.max_dt_s > 0.0f && s.max_dt_s <= 100.0f)) {
        return SettingsError::MaxDtOutOfRange;
    }
    return SettingsError::Ok;
}

constexpr SettingsError validate(const RobustSettings& s) {
    const SettingsError base = validate(ClassicSettings{s.beta, s.init_from_accel, s.max_dt_s});
    if (base != SettingsError::Ok) {
        return base;
    }
    if (!(is_off(s.accel_tau_s) || in_range(s.accel_tau_s, 0.01f, 100.0f))) {
        return SettingsError::AccelTauOutOfRange;
    }
    if (!in_range(s.startup_gain, 0.0f, 10.0f) || !in_range(s.startup_time_s, 0.0f, 60.0f)) {
        return SettingsError::StartupOutOfRange;
    }
    if (!in_range(s.zeta, 0.0f, 1.0f)) {
        return SettingsError::ZetaOutOfRange;
    }
    if (s.rest_bias &&
        !(s.rest_gyro_dev_dps > 0.0f && s.rest_gyro_max_dps > 0.0f && s.rest_accel_g > 0.0f &&
          in_range(s.rest_time_s, 0.001f, 600.0f) && in_range(s.rest_lpf_tau_s, 0.001f, 600.0f) &&
          in_range(s.rest_bias_tau_s, 0.001f, 600.0f))) {
        return SettingsError::RestOutOfRange;
    }
    if (!(is_off(s.gyro_range_dps) || in_range(s.gyro_range_dps, 100.0f, 5000.0f)) ||
        !in_range(s.recovery_time_s, 0.0f, 600.0f)) {
        return SettingsError::GyroRangeOutOfRange;
    }
    if (!(is_off(s.accel_reject_g) || in_range(s.accel_reject_g, 1e-6f, 16.0f))) {
        return SettingsError::AccelRejectOutOfRange;
    }
    if (!(is_off(s.accel_rotation_rad) || in_range(s.accel_rotation_rad, 10.0f, 10000.0f))) {
        return SettingsError::AccelRotationOutOfRange;
    }
    return SettingsError::Ok;
}

/// Validates `s` and, when valid, stores Filter::coefficients(s) in `c`; otherwise `c` stays as it
/// was (the filters' configure()).
template <class Filter, class Settings, class Coefficients>
constexpr SettingsError apply_settings(const Settings& s, Coefficients& c) {
    const SettingsError e = validate(s);
    if (e == SettingsError::Ok) {
        c = Filter::coefficients(s);
    }
    return e;
}

} // namespace fusion::filter
