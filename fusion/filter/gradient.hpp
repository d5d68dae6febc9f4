#pragma once
// The Madgwick (2010) IMU filter's two shared steps, written once over the scalar type T.
//
// Source: S. Madgwick, "An efficient orientation filter for inertial and inertial/magnetic sensor
// arrays", internal report, 2010, and its reference C code (x-io MadgwickAHRS.c,
// MadgwickAHRSupdateIMU). This is the 2010 gradient-descent filter, NOT the thesis (chapter 7)
// complementary filter that x-io Fusion implements.
//
// Quaternion q = (q0, q1, q2, q3) maps sensor vectors to the earth frame (fusion/quaternion.hpp).
// Objective (report eq. 25 with earth gravity d = (0, 0, 1)): f(q, a) = q* (0,d) q - a, the
// predicted gravity in the sensor frame minus the normalised accelerometer reading a; its
// gradient J^T f (report eq. 20-21) written out term by term exactly as in the reference code.
#include "fusion/quaternion.hpp"

namespace fusion::filter {

/// Gradient J^T f of the IMU objective at unit q for a unit accelerometer direction (ax, ay, az).
/// Not normalised. Madgwick 2010 eq. (25)/(20)-(21); identical terms to MadgwickAHRSupdateIMU.
template <class T>
constexpr Quaternion<T> madgwick_gradient(const Quaternion<T>& q, T ax, T ay, T az) {
    const T two = T(2);
    const T four = T(4);
    const T eight = T(8);
    const T q0 = q.w, q1 = q.x, q2 = q.y, q3 = q.z;
    const T _2q0 = two * q0, _2q1 = two * q1, _2q2 = two * q2, _2q3 = two * q3;
    const T _4q0 = four * q0, _4q1 = four * q1, _4q2 = four * q2;
    const T _8q1 = eight * q1, _8q2 = eight * q2;
    const T q0q0 = q0 * q0, q1q1 = q1 * q1, q2q2 = q2 * q2, q3q3 = q3 * q3;
    return {_4q0 * q2q2 + _2q2 * ax + _4q0 * q1q1 - _2q1 * ay,
            _4q1 * q3q3 - _2q3 * ax + four * q0q0 * q1 - _2q0 * ay - _4q1 + _8q1 * q1q1 +
                _8q1 * q2q2 + _4q1 * az,
            four * q0q0 * q2 + _2q0 * ax + _4q2 * q3q3 - _2q3 * ay - _4q2 + _8q2 * q1q1 +
                _8q2 * q2q2 + _4q2 * az,
            four * q1q1 * q3 - _2q1 * ax + four * q2q2 * q3 - _2q2 * ay};
}

/// One integration step: q <- normalise(q + (q (x) (0, w) / 2) dt - step * s_hat), with
/// half_dt = dt / 2 and step = beta dt (report eq. 42-43, the reference code's order).
/// A zero result (impossible for unit q and finite input) leaves q unchanged.
template <class T, class A>
void madgwick_integrate(Quaternion<T>& q, T wx, T wy, T wz, const Quaternion<T>& s_step, T half_dt) {
    const Quaternion<T> p = q;
    T w = p.w + (-p.x * wx - p.y * wy - p.z * wz) * half_dt - s_step.w;
    T x = p.x + (p.w * wx + p.y * wz - p.z * wy) * half_dt - s_step.x;
    T y = p.y + (p.w * wy - p.x * wz + p.z * wx) * half_dt - s_step.y;
    T z = p.z + (p.w * wz + p.x * wy - p.y * wx) * half_dt - s_step.z;
    if (A::normalize4(w, x, y, z)) {
        q = {w, x, y, z};
    }
}

} // namespace fusion::filter
