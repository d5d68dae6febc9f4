#pragma once
// Interpolation between orientations on the unit hypersphere S3: lerp, nlerp, slerp.
// Source: K. Shoemake, "Animating rotation with quaternion curves", SIGGRAPH 1985 (slerp); the
// angle between the quaternions is taken as Omega = 2 atan2(|a - b|, |a + b|), exact for nearly
// equal inputs where acos(a . b) loses half the digits (W. Kahan, "How futile are mindless
// assessments of roundoff", 2006, section 12).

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
/// sin((1 - t) Omega) / sin(Omega) a + sin(t Omega) / sin(Omega) b. t = 0 returns a and t = 1 b
/// (oriented for `path`) bit for bit. Below Omega = small_angle<T>() the weights become 1 - t and
/// t, whose error there is below rounding. t outside [0, 1] extrapolates along the great circle.
template <class T>
Quaternion<T> slerp(const Quaternion<T>& a, const Quaternion<T>& b_in, T t,
                    Path path = Path::shortest) {
    const Quaternion<T> b = detail::orient_for_path(a, b_in, path);
    const T diff = (a - b).norm(); // 2 sin(Omega / 2)
    const T sum = (a + b).norm();  // 2 cos(Omega / 2)
    const T omega = T(2) * detail::atan2(diff, sum);
    T ka = T(1) - t;
    T kb = t;
    if (omega >= detail::small_angle<T>()) {
        // Dividing by sin(Omega) itself (not |a - b| |a + b| / 2) keeps the endpoints exact:
        // sin(1 * Omega) / sin(Omega) == 1 and sin(0) == 0 in IEEE arithmetic.
        const T s = detail::sin(omega);
        ka = detail::sin(ka * omega) / s;
        kb = detail::sin(kb * omega) / s;
    }
    return a * ka + b * kb;
}

} // namespace fusion
