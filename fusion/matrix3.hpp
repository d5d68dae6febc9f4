#pragma once
// 3x3 matrices and the quaternion <-> rotation matrix conversions.
// Convention (fusion/quaternion.hpp): column vectors, v_earth = R v_sensor, R(0,1) = 2(xy - wz).
// The row-vector form v^T R^T found on some slides is the transpose of this R.

#include "fusion/quaternion.hpp"
#include "fusion/scalar.hpp"
#include "fusion/vector3.hpp"

namespace fusion {

/// Row-major 3x3 matrix: m[row][col].
template <class T> struct Mat3 {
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
        return {{{m[0][0], m[1][0], m[2][0]},
                 {m[0][1], m[1][1], m[2][1]},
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
template <class T> Mat3<T> axis_rotation_matrix(int axis, T angle_rad) {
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
template <class T> constexpr Mat3<T> to_matrix(const Quaternion<T>& q) {
    // Doubling first (exact) saves six multiplies: (2x) y == 2 (x y) bit for bit, and so
    // (2y) x == (2x) y. The products are in Eigen's order, which lets GCC allocate registers as
    // it does for Eigen (four fewer moves on x86-64; the values are the same).
    const T tx = T(2) * q.x, ty = T(2) * q.y, tz = T(2) * q.z;
    const T twx = tx * q.w, twy = ty * q.w, twz = tz * q.w;
    const T txx = tx * q.x, txy = ty * q.x, txz = tz * q.x;
    const T tyy = ty * q.y, tyz = tz * q.y, tzz = tz * q.z;
    const T one = T(1);
    return {{{one - (tyy + tzz), txy - twz, txz + twy},
             {txy + twz, one - (txx + tzz), tyz - twx},
             {txz - twy, tyz + twx, one - (txx + tyy)}}};
}

/// Unit quaternion of a rotation matrix by Shepperd's method (S. W. Shepperd, "Quaternion from
/// rotation matrix", J. Guidance and Control 1(3), 1978; also Buss & Fillmore): of the four
/// quantities 4w^2 = 1 + tr, 4x^2 = 1 + 2 m00 - tr, 4y^2 = 1 + 2 m11 - tr, 4z^2 = 1 + 2 m22 - tr
/// take one that is >= 1, say 4x^2. The off-diagonal sums and differences give the other
/// components times 4x (m21 - m12 = 4wx, m01 + m10 = 4xy, ...), so p = (m21 - m12, 4x^2, m01 + m10,
/// m02 + m20) = 4x q and q = p / |p|: one square root, no division by a small number. The choice
/// (Shoemake 1987, as in Eigen): w when tr > 0 (then 4w^2 > 1), else the largest diagonal element,
/// whose 4x^2 >= 1 - tr / 3 >= 1; one comparison for the common case instead of Shepperd's three.
/// Normalising |p| also makes slightly non-orthonormal input (accumulated rounding, a matrix
/// printed with 6 digits) yield the nearby unit quaternion. The result has w >= 0.
template <class T> Quaternion<T> from_matrix(const Mat3<T>& r) {
    const T d0 = r.m[0][0], d1 = r.m[1][1], d2 = r.m[2][2];
    const T tr = d0 + d1 + d2;
    if (tr > T(0)) {
        const Quaternion<T> p{T(1) + tr, r.m[2][1] - r.m[1][2], r.m[0][2] - r.m[2][0],
                              r.m[1][0] - r.m[0][1]};
        return p * (T(1) / detail::sqrt(p.squared_norm())); // p.w > 1
    }
    Quaternion<T> p{};
    if (d0 >= d1 && d0 >= d2) {
        p = {r.m[2][1] - r.m[1][2], T(1) + d0 - d1 - d2, r.m[0][1] + r.m[1][0],
             r.m[0][2] + r.m[2][0]};
    } else if (d1 >= d2) {
        p = {r.m[0][2] - r.m[2][0], r.m[0][1] + r.m[1][0], T(1) + d1 - d0 - d2,
             r.m[1][2] + r.m[2][1]};
    } else {
        p = {r.m[1][0] - r.m[0][1], r.m[0][2] + r.m[2][0], r.m[1][2] + r.m[2][1],
             T(1) + d2 - d0 - d1};
    }
    const T scale = (p.w < T(0) ? T(-1) : T(1)) / detail::sqrt(p.squared_norm());
    return p * scale;
}

using Mat3f = Mat3<float>;
using Mat3d = Mat3<double>;

} // namespace fusion
