#pragma once
// The six-position accelerometer calibration as a board runs it (STMicroelectronics AN4508
// §5, per axis): each axis held pointing up and pointing down, still. Samples come one at a
// time; every `window` samples the window is checked for stillness (calibration.hpp). A still
// window is a face when one axis reads at least kFaceMin and the other two together at most
// kFaceOffAxisMax (so a pause on the way between faces is not taken for one); the first such
// window of a face captures it, and a later one with less off-axis gravity replaces its reading.
// With all six: per axis, offset = (up + down) / 2 and scale = (up - down) / 2, so the
// correction is gain = 1 / scale after subtracting the offset. Integer only (Q7.24): the
// fixed-point builds run it too. Cross-axis terms need poses off the faces: the host's fit
// (imu-sim calibrate --method fit) computes them.
#include <cstddef>
#include <cstdint>

#include "drivers/mpu6050/calibration.hpp"
#include "drivers/mpu6050/sample.hpp"
#include "drivers/mpu6050/sensor_calibration.hpp"

namespace mpu6050 {

/// Faces as bits: bit 2 * axis for the axis pointing up (+1 g), bit 2 * axis + 1 pointing down.
inline constexpr std::uint8_t kAllFaces = 0x3F;
/// Least reading of the axis along gravity for a face (0.9 g: tilted by 25 degrees at most,
/// with the specification's worst zero-g offsets of 80 mg).
inline constexpr std::int32_t kFaceMin = (std::int32_t{9} << 24) / 10;
/// Most gravity across the face's axis: 0.12 g (the specification's worst zero-g offsets,
/// 50 mg and 80 mg, are 94 mg together; the rest allows a tilt of about 2 degrees).
inline constexpr std::int64_t kFaceOffAxisMax = (std::int64_t{12} << 24) / 100;

/// "+X", "-X", ... for face bit i.
constexpr const char* face_name(unsigned face) {
    constexpr const char* kNames[6] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};
    return kNames[face % 6U];
}

class SixPosition {
  public:
    /// `window`: samples per stillness check (about one second's worth).
    explicit SixPosition(std::uint16_t window = 200)
        : window_{static_cast<std::uint16_t>(window < 2U ? 2U : window)} {}

    struct Event {
        enum class Kind : std::uint8_t { None, Captured, Done };
        Kind kind;
        std::uint8_t face; ///< Captured: its bit index
    };

    Event add(const Sample& s) {
        still_.add(s.raw);
        if (still_.count() < window_) {
            return {Event::Kind::None, 0};
        }
        const StillWindow::Verdict v = still_.check(options_, s.gyro_range, s.accel_range);
        Event e{Event::Kind::None, 0};
        if (v.still) {
            e = capture(s.accel_range);
        }
        still_.clear();
        return e;
    }

    [[nodiscard]] std::uint8_t captured() const { return captured_; }
    [[nodiscard]] bool done() const { return captured_ == kAllFaces; }

    /// `base` with the accelerometer offset and a diagonal gain from the six faces (the gyro
    /// part kept); `base` itself until done().
    [[nodiscard]] CalibrationQ24 result(const CalibrationQ24& base) const {
        CalibrationQ24 c = base;
        if (!done()) {
            return c;
        }
        for (std::size_t i = 0; i < 3U; ++i) {
            const std::int64_t up = reading_[2 * i];
            const std::int64_t down = reading_[2 * i + 1];
            c.accel_offset[i] = static_cast<std::int32_t>((up + down) / 2);
            const std::int64_t half = (up - down) / 2; // > 0.9 g by the face test
            for (unsigned j = 0; j < 3U; ++j) {
                c.accel_gain[i][j] = 0;
            }
            c.accel_gain[i][i] = static_cast<std::int32_t>((std::int64_t{1} << 48) / half);
        }
        return c;
    }

  private:
    Event capture(AccelRange range) {
        unsigned axis = 0;
        std::int32_t best = 0;
        std::int32_t mean[3] = {};
        for (unsigned i = 0; i < 3U; ++i) {
            mean[i] = still_.accel_mean(i, range).raw();
            const std::int32_t m = mean[i] < 0 ? -mean[i] : mean[i];
            if (m > best) {
                best = m;
                axis = i;
            }
        }
        const auto face = static_cast<std::uint8_t>(2U * axis + (mean[axis] < 0 ? 1U : 0U));
        const auto bit = static_cast<std::uint8_t>(1U << face);
        std::int64_t off2 = 0; // Q14.48
        for (unsigned i = 0; i < 3U; ++i) {
            off2 += i == axis ? 0 : std::int64_t{mean[i]} * mean[i];
        }
        if (best < kFaceMin || off2 > kFaceOffAxisMax * kFaceOffAxisMax) {
            return {Event::Kind::None, 0};
        }
        const bool first = (captured_ & bit) == 0U;
        if (first || off2 < off_axis2_[face]) {
            reading_[face] = mean[axis];
            off_axis2_[face] = off2;
        }
        if (!first) {
            return {Event::Kind::None, 0};
        }
        captured_ = static_cast<std::uint8_t>(captured_ | bit);
        return {done() ? Event::Kind::Done : Event::Kind::Captured, face};
    }

    CalibrationOptions options_{};
    StillWindow still_{};
    std::uint16_t window_;
    std::uint8_t captured_ = 0;
    std::int32_t reading_[6] = {};   ///< Q7.24 g of the axis along gravity, per face
    std::int64_t off_axis2_[6] = {}; ///< its squared gravity across, Q14.48
};

} // namespace mpu6050
