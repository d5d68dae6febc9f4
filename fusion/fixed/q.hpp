#pragma once
// Signed fixed-point number with F fraction bits in an int32: value = raw / 2^F (Q(31-F).F).
// Q<24> is Q7.24 (range [-128, 128), resolution 2^-24 = 6.0e-8); Q<30> is Q1.30.
// - Format in the type: Q<24> and Q<30> do not mix implicitly; convert with requantize<G>().
// - Every operation saturates to [INT32_MIN, INT32_MAX] instead of wrapping.
// - Products use an int64 intermediate and round to nearest (ties away from zero is not needed:
//   adding 2^(F-1) before the arithmetic shift rounds half up, the usual DSP choice).
// - No float anywhere at run time. from_double() is for constants evaluated at compile time
//   (constexpr) and for host-side conversion; it must not be called at run time on the target.
// Right shifts of negative values are arithmetic (GCC/Clang documented behaviour, C++20 mandates it).
#include <cstdint>

#include "fusion/fixed/inline.hpp"

namespace fusion::fixed {

namespace detail {
FUSION_INLINE constexpr std::int32_t saturate32(std::int64_t v) {
    return v > INT32_MAX ? INT32_MAX : (v < INT32_MIN ? INT32_MIN : static_cast<std::int32_t>(v));
}
/// Rounded arithmetic right shift of an int64 by s >= 1 bits.
FUSION_INLINE constexpr std::int64_t round_shift(std::int64_t v, int s) {
    return (v + (std::int64_t{1} << (s - 1))) >> s;
}
} // namespace detail

template <int F>
class Q {
    static_assert(F >= 1 && F <= 30, "Q<F>: 1 <= F <= 30 fraction bits");

  public:
    static constexpr int fraction_bits = F;

    constexpr Q() = default;
    /// The integer value v (saturated): Q<24>(2) is 2.0.
    explicit constexpr Q(int v) : raw_(detail::saturate32(static_cast<std::int64_t>(v) * (std::int64_t{1} << F))) {}

    static constexpr Q from_raw(std::int32_t raw) {
        Q q;
        q.raw_ = raw;
        return q;
    }
    /// Nearest representable value, saturated. Compile-time constants and host code only.
    static constexpr Q from_double(double v) {
        const double scaled = v * static_cast<double>(std::int64_t{1} << F);
        if (!(scaled >= 0.0) && !(scaled < 0.0)) { // NaN -> 0
            return Q{};
        }
        if (scaled >= 2147483647.0) {
            return from_raw(INT32_MAX);
        }
        if (scaled <= -2147483648.0) {
            return from_raw(INT32_MIN);
        }
        return from_raw(static_cast<std::int32_t>(scaled < 0 ? scaled - 0.5 : scaled + 0.5));
    }
    /// Host-side conversion for output and tests.
    constexpr double to_double() const {
        return static_cast<double>(raw_) / static_cast<double>(std::int64_t{1} << F);
    }
    constexpr std::int32_t raw() const { return raw_; }

    /// The same value in G fraction bits (rounded to nearest, saturated).
    template <int G>
    constexpr Q<G> requantize() const {
        if constexpr (G >= F) {
            return Q<G>::from_raw(detail::saturate32(static_cast<std::int64_t>(raw_) * (std::int64_t{1} << (G - F))));
        } else {
            return Q<G>::from_raw(detail::saturate32(detail::round_shift(raw_, F - G)));
        }
    }

    FUSION_INLINE constexpr Q operator-() const { return from_raw(detail::saturate32(-static_cast<std::int64_t>(raw_))); }
    friend FUSION_INLINE constexpr Q operator+(Q a, Q b) {
        return from_raw(detail::saturate32(static_cast<std::int64_t>(a.raw_) + b.raw_));
    }
    friend FUSION_INLINE constexpr Q operator-(Q a, Q b) {
        return from_raw(detail::saturate32(static_cast<std::int64_t>(a.raw_) - b.raw_));
    }
    /// Product rounded to nearest, saturated (int64 intermediate).
    friend FUSION_INLINE constexpr Q operator*(Q a, Q b) {
        return from_raw(detail::saturate32(
            detail::round_shift(static_cast<std::int64_t>(a.raw_) * b.raw_, F)));
    }
    FUSION_INLINE constexpr Q& operator+=(Q b) { return *this = *this + b; }
    FUSION_INLINE constexpr Q& operator-=(Q b) { return *this = *this - b; }
    FUSION_INLINE constexpr Q& operator*=(Q b) { return *this = *this * b; }

    friend constexpr bool operator<(Q a, Q b) { return a.raw_ < b.raw_; }
    friend constexpr bool operator>(Q a, Q b) { return a.raw_ > b.raw_; }
    friend constexpr bool operator<=(Q a, Q b) { return a.raw_ <= b.raw_; }
    friend constexpr bool operator>=(Q a, Q b) { return a.raw_ >= b.raw_; }
    friend constexpr bool operator==(Q a, Q b) { return a.raw_ == b.raw_; }
    friend constexpr bool operator!=(Q a, Q b) { return a.raw_ != b.raw_; }

  private:
    std::int32_t raw_ = 0;
};

/// Q7.24: the format of every quantity in the fixed-point filters (gyro rad/s up to 128,
/// acceleration in g up to 128, quaternion components, gains, dt in seconds).
using Q24 = Q<24>;
/// Q1.30: the MPU-6050 DMP's quaternion format (1.0 = 2^30).
using Q30 = Q<30>;

} // namespace fusion::fixed
