#include "host_sim/lib/eval.hpp"

#include <cmath>
#include <limits>

namespace imu_sim {
namespace {

constexpr double RAD_TO_DEG = 180.0 / 3.14159265358979323846;

/// d = e (x) r^-1 for normalised e and r; returns false if either has zero or non-finite norm.
bool difference(const double e[4], const double r[4], double d[4]) {
    const double ne = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2] + e[3] * e[3]);
    const double nr = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3]);
    if (!(ne > 0.0) || !(nr > 0.0) || !std::isfinite(ne) || !std::isfinite(nr)) {
        return false;
    }
    const double aw = e[0] / ne, ax = e[1] / ne, ay = e[2] / ne, az = e[3] / ne;
    const double bw = r[0] / nr, bx = -r[1] / nr, by = -r[2] / nr, bz = -r[3] / nr;
    d[0] = aw * bw - ax * bx - ay * by - az * bz;
    d[1] = aw * bx + ax * bw + ay * bz - az * by;
    d[2] = aw * by - ax * bz + ay * bw + az * bx;
    d[3] = aw * bz + ax * by - ay * bx + az * bw;
    return true;
}

double wrap_deg(double a) {
    while (a > 180.0) {
        a -= 360.0;
    }
    while (a < -180.0) {
        a += 360.0;
    }
    return a;
}

} // namespace

double inclination_error_deg(const double est[4], const double ref[4]) {
    double d[4];
    if (!difference(est, ref, d)) {
        return std::numeric_limits<double>::quiet_NaN();
    }
    const double c = std::sqrt(d[0] * d[0] + d[3] * d[3]);
    return 2.0 * std::acos(c > 1.0 ? 1.0 : c) * RAD_TO_DEG;
}

EvalResult evaluate(const SampleFile& truth, const std::vector<EstimateRow>& estimate) {
    EvalResult res;
    if (estimate.size() != truth.rows.size()) {
        res.error = "estimate has " + std::to_string(estimate.size()) + " rows, truth has " +
                    std::to_string(truth.rows.size()) + " (expected one estimate per sample)";
        return res;
    }
    double sum2 = 0.0;
    bool have_first = false;
    double first_heading = 0.0, last_heading = 0.0;
    double below_since = std::numeric_limits<double>::quiet_NaN();
    double converged_at = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t i = 0; i < truth.rows.size(); ++i) {
        const SampleRow& t = truth.rows[i];
        const double ref[4] = {t.qw, t.qx, t.qy, t.qz};
        if (!std::isfinite(t.qw) || !std::isfinite(t.qx) || !std::isfinite(t.qy) ||
            !std::isfinite(t.qz)) {
            continue;
        }
        const EstimateRow& e = estimate[i];
        const double est[4] = {e.qw, e.qx, e.qy, e.qz};
        double d[4];
        if (!difference(est, ref, d)) {
            res.error =
                "estimate row " + std::to_string(i + 1) + ": quaternion is zero or not finite";
            return res;
        }
        const double c = std::sqrt(d[0] * d[0] + d[3] * d[3]);
        const double incl = 2.0 * std::acos(c > 1.0 ? 1.0 : c) * RAD_TO_DEG;
        if (std::isnan(converged_at)) {
            if (incl < 1.0) {
                if (std::isnan(below_since)) {
                    below_since = t.t_s;
                } else if (t.t_s - below_since >= 1.0) {
                    converged_at = below_since;
                }
            } else {
                below_since = std::numeric_limits<double>::quiet_NaN();
            }
        }
        if (!t.moving) {
            continue;
        }
        const double heading = 2.0 * std::atan2(d[3], d[0]) * RAD_TO_DEG;
        if (!have_first) {
            first_heading = heading;
            have_first = true;
        }
        last_heading = heading;
        sum2 += incl * incl;
        ++res.samples_used;
        if (incl > res.incl_max_deg) {
            res.incl_max_deg = incl;
            res.incl_max_t_s = t.t_s;
        }
    }
    if (res.samples_used == 0) {
        res.error = "no row with moving == 1 and finite truth to score";
        return res;
    }
    res.incl_rmse_deg = std::sqrt(sum2 / static_cast<double>(res.samples_used));
    res.heading_drift_deg = wrap_deg(last_heading - first_heading);
    res.convergence_s = converged_at;
    return res;
}

} // namespace imu_sim
