// Small vectors of SIMD lanes (structure of arrays: x holds the x of
// V::width vertices) and the few operations the vertex stage needs.
// Everything is in the instruction-set namespace of the lane library, so
// copies compiled for different ISAs never meet at link time.
#pragma once

#include <tessera/simd/simd.h>

#include <glm/glm.hpp>

#include <cfloat>

namespace tessera::detail {
inline namespace TESSERA_SIMD_ISA_NS {

template <class V>
struct Vec3 {
    V x, y, z;
};
template <class V>
struct Vec4 {
    V x, y, z, w;
};

// Broadcasts. Member access only: no glm function is called (their inline
// copies are not in our ISA namespace).
template <class V>
inline Vec3<V> splat(const glm::vec3& v) {
    return {V(v.x), V(v.y), V(v.z)};
}
template <class V>
inline Vec4<V> splat(const glm::vec4& v) {
    return {V(v.x), V(v.y), V(v.z), V(v.w)};
}

template <class V>
inline Vec3<V> operator+(const Vec3<V>& a, const Vec3<V>& b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class V>
inline Vec3<V> operator-(const Vec3<V>& a, const Vec3<V>& b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class V>
inline Vec3<V> operator-(const Vec3<V>& a) {
    return {-a.x, -a.y, -a.z};
}
template <class V>
inline Vec3<V> operator*(const Vec3<V>& a, V s) {
    return {a.x * s, a.y * s, a.z * s};
}
template <class V>
inline V dot(const Vec3<V>& a, const Vec3<V>& b) {
    return fma(a.x, b.x, fma(a.y, b.y, a.z * b.z));
}
template <class V>
inline V dot(const Vec4<V>& a, const Vec4<V>& b) {
    return fma(a.x, b.x, fma(a.y, b.y, fma(a.z, b.z, a.w * b.w)));
}

// v / |v|, or the zero vector when |v|^2 < FLT_MIN (zero and tiny vectors,
// whose direction float cannot resolve) or is not finite: never NaN.
template <class V>
inline Vec3<V> normalize_or_zero(const Vec3<V>& v) {
    const V len2 = dot(v, v);
    const V s = select(cmp_ge(len2, V(FLT_MIN)) & is_finite(len2), rsqrt(len2), V(0.0f));
    return v * s;
}

// Positions: a * b + c as a multiply, then an add, never fused. Every ISA
// copy computes the same two roundings (-ffp-contract=off keeps the compiler
// from fusing the pair), so clip coordinates and clip distances are bit-
// identical between scalar, SSE4, AVX2 and AVX-512: an ulp moves a snapped
// vertex and flips pixel ownership (pipeline.md section 7). Only positions
// need this; colors keep fma (their differences stay far below 1/255).
template <class V>
inline V mul_add_unfused(V a, V b, V c) {
    const V product = a * b;
    return product + c;
}

// Column-major 4x4 (glm layout: m[4 * column + row]) times (x, y, z, w), in
// the fixed order ((m0 x + m1 y) + m2 z) + m3 w, unfused (see above).
template <class V>
inline Vec4<V> transform4(const float* m, const Vec4<V>& p) {
    auto row = [&](int r) {
        const V xy = mul_add_unfused(V(m[4 + r]), p.y, V(m[r]) * p.x);
        return mul_add_unfused(V(m[12 + r]), p.w, mul_add_unfused(V(m[8 + r]), p.z, xy));
    };
    return {row(0), row(1), row(2), row(3)};
}
// Plane . point, unfused in the same order as transform4: a user clip distance.
template <class V>
inline V plane_distance(const glm::vec4& plane, const Vec4<V>& p) {
    const V xy = mul_add_unfused(V(plane.y), p.y, V(plane.x) * p.x);
    return mul_add_unfused(V(plane.w), p.w, mul_add_unfused(V(plane.z), p.z, xy));
}
// Column-major 3x3 times (x, y, z).
template <class V>
inline Vec3<V> transform3(const float* m, const Vec3<V>& n) {
    auto row = [&](int r) { return fma(V(m[r]), n.x, fma(V(m[3 + r]), n.y, V(m[6 + r]) * n.z)); };
    return {row(0), row(1), row(2)};
}

inline const float* floats(const glm::mat4& m) { return reinterpret_cast<const float*>(&m); }
inline const float* floats(const glm::mat3& m) { return reinterpret_cast<const float*>(&m); }
inline const float* floats(const glm::vec4& v) { return &v.x; }
static_assert(sizeof(glm::mat4) == 16 * sizeof(float) && sizeof(glm::mat3) == 9 * sizeof(float));
static_assert(sizeof(glm::vec3) == 3 * sizeof(float) && sizeof(glm::vec4) == 4 * sizeof(float));

}  // namespace TESSERA_SIMD_ISA_NS
}  // namespace tessera::detail
