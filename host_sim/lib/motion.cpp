#include "host_sim/lib/motion.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "fusion/axis_angle.hpp"
#include "fusion/bezier.hpp"
#include "fusion/interpolation.hpp"
#include "fusion/scalar.hpp"
#include "fusion/squad.hpp"

namespace imu_sim {
namespace {
using Q = fusion::Quaternion<double>;
using V = fusion::Vec3<double>;
constexpr double kPi = fusion::pi_v<double>;
constexpr double kDeg = kPi / 180.0;
constexpr double kG = 9.81;
constexpr double kDiffStep_s = 1e-4;

V vec(double x, double y, double z) {
    return V{x, y, z};
}

/// Body rate from an orientation function by central difference of the relative rotation:
/// w = rotvec(q(t-h)* q(t+h)) / 2h (exact for constant-rate motion).
template <class F> fusion::Vec3<double> body_rate(const F& orientation, double t_s, double h_s) {
    const Q before = orientation(t_s - h_s);
    const Q after = orientation(t_s + h_s);
    return fusion::to_rotation_vector(before.conjugate() * after) * (1.0 / (2.0 * h_s));
}

/// Extrinsic x (roll) then y (pitch): q = Ry(pitch) Rx(roll).
Q tilt(double roll_rad, double pitch_rad) {
    return fusion::from_axis_angle(vec(0, 1, 0), pitch_rad) *
           fusion::from_axis_angle(vec(1, 0, 0), roll_rad);
}

/// Resolves the static/shake tilt: as given, or drawn up to 60 degrees from the seed.
Q scenario_tilt(const ScenarioOptions& o) {
    if (o.tilt_given) {
        return tilt(o.roll_deg * kDeg, o.pitch_deg * kDeg);
    }
    std::mt19937_64 rng(o.seed);
    std::uniform_real_distribution<double> angle(-60.0 * kDeg, 60.0 * kDeg);
    const double roll = angle(rng);
    return tilt(roll, angle(rng));
}

class StaticMotion final : public Motion {
  public:
    explicit StaticMotion(const Q& q) : q_{q} {}
    MotionState at(double /*t_s*/) const override { return {q_, vec(0, 0, 0), vec(0, 0, 0)}; }

  private:
    Q q_;
};

/// Rest, then a constant body rate about one sensor axis: q(t) = exp(w (t - rest) / 2).
class ConstantRotation final : public Motion {
  public:
    ConstantRotation(const V& axis, double rate_rad_s, double rest_s)
        : axis_{axis}, rate_{rate_rad_s}, rest_s_{rest_s} {}
    MotionState at(double t_s) const override {
        const double moving = std::max(0.0, t_s - rest_s_);
        const V w = t_s < rest_s_ ? vec(0, 0, 0) : axis_ * rate_;
        return {fusion::from_axis_angle(axis_, rate_ * moving), w, vec(0, 0, 0)};
    }

  private:
    V axis_;
    double rate_;
    double rest_s_;
};

/// Random key orientations every 1.5 s joined by a C1 squad spline, and a random position path of
/// C1 cubic Bezier segments (Catmull-Rom tangents) giving linear acceleration up to ~0.5 g.
class SmoothMotion final : public Motion {
  public:
    SmoothMotion(const ScenarioOptions& o) : rest_s_{o.rest_s} {
        std::mt19937_64 rng(o.seed);
        std::uniform_real_distribution<double> tilt_angle(-50.0 * kDeg, 50.0 * kDeg);
        std::uniform_real_distribution<double> yaw_angle(-kPi, kPi);
        std::uniform_real_distribution<double> position(-0.15, 0.15);
        const auto count = static_cast<std::size_t>(std::ceil(o.duration_s / kKeyInterval_s)) + 3;
        keys_.push_back(Q::identity());
        points_.push_back(vec(0, 0, 0));
        for (std::size_t i = 1; i < count; ++i) {
            const double roll = tilt_angle(rng);
            const double pitch = tilt_angle(rng);
            keys_.push_back(fusion::from_axis_angle(vec(0, 0, 1), yaw_angle(rng)) *
                            tilt(roll, pitch));
            const double x = position(rng);
            const double y = position(rng);
            points_.push_back(vec(x, y, position(rng)));
        }
        keys_[1] = Q::identity(); // start the motion gently from the rest orientation
        points_[1] = vec(0, 0, 0);
        spline_ =
            fusion::KeyframeSpline<double>{keys_.data(), keys_.size(), rest_s_, kKeyInterval_s};
    }

    MotionState at(double t_s) const override {
        const auto orientation = [this](double t) { return spline_.at_time(std::max(t, rest_s_)); };
        const Q q = orientation(t_s);
        const V w = t_s < rest_s_ ? vec(0, 0, 0) : body_rate(orientation, t_s, kDiffStep_s);
        const double h = 1e-3;
        const V a =
            t_s < rest_s_ + h
                ? vec(0, 0, 0)
                : (position(t_s + h) - position(t_s) * 2.0 + position(t_s - h)) * (1.0 / (h * h));
        return {q, w, a};
    }

  private:
    static constexpr double kKeyInterval_s = 1.5;

    V position(double t_s) const {
        const double u = std::max(0.0, (t_s - rest_s_) / kKeyInterval_s);
        const auto i = std::min(static_cast<std::size_t>(u), points_.size() - 3);
        const double f = std::min(1.0, u - static_cast<double>(i));
        const V& p0 = points_[i];
        const V& p1 = points_[i + 1];
        const V before = i == 0 ? p0 : points_[i - 1];
        const V& after = points_[i + 2];
        // Cubic Bezier with Catmull-Rom tangents: C1 at every waypoint.
        const std::array<V, 4> control{p0, p0 + (p1 - before) * (1.0 / 6.0),
                                       p1 - (after - p0) * (1.0 / 6.0), p1};
        return fusion::bezier(control, f);
    }

    double rest_s_;
    std::vector<Q> keys_;
    std::vector<V> points_;
    fusion::KeyframeSpline<double> spline_{};
};

/// A fixed tilt with small rotations and strong linear acceleration: 2.5 Hz shaking of 0.6 g
/// along a random horizontal direction plus 17 Hz vibration of 0.3 g, the case acceleration
/// rejection is for.
class ShakeMotion final : public Motion {
  public:
    ShakeMotion(const ScenarioOptions& o) : base_{scenario_tilt(o)}, rest_s_{o.rest_s} {
        std::mt19937_64 rng(o.seed ^ 0x5A5A5A5AULL);
        std::uniform_real_distribution<double> heading(-kPi, kPi);
        const double h = heading(rng);
        direction_ = vec(std::cos(h), std::sin(h), 0.0);
    }
    MotionState at(double t_s) const override {
        if (t_s < rest_s_) {
            return {base_, vec(0, 0, 0), vec(0, 0, 0)};
        }
        const auto orientation = [this](double t) {
            const double s = std::max(0.0, t - rest_s_);
            return base_ *
                   fusion::from_axis_angle(vec(1, 0, 0), 5.0 * kDeg * std::sin(2 * kPi * s)) *
                   fusion::from_axis_angle(vec(0, 1, 0), 4.0 * kDeg * std::sin(2 * kPi * 0.7 * s));
        };
        const double s = t_s - rest_s_;
        const double shake = 0.6 * kG * std::sin(2 * kPi * 2.5 * s);
        const double vibration = 0.3 * kG * std::sin(2 * kPi * 17.0 * s);
        const V a = direction_ * shake + vec(0, 0, 1) * vibration;
        return {orientation(t_s), body_rate(orientation, t_s, kDiffStep_s), a};
    }

  private:
    Q base_;
    double rest_s_;
    V direction_{1, 0, 0};
};

/// The six-position calibration: the rest with +z up, then each other face up (+x, +y, -x, -y,
/// -z) and then random orientations, each held still for kHold_s after a kMove_s move (a slerp
/// with a smoothstep profile: no jerk at either end), the last held for ever.
class SixPositionMotion final : public Motion {
  public:
    static constexpr double kMove_s = 2.0;
    static constexpr double kHold_s = 3.0;
    static constexpr std::size_t kRandomPoses = 12;

    explicit SixPositionMotion(const ScenarioOptions& o)
        : rest_s_{std::max(o.rest_s, kHold_s)}, keys_{faces()} {
        std::mt19937_64 rng(o.seed ^ 0x6C62272E07BB0142ULL);
        std::normal_distribution<double> unit(0.0, 1.0);
        for (std::size_t i = 0; i < kRandomPoses; ++i) {
            // A uniformly random orientation: a normalised 4-D Gaussian (Shoemake / Muller).
            const double w = unit(rng);
            const double x = unit(rng);
            const double y = unit(rng);
            const Q q{w, x, y, unit(rng)};
            keys_.push_back(q.normalized());
        }
    }

    MotionState at(double t_s) const override {
        const auto orientation = [this](double t) { return orientation_at(t); };
        return {orientation(t_s), body_rate(orientation, t_s, kDiffStep_s), vec(0, 0, 0)};
    }

  private:
    /// Sensor -> earth with +z (the rest), +x, +y, -x, -y and -z up.
    static std::vector<Q> faces() {
        const double quarter = kPi / 2.0;
        return {Q::identity(),
                fusion::from_axis_angle(vec(0, 1, 0), -quarter), // +x up
                fusion::from_axis_angle(vec(1, 0, 0), quarter),  // +y up
                fusion::from_axis_angle(vec(0, 1, 0), quarter),  // -x up
                fusion::from_axis_angle(vec(1, 0, 0), -quarter), // -y up
                fusion::from_axis_angle(vec(1, 0, 0), kPi)};     // -z up
    }

    Q orientation_at(double t_s) const {
        if (t_s <= rest_s_) {
            return keys_[0];
        }
        const double period = kMove_s + kHold_s;
        const double u = (t_s - rest_s_) / period;
        const auto i = static_cast<std::size_t>(u);
        if (i + 1 >= keys_.size()) {
            return keys_.back();
        }
        const double f = std::min(1.0, (u - static_cast<double>(i)) * period / kMove_s);
        const double s = f * f * (3.0 - 2.0 * f);
        return fusion::slerp(keys_[i], keys_[i + 1], s);
    }

    double rest_s_;
    std::vector<Q> keys_;
};

} // namespace

const std::vector<ScenarioInfo>& scenarios() {
    static const std::vector<ScenarioInfo> list{
        {"static", "at rest at a tilt (--roll/--pitch degrees, else drawn from the seed)"},
        {"rotate-x", "rest, then a constant rate (--rate-dps) about the sensor x axis"},
        {"rotate-y", "rest, then a constant rate about the sensor y axis"},
        {"rotate-z", "rest, then a constant rate about the sensor z axis"},
        {"smooth", "random smooth motion: squad through random keys, Bezier position path"},
        {"shake", "fixed tilt, small rotations, 0.6 g shaking and 0.3 g vibration"},
        {"six-position", "calibration: each face up held 3 s (all six by rest + 25 s), then 12 "
                         "random poses (by rest + 85 s)"},
    };
    return list;
}

std::unique_ptr<Motion> make_motion(const ScenarioOptions& o, std::string& error) {
    const double rate = o.rate_dps * kDeg;
    if (o.name == "static") {
        return std::make_unique<StaticMotion>(scenario_tilt(o));
    }
    if (o.name == "rotate-x") {
        return std::make_unique<ConstantRotation>(vec(1, 0, 0), rate, o.rest_s);
    }
    if (o.name == "rotate-y") {
        return std::make_unique<ConstantRotation>(vec(0, 1, 0), rate, o.rest_s);
    }
    if (o.name == "rotate-z") {
        return std::make_unique<ConstantRotation>(vec(0, 0, 1), rate, o.rest_s);
    }
    if (o.name == "smooth") {
        return std::make_unique<SmoothMotion>(o);
    }
    if (o.name == "shake") {
        return std::make_unique<ShakeMotion>(o);
    }
    if (o.name == "six-position") {
        return std::make_unique<SixPositionMotion>(o);
    }
    error = "unknown scenario '" + o.name + "' (see imu-sim gen --help)";
    return nullptr;
}

} // namespace imu_sim
