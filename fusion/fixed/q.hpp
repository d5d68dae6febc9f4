#pragma once
// Signed fixed-point number with F fraction bits in an int32: value = raw / 2^F (Q(31-F).F).
// Q<24> is Q7.24 (range [-128, 128), resolution 2^-24 = 6.0e-8); Q<30> is Q1.30.
// - Format in the type: Q<24> and Q<30> do not mix implicitly; convert with requantize<G>().
// - Explicit saturation: sat_add / sat_sub / sat_mul / sat_neg / clamp / from_double /
//   requantize saturate; the plain operators + - * wrap (defined behaviour, through uint32) and
//   are for intermediates whose range the caller has bounded (see the operators' comment).
// - Products use an int64 intermediate and round to nearest (adding 2^(F-1) before the
//   arithmetic shift rounds half up, the usual DSP choice).
// - No float anywhere at run time. from_double() is for constants evaluated at compile time
//   (constexpr) and for host-side conversion; it must not be called at run time on the target.
// Right shifts of negative values are arithmetic (GCC/Clang documented behaviour, C++20 mandates
// it).
#include <cstdint>

#include "fusion/fixed/inline.hpp"
#include "fusion/fixed/mul.hpp"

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

template <int F> class Q {
    static_assert(F >= 1 && F <= 30, "Q<F>: 1 <= F <= 30 fraction bits");

  public:
    static constexpr int fraction_bits = F;

    constexpr Q() = default;
    /// The integer value v (saturated): Q<24>(2) is 2.0.
    explicit constexpr Q(int v)
        : raw_(detail::saturate32(static_cast<std::int64_t>(v) * (std::int64_t{1} << F))) {}

    static constexpr Q from_raw(std::int32_t raw) {
        Q q;
        q.raw_ = raw;
        return q;
    }
    /// Nearest representable value, saturated. Compile-time constants and host code only.
    static constexpr Q from_double(double v) {
        const double scaled = v * static_cast<double>(std::int64_t{1} << F);
        // cppcheck-suppress incorrectLogicOperator ; true for NaN only, which compares false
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
    template <int G> constexpr Q<G> requantize() const {
        if constexpr (G >= F) {
            return Q<G>::from_raw(
                detail::saturate32(static_cast<std::int64_t>(raw_) * (std::int64_t{1} << (G - F))));
        } else {
            return Q<G>::from_raw(detail::saturate32(detail::round_shift(raw_, F - G)));
        }
    }

    // Hot-path arithmetic: + - * round to nearest but do NOT saturate; they wrap (through
    // uint32, so without undefined behaviour). The filters bound their inputs once at entry
    // (clamp(), saturate()) and keep every intermediate inside the range by construction (the
    // headroom is stated where they do it). Use sat_add / sat_sub / sat_mul where it is not.
    FUSION_INLINE constexpr Q operator-() const {
        return from_raw(static_cast<std::int32_t>(0u - static_cast<std::uint32_t>(raw_)));
    }
    friend FUSION_INLINE constexpr Q operator+(Q a, Q b) {
        return from_raw(static_cast<std::int32_t>(static_cast<std::uint32_t>(a.raw_) +
                                                  static_cast<std::uint32_t>(b.raw_)));
    }
    friend FUSION_INLINE constexpr Q operator-(Q a, Q b) {
        return from_raw(static_cast<std::int32_t>(static_cast<std::uint32_t>(a.raw_) -
                                                  static_cast<std::uint32_t>(b.raw_)));
    }
    /// Product rounded to nearest (int64 intermediate), low 32 bits kept (wraps if out of range).
    friend FUSION_INLINE constexpr Q operator*(Q a, Q b) {
        const std::int64_t p = detail::round_shift(detail::smul64(a.raw_, b.raw_), F);
        return from_raw(static_cast<std::int32_t>(
            static_cast<std::uint32_t>(static_cast<std::uint64_t>(p) & 0xFFFFFFFFu)));
    }
    FUSION_INLINE constexpr Q& operator+=(Q b) { return *this = *this + b; }
    FUSION_INLINE constexpr Q& operator-=(Q b) { return *this = *this - b; }
    FUSION_INLINE constexpr Q& operator*=(Q b) { return *this = *this * b; }

    // Saturating arithmetic: the result is clamped to [INT32_MIN, INT32_MAX] raw.
    friend constexpr Q sat_add(Q a, Q b) {
        return from_raw(detail::saturate32(static_cast<std::int64_t>(a.raw_) + b.raw_));
    }
    friend constexpr Q sat_sub(Q a, Q b) {
        return from_raw(detail::saturate32(static_cast<std::int64_t>(a.raw_) - b.raw_));
    }
    friend constexpr Q sat_neg(Q a) {
        return from_raw(detail::saturate32(-static_cast<std::int64_t>(a.raw_)));
    }
    friend constexpr Q sat_mul(Q a, Q b) {
        return from_raw(detail::saturate32(detail::round_shift(detail::smul64(a.raw_, b.raw_), F)));
    }
    /// This value limited to [-2^(B-1), 2^(B-1) - 1] raw (one SSAT instruction on ARMv7-M:
    /// GCC recognises the pattern), e.g. Q24 saturated_bits<31>() is [-64, 64).
    template <int B> FUSION_INLINE constexpr Q saturated_bits() const {
        static_assert(B >= 2 && B <= 31, "saturated_bits: 2..31 bits");
        constexpr std::int32_t hi = (std::int32_t{1} << (B - 1)) - 1;
        constexpr std::int32_t lo = -(std::int32_t{1} << (B - 1));
#if defined(__ARM_FEATURE_SAT) && defined(__GNUC__)
        if (!__builtin_is_constant_evaluated()) {
            return from_raw(static_cast<std::int32_t>(__builtin_arm_ssat(raw_, B)));
        }
#endif
        return from_raw(raw_ > hi ? hi : (raw_ < lo ? lo : raw_));
    }
    /// v limited to [-limit, limit] (limit >= 0).
    friend FUSION_INLINE constexpr Q clamp(Q v, Q limit) {
        return v.raw_ > limit.raw_ ? limit : (v.raw_ < -limit.raw_ ? from_raw(-limit.raw_) : v);
    }

    friend constexpr bool operator<(Q a, Q b) {
        return a.raw_ < b.raw_;
    }
    friend constexpr bool operator>(Q a, Q b) {
        return a.raw_ > b.raw_;
    }
    friend constexpr bool operator<=(Q a, Q b) {
        return a.raw_ <= b.raw_;
    }
    friend constexpr bool operator>=(Q a, Q b) {
        return a.raw_ >= b.raw_;
    }
    friend constexpr bool operator==(Q a, Q b) {
        return a.raw_ == b.raw_;
    }
    friend constexpr bool operator!=(Q a, Q b) {
        return a.raw_ != b.raw_;
    }

  private:
    std::int32_t raw_ = 0;
};

/// Q7.24: the format of every quantity in the fixed-point filters (gyro rad/s up to 128,
/// acceleration in g up to 128, quaternion components, gains, dt in seconds).
using Q24 = Q<24>;
/// Q1.30: the MPU-6050 DMP's quaternion format (1.0 = 2^30).
using Q30 = Q<30>;

} // namespace fusion::fixed
