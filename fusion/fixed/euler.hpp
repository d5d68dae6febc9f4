#pragma once
// Euler angles of a Q30 quaternion in integer arithmetic: the 12 sequences and both conventions
// of fusion/euler.hpp, the same method (Bernardes and Viollet 2022, Algorithm 1) and the same
// ranges and gimbal-lock rule, with every atan2 and both half-lengths from one CORDIC routine.
// No floating point, so the text output carries Euler columns on every core, and the angles are
// those of the very quaternion the line carries. Angles are binary angles: 2^32 units per turn
// (1.46e-9 rad), so sums wrap into [-pi, pi) by themselves (pi itself reads -pi: a half turn is
// reported as -180 degrees). The quantisation of the Q30 input (~4e-9 rad) is the limit.
//
// CORDIC vectoring (J. E. Volder, "The CORDIC trigonometric computing technique", IRE Trans.
// Electronic Computers EC-8(3), 1959): (x, y) is rotated onto the x axis by the angles
// atan(2^-i), each a shift and an add; the angles turned add up to atan2(y, x), and x ends as
// K sqrt(x^2 + y^2), K = prod sqrt(1 + 2^-2i) = 1.6467602581..., the same K for every vector, so
// ratios of such lengths are exact.
#include <array>
#include <cstddef>
#include <cstdint>

#include "fusion/euler.hpp"

namespace fusion::fixed {

/// Binary angles: 2^32 units per turn, as int32 in [-pi, pi).
inline constexpr std::uint32_t kAngleHalfTurn = 0x80000000U;  ///< pi
inline constexpr std::int32_t kAngleQuarterTurn = 0x40000000; ///< pi / 2
/// Binary angle units per radian, 2^31 / pi.
inline constexpr double kUnitsPerRad = 2147483648.0 / fusion::pi_v<double>;
/// Gimbal-lock threshold: fusion::gimbal_lock_threshold<float>(), 1e-4 rad (the split of the
/// first and third angle is uncertain by ~1e-3 rad there, as in float), truncated to units.
inline constexpr auto kGimbalLockAngle = static_cast<std::int32_t>(
    static_cast<double>(fusion::gimbal_lock_threshold<float>()) * kUnitsPerRad);
static_assert(kGimbalLockAngle == 68356);

inline constexpr int kCordicSteps = 30;

namespace detail {

/// atan(x) for |x| <= 1/2 by its Taylor series, at compile time (40 terms: below 1e-25).
constexpr double atan_series(double x) {
    double term = x;
    double sum = 0.0;
    for (int n = 0; n < 40; ++n) {
        sum += term / static_cast<double>(2 * n + 1);
        term *= -x * x;
    }
    return sum;
}

constexpr std::array<std::int32_t, kCordicSteps> make_atan_table() {
    std::array<std::int32_t, kCordicSteps> t{};
    t[0] = 0x20000000; // atan(1) = pi / 4, exactly 2^29
    double x = 1.0;
    for (int i = 1; i < kCordicSteps; ++i) {
        x *= 0.5;
        const double units = atan_series(x) * kUnitsPerRad;
        // units > 0: +0.5 and truncation round to nearest.
        // NOLINTNEXTLINE(bugprone-incorrect-roundings)
        t[static_cast<std::size_t>(i)] = static_cast<std::int32_t>(units + 0.5);
    }
    return t;
}

/// atan(2^-i) in binary angle units, i = 0..29 (the last is 1: the residual is one unit).
inline constexpr std::array<std::int32_t, kCordicSteps> kAtanTable = make_atan_table();

} // namespace detail

struct Polar {
    std::int32_t angle;  ///< atan2(y, x), binary angle in [-pi, pi); 0 for (0, 0)
    std::int32_t length; ///< sqrt(x^2 + y^2) times the CORDIC gain K (1.6468)
};

/// atan2 and length of (x, y), sqrt(x^2 + y^2) < 1.3e9 (so that K times it stays below 2^31).
/// Small vectors are shifted up first (the length shifted back), so the angle keeps its
/// precision; the angle is within 1e-7 rad + 2 / |(x, y)| of atan2 (tests/fusion).
constexpr Polar cordic_vector(std::int32_t x, std::int32_t y) {
    if (x == 0 && y == 0) {
        return {0, 0}; // no direction (the steps below would add up every table angle)
    }
    std::uint32_t angle = 0; // wraps modulo a turn
    if (x < 0) {             // into the right half plane: a half turn
        angle = kAngleHalfTurn;
        x = -x;
        y = -y;
    }
    int shift = 0;
    for (std::int32_t m = x | (y < 0 ? -y : y); m < (std::int32_t{1} << 27) && shift < 27; m *= 2) {
        ++shift;
    }
    x *= std::int32_t{1} << shift;
    y *= std::int32_t{1} << shift;
    for (int i = 0; i < kCordicSteps; ++i) { // all steps even at y = 0: the same K for all
        // Turn towards the axis: by -atan(2^-i) while y > 0, by +atan(2^-i) while y < 0. The
        // sign mask negates the steps for y < 0 without a branch: (v ^ m) - m is v or -v.
        const std::int32_t m = y < 0 ? -1 : 0; // shifts below: arithmetic (floor)
        const std::int32_t dx = ((y >> i) ^ m) - m;
        const std::int32_t dy = ((x >> i) ^ m) - m;
        const auto da =
            static_cast<std::uint32_t>((detail::kAtanTable[static_cast<std::size_t>(i)] ^ m) - m);
        x += dx;
        y -= dy;
        angle += da;
    }
    return {static_cast<std::int32_t>(angle), x >> shift};
}

/// Euler angles as binary angles, in the order of the sequence as given (as fusion::EulerResult;
/// fusion/euler.hpp gives the ranges and the gimbal-lock rule, here with [-pi, pi) for pi].
struct EulerAngles32 {
    std::int32_t first, second, third;
    bool gimbal_lock;
    bool valid; ///< false (angles 0) when the input is not a unit quaternion (is_unit_q30)
};

/// |q| within 2 % of 1: the range to_euler_q30 takes. The bound keeps every CORDIC length
/// below 2^31 (the third vector's, the largest: K^2 sqrt(2) |q| 2^29 = 2.10e9 at |q| = 1.02);
/// a normalised float quaternion in Q30 is within 1e-6 of 1. False for a zero quaternion (what
/// protocol::to_q30 makes of a NaN one).
constexpr bool is_unit_q30(const std::int32_t (&q30)[4]) {
    // In Q14 (the components over 2^16): four squares of at most 2^30 add up in 32 bits (only
    // four components of -2^31 reach 2^32, which wraps to 0: not unit either), and the
    // truncation (6e-5) is far inside the 2 % band.
    std::uint32_t n2 = 0;
    for (const std::int32_t c : q30) {
        const std::int32_t c14 = c >> 16; // floor: the 6e-5 of it does not matter here
        n2 += static_cast<std::uint32_t>(c14 * c14);
    }
    constexpr std::uint32_t lo = 257805412; // 0.98^2 * 2^28, rounded
    constexpr std::uint32_t hi = 279280248; // 1.02^2 * 2^28, rounded
    return n2 >= lo && n2 <= hi;
}

/// The Euler angles of the unit quaternion q30 = (w, x, y, z) / 2^30 for `seq` under
/// `convention`; q and -q give the same angles. Not a unit quaternion (is_unit_q30): `valid`
/// false and the angles 0.
constexpr EulerAngles32 to_euler_q30(EulerSequence seq, EulerConvention convention,
                                     const std::int32_t (&q30)[4]) {
    if (!is_unit_q30(q30)) {
        return {0, 0, 0, false, false};
    }
    // Q29 components (one bit of headroom for the sums below: |a|..|d| <= 2^30, |(a, b)| and
    // |(c, d)| <= sqrt(2) 2^29, the third vector's K times that); one sign of q. Negated before
    // the halving (no overflow: |components| < 2^31 for a unit q), so q and -q give the same
    // numbers.
    const std::int32_t sign_q = q30[0] < 0 ? -1 : 1;
    const std::int32_t q[4] = {(sign_q * q30[0]) >> 1, (sign_q * q30[1]) >> 1,
                               (sign_q * q30[2]) >> 1, (sign_q * q30[3]) >> 1};
    const fusion::detail::EulerIndices ix = fusion::detail::euler_indices(seq, convention);
    const bool extrinsic = ix.extrinsic;
    const bool proper = ix.proper;
    const int sign = ix.sign;
    const std::int32_t qi = q[1 + ix.i], qj = q[1 + ix.j], qk = q[1 + ix.k] * sign;
    const std::int32_t a = proper ? q[0] : q[0] - qj;
    const std::int32_t b = proper ? qi : qi + qk;
    const std::int32_t c = proper ? qj : qj + q[0];
    const std::int32_t d = proper ? qk : qk - qi;

    const Polar ab = cordic_vector(a, b);
    const Polar cd = cordic_vector(c, d);
    // theta2 = 2 atan2(|cd|, |ab|) in [0, pi], as uint32 (a half turn does not fit int32 until
    // pi / 2 is taken off below). The CORDIC residual of a few units can fall outside: clamped
    // to 0 and to just below pi.
    const std::int32_t half = cordic_vector(ab.length, cd.length).angle;
    std::uint32_t theta2 = half <= 0 ? 0U : 2U * static_cast<std::uint32_t>(half);
    if (theta2 > 0x7FFFFFFFU) {
        theta2 = 0x7FFFFFFFU;
    }
    const bool at_zero = theta2 <= static_cast<std::uint32_t>(kGimbalLockAngle);
    const bool at_pi = theta2 >= kAngleHalfTurn - static_cast<std::uint32_t>(kGimbalLockAngle);
    const auto half_sum = static_cast<std::uint32_t>(ab.angle);
    const auto half_diff = static_cast<std::uint32_t>(cd.angle);

    // Modulo a turn: the wrap into [-pi, pi) is the conversion to int32.
    std::uint32_t t1 = half_sum - half_diff;
    std::uint32_t t3 = half_sum + half_diff;
    if (at_zero || at_pi) {
        if (extrinsic) {
            t3 = 0;
            t1 = at_zero ? 2U * half_sum : 0U - 2U * half_diff;
        } else {
            t1 = 0;
            t3 = at_zero ? 2U * half_sum : 2U * half_diff;
        }
    }
    if (!proper) {
        t3 = sign < 0 ? 0U - t3 : t3;
        theta2 -= static_cast<std::uint32_t>(kAngleQuarterTurn);
    }
    const auto s1 = static_cast<std::int32_t>(t1);
    const auto s2 = static_cast<std::int32_t>(theta2);
    const auto s3 = static_cast<std::int32_t>(t3);
    const bool lock = at_zero || at_pi;
    return extrinsic ? EulerAngles32{s1, s2, s3, lock, true}
                     : EulerAngles32{s3, s2, s1, lock, true};
}

/// Fraction bits of degrees_q22(): degrees = value / 2^22 (2.4e-7 degree).
inline constexpr int kDegreeBits = 22;

/// A binary angle in degrees times 2^22, rounded: angle * 360 * 2^22 / 2^32 = angle * 45 / 128.
constexpr std::int32_t degrees_q22(std::int32_t angle) {
    return static_cast<std::int32_t>((std::int64_t{angle} * 45 + 64) >> 7);
}

} // namespace fusion::fixed
