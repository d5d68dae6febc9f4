#pragma once
// `classic`: Madgwick's 2010 IMU (gyro + accelerometer) gradient-descent filter exactly as
// published (report eq. 42-43; x-io MadgwickAHRSupdateIMU), with a per-sample dt, an exact
// square root and the guards of filter_base.hpp. T = float, or fixed::Q24 for `classic-fixed`.
#include "fusion/filter/filter_base.hpp"
#include "fusion/filter/gradient.hpp"
#include "fusion/filter/settings.hpp"

namespace fusion::filter {

template <class T>
class Classic : public FilterBase<T> {
    using A = Arith<T>;

  public:
    using Settings = ClassicSettings;
    /// Settings converted to T once (constexpr: for fixed point, at compile time).
    struct Coefficients {
        T beta;
        T max_dt;
        bool init_from_accel;
    };
    static constexpr Coefficients coefficients(const Settings& s) {
        return {A::from_settings(s.beta), A::from_settings(s.max_dt_s), s.init_from_accel};
    }

    constexpr Classic() : c_(coefficients(Settings{})) {}
    constexpr explicit Classic(const Coefficients& c) : c_(c) {}

    /// Validates and applies settings; on error the filter keeps its previous settings.
    SettingsError configure(const Settings& s) {
        const SettingsError e = validate(s);
        if (e == SettingsError::ok) {
            c_ = coefficients(s);
        }
        return e;
    }
    void reset() { this->reset_base(); }
    constexpr Flags flags() const { return Flags{!this->initialised_, false, false, false}; }
    /// Classic Madgwick estimates no bias.
    constexpr Vec3<T> bias() const { return {T(0), T(0), T(0)}; }

    /// One sample: gyro in rad/s, accelerometer in g (any scale: it is normalised), dt in s.
    UpdateResult update(const Vec3<T>& gyro_rad_s, const Vec3<T>& accel_g, T dt_s) {
        if (!this->accept(gyro_rad_s, accel_g, dt_s, c_.max_dt)) {
            ++this->rejected_;
            return UpdateResult::rejected;
        }
        if (!this->initialised_) {
            if (c_.init_from_accel) {
                this->q_ = this->from_accel(accel_g.x, accel_g.y, accel_g.z);
            }
            this->initialised_ = true;
        }
        this->last_accel_ = accel_g;
        T ax = accel_g.x, ay = accel_g.y, az = accel_g.z;
        Quaternion<T> step{T(0), T(0), T(0), T(0)};
        UpdateResult result = UpdateResult::gyro_only;
        if (A::normalize3(ax, ay, az)) {
            Quaternion<T> s = madgwick_gradient(this->q_, ax, ay, az);
            if (A::normalize4(s.w, s.x, s.y, s.z)) {
                const T k = c_.beta * dt_s;
                step = {s.w * k, s.x * k, s.y * k, s.z * k};
                result = UpdateResult::corrected;
            }
        }
        madgwick_integrate<T, A>(this->q_, gyro_rad_s.x, gyro_rad_s.y, gyro_rad_s.z, step,
                                 dt_s * A::constant(0.5));
        return result;
    }

  private:
    Coefficients c_;
};

} // namespace fusion::filter
