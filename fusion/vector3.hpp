#pragma once
// Three-component vector, generic over the scalar type. Plain aggregate: Vec3<float>{1, 2, 3}.

#include "fusion/scalar.hpp"

namespace fusion {

template <class T> struct Vec3 {
    T x, y, z;

    static constexpr Vec3 zero() { return {T(0), T(0), T(0)}; }

    constexpr Vec3 operator-() const { return {-x, -y, -z}; }
    constexpr Vec3& operator+=(const Vec3& o) {
        x += o.x;
        y += o.y;
        z += o.z;
        return *this;
    }
    constexpr Vec3& operator-=(const Vec3& o) {
        x -= o.x;
        y -= o.y;
        z -= o.z;
        return *this;
    }
    constexpr Vec3& operator*=(T s) {
        x *= s;
        y *= s;
        z *= s;
        return *this;
    }

    constexpr T dot(const Vec3& o) const { return x * o.x + y * o.y + z * o.z; }
    constexpr Vec3 cross(const Vec3& o) const {
        return {y * o.z - z * o.y, z * o.x - x * o.z, x * o.y - y * o.x};
    }
    constexpr T squared_norm() const { return dot(*this); }
    /// Euclidean length.
    T norm() const { return detail::sqrt(squared_norm()); }
    /// Unit vector in the same direction; the zero vector is returned unchanged (never NaN).
    Vec3 normalized() const {
        const T n = norm();
        return n > T(0) ? Vec3{x / n, y / n, z / n} : *this;
    }
};

template <class T> constexpr Vec3<T> operator+(const Vec3<T>& a, const Vec3<T>& b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T> constexpr Vec3<T> operator-(const Vec3<T>& a, const Vec3<T>& b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class T> constexpr Vec3<T> operator*(const Vec3<T>& v, T s) {
    return {v.x * s, v.y * s, v.z * s};
}
template <class T> constexpr Vec3<T> operator*(T s, const Vec3<T>& v) {
    return {s * v.x, s * v.y, s * v.z};
}
template <class T> constexpr Vec3<T> operator/(const Vec3<T>& v, T s) {
    return {v.x / s, v.y / s, v.z / s};
}

template <class T> constexpr T dot(const Vec3<T>& a, const Vec3<T>& b) {
    return a.dot(b);
}
template <class T> constexpr Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) {
    return a.cross(b);
}
template <class T> T norm(const Vec3<T>& v) {
    return v.norm();
}
template <class T> Vec3<T> normalized(const Vec3<T>& v) {
    return v.normalized();
}

/// Linear interpolation (1 - t) a + t b; t = 0 gives a and t = 1 gives b exactly.
template <class T> constexpr Vec3<T> lerp(const Vec3<T>& a, const Vec3<T>& b, T t) {
    return a * (T(1) - t) + b * t;
}

} // namespace fusion
