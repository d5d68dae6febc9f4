#pragma once
// The Hamilton product behind Quaternion::operator* (fusion/quaternion.hpp): the portable scalar
// reference, and on x86 hosts (SSE) a 4-lane kernel for float that gives bit-identical results.
//
// Both paths compute, per component (Sola 2017 eq. 12, scalar first, a * b applies b first):
//     w = (a.w b.w - a.x b.x) - (a.z b.z + a.y b.y)
//     x = (a.x b.w - a.z b.y) + (a.y b.z + a.w b.x)
//     y = (a.y b.w - a.x b.z) + (a.z b.x + a.w b.y)
//     z = (a.z b.w - a.y b.x) + (a.x b.y + a.w b.z)
// i.e. every lane is (t1 - t2) + s with s = s1 + s2, and the w lane negates s. The kernel does the
// same multiplies, the same additions in the same order and with the same operand order per lane;
// the w lane adds -s (sign bit flipped by XOR, exact) instead of subtracting s: both are the
// correctly rounded x + (-y), with the same signed-zero rule (IEEE 754-2019 sections 5.4.1 and
// 6.3). Results are therefore bit-identical for every input, except that when a result is NaN its
// sign and payload may differ (section 6.3 leaves them unspecified, and Arm's default NaN differs
// from x86 anyway). The lane layout is Eigen's SSE quaternion kernel
// (Eigen/src/Geometry/arch/Geometry_SIMD.h) moved to the scalar-first order: one unshuffled
// multiply a * b.wwww, seven single-source shuffles, one XOR. Seven is the fewest: each lane
// needs every a and every b component once over the four products, so at most one product leaves
// a in place, and that one (a * b.wwww) shares its w-lane term with the only one that could leave
// b in place (a.wwww * b).
//
// The kernel uses GCC/Clang generic vectors, not <xmmintrin.h>: single-source integer shuffles
// compile to one pshufd each (no register copy, unlike shufps), loads and stores are one movups
// through memcpy (no cast, so -Wcast-align and strict aliasing stay clean). Define FUSION_NO_SIMD
// to force the scalar path everywhere. The Arm targets (no SSE) only ever see the scalar path.

#include <type_traits>

#if defined(__SSE__) && defined(__has_builtin) && !defined(FUSION_NO_SIMD)
#if __has_builtin(__builtin_shufflevector) && __has_builtin(__builtin_bit_cast) &&                 \
    __has_builtin(__builtin_is_constant_evaluated)
#define FUSION_SIMD_HAMILTON 1
#endif
#endif
#ifndef FUSION_SIMD_HAMILTON
/// 1 when Quaternion<float>::operator* uses the SSE kernel at run time (x86 host builds).
#define FUSION_SIMD_HAMILTON 0
#endif

namespace fusion::detail {

/// The reference Hamilton product a * b for any quaternion type Q with members w, x, y, z.
template <class Q> constexpr Q hamilton_scalar(const Q& a, const Q& b) {
    return {a.w * b.w - a.x * b.x - (a.z * b.z + a.y * b.y),
            a.x * b.w - a.z * b.y + (a.y * b.z + a.w * b.x),
            a.y * b.w - a.x * b.z + (a.z * b.x + a.w * b.y),
            a.z * b.w - a.y * b.x + (a.x * b.y + a.w * b.z)};
}

#if FUSION_SIMD_HAMILTON

namespace simd {

typedef float F4 __attribute__((vector_size(16)));
typedef unsigned int U4 __attribute__((vector_size(16)));

/// Lanes (v[i], v[j], v[k], v[l]); an integer shuffle so that it is one pshufd.
template <int i, int j, int k, int l> inline F4 swizzle(F4 v) {
    const U4 u = __builtin_bit_cast(U4, v);
    return __builtin_bit_cast(F4, __builtin_shufflevector(u, u, i, j, k, l));
}

} // namespace simd

/// hamilton_scalar(a, b) for a float quaternion laid out as 4 contiguous floats (w, x, y, z),
/// computed in the 4 SSE lanes w, x, y, z = 0, 1, 2, 3. Bit-identical to hamilton_scalar (see the
/// header comment for the NaN caveat).
template <class Q> inline Q hamilton_simd(const Q& a, const Q& b) {
    static_assert(std::is_same_v<decltype(a.w), float> && sizeof(Q) == sizeof(simd::F4) &&
                      std::is_standard_layout_v<Q> && std::is_trivially_copyable_v<Q>,
                  "hamilton_simd needs a struct of exactly four floats w, x, y, z");
    using simd::F4;
    using simd::swizzle;
    F4 va;
    F4 vb;
    __builtin_memcpy(&va, &a, sizeof va);
    __builtin_memcpy(&vb, &b, sizeof vb);
    // Lane by lane (w, x, y, z), the terms of the formulas above:
    //   t1 = a.w b.w, a.x b.w, a.y b.w, a.z b.w      t2 = a.x b.x, a.z b.y, a.x b.z, a.y b.x
    //   s1 = a.z b.z, a.y b.z, a.z b.x, a.x b.y      s2 = a.y b.y, a.w b.x, a.w b.y, a.w b.z
    const F4 t1 = va * swizzle<0, 0, 0, 0>(vb);
    const F4 t2 = swizzle<1, 3, 1, 2>(va) * swizzle<1, 2, 3, 1>(vb);
    const F4 s1 = swizzle<3, 2, 3, 1>(va) * swizzle<3, 3, 1, 2>(vb);
    const F4 s2 = swizzle<2, 0, 0, 0>(va) * swizzle<2, 1, 2, 3>(vb);
    const simd::U4 w_sign = {0x80000000u, 0u, 0u, 0u};
    const F4 s = __builtin_bit_cast(F4, __builtin_bit_cast(simd::U4, s1 + s2) ^ w_sign);
    const F4 r = (t1 - t2) + s;
    Q out;
    __builtin_memcpy(&out, &r, sizeof out);
    return out;
}

#endif // FUSION_SIMD_HAMILTON

/// a * b: the SSE kernel for float quaternions at run time on x86 hosts, else hamilton_scalar.
template <class Q> constexpr Q hamilton_product(const Q& a, const Q& b) {
#if FUSION_SIMD_HAMILTON
    if constexpr (std::is_same_v<decltype(a.w), float> && sizeof(Q) == 4 * sizeof(float)) {
        if (!__builtin_is_constant_evaluated()) {
            return hamilton_simd(a, b);
        }
    }
#endif
    return hamilton_scalar(a, b);
}

} // namespace fusion::detail
