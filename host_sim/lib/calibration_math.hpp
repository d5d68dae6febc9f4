#pragma once
// The 3-vector and 3 x 3 steps and the Gauss-Newton solver the host calibration solvers share
// (calibration_solve.cpp, calibration_gyro.cpp, calibration_board.cpp), on the Vec and Mat of
// calibration_solve.hpp.
#include <cmath>
#include <cstddef>
#include <vector>

#include "host_sim/lib/calibration_solve.hpp"

namespace imu_sim::calibration {

inline double norm(const Vec& v) {
    return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

inline Vec apply(const Mat& m, const Vec& v) {
    Vec out{};
    for (std::size_t i = 0; i < 3; ++i) {
        out[i] = m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2];
    }
    return out;
}

inline Vec minus(const Vec& a, const Vec& b) {
    return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

/// Solves A x = b (n x n, row-major) by Gaussian elimination with partial pivoting; false when
/// a pivot is below `tiny` times the largest.
bool solve_linear(std::vector<double> a, std::vector<double> b, std::vector<double>& x,
                  double tiny);

/// Gauss-Newton from `p` on the residuals `f(p)` (a numerical Jacobian by central differences:
/// the problems here are small and smooth): at most `iterations` steps, until no parameter
/// moves by more than `tolerance`. False when the normal equations are singular (the data do
/// not determine the parameters).
template <class Residuals>
bool gauss_newton(const Residuals& f, std::vector<double>& p, int iterations, double tolerance,
                  double tiny) {
    const std::size_t n = p.size();
    for (int iteration = 0; iteration < iterations; ++iteration) {
        const std::vector<double> r = f(p);
        const std::size_t m = r.size();
        std::vector<double> jac(m * n);
        for (std::size_t j = 0; j < n; ++j) {
            std::vector<double> hi = p;
            std::vector<double> lo = p;
            const double h = 1e-6;
            hi[j] += h;
            lo[j] -= h;
            const std::vector<double> rh = f(hi);
            const std::vector<double> rl = f(lo);
            for (std::size_t k = 0; k < m; ++k) {
                jac[k * n + j] = (rh[k] - rl[k]) / (2.0 * h);
            }
        }
        std::vector<double> jtj(n * n, 0.0);
        std::vector<double> jtr(n, 0.0);
        for (std::size_t k = 0; k < m; ++k) {
            for (std::size_t i = 0; i < n; ++i) {
                jtr[i] -= jac[k * n + i] * r[k];
                for (std::size_t j = 0; j < n; ++j) {
                    jtj[i * n + j] += jac[k * n + i] * jac[k * n + j];
                }
            }
        }
        std::vector<double> step;
        if (!solve_linear(jtj, jtr, step, tiny)) {
            return false;
        }
        double size = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            p[i] += step[i];
            size = std::max(size, std::fabs(step[i]));
        }
        if (size < tolerance) {
            break;
        }
    }
    return true;
}

} // namespace imu_sim::calibration
