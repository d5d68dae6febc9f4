#pragma once
// `robust` (the default): the Madgwick 2010 gradient-descent core (gradient.hpp, shared with
// classic.hpp) plus switchable parts, each measured on the BROAD trials (docs/filters.md):
//  1. start from the first accelerometer sample;
//  2. correction reference = the accelerometer low-pass filtered in an almost-inertial frame: the
//     filter states are transported with the bias-corrected gyro as vectors fixed in the
//     gyro-integrated frame, seen from the sensor (r' = r - dt w x r + dt^2/2 w x (w x r), the
//     second-order expansion of the rotation), then low-pass filtered toward a: a second-order
//     Butterworth (u' = (a - r) / tau, r' = (u - r) / (tau / 2), kept as r and v = u - r) or a
//     first-order one (r += (dt / tau) (a - r)). Linear accelerations average out in that frame
//     while gravity does not (idea and filter: VQF, Laidig & Seel 2023, sec. 3.2, which filters in
//     the inertial frame; here the same filter expressed in sensor axes); its rate 1 / tau is
//     raised by the body rate averaged over tau divided by an angle (accel_rotation_rad), since
//     the gyro's scale and axis errors that the transport carries into it grow with the angle
//     turned;
//  3. the gradient step toward that reference with gain beta, with a start-up ramp;
//  4. gyro bias: Madgwick's zeta term (report eq. 47-48, w_eps = 2 q* (x) s_hat) and a rest
//     detector (gyro steady and close to the bias, accelerometer close to the reference) that
//     moves the bias to the gyro mean while at rest;
//  5. acceleration rejection (|a| far from 1 g: sample kept out of the reference low-pass);
//  6. gyro over-range recovery (start-up gain for a while after an axis nears full scale).
// T = float, or fixed::Q24 for `robust-fixed`.
#include <type_traits>

#include "fusion/filter/filter_base.hpp"
#include "fusion/filter/gradient.hpp"
#include "fusion/filter/settings.hpp"

namespace fusion::filter {

template <class T> class Robust : public FilterBase<T> {
    using A = Arith<T>;

  public:
    using Settings = RobustSettings;
    /// Settings converted to T once (constexpr: for fixed point, at compile time).
    struct Coefficients {
        T beta, max_dt;
        T inv_accel_tau;      ///< 1 / accel_tau_s; 0 = raw accelerometer as reference
        T inv_accel_rotation; ///< 1 / accel_rotation_rad; 0 = off
        T startup_gain, startup_time, startup_slope; ///< slope = (gain - beta) / time
        T zeta;
        typename A::Norm2 rest_dev2, rest_max2, rest_acc2;
        T rest_time, inv_rest_lpf_tau, inv_rest_bias_tau;
        typename A::Norm2 reject_lo2, reject_hi2; ///< (1 -+ accel_reject_g)^2
        T gyro_limit, recovery_time;              ///< gyro_limit = 0: off
        bool init_from_accel, rest_bias, reject;
        bool butterworth; ///< second-order reference low-pass (else first order)
    };
    /// Intermediate type of coefficients(): float for T = float, so that configure() at run
    /// time (the `beta` command on the M4F) needs no soft double; double for fixed point, whose
    /// coefficients are compile-time constants (a core without an FPU never calls configure()).
    /// Quotients of two settings are correctly rounded either way (float(a / b) in double is
    /// the float quotient, the double having more than 2 * 24 + 2 bits); the products below
    /// round twice in float, and the default settings give the same bits as the former
    /// all-double computation (tests/fusion/filter/test_coefficients.cpp).
    using Real = std::conditional_t<std::is_same_v<T, float>, float, double>;
    static constexpr T from_real(Real v) {
        if constexpr (std::is_same_v<T, float>) {
            return v;
        } else {
            return A::constant(v);
        }
    }
    static constexpr typename A::Norm2 norm2_from_real(Real v) {
        if constexpr (std::is_same_v<T, float>) {
            return v;
        } else {
            return A::norm2_constant(v);
        }
    }
    static constexpr Coefficients coefficients(const Settings& s) {
        constexpr double deg_d = pi_v<double> / 180.0;
        constexpr Real deg = static_cast<Real>(deg_d);
        constexpr Real deg2 = static_cast<Real>(deg_d * deg_d); // (pi / 180)^2, rounded once
        const auto real = [](float v) { return static_cast<Real>(v); };
        // (x deg)^2 as x^2 deg^2: x^2 is exact for settings of up to 12 significant bits.
        const Real dev2 = real(s.rest_gyro_dev_dps) * real(s.rest_gyro_dev_dps) * deg2;
        const Real mx2 = real(s.rest_gyro_max_dps) * real(s.rest_gyro_max_dps) * deg2;
        const Real acc = real(s.rest_accel_g);
        const Real rj = real(s.accel_reject_g);
        const Real one = 1;
        const bool ramp = s.startup_time_s > 0.0f;
        return {A::from_settings(s.beta),
                A::from_settings(s.max_dt_s < A::dt_limit ? s.max_dt_s : A::dt_limit),
                s.accel_tau_s > 0.0f ? from_real(one / real(s.accel_tau_s)) : T(0),
                s.accel_rotation_rad > 0.0f ? from_real(one / real(s.accel_rotation_rad)) : T(0),
                A::from_settings(s.startup_gain),
                A::from_settings(s.startup_time_s),
                ramp ? from_real(real(s.startup_gain - s.beta) / real(s.startup_time_s)) : T(0),
                A::from_settings(s.zeta),
                norm2_from_real(dev2),
                norm2_from_real(mx2),
                norm2_from_real(acc * acc),
                A::from_settings(s.rest_time_s),
                from_real(one / real(s.rest_lpf_tau_s)),
                from_real(one / real(s.rest_bias_tau_s)),
                norm2_from_real(rj < one ? (one - rj) * (one - rj) : Real(0)),
                norm2_from_real((one + rj) * (one + rj)),
                from_real(static_cast<Real>(0.98) * real(s.gyro_range_dps) * deg),
                A::from_settings(s.recovery_time_s),
                s.init_from_accel,
                s.rest_bias,
                rj > Real(0),
                s.accel_butterworth};
    }

    /// The default settings' coefficients, computed at compile time (no run-time float for
    /// fixed point).
    static const Coefficients default_coefficients;

    Robust() : c_(default_coefficients) {}
    /// From coefficients(settings): the way to configure a fixed-point filter on a core without
    /// an FPU, with `constexpr` coefficients (the same function configure() uses).
    constexpr explicit Robust(const Coefficients& c) : c_(c) {}

    /// Validates and applies settings (x-io Fusion's FusionAhrsSetSettings); on error the filter
    /// keeps its previous settings.
    SettingsError configure(const Settings& s) { return apply_settings<Robust>(s, c_); }
    void reset() {
        this->reset_base();
        bias_ = ref_ = ref_lead_ = gyro_mean_ = accel_mean_ = Vec3<T>{T(0), T(0), T(0)};
        elapsed_ = rest_elapsed_ = recovery_left_ = turn_ = T(0);
        flags_ = Flags{};
    }
    constexpr Flags flags() const { return flags_; }
    /// Gyro bias estimate, rad/s (subtracted from the gyro before integration).
    constexpr const Vec3<T>& bias() const { return bias_; }

    /// One sample: gyro in rad/s, accelerometer in g, dt in s.
    /// Fixed-point headroom (Q7.24, |x| < 128): |g| < 64 rad/s, |a| < 32 g by bound_*(),
    /// |bias| < 16 rad/s, dt <= 0.5 s: |w| < 80, w dt / 2 < 20, predicted q < 1 + 3 * 20 = 61.
    /// The transport angle is saturated to 0.5 rad per axis; the second-order rotation keeps
    /// |r| close to |a| <= 55, so r - theta x r + ... < 94 and a - r < 88; the Butterworth's
    /// v = u - r = (tau / 2) r' stays below a third of the largest input step (its step
    /// response), |v| < 0.33 * 64 < 22, so v + k (a - r) < 23; gyro and accel deviations in
    /// the rest detector stay below 128 (both terms < 64).
    UpdateResult update(const Vec3<T>& gyro_rad_s, const Vec3<T>& accel_g, T dt_s) {
        decltype(auto) g = this->bound_gyro(gyro_rad_s);
        decltype(auto) a = this->bound_accel(accel_g);
        if (!this->accept(A::sq3(g.x, g.y, g.z), A::sq3(a.x, a.y, a.z), dt_s, c_.max_dt)) {
            ++this->rejected_;
            return UpdateResult::Rejected;
        }
        if (!this->initialised_) {
            start(g, a);
        }
        const T wx = g.x - bias_.x, wy = g.y - bias_.y, wz = g.z - bias_.z;
        const T gain = gain_now(g, dt_s);
        update_reference(wx, wy, wz, a, dt_s);
        if (c_.rest_bias) {
            detect_rest(g, a, dt_s);
        }

        Quaternion<T> p = madgwick_predict(this->q_, wx, wy, wz, A::half(dt_s));
        UpdateResult result = UpdateResult::GyroOnly;
        const typename A::Norm2 r2 = A::sq3(ref_.x, ref_.y, ref_.z);
        if (A::positive(r2)) {
            const typename A::InvNorm r = A::inv_norm(r2);
            const Quaternion<T> s = madgwick_gradient(this->q_, A::apply(ref_.x, r),
                                                      A::apply(ref_.y, r), A::apply(ref_.z, r));
            if (madgwick_correct<T, A>(p, s, A::mul(gain, dt_s))) {
                result = UpdateResult::Corrected;
                if (c_.zeta > T(0)) {
                    zeta_step(s, dt_s);
                }
            }
        }
        madgwick_normalize<T, A>(this->q_, p); // inputs are bounded here: always usable
        return result;
    }

  private:
    FUSION_INLINE void start(const Vec3<T>& g, const Vec3<T>& a) {
        if (c_.init_from_accel) {
            this->q_ = this->from_accel(a.x, a.y, a.z);
        }
        ref_ = a;
        ref_lead_ = Vec3<T>{T(0), T(0), T(0)};
        gyro_mean_ = g;
        accel_mean_ = a;
        this->initialised_ = true;
    }

    /// Start-up ramp (and over-range recovery): gain - slope * elapsed, down to beta.
    FUSION_INLINE T gain_now(const Vec3<T>& g, T dt) {
        if (c_.gyro_limit > T(0) &&
            (c_.gyro_limit < g.x || g.x < -c_.gyro_limit || c_.gyro_limit < g.y ||
             g.y < -c_.gyro_limit || c_.gyro_limit < g.z || g.z < -c_.gyro_limit)) {
            recovery_left_ = c_.recovery_time;
        }
        flags_.recovering = recovery_left_ > T(0);
        if (flags_.recovering) {
            recovery_left_ -= dt;
            return c_.startup_gain;
        }
        flags_.initialising = elapsed_ < c_.startup_time;
        if (flags_.initialising) {
            const T gain = c_.startup_gain - c_.startup_slope * elapsed_;
            elapsed_ += dt;
            return gain;
        }
        return c_.beta;
    }

    /// Reference low-pass in the gyro-integrated frame (see the header comment, part 2).
    FUSION_INLINE void update_reference(T wx, T wy, T wz, const Vec3<T>& a, T dt) {
        if (!(c_.inv_accel_tau > T(0)) || flags_.recovering) {
            ref_ = a; // no filtered reference, or its gyro transport was over range
            ref_lead_ = Vec3<T>{T(0), T(0), T(0)};
            return;
        }
        // Fixed: rad per sample saturated to [-0.5, 0.5) (B = 24 bits of Q24): 143 rad/s at
        // 285 Hz, never reached by a real gyro; it keeps |theta x r| <= 32.
        const Vec3<T> th{A::template bound<24>(wx * dt), A::template bound<24>(wy * dt),
                         A::template bound<24>(wz * dt)};
        transport(ref_, th);
        if (c_.butterworth) {
            // Second order here too: the first-order rotation would lengthen v by theta^2 / 2
            // per sample, which outgrows the filter's damping 2 dt / tau at fast rates.
            transport(ref_lead_, th);
        }
        T k = dt * c_.inv_accel_tau;
        if (c_.inv_accel_rotation > T(0)) {
            // The angle turned per sample (|th|_1 <= 1.5), over accel_rotation_rad (>= 10 rad):
            // its mean over tau, turn_ <= 0.15, is added to the rate dt / tau.
            const T turn =
                A::mul(magnitude(th.x) + magnitude(th.y) + magnitude(th.z), c_.inv_accel_rotation);
            turn_ += A::mul(turn - turn_, k);
            k += turn_;
        }
        if (c_.reject) {
            const typename A::Norm2 n2 = A::sq3(a.x, a.y, a.z);
            flags_.accel_rejected = n2 < c_.reject_lo2 || c_.reject_hi2 < n2;
            if (flags_.accel_rejected) {
                return;
            }
        }
        if (c_.butterworth) {
            // 1 / (1 + s tau + s^2 tau^2 / 2): u' = (a - r) / tau, r' = (u - r) / (tau / 2), in
            // r and v = u - r: u += k (a - r), then r += 2 k (u - r), v = u - r.
            const Vec3<T> v = add(ref_lead_, scale(sub(a, ref_), k));
            const Vec3<T> step = scale(v, k + k);
            ref_ = add(ref_, step);
            ref_lead_ = sub(v, step);
        } else {
            ref_ = add(ref_, scale(sub(a, ref_), k));
        }
    }

    /// v as a vector fixed in the gyro-integrated frame, one step later: v - th x v +
    /// th x (th x v) / 2 (the rotation by -th to second order).
    static FUSION_INLINE void transport(Vec3<T>& v, const Vec3<T>& th) {
        const Vec3<T> c1 = cross(th, v);
        const Vec3<T> c2 = cross(th, c1);
        v = Vec3<T>{v.x - c1.x + A::half(c2.x), v.y - c1.y + A::half(c2.y),
                    v.z - c1.z + A::half(c2.z)};
    }

    // Vector steps. Float: written out and always inlined, because at -Os gcc keeps
    // fusion::Vec3's operators out of line, and a call per operation with its result passed
    // through the stack was about a third of the M4F update; the expressions and their order
    // are Vec3's, so the results are the same bits. Fixed point keeps Vec3's operators (its
    // products are long multiplies: inlined everywhere they would not fit the ARMv6-M image).
    static FUSION_INLINE Vec3<T> add(const Vec3<T>& a, const Vec3<T>& b) {
        if constexpr (A::bounds_inputs) {
            return a + b;
        } else {
            return {a.x + b.x, a.y + b.y, a.z + b.z};
        }
    }
    static FUSION_INLINE Vec3<T> sub(const Vec3<T>& a, const Vec3<T>& b) {
        if constexpr (A::bounds_inputs) {
            return a - b;
        } else {
            return {a.x - b.x, a.y - b.y, a.z - b.z};
        }
    }
    static FUSION_INLINE Vec3<T> scale(const Vec3<T>& v, T s) {
        if constexpr (A::bounds_inputs) {
            return v * s;
        } else {
            return {v.x * s, v.y * s, v.z * s};
        }
    }
    static FUSION_INLINE T magnitude(T v) { return v < T(0) ? -v : v; }
    static FUSION_INLINE Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) {
        if constexpr (A::bounds_inputs) {
            return a.cross(b);
        } else {
            return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
        }
    }

    /// Rest detector and bias update at rest (settings: rest_*).
    FUSION_INLINE void detect_rest(const Vec3<T>& g, const Vec3<T>& a, T dt) {
        const T k = dt * c_.inv_rest_lpf_tau;
        gyro_mean_ = add(gyro_mean_, scale(sub(g, gyro_mean_), k));
        // sensor frame: independent of the bias estimate
        accel_mean_ = add(accel_mean_, scale(sub(a, accel_mean_), k));
        const Vec3<T> dg = sub(g, gyro_mean_), db = sub(gyro_mean_, bias_),
                      da = sub(a, accel_mean_);
        const bool still = A::sq3(dg.x, dg.y, dg.z) < c_.rest_dev2 &&
                           A::sq3(db.x, db.y, db.z) < c_.rest_max2 &&
                           A::sq3(da.x, da.y, da.z) < c_.rest_acc2;
        if (!still) {
            rest_elapsed_ = T(0);
            flags_.at_rest = false;
            return;
        }
        if (rest_elapsed_ < c_.rest_time) {
            rest_elapsed_ += dt;
            return;
        }
        flags_.at_rest = true;
        bias_ = this->template bound3<29>(
            add(bias_, scale(sub(gyro_mean_, bias_), dt * c_.inv_rest_bias_tau)));
    }

    /// Madgwick 2010 eq. 47-48: w_eps = 2 q* (x) s_hat (vector part), bias += zeta w_eps dt,
    /// for the unnormalised gradient s (q* (x) s is linear in s: normalise after the product).
    FUSION_INLINE void zeta_step(const Quaternion<T>& s, T dt) {
        const Quaternion<T>& q = this->q_;
        const typename A::InvNormScaled r =
            A::inv_norm(A::sq4(s.w, s.x, s.y, s.z), A::constant(2.0) * c_.zeta * dt);
        bias_.x += A::apply(q.w * s.x - q.x * s.w - q.y * s.z + q.z * s.y, r);
        bias_.y += A::apply(q.w * s.y + q.x * s.z - q.y * s.w - q.z * s.x, r);
        bias_.z += A::apply(q.w * s.z - q.x * s.y + q.y * s.x - q.z * s.w, r);
        bias_ = this->template bound3<29>(bias_); // fixed: |bias| < 16 rad/s (headroom)
    }

    Coefficients c_;
    Vec3<T> bias_{T(0), T(0), T(0)};
    Vec3<T> ref_{T(0), T(0), T(0)};
    Vec3<T> ref_lead_{T(0), T(0), T(0)}; ///< Butterworth: v = u - r, its first state u
    Vec3<T> gyro_mean_{T(0), T(0), T(0)};
    Vec3<T> accel_mean_{T(0), T(0), T(0)};
    T elapsed_ = T(0), rest_elapsed_ = T(0), recovery_left_ = T(0);
    T turn_ = T(0); ///< mean angle turned per sample / accel_rotation_rad (low-pass over tau)
    Flags flags_{};
};

template <class T>
constexpr typename Robust<T>::Coefficients
    Robust<T>::default_coefficients = Robust<T>::coefficients(RobustSettings{});

} // namespace fusion::filter
