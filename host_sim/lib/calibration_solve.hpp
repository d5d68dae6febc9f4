#pragma once
// Accelerometer and gyro calibration from a capture held still in several orientations
// (`imu-sim calibrate`): still poses found in the samples, then either
// - the six-position method (each axis up and down): with a_up_i = M e_i + b and
//   a_down_i = -M e_i + b, the offset is b = (a_up_i + a_down_i) / 2 and the sensitivity matrix's
//   column i is (a_up_i - a_down_i) / 2 (STMicroelectronics AN4508 section 5; the diagonal is the
//   per-axis scale, the rest the cross-axis terms); or
// - a least-squares fit over any number of still poses: find the offset b and a symmetric gain G
//   with |G (a_k - b)| = 1 g for every pose k (an ellipsoid fit, Gauss-Newton), for users who
//   cannot hold exact faces;
// and the gyro bias as the mean rate over every still pose; then, given the accelerometer
// solution, the gyro's gain from the moves between consecutive still poses: the bias-corrected
// rate integrated over a move must turn the gravity direction of one pose into the next's
// (Tedaldi, Pretto, Menegatti, ICRA 2014; Gauss-Newton over a full 3 x 3 gain). The result is the
// driver's mpu6050::SensorCalibration (drivers/mpu6050/sensor_calibration.hpp).
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "drivers/mpu6050/sample.hpp"
#include "drivers/mpu6050/sensor_calibration.hpp"
#include "hal/host/trace_record.hpp"
#include "host_sim/lib/sample_csv.hpp"

namespace imu_sim::calibration {

using Vec = std::array<double, 3>;
using Mat = std::array<Vec, 3>;

/// One sample in physical units, chip axes.
struct Reading {
    Vec accel_g{};
    Vec gyro_dps{};
};

struct Capture {
    std::vector<Reading> readings;
    double sample_rate_hz = 0.0;
    /// The same samples as register values at their ranges (what a board reads).
    std::vector<mpu6050::RawSample> raw;
    mpu6050::GyroRange gyro_range = mpu6050::GyroRange::Dps250;
    mpu6050::AccelRange accel_range = mpu6050::AccelRange::G2;
};

/// The readings of a sample CSV (its ranges convert the raw values).
Capture capture_from_samples(const SampleFile& file);
/// The samples a register trace reads (every good 14-byte burst from ACCEL_XOUT_H), at the
/// ranges and rate of its `@config:` line; nullopt and `error` when it has none.
std::optional<Capture> capture_from_trace(const hal::host::Trace& trace, const std::string& name,
                                          std::string& error);

/// What counts as still: blocks of `block_s` whose per-axis spread is small, consecutive ones
/// agreeing in their mean, together at least `min_duration_s` after dropping the first and last
/// block (the ends of the moves).
struct DetectOptions {
    double block_s = 0.25;
    double min_duration_s = 1.0;
    double max_gyro_sigma_dps = 1.0;
    double max_accel_sigma_g = 0.02;
    double max_accel_step_g = 0.01; ///< block mean against the block before it
    double face_cos = 0.9;          ///< a face is up when |a_i| / |a| exceeds this
};

/// Faces in the order +x, -x, +y, -y, +z, -z (index = 2 * axis + (down ? 1 : 0)).
inline constexpr const char* kFaceNames[6] = {"+x", "-x", "+y", "-y", "+z", "-z"};

struct Pose {
    std::size_t first = 0; ///< index of its first reading in the capture
    std::size_t count = 0; ///< readings averaged
    Vec accel_g{};         ///< mean specific force
    Vec gyro_dps{};        ///< mean rate
    int face = -1;         ///< the face up (index into kFaceNames), -1 for none
    double face_cos = 0.0; ///< how well it is aligned: |a_i| / |a| of its largest axis
};

std::vector<Pose> detect_poses(const Capture& capture, const DetectOptions& options = {});

/// Board: the board's own computation (`cal six` and `cal` of docs/calibration.md, "On the
/// board"), run on the capture's register values with the firmware's code: one-second windows,
/// the integer stillness check, per-axis offset and scale, the gyro bias of the first still
/// window. The board's windows start when `cal six` is typed and its `cal` is one measurement
/// taken when it is typed, so on the board the same capture gives these values only for the
/// same window alignment.
enum class Method { SixPosition, Fit, Board };

constexpr const char* method_name(Method m) {
    return m == Method::SixPosition ? "six-position" : (m == Method::Fit ? "fit" : "board");
}

struct Solution {
    bool ok = false;
    std::string error;               ///< why there is no accelerometer solution
    std::vector<int> missing;        ///< six-position: the faces not found
    Vec offset_g{};                  ///< b
    Mat sensitivity{};               ///< M: reading = M f + b
    Mat gain{};                      ///< M^-1 (fit: G)
    Vec gyro_bias_dps{};             ///< mean rate over every still pose
    std::vector<double> residual_mg; ///< |gain (a_k - b)| - 1 per pose, in mg
    std::vector<int> used;           ///< poses the solution used (index into the pose list)
    Mat gyro_gain{Vec{1, 0, 0}, Vec{0, 1, 0}, Vec{0, 0, 1}};        ///< corrected = gain (w - bias)
    Mat gyro_sensitivity{Vec{1, 0, 0}, Vec{0, 1, 0}, Vec{0, 0, 1}}; ///< its inverse
    bool gyro_gain_fitted = false;
    std::string gyro_note;                 ///< why the gyro gain was left at the identity
    std::vector<double> move_residual_deg; ///< per move: gravity predicted vs measured, deg
    [[nodiscard]] Vec scale() const {
        return {sensitivity[0][0], sensitivity[1][1], sensitivity[2][2]};
    }
    [[nodiscard]] mpu6050::SensorCalibration to_driver() const;
    /// In a board's Q7.24 integers (g, rad/s), rounded to nearest.
    [[nodiscard]] mpu6050::CalibrationQ24 to_board() const;
};

/// Solves from detected poses. No still pose at all: not ok, with the error saying so.
Solution solve(const std::vector<Pose>& poses, Method method);

/// The board's computation over the whole capture (Method::Board); the residuals are those of
/// `poses`. `board_values` gets the Q7.24 values a board would store.
Solution solve_board(const Capture& capture, const std::vector<Pose>& poses,
                     mpu6050::CalibrationQ24* board_values = nullptr);

/// Fits the gyro gain of an accelerometer solution (`solution.ok`) from the moves between
/// consecutive poses of `capture` (at least kMinMoves, turning about more than one axis);
/// otherwise leaves the identity and says why in `gyro_note`.
void solve_gyro_gain(const Capture& capture, const std::vector<Pose>& poses, Solution& solution);
inline constexpr std::size_t kMinMoves = 6;

/// The board commands that set `values` as the calibration in use, one per line in the
/// record's order: `cal ao0 V` .. `cal gg22 V` (firmware/app/command_parser.hpp).
std::string board_commands(const mpu6050::CalibrationQ24& values);

/// "missing poses: -x up -y up" for the faces (kFaceNames indices) of `missing`.
std::string missing_faces(const std::vector<int>& missing);

/// |gain (a_k - offset)| - 1 g for each pose k, in mg.
std::vector<double> residuals_mg(const std::vector<Pose>& poses, const Mat& gain,
                                 const Vec& offset);

/// The inverse of a 3 x 3 matrix; nullopt when it is (nearly) singular.
std::optional<Mat> inverse(const Mat& m);

} // namespace imu_sim::calibration
