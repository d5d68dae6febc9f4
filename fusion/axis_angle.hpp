#pragma once
// Axis-angle, rotation vector, and the quaternion exponential, logarithm, power and angular
// distance. Rotation vector = unit axis times angle in radians (right-hand rule, active rotation,
// see fusion/quaternion.hpp). Sources: Sola 2017 sections 2.4.1-2.4.3 (exp, log, power) and
// eq. 101 (rotation vector); the half-angle atan2 form of the angle is exact near 0 and pi where
// acos(w) loses half the digits.

#include "fusion/quaternion.hpp"
#include "fusion/scalar.hpp"
#include "fusion/vector3.hpp"

namespace fusion {

/// A rotation of `angle_rad` about unit vector `axis`.
template <class T> struct AxisAngle {
    Vec3<T> axis;
    T angle_rad;
};

namespace detail {

/// sin(x)/x, by its Taylor series 1 - x^2/6 below small_angle() where the quotient cancels.
template <class T> T sinc(T v) {
    return abs(v) < small_angle<T>() ? T(1) - v * v / T(6) : sin(v) / v;
}

} // namespace detail

/// Unit quaternion rotating by `angle_rad` about `axis` (normalised here). A zero axis gives
/// identity.
template <class T> Quaternion<T> from_axis_angle(const Vec3<T>& axis, T angle_rad) {
    const T n = axis.norm();
    if (!(n > T(0))) {
        return Quaternion<T>::identity();
    }
    const T half = angle_rad / T(2);
    const T s = detail::sin(half) / n;
    return {detail::cos(half), axis.x * s, axis.y * s, axis.z * s};
}

template <class T> Quaternion<T> from_axis_angle(const AxisAngle<T>& aa) {
    return from_axis_angle(aa.axis, aa.angle_rad);
}

/// Axis and angle of a unit quaternion, angle in [0, pi] (q is taken canonical first: q and -q
/// give the same answer). Identity gives axis (1, 0, 0) and angle 0.
template <class T> AxisAngle<T> to_axis_angle(const Quaternion<T>& q_in) {
    const Quaternion<T> q = q_in.canonical();
    const Vec3<T> v = q.vec();
    const T n = v.norm();
    if (!(n > T(0))) {
        return {{T(1), T(0), T(0)}, T(0)};
    }
    return {v / n, T(2) * detail::atan2(n, q.w)};
}

/// Unit quaternion of rotation vector r (axis * angle, radians): exp of the pure quaternion r/2.
template <class T> Quaternion<T> from_rotation_vector(const Vec3<T>& r) {
    const T half = r.norm() / T(2);
    const T s = detail::sinc(half) / T(2); // sin(|r|/2) / |r|
    return {detail::cos(half), r.x * s, r.y * s, r.z * s};
}

/// Rotation vector of a unit quaternion, |r| in [0, pi] (canonical: q and -q agree).
template <class T> Vec3<T> to_rotation_vector(const Quaternion<T>& q_in) {
    const Quaternion<T> q = q_in.canonical();
    const Vec3<T> v = q.vec();
    const T n = v.norm();
    // 2 atan2(n, w) / n; for tiny n (w ~ 1) the quotient tends to 2 / w.
    const T scale = n < detail::small_angle<T>() ? T(2) / q.w : T(2) * detail::atan2(n, q.w) / n;
    return v * scale;
}

/// Quaternion exponential exp(w + v) = e^w (cos|v|, sin|v| v/|v|) (Sola 2017 eq. 47).
template <class T> Quaternion<T> exp(const Quaternion<T>& q) {
    const T n = q.vec().norm();
    const T ew = detail::exp(q.w);
    const T s = ew * detail::sinc(n);
    return {ew * detail::cos(n), q.x * s, q.y * s, q.z * s};
}

/// Quaternion logarithm log q = (ln|q|, atan2(|v|, w) v/|v|) (Sola 2017 eq. 52). For a unit
/// quaternion the scalar part is 0 and the vector part is half the rotation vector of q as given
/// (not canonicalised: -q gives the long way round). The zero quaternion has no logarithm: zero.
template <class T> Quaternion<T> log(const Quaternion<T>& q) {
    const T qn = q.norm();
    if (!(qn > T(0))) {
        return {T(0), T(0), T(0), T(0)};
    }
    const T n = q.vec().norm();
    // atan2(n, w) / n, tending to 1 / w for tiny n when w > 0.
    const T s = (n < detail::small_angle<T>() * qn && q.w > T(0)) ? T(1) / q.w
                : (n > T(0))                                      ? detail::atan2(n, q.w) / n
                                                                  : T(0);
    return {detail::log(qn), q.x * s, q.y * s, q.z * s};
}

/// Power q^t = exp(t log q) of a unit quaternion: rotation about the same axis by t times the
/// angle of q as given (use canonical() first for the short way). q^0 = identity, q^1 = q.
template <class T> Quaternion<T> power(const Quaternion<T>& q, T t) {
    const Quaternion<T> l = log(q);
    return exp(Quaternion<T>{T(0), l.x * t, l.y * t, l.z * t});
}

/// Angle in [0, pi] of the rotation taking orientation a to orientation b, i.e. of a* b; q and -q
/// are the same orientation. 2 atan2(|v|, |w|) stays exact for nearly equal inputs.
template <class T> T angular_distance(const Quaternion<T>& a, const Quaternion<T>& b) {
    const Quaternion<T> d = a.conjugate() * b;
    return T(2) * detail::atan2(d.vec().norm(), detail::abs(d.w));
}

} // namespace fusion
