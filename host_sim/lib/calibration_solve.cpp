// The host's calibration solvers (calibration_solve.hpp): still poses, the six-position and
// fit solutions, the gyro gain from the moves. The board's own computation and its commands are
// in calibration_board.cpp, the gyro gain from the moves in calibration_gyro.cpp.
#include "host_sim/lib/calibration_solve.hpp"

#include "host_sim/lib/calibration_math.hpp"

#include <algorithm>
#include <cmath>

#include "drivers/mpu6050/convert.hpp"
#include "drivers/mpu6050/registers.hpp"
#include "drivers/mpu6050/sample.hpp"
#include "fusion/axis_angle.hpp"
#include "fusion/quaternion.hpp"
#include "hal/trace/config.hpp"

namespace imu_sim::calibration {
namespace {

double accel_lsb(int fs_g) {
    const auto range = mpu6050::accel_range_from_g(fs_g);
    return range.ok() ? mpu6050::kAccelLsbPerG[static_cast<int>(range.value())] : 32768.0 / fs_g;
}

double gyro_lsb(int fs_dps) {
    const auto range = mpu6050::gyro_range_from_dps(fs_dps);
    return range.ok() ? mpu6050::kGyroLsbPerDps[static_cast<int>(range.value())] : 32768.0 / fs_dps;
}

Reading reading(const std::int16_t (&a)[3], const std::int16_t (&g)[3], double a_lsb,
                double g_lsb) {
    Reading r;
    for (std::size_t i = 0; i < 3; ++i) {
        r.accel_g[i] = a[i] / a_lsb;
        r.gyro_dps[i] = g[i] / g_lsb;
    }
    return r;
}

/// Mean and standard deviation over readings [first, first + n).
struct Stats {
    Vec accel_mean{}, gyro_mean{}, accel_sigma{}, gyro_sigma{};
};

Stats stats(const Capture& c, std::size_t first, std::size_t n) {
    Stats s;
    for (std::size_t k = first; k < first + n; ++k) {
        for (std::size_t i = 0; i < 3; ++i) {
            s.accel_mean[i] += c.readings[k].accel_g[i];
            s.gyro_mean[i] += c.readings[k].gyro_dps[i];
        }
    }
    const auto count = static_cast<double>(n);
    for (std::size_t i = 0; i < 3; ++i) {
        s.accel_mean[i] /= count;
        s.gyro_mean[i] /= count;
    }
    for (std::size_t k = first; k < first + n; ++k) {
        for (std::size_t i = 0; i < 3; ++i) {
            const double da = c.readings[k].accel_g[i] - s.accel_mean[i];
            const double dg = c.readings[k].gyro_dps[i] - s.gyro_mean[i];
            s.accel_sigma[i] += da * da;
            s.gyro_sigma[i] += dg * dg;
        }
    }
    for (std::size_t i = 0; i < 3; ++i) {
        s.accel_sigma[i] = std::sqrt(s.accel_sigma[i] / count);
        s.gyro_sigma[i] = std::sqrt(s.gyro_sigma[i] / count);
    }
    return s;
}

Pose make_pose(const Capture& c, std::size_t first, std::size_t n, double face_cos) {
    const Stats s = stats(c, first, n);
    Pose p;
    p.first = first;
    p.count = n;
    p.accel_g = s.accel_mean;
    p.gyro_dps = s.gyro_mean;
    const double len = norm(p.accel_g);
    std::size_t axis = 0;
    for (std::size_t i = 1; i < 3; ++i) {
        axis = std::fabs(p.accel_g[i]) > std::fabs(p.accel_g[axis]) ? i : axis;
    }
    p.face_cos = len > 0.0 ? std::fabs(p.accel_g[axis]) / len : 0.0;
    if (p.face_cos > face_cos) {
        p.face = static_cast<int>(2 * axis) + (p.accel_g[axis] < 0.0 ? 1 : 0);
    }
    return p;
}

/// Fit parameters: b (3), then the symmetric G as g00 g11 g22 g01 g02 g12.
constexpr std::size_t kFitParams = 9;

Mat gain_of(const std::vector<double>& p) {
    return Mat{Vec{p[3], p[6], p[7]}, Vec{p[6], p[4], p[8]}, Vec{p[7], p[8], p[5]}};
}

std::vector<double> fit_residuals(const std::vector<Pose>& poses, const std::vector<double>& p) {
    const Mat g = gain_of(p);
    const Vec b{p[0], p[1], p[2]};
    std::vector<double> r;
    r.reserve(poses.size());
    for (const Pose& pose : poses) {
        r.push_back(norm(apply(g, minus(pose.accel_g, b))) - 1.0);
    }
    return r;
}

/// The ellipsoid fit: |G (a_k - b)| - 1 over the poses, from b = 0 and G = I / mean |a|.
bool fit(const std::vector<Pose>& poses, std::vector<double>& p) {
    double mean_norm = 0.0;
    for (const Pose& pose : poses) {
        mean_norm += norm(pose.accel_g) / static_cast<double>(poses.size());
    }
    p.assign(kFitParams, 0.0);
    p[3] = p[4] = p[5] = 1.0 / mean_norm;
    return gauss_newton([&](const std::vector<double>& q) { return fit_residuals(poses, q); }, p,
                        50, 1e-12, 1e-10);
}

/// One move: the readings between two still poses and the unit gravity direction (up, sensor
/// frame, accelerometer-corrected) at its start and end.
} // namespace

bool solve_linear(std::vector<double> a, std::vector<double> b, std::vector<double>& x,
                  double tiny) {
    const std::size_t n = b.size();
    double largest = 0.0;
    for (const double v : a) {
        largest = std::max(largest, std::fabs(v));
    }
    for (std::size_t col = 0; col < n; ++col) {
        std::size_t pivot = col;
        for (std::size_t r = col + 1; r < n; ++r) {
            pivot = std::fabs(a[r * n + col]) > std::fabs(a[pivot * n + col]) ? r : pivot;
        }
        if (!(std::fabs(a[pivot * n + col]) > tiny * largest)) {
            return false;
        }
        for (std::size_t k = 0; k < n; ++k) {
            std::swap(a[col * n + k], a[pivot * n + k]);
        }
        std::swap(b[col], b[pivot]);
        for (std::size_t r = col + 1; r < n; ++r) {
            const double f = a[r * n + col] / a[col * n + col];
            for (std::size_t k = col; k < n; ++k) {
                a[r * n + k] -= f * a[col * n + k];
            }
            b[r] -= f * b[col];
        }
    }
    x.assign(n, 0.0);
    for (std::size_t r = n; r-- > 0;) {
        double s = b[r];
        for (std::size_t k = r + 1; k < n; ++k) {
            s -= a[r * n + k] * x[k];
        }
        x[r] = s / a[r * n + r];
    }
    return true;
}

namespace {
void set_ranges(Capture& c, int gyro_fs_dps, int accel_fs_g) {
    c.gyro_range = mpu6050::gyro_range_from_dps(gyro_fs_dps).value_or(mpu6050::GyroRange::Dps250);
    c.accel_range = mpu6050::accel_range_from_g(accel_fs_g).value_or(mpu6050::AccelRange::G2);
}
} // namespace

Capture capture_from_samples(const SampleFile& file) {
    Capture c;
    c.sample_rate_hz = file.sample_rate_hz;
    const double a_lsb = accel_lsb(file.accel_fs_g);
    const double g_lsb = gyro_lsb(file.gyro_fs_dps);
    set_ranges(c, file.gyro_fs_dps, file.accel_fs_g);
    c.readings.reserve(file.rows.size());
    for (const SampleRow& r : file.rows) {
        const mpu6050::RawSample raw{{r.ax, r.ay, r.az}, r.temp, {r.gx, r.gy, r.gz}};
        c.readings.push_back(reading(raw.accel, raw.gyro, a_lsb, g_lsb));
        c.raw.push_back(raw);
    }
    return c;
}

std::optional<Capture> capture_from_trace(const hal::host::Trace& trace, const std::string& name,
                                          std::string& error) {
    const auto value = trace.meta("config");
    const hal::trace::Config config =
        value ? hal::trace::parse_config({value->data(), value->size()}) : hal::trace::Config{};
    if (config.accel_fs_g == 0 || config.gyro_fs_dps == 0 || config.sample_rate_hz == 0) {
        error = name + ": the trace has no `@config:` line with gyro_fs_dps, accel_fs_g and "
                       "sample_rate_hz (the ranges convert its samples)";
        return std::nullopt;
    }
    Capture c;
    c.sample_rate_hz = config.sample_rate_hz;
    const double a_lsb = accel_lsb(static_cast<int>(config.accel_fs_g));
    const double g_lsb = gyro_lsb(static_cast<int>(config.gyro_fs_dps));
    set_ranges(c, static_cast<int>(config.gyro_fs_dps), static_cast<int>(config.accel_fs_g));
    const auto block = mpu6050::addr(mpu6050::Reg::ACCEL_XOUT_H);
    for (const hal::host::TraceRecord& r : trace.records) {
        if (r.op != hal::host::TraceOp::WriteRead || r.tx.size() != 1 || r.tx[0] != block ||
            r.rx.size() != mpu6050::kSampleBlockBytes || !r.status.is_ok()) {
            continue;
        }
        std::uint8_t bytes[mpu6050::kSampleBlockBytes];
        std::copy(r.rx.begin(), r.rx.end(), bytes);
        const mpu6050::RawSample s = mpu6050::decode_sample(bytes);
        c.readings.push_back(reading(s.accel, s.gyro, a_lsb, g_lsb));
        c.raw.push_back(s);
    }
    return c;
}

std::vector<Pose> detect_poses(const Capture& capture, const DetectOptions& o) {
    std::vector<Pose> poses;
    const auto n = static_cast<std::size_t>(
        std::max(1.0, std::round(o.block_s * std::max(capture.sample_rate_hz, 1.0))));
    const std::size_t blocks = capture.readings.size() / n;
    std::size_t group_first = 0; // first block of the still run
    std::size_t group_blocks = 0;
    Vec last_mean{};
    const auto close = [&] {
        // Drop the first and last block: the end of the move before, the start of the next.
        if (group_blocks >= 3) {
            const std::size_t inner = group_blocks - 2;
            if (static_cast<double>(inner * n) / capture.sample_rate_hz >=
                o.min_duration_s - 1e-9) {
                poses.push_back(make_pose(capture, (group_first + 1) * n, inner * n, o.face_cos));
            }
        }
        group_blocks = 0;
    };
    for (std::size_t k = 0; k < blocks; ++k) {
        const Stats s = stats(capture, k * n, n);
        bool still = true;
        for (std::size_t i = 0; i < 3; ++i) {
            still = still && s.gyro_sigma[i] < o.max_gyro_sigma_dps &&
                    s.accel_sigma[i] < o.max_accel_sigma_g;
        }
        bool joins = still && group_blocks > 0;
        for (std::size_t i = 0; joins && i < 3; ++i) {
            joins = std::fabs(s.accel_mean[i] - last_mean[i]) < o.max_accel_step_g;
        }
        if (!joins) {
            close();
            if (still) {
                group_first = k;
                group_blocks = 1;
            }
        } else {
            ++group_blocks;
        }
        last_mean = s.accel_mean;
    }
    close();
    return poses;
}

std::string missing_faces(const std::vector<int>& missing) {
    std::string text = "missing poses:";
    for (const int f : missing) {
        text += std::string(" ") + kFaceNames[f] + " up";
    }
    return text;
}

std::vector<double> residuals_mg(const std::vector<Pose>& poses, const Mat& gain,
                                 const Vec& offset) {
    std::vector<double> out;
    out.reserve(poses.size());
    for (const Pose& p : poses) {
        out.push_back((norm(apply(gain, minus(p.accel_g, offset))) - 1.0) * 1e3);
    }
    return out;
}

std::optional<Mat> inverse(const Mat& m) {
    const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                       m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                       m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    if (!(std::fabs(det) > 1e-12)) {
        return std::nullopt;
    }
    Mat r{};
    for (std::size_t i = 0; i < 3; ++i) {
        for (std::size_t j = 0; j < 3; ++j) {
            // Cofactor of (j, i) over the determinant.
            const std::size_t r0 = (j + 1) % 3;
            const std::size_t r1 = (j + 2) % 3;
            const std::size_t c0 = (i + 1) % 3;
            const std::size_t c1 = (i + 2) % 3;
            r[i][j] = (m[r0][c0] * m[r1][c1] - m[r0][c1] * m[r1][c0]) / det;
        }
    }
    return r;
}

Solution solve(const std::vector<Pose>& poses, Method method) {
    Solution s;
    if (poses.empty()) {
        s.error = "no still pose found (hold the sensor still for at least 1 s in each "
                  "orientation)";
        return s;
    }
    std::size_t total = 0;
    for (const Pose& p : poses) {
        total += p.count;
        for (std::size_t i = 0; i < 3; ++i) {
            s.gyro_bias_dps[i] += p.gyro_dps[i] * static_cast<double>(p.count);
        }
    }
    for (double& v : s.gyro_bias_dps) {
        v /= static_cast<double>(total);
    }
    if (method == Method::SixPosition) {
        int best[6] = {-1, -1, -1, -1, -1, -1};
        for (std::size_t k = 0; k < poses.size(); ++k) {
            const int f = poses[k].face;
            if (f >= 0 && (best[f] < 0 ||
                           poses[k].face_cos > poses[static_cast<std::size_t>(best[f])].face_cos)) {
                best[f] = static_cast<int>(k);
            }
        }
        for (int f = 0; f < 6; ++f) {
            if (best[f] < 0) {
                s.missing.push_back(f);
            }
        }
        if (!s.missing.empty()) {
            s.error = missing_faces(s.missing);
            return s;
        }
        for (std::size_t axis = 0; axis < 3; ++axis) {
            const Vec& up = poses[static_cast<std::size_t>(best[2 * axis])].accel_g;
            const Vec& down = poses[static_cast<std::size_t>(best[2 * axis + 1])].accel_g;
            for (std::size_t i = 0; i < 3; ++i) {
                s.offset_g[i] += (up[i] + down[i]) / 6.0;
                s.sensitivity[i][axis] = (up[i] - down[i]) / 2.0;
            }
            s.used.push_back(best[2 * axis]);
            s.used.push_back(best[2 * axis + 1]);
        }
        const auto g = inverse(s.sensitivity);
        if (!g) {
            s.error = "the six poses give a singular sensitivity matrix";
            return s;
        }
        s.gain = *g;
    } else {
        if (poses.size() < kFitParams) {
            s.error = "a fit needs at least " + std::to_string(kFitParams) +
                      " still poses in different orientations, found " +
                      std::to_string(poses.size());
            return s;
        }
        std::vector<double> p;
        if (!fit(poses, p)) {
            s.error = "the still poses do not span enough orientations for a fit (tilt it "
                      "towards every face)";
            return s;
        }
        s.offset_g = {p[0], p[1], p[2]};
        s.gain = gain_of(p);
        const auto m = inverse(s.gain);
        if (!m) {
            s.error = "the fit gave a singular gain";
            return s;
        }
        s.sensitivity = *m;
        for (std::size_t k = 0; k < poses.size(); ++k) {
            s.used.push_back(static_cast<int>(k));
        }
    }
    s.residual_mg = residuals_mg(poses, s.gain, s.offset_g);
    s.ok = true;
    return s;
}

mpu6050::SensorCalibration Solution::to_driver() const {
    mpu6050::SensorCalibration c;
    constexpr double kRad = 3.14159265358979323846 / 180.0;
    for (std::size_t i = 0; i < 3; ++i) {
        c.accel_offset_g[i] = static_cast<float>(offset_g[i]);
        c.gyro_offset_rad_s[i] = static_cast<float>(gyro_bias_dps[i] * kRad);
        for (std::size_t j = 0; j < 3; ++j) {
            c.accel_gain[i][j] = static_cast<float>(gain[i][j]);
            c.gyro_gain[i][j] = static_cast<float>(gyro_gain[i][j]);
        }
    }
    return c;
}

} // namespace imu_sim::calibration
