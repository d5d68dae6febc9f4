#pragma once
// The Madgwick (2010) IMU filter's two shared steps, written once over the scalar type T.
//
// Source: S. Madgwick, "An efficient orientation filter for inertial and inertial/magnetic sensor
// arrays", internal report, 2010 (eq. 25-26, 42-43), and its reference C code (x-io
// MadgwickAHRS.c, MadgwickAHRSupdateIMU). This is the 2010 gradient-descent filter, NOT the
// thesis (chapter 7) complementary filter that x-io Fusion implements.
//
// Quaternion q = (q0, q1, q2, q3) maps sensor vectors to the earth frame (fusion/quaternion.hpp).
// Objective (report eq. 25 with earth gravity d = (0, 0, 1)): f(q, a) = q* (0,d) q - a, the
// predicted gravity in the sensor frame minus the normalised accelerometer reading a:
//   f = (2(q1 q3 - q0 q2) - ax, 2(q0 q1 + q2 q3) - ay, 1 - 2(q1^2 + q2^2) - az)
// and its gradient J^T f with the Jacobian of eq. 26. Multiplied out, J^T f is term for term the
// polynomial of the reference code (s0 = 4q0q2^2 + 2q2ax + 4q0q1^2 - 2q1ay, ...); the factored
// form here needs 16 instead of about 40 multiplications.
#include "fusion/filter/arith.hpp"
#include "fusion/quaternion.hpp"

namespace fusion::filter {

/// Half the gradient, J^T f / 2, at unit q for a unit accelerometer direction (ax, ay, az). The
/// filters use only its direction (normalised step), so the factor 1/2 changes nothing.
template <class T, class A = Arith<T>>
FUSION_INLINE constexpr Quaternion<T> madgwick_gradient(const Quaternion<T>& q, T ax, T ay, T az) {
    const T q0 = q.w, q1 = q.x, q2 = q.y, q3 = q.z;
    const T nq0 = -q0, nq1 = -q1, nq2 = -q2;
    const T h1 = A::dot2(q1, q3, nq0, q2); // q1 q3 - q0 q2
    const T h2 = A::dot2(q0, q1, q2, q3);
    const T n12 = A::dot2(q1, q1, q2, q2);
    const T f1 = h1 + h1 - ax;
    const T f2 = h2 + h2 - ay;
    const T f3 = T(1) - (n12 + n12) - az;
    const T f3x2 = f3 + f3;
    // J^T / 2 = [ -q2 q1 0 ; q3 q0 -2q1 ; -q0 q3 -2q2 ; q1 q2 0 ] (rows: s0..s3)
    return {A::dot2(q1, f2, nq2, f1), A::dot3(q3, f1, q0, f2, nq1, f3x2),
            A::dot3(q3, f2, nq0, f1, nq2, f3x2), A::dot2(q1, f1, q2, f2)};
}

/// The gyro part of one step: q + q (x) (0, w dt / 2) (report eq. 42), not yet normalised.
template <class T, class A = Arith<T>>
FUSION_INLINE constexpr Quaternion<T> madgwick_predict(const Quaternion<T>& p, T wx, T wy, T wz,
                                                       T half_dt) {
    const T hx = A::mul(wx, half_dt), hy = A::mul(wy, half_dt), hz = A::mul(wz, half_dt);
    const T nhx = -hx, nhy = -hy, nhz = -hz;
    return {p.w - A::dot3(p.x, hx, p.y, hy, p.z, hz), p.x + A::dot3(p.w, hx, p.y, hz, p.z, nhy),
            p.y + A::dot3(p.w, hy, p.x, nhz, p.z, hx), p.z + A::dot3(p.w, hz, p.x, hy, p.y, nhx)};
}

/// The correction of one step (eq. 43): p <- p - gain dt s / |s|, the normalised gradient
/// step. False (p unchanged) when s is exactly zero.
template <class T, class A>
FUSION_INLINE bool madgwick_correct(Quaternion<T>& p, const Quaternion<T>& s, T gain_dt) {
    const typename A::Norm2 n2 = A::sq4(s.w, s.x, s.y, s.z);
    if (!A::positive(n2)) {
        return false;
    }
    const typename A::InvNormScaled r = A::inv_norm(n2, gain_dt);
    p = {p.w - A::apply(s.w, r), p.x - A::apply(s.x, r), p.y - A::apply(s.y, r),
         p.z - A::apply(s.z, r)};
    return true;
}

/// q <- p / |p|. Returns false, q unchanged, when |p|^2 is not usable (Arith::usable): NaN,
/// infinite, or for float so small that it cannot be normalised exactly (a correction step that
/// cancelled the prediction: its direction is rounding noise, so the previous q is kept).
template <class T, class A>
FUSION_INLINE bool madgwick_normalize(Quaternion<T>& q, const Quaternion<T>& p) {
    const typename A::Norm2 n2 = A::sq4(p.w, p.x, p.y, p.z);
    if (!A::usable(n2)) {
        return false;
    }
    Quaternion<T> u = p;
    A::scale4(u.w, u.x, u.y, u.z, n2);
    q = u;
    return true;
}

} // namespace fusion::filter
