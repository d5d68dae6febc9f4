#pragma once
// Interpolation between orientations on the unit hypersphere S3: lerp, nlerp, slerp.
// Source: K. Shoemake, "Animating rotation with quaternion curves", SIGGRAPH 1985 (slerp).

#include <cstdint>

#include "fusion/quaternion.hpp"
#include "fusion/scalar.hpp"

namespace fusion {

/// Which way round to interpolate. q and -q are one orientation, so there are two arcs.
enum class Path : std::uint8_t {
    shortest, ///< negate b when a . b < 0: rotation through at most 180 deg (the default)
    long_way, ///< negate b when a . b > 0: the complementary arc, more than 180 deg
    as_given, ///< use a and b as they are (curves whose inputs are already hemisphere-consistent)
};

namespace detail {

template <class T>
constexpr Quaternion<T> orient_for_path(const Quaternion<T>& a, const Quaternion<T>& b, Path p) {
    const T d = a.dot(b);
    const bool flip = (p == Path::shortest && d < T(0)) || (p == Path::long_way && d > T(0));
    return flip ? -b : b;
}

} // namespace detail

/// Component-wise (1 - t) a + t b after orienting b for `path`; not unit length in between.
template <class T>
constexpr Quaternion<T> lerp(const Quaternion<T>& a, const Quaternion<T>& b, T t,
                             Path path = Path::shortest) {
    return a * (T(1) - t) + detail::orient_for_path(a, b, path) * t;
}

/// Normalised lerp: the slerp path at non-constant speed, cheaper (no trigonometry).
template <class T>
Quaternion<T> nlerp(const Quaternion<T>& a, const Quaternion<T>& b, T t,
                    Path path = Path::shortest) {
    return lerp(a, b, t, path).normalized();
}

/// Spherical linear interpolation of unit quaternions at constant angular velocity:
/// sin((1 - t) Omega) / sin(Omega) a + sin(t Omega) / sin(Omega) b, Omega the angle between a and b
/// (oriented for `path`). t = 0 returns a and t = 1 returns b bit for bit (sin(Omega) / sin(Omega)
/// is exactly 1). t outside [0, 1] extrapolates along the great circle.
/// Numerics: Omega = acos(a . b) loses half its digits for nearly equal inputs, but there the
/// weights sin(t Omega) / sin(Omega) = t (1 + (1 - t^2) Omega^2 / 6 + ...) depend on Omega only at
/// second order, so the interpolated orientation stays within rounding (measured: float results
/// within 1.7e-7 rad of a double reference for inputs 1e-4 to 0.1 rad apart; the tests check
/// near-identical inputs down to 1e-17 rad). When a . b >= 1 - epsilon (Omega below ~5e-4 rad in
/// float, ~2e-8 in double) the weights are exactly 1 - t and t, whose error is below rounding.
/// a . b < 0 happens only with Path::long_way or as_given; near Omega = pi acos is useless (the
/// weights are ~1/sin(Omega)), so there Omega = pi - 2 asin(|a + b| / 2) from the chord. Exactly
/// antipodal inputs (the same orientation the long way: a full turn) have no unique great circle;
/// one through a * (0, 1, 0, 0) is used and the t = 1 end is -a to rounding. Never NaN.
template <class T>
Quaternion<T> slerp(const Quaternion<T>& a, const Quaternion<T>& b, T t,
                    Path path = Path::shortest) {
    // b is used as sign * b; the sign goes into its weight at the end (no flipped copy).
    const T raw = a.dot(b);
    const bool flip =
        (path == Path::shortest && raw < T(0)) || (path == Path::long_way && raw > T(0));
    const T sign = flip ? T(-1) : T(1);
    const T d = raw * sign;
    T ka = T(1) - t;
    T kb = t;
    T omega = T(0);
    if (d >= T(0)) {
        if (d < T(1) - detail::epsilon<T>()) {
            omega = detail::acos(d); // d in [0, 1): no clamp needed
        }
    } else {
        const T half_chord = (a + b * sign).norm() / T(2); // sin((pi - Omega) / 2)
        if (!(half_chord > detail::epsilon<T>())) {
            const Quaternion<T> p = a * Quaternion<T>{T(0), T(1), T(0), T(0)}; // unit, a . p = 0
            const T angle = pi_v<T> * t;
            return a * detail::cos(angle) + p * detail::sin(angle);
        }
        omega = pi_v<T> - T(2) * detail::asin_clamped(half_chord);
    }
    if (omega > T(0)) {
        const T s = detail::sin(omega);
        ka = detail::sin(ka * omega) / s;
        kb = detail::sin(kb * omega) / s;
    }
    return a * ka + b * (kb * sign);
}

} // namespace fusion
