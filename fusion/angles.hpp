#pragma once
// Angle units and wrapping. All fusion functions take radians; these convert at the edges.

#include "fusion/scalar.hpp"

namespace fusion {

template <class T> constexpr T deg_to_rad(T deg) {
    return deg * (pi_v<T> / T(180));
}

template <class T> constexpr T rad_to_deg(T rad) {
    return rad * (T(180) / pi_v<T>);
}

/// Wraps an angle into [-pi, pi). Finite input only.
template <class T> T wrap_pi(T rad) {
    const T two_pi = T(2) * pi_v<T>;
    T r = rad - two_pi * detail::floor((rad + pi_v<T>) / two_pi);
    // Rounding can land exactly on +pi (or a hair below -pi); fold back into the half-open range.
    if (r >= pi_v<T>) {
        r -= two_pi;
    }
    if (r < -pi_v<T>) {
        r += two_pi;
    }
    return r;
}

/// Wraps an angle into [0, 2 pi). Finite input only.
template <class T> T wrap_two_pi(T rad) {
    const T two_pi = T(2) * pi_v<T>;
    T r = rad - two_pi * detail::floor(rad / two_pi);
    if (r >= two_pi) {
        r -= two_pi;
    }
    if (r < T(0)) {
        r += two_pi;
    }
    return r;
}

/// Signed shortest difference to - from, in [-pi, pi): from + angle_difference(from, to) == to
/// modulo 2 pi.
template <class T> T angle_difference(T from_rad, T to_rad) {
    return wrap_pi(to_rad - from_rad);
}

/// Interpolates an angle the short way round the circle (179 deg -> -179 deg passes 180 deg, not
/// 0); the result is wrapped into [-pi, pi). t = 0 gives wrap_pi(a), t = 1 gives wrap_pi(b)
/// up to rounding.
template <class T> T lerp_angle(T a_rad, T b_rad, T t) {
    return wrap_pi(a_rad + angle_difference(a_rad, b_rad) * t);
}

} // namespace fusion
