#pragma once
// Float <-> Q30 for quaternion components on the wire: value = q30 / 2^30 (the MPU-6050 DMP's own
// quaternion format, InvenSense "MPU Hardware Offset Registers / DMP" application notes).
// An int32 Q30 could hold [-2, 2), but a unit quaternion's components lie in [-1, 1], so the
// protocol clamps to exactly +-1.0 (+-2^30): a receiver can rely on |q30| <= 2^30.
#include <cstdint>

namespace protocol {

inline constexpr std::int32_t kQ30One = std::int32_t{1} << 30;

/// A component further than this beyond +-1 (or not finite) is reported as out of range: a
/// normalised float quaternion can exceed 1 by an ulp or two (1.0000001f), which is not a fault.
inline constexpr float kQ30RangeTolerance = 1.0f / 65536.0f;

struct Q30Conversion {
    std::int32_t value;
    bool out_of_range; ///< NaN, infinite, or |x| > 1 + kQ30RangeTolerance
};

/// round(x * 2^30), ties away from zero, clamped to [-2^30, 2^30]; NaN -> 0.
/// x * 2^30 is exact in float (a power-of-two scale), so the only rounding is the final one.
/// Comparisons only: +-inf land in the clamps, and NaN, which compares false with everything,
/// is what is left after them.
constexpr Q30Conversion to_q30(float x) {
    if (x >= 1.0f) {
        return {kQ30One, x > 1.0f + kQ30RangeTolerance};
    }
    if (x <= -1.0f) {
        return {-kQ30One, x < -1.0f - kQ30RangeTolerance};
    }
    if (!(x > -1.0f)) { // NaN
        return {0, true};
    }
    const float scaled = x * 1073741824.0f; // 2^30
    // |scaled| < 2^30: the truncation fits int32, and scaled - truncated is exact (for
    // |scaled| >= 2^24 the float is already an integer; below that the int is representable).
    std::int32_t truncated = static_cast<std::int32_t>(scaled);
    const float fraction = scaled - static_cast<float>(truncated);
    if (fraction >= 0.5f) {
        ++truncated;
    } else if (fraction <= -0.5f) {
        --truncated;
    }
    return {truncated, false};
}

/// q30 / 2^30 as float (rounded to nearest float; exact when |q30| < 2^24 or the low bits are 0).
constexpr float from_q30(std::int32_t q30) {
    return static_cast<float>(q30) * (1.0f / 1073741824.0f);
}

} // namespace protocol
