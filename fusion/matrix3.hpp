#pragma once
// 3x3 matrices and the quaternion <-> rotation matrix conversions.
// Convention (fusion/quaternion.hpp): column vectors, v_earth = R v_sensor, R(0,1) = 2(xy - wz).
// The row-vector form v^T R^T found on some slides is the transpose of this R.

#include "fusion/quaternion.hpp"
#include "fusion/scalar.hpp"
#include "fusion/vector3.hpp"

namespace fusion {

/// Row-major 3x3 matrix: m[row][col].
template <class T>
struct Mat3 {
    T m[3][3];

    static constexpr Mat3 identity() {
        return {{{T(1), T(0), T(0)}, {T(0), T(1), T(0)}, {T(0), T(0), T(1)}}};
    }
    /// Rows given in reading order (row major), the layout `imu-sim convert` prints.
    static constexpr Mat3 from_row_major(const T (&r)[9]) {
        return {{{r[0], r[1], r[2]}, {r[3], r[4], r[5]}, {r[6], r[7], r[8]}}};
    }

    constexpr T operator()(int row, int col) const { return m[row][col]; }
    constexpr T& operator()(int row, int col) { return m[row][col]; }

    constexpr Mat3 transpose() const {
        return {{{m[0][0], m[1][0], m[2][0]}, {m[0][1], m[1][1], m[2][1]},
                 {m[0][2], m[1][2], m[2][2]}}};
    }
    constexpr T trace() const { return m[0][0] + m[1][1] + m[2][2]; }
    constexpr T determinant() const {
        return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
               m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
               m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    }
    constexpr Vec3<T> row(int r) const { return {m[r][0], m[r][1], m[r][2]}; }
    constexpr Vec3<T> col(int c) const { return {m[0][c], m[1][c], m[2][c]}; }

    constexpr Vec3<T> operator*(const Vec3<T>& v) const {
        return {row(0).dot(v), row(1).dot(v), row(2).dot(v)};
    }
    constexpr Mat3 operator*(const Mat3& b) const {
        Mat3 r{};
        for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j) {
                r.m[i][j] = m[i][0] * b.m[0][j] + m[i][1] * b.m[1][j] + m[i][2] * b.m[2][j];
            }
        }
        return r;
    }
};

/// Elementary rotation by `angle_rad` about coordinate axis `axis` (0 = x, 1 = y, 2 = z), active.
template <class T>
Mat3<T> axis_rotation_matrix(int axis, T angle_rad) {
    const T c = detail::cos(angle_rad);
    const T s = detail::sin(angle_rad);
    Mat3<T> r = Mat3<T>::identity();
    const int a = (axis + 1) % 3;
    const int b = (axis + 2) % 3;
    r.m[a][a] = c;
    r.m[a][b] = -s;
    r.m[b][a] = s;
    r.m[b][b] = c;
    return r;
}

/// Rotation matrix of a unit quaternion (Sola 2017 eq. 115): v_earth = R v_sensor.
/// q and -q give the same matrix (every term is quadratic in q).
template <class T>
constexpr Mat3<T> to_matrix(const Quaternion<T>& q) {
    const T xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
    const T xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
    const T wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
    const T one = T(1), two = T(2);
    return {{{one - two * (yy + zz), two * (xy - wz), two * (xz + wy)},
             {two * (xy + wz), one - two * (xx + zz), two * (yz - wx)},
             {two * (xz - wy), two * (yz + wx), one - two * (xx + yy)}}};
}

/// Unit quaternion of a rotation matrix by Shepperd's method (S. W. Shepperd, "Quaternion from
/// rotation matrix", J. Guidance and Control 1(3), 1978; also Buss & Fillmore): of the four
/// quantities 4w^2 = 1 + tr, 4x^2 = 1 + 2 m00 - tr, 4y^2 = 1 + 2 m11 - tr, 4z^2 = 1 + 2 m22 - tr
/// (which sum to 4, so the largest is >= 1) take the square root of the largest and get the other
/// three components from off-diagonal sums and differences, dividing by it. The result is
/// normalised, so slightly non-orthonormal input (accumulated rounding, a matrix from text with
/// 6 digits) yields the nearby rotation; the result is canonical except for the w = 0 sign.
template <class T>
Quaternion<T> from_matrix(const Mat3<T>& r) {
    const T tr = r.trace();
    const T d0 = r.m[0][0], d1 = r.m[1][1], d2 = r.m[2][2];
    Quaternion<T> q{};
    if (tr >= d0 && tr >= d1 && tr >= d2) {
        const T s = detail::sqrt(T(1) + tr) * T(2); // s = 4w
        q = {s / T(4), (r.m[2][1] - r.m[1][2]) / s, (r.m[0][2] - r.m[2][0]) / s,
             (r.m[1][0] - r.m[0][1]) / s};
    } else if (d0 >= d1 && d0 >= d2) {
        const T s = detail::sqrt(T(1) + d0 - d1 - d2) * T(2); // s = 4x
        q = {(r.m[2][1] - r.m[1][2]) / s, s / T(4), (r.m[0][1] + r.m[1][0]) / s,
             (r.m[0][2] + r.m[2][0]) / s};
    } else if (d1 >= d2) {
        const T s = detail::sqrt(T(1) + d1 - d0 - d2) * T(2); // s = 4y
        q = {(r.m[0][2] - r.m[2][0]) / s, (r.m[0][1] + r.m[1][0]) / s, s / T(4),
             (r.m[1][2] + r.m[2][1]) / s};
    } else {
        const T s = detail::sqrt(T(1) + d2 - d0 - d1) * T(2); // s = 4z
        q = {(r.m[1][0] - r.m[0][1]) / s, (r.m[0][2] + r.m[2][0]) / s,
             (r.m[1][2] + r.m[2][1]) / s, s / T(4)};
    }
    return q.w < T(0) ? (-q).normalized() : q.normalized();
}

using Mat3f = Mat3<float>;
using Mat3d = Mat3<double>;

} // namespace fusion
