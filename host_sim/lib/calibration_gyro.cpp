// The gyro gain from the moves between still poses (calibration_solve.hpp, solve_gyro_gain):
// the offset-corrected rate through the gain, integrated over a move, must carry the gravity
// direction of the pose before into that of the pose after (Tedaldi, Pretto, Menegatti, ICRA
// 2014); Gauss-Newton over the 9 entries of the gain.
#include <algorithm>
#include <cmath>

#include "fusion/axis_angle.hpp"
#include "fusion/quaternion.hpp"
#include "host_sim/lib/calibration_math.hpp"
#include "host_sim/lib/calibration_solve.hpp"

namespace imu_sim::calibration {
namespace {

struct Move {
    std::size_t first = 0;
    std::size_t last = 0; ///< inclusive
    Vec up_before{};
    Vec up_after{};
};

Vec unit(const Vec& v) {
    const double n = norm(v);
    return {v[0] / n, v[1] / n, v[2] / n};
}

/// The residuals of every move for the gyro gain `p` (row-major 9): the up direction of the
/// pose before, carried through the integrated rotation, minus the pose after's (3 each).
std::vector<double> move_residuals(const Capture& c, const std::vector<Move>& moves,
                                   const Vec& bias_dps, const std::vector<double>& p) {
    constexpr double kRad = 3.14159265358979323846 / 180.0;
    const double dt = 1.0 / c.sample_rate_hz;
    const Mat g{Vec{p[0], p[1], p[2]}, Vec{p[3], p[4], p[5]}, Vec{p[6], p[7], p[8]}};
    std::vector<double> r;
    r.reserve(moves.size() * 3);
    for (const Move& m : moves) {
        // q: the sensor frame at the move's end relative to its start (body-frame integration,
        // the mean of two consecutive rates over each interval).
        fusion::Quaternion<double> q = fusion::Quaternion<double>::identity();
        for (std::size_t k = m.first; k < m.last; ++k) {
            Vec w{};
            for (std::size_t i = 0; i < 3; ++i) {
                w[i] =
                    0.5 * (c.readings[k].gyro_dps[i] + c.readings[k + 1].gyro_dps[i]) - bias_dps[i];
            }
            const Vec wc = apply(g, w);
            q = q * fusion::from_rotation_vector(fusion::Vec3<double>{wc[0], wc[1], wc[2]} *
                                                 (kRad * dt));
        }
        const fusion::Vec3<double> up{m.up_before[0], m.up_before[1], m.up_before[2]};
        const fusion::Vec3<double> predicted = q.rotate_inverse(up);
        r.push_back(predicted.x - m.up_after[0]);
        r.push_back(predicted.y - m.up_after[1]);
        r.push_back(predicted.z - m.up_after[2]);
    }
    return r;
}

/// The gyro gain from the identity.
bool fit_gyro(const Capture& c, const std::vector<Move>& moves, const Vec& bias_dps,
              std::vector<double>& p) {
    p = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    return gauss_newton(
        [&](const std::vector<double>& q) { return move_residuals(c, moves, bias_dps, q); }, p, 20,
        1e-10, 1e-8);
}

} // namespace

void solve_gyro_gain(const Capture& capture, const std::vector<Pose>& poses, Solution& s) {
    s.move_residual_deg.clear();
    if (!s.ok || capture.sample_rate_hz <= 0.0) {
        s.gyro_note = "no accelerometer solution";
        return;
    }
    std::vector<Move> moves;
    for (std::size_t k = 0; k + 1 < poses.size(); ++k) {
        Move m;
        m.first = poses[k].first + poses[k].count - 1;
        m.last = poses[k + 1].first;
        m.up_before = unit(apply(s.gain, minus(poses[k].accel_g, s.offset_g)));
        m.up_after = unit(apply(s.gain, minus(poses[k + 1].accel_g, s.offset_g)));
        // A move that turns the up direction by less than 10 degrees says little.
        const double c = m.up_before[0] * m.up_after[0] + m.up_before[1] * m.up_after[1] +
                         m.up_before[2] * m.up_after[2];
        if (m.last > m.first && c < std::cos(10.0 * 3.14159265358979323846 / 180.0)) {
            moves.push_back(m);
        }
    }
    if (moves.size() < kMinMoves) {
        s.gyro_note = "gyro gain left at the identity: " + std::to_string(moves.size()) +
                      " moves between still poses, at least " + std::to_string(kMinMoves) +
                      " needed";
        return;
    }
    std::vector<double> p;
    std::optional<Mat> m;
    if (fit_gyro(capture, moves, s.gyro_bias_dps, p)) {
        s.gyro_gain = Mat{Vec{p[0], p[1], p[2]}, Vec{p[3], p[4], p[5]}, Vec{p[6], p[7], p[8]}};
        m = inverse(s.gyro_gain);
    }
    if (!m) {
        s.gyro_gain = Mat{Vec{1, 0, 0}, Vec{0, 1, 0}, Vec{0, 0, 1}};
        s.gyro_note = "gyro gain left at the identity: the moves do not turn about enough axes";
        return;
    }
    s.gyro_sensitivity = *m;
    s.gyro_gain_fitted = true;
    const std::vector<double> r = move_residuals(capture, moves, s.gyro_bias_dps, p);
    for (std::size_t k = 0; k < moves.size(); ++k) {
        const double e = std::sqrt(r[3 * k] * r[3 * k] + r[3 * k + 1] * r[3 * k + 1] +
                                   r[3 * k + 2] * r[3 * k + 2]);
        s.move_residual_deg.push_back(2.0 * std::asin(std::min(1.0, e / 2.0)) * 180.0 /
                                      3.14159265358979323846);
    }
}

} // namespace imu_sim::calibration
