#pragma once
// A small single-precision atan2 for the firmware images' Euler output, in place of newlib's
// atan2f + atanf (756 bytes on the M4F). Properties (tests/firmware/test_compact_atan2f.cpp):
// - within 3 ulp of the exact value, measured worst 2.52 ulp just above tan(pi/8), over a
//   million seeded pairs (a quarter of them in that band and near 1) against the
//   double-precision library; newlib's is within 1-2, both far below the output's resolution;
// - the C99 Annex F.9.1.4 special values (signed zeros, infinities, NaN);
// - exact where the Euler extraction needs it: atan2(+-0, x > 0) = +-0 and atan2(y > 0, 0) =
//   the float nearest pi/2.
//
// Method: t = min(|y|, |x|) / max(|y|, |x|) in [0, 1]; above tan(pi/8), atan t = pi/4 +
// atan((t - 1) / (t + 1)) (pi/4 as a float plus its rounding error) brings the argument into
// [-tan(pi/8), tan(pi/8)], where atan u = u (1 + c1 u^2 + ... + c5 u^10), a minimax fit of
// atan(u)/u in u^2 on that interval (relative error 6e-10 before rounding the coefficients to
// float; Lawson's iteratively reweighted least squares on 4,000 Chebyshev nodes), evaluated as u +
// u^3 (c1 + ...). Then the octant: pi/2 - r when |y| > |x|, pi - r when x < 0, the sign of y.
namespace firmware {

constexpr float compact_atan2f(float y, float x) {
    if (__builtin_isnan(x) != 0 || __builtin_isnan(y) != 0) {
        return x + y;
    }
    constexpr float kPi = 3.14159265358979323846f;
    constexpr float kHalfPi = 1.57079632679489661923f;
    constexpr float kQuarterPi = 0.78539816339744830962f;
    constexpr float kQuarterPiLo = -2.1855695e-8f; // pi/4 - kQuarterPi
    constexpr float kTanEighthPi = 0.41421356237309504880f;
    const float ax = x < 0.0f ? -x : x;
    const float ay = y < 0.0f ? -y : y;
    const bool steep = ay > ax;
    const float num = steep ? ax : ay; // num <= den
    const float den = steep ? ay : ax;
    float t = 0.0f; // both zero: the angle of the zero vector is 0 (or pi, by the signs below)
    if (__builtin_isinf(den) != 0) {
        t = __builtin_isinf(num) != 0 ? 1.0f : 0.0f;
    } else if (den > 0.0f) {
        t = num / den;
    }
    float base = 0.0f;
    float base_lo = 0.0f;
    if (t > kTanEighthPi) {
        base = kQuarterPi;
        base_lo = kQuarterPiLo;
        t = (t - 1.0f) / (t + 1.0f);
    }
    const float s = t * t;
    const float p =
        -0.33333307504653931f +
        s * (0.19998238980770111f +
             s * (-0.14240433275699615f + s * (0.10575813055038452f + s * -0.0604022741317749f)));
    float r = base + (base_lo + (t + t * s * p));
    if (steep) {
        r = kHalfPi - r;
    }
    if (__builtin_signbit(x) != 0) {
        r = kPi - r;
    }
    return __builtin_signbit(y) != 0 ? -r : r;
}

} // namespace firmware
