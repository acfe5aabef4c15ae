// 4-wide SSE4.1 lanes: vfloat4, vint4, vmask4. Defined only when the
// translation unit is compiled for SSE4.1 (TESSERA_SIMD_HAS_SSE4).
//
// A vmask4 holds all-ones / all-zero 32-bit lanes; it serves float and int
// comparisons alike (Embree's vboolf4).
#pragma once

#include "tessera/simd/isa_namespace.h"

#if TESSERA_SIMD_HAS_SSE4

#include <immintrin.h>  // SSE4.1, and FMA when the target has it

#include <cfloat>
#include <cstdint>

namespace tessera::simd {
inline namespace TESSERA_SIMD_ISA_NS {

struct vmask4 {
    static constexpr int width = 4;
    __m128 m;
    vmask4() = default;
    explicit vmask4(__m128 x) : m(x) {}
    explicit vmask4(__m128i x) : m(_mm_castsi128_ps(x)) {}
    explicit vmask4(bool b) : m(_mm_castsi128_ps(_mm_set1_epi32(b ? -1 : 0))) {}
    __m128i as_int() const { return _mm_castps_si128(m); }
};
inline vmask4 operator&(vmask4 a, vmask4 b) { return vmask4(_mm_and_ps(a.m, b.m)); }
inline vmask4 operator|(vmask4 a, vmask4 b) { return vmask4(_mm_or_ps(a.m, b.m)); }
inline vmask4 operator^(vmask4 a, vmask4 b) { return vmask4(_mm_xor_ps(a.m, b.m)); }
inline vmask4 operator~(vmask4 a) { return vmask4(_mm_xor_ps(a.m, _mm_castsi128_ps(_mm_set1_epi32(-1)))); }
inline int movemask(vmask4 a) { return _mm_movemask_ps(a.m); }  // bit k = lane k
inline bool any(vmask4 a) { return movemask(a) != 0; }
inline bool all(vmask4 a) { return movemask(a) == 0xf; }
inline bool none(vmask4 a) { return movemask(a) == 0; }

struct vint4 {
    using value_type = std::int32_t;
    using mask_type = vmask4;
    static constexpr int width = 4;
    __m128i v;

    vint4() = default;
    explicit vint4(__m128i x) : v(x) {}
    vint4(std::int32_t x) : v(_mm_set1_epi32(x)) {}  // broadcast
    vint4(std::int32_t a, std::int32_t b, std::int32_t c, std::int32_t d) : v(_mm_setr_epi32(a, b, c, d)) {}
    static vint4 load(const std::int32_t* p) { return vint4(_mm_load_si128(reinterpret_cast<const __m128i*>(p))); }
    static vint4 loadu(const std::int32_t* p) { return vint4(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p))); }
    static vint4 load_first(const std::int32_t* p, int n) {
        alignas(16) std::int32_t t[4] = {0, 0, 0, 0};
        for (int k = 0; k < n && k < 4; ++k) t[k] = p[k];
        return load(t);
    }
};
inline void store(std::int32_t* p, vint4 a) { _mm_store_si128(reinterpret_cast<__m128i*>(p), a.v); }
inline void storeu(std::int32_t* p, vint4 a) { _mm_storeu_si128(reinterpret_cast<__m128i*>(p), a.v); }
inline void store_first(std::int32_t* p, vint4 a, int n) {
    alignas(16) std::int32_t t[4];
    store(t, a);
    for (int k = 0; k < n && k < 4; ++k) p[k] = t[k];
}
inline vint4 operator+(vint4 a, vint4 b) { return vint4(_mm_add_epi32(a.v, b.v)); }
inline vint4 operator-(vint4 a, vint4 b) { return vint4(_mm_sub_epi32(a.v, b.v)); }
inline vint4 operator-(vint4 a) { return vint4(_mm_sub_epi32(_mm_setzero_si128(), a.v)); }
inline vint4 operator*(vint4 a, vint4 b) { return vint4(_mm_mullo_epi32(a.v, b.v)); }
inline vint4 operator&(vint4 a, vint4 b) { return vint4(_mm_and_si128(a.v, b.v)); }
inline vint4 operator|(vint4 a, vint4 b) { return vint4(_mm_or_si128(a.v, b.v)); }
inline vint4 operator^(vint4 a, vint4 b) { return vint4(_mm_xor_si128(a.v, b.v)); }
// Shift counts must be in [0, 31].
inline vint4 operator<<(vint4 a, int n) { return vint4(_mm_sll_epi32(a.v, _mm_cvtsi32_si128(n))); }
inline vint4 operator>>(vint4 a, int n) { return vint4(_mm_sra_epi32(a.v, _mm_cvtsi32_si128(n))); }
inline vint4 shr_logical(vint4 a, int n) { return vint4(_mm_srl_epi32(a.v, _mm_cvtsi32_si128(n))); }
inline vint4 min(vint4 a, vint4 b) { return vint4(_mm_min_epi32(a.v, b.v)); }
inline vint4 max(vint4 a, vint4 b) { return vint4(_mm_max_epi32(a.v, b.v)); }
inline vmask4 cmp_eq(vint4 a, vint4 b) { return vmask4(_mm_cmpeq_epi32(a.v, b.v)); }
inline vmask4 cmp_neq(vint4 a, vint4 b) { return ~cmp_eq(a, b); }
inline vmask4 cmp_lt(vint4 a, vint4 b) { return vmask4(_mm_cmplt_epi32(a.v, b.v)); }
inline vmask4 cmp_gt(vint4 a, vint4 b) { return vmask4(_mm_cmpgt_epi32(a.v, b.v)); }
inline vmask4 cmp_le(vint4 a, vint4 b) { return ~cmp_gt(a, b); }
inline vmask4 cmp_ge(vint4 a, vint4 b) { return ~cmp_lt(a, b); }
inline vint4 select(vmask4 m, vint4 a, vint4 b) { return vint4(_mm_blendv_epi8(b.v, a.v, m.as_int())); }
// Lane k = base[index[k]] (indices must be in range). SSE4 has no gather.
inline vint4 gather(const std::int32_t* base, vint4 index) {
    return vint4(_mm_setr_epi32(base[_mm_extract_epi32(index.v, 0)], base[_mm_extract_epi32(index.v, 1)],
                                base[_mm_extract_epi32(index.v, 2)], base[_mm_extract_epi32(index.v, 3)]));
}

struct vfloat4 {
    using value_type = float;
    using mask_type = vmask4;
    using int_type = vint4;
    static constexpr int width = 4;
    __m128 v;

    vfloat4() = default;
    explicit vfloat4(__m128 x) : v(x) {}
    vfloat4(float x) : v(_mm_set1_ps(x)) {}  // broadcast
    vfloat4(float a, float b, float c, float d) : v(_mm_setr_ps(a, b, c, d)) {}
    static vfloat4 load(const float* p) { return vfloat4(_mm_load_ps(p)); }
    static vfloat4 loadu(const float* p) { return vfloat4(_mm_loadu_ps(p)); }
    // Lanes [0, n) from p, the others 0; reads nothing beyond p[n-1].
    static vfloat4 load_first(const float* p, int n) {
        alignas(16) float t[4] = {0.0f, 0.0f, 0.0f, 0.0f};
        for (int k = 0; k < n && k < 4; ++k) t[k] = p[k];
        return load(t);
    }
    // Lane k = base[k * stride + component]: one field of consecutive AoS records.
    static vfloat4 load_soa(const float* base, int stride, int component) {
        const float* p = base + component;
        return vfloat4(p[0], p[stride], p[2 * stride], p[3 * stride]);
    }
    vfloat4& operator+=(vfloat4 b) { return *this = vfloat4(_mm_add_ps(v, b.v)); }
    vfloat4& operator-=(vfloat4 b) { return *this = vfloat4(_mm_sub_ps(v, b.v)); }
    vfloat4& operator*=(vfloat4 b) { return *this = vfloat4(_mm_mul_ps(v, b.v)); }
};
inline void store(float* p, vfloat4 a) { _mm_store_ps(p, a.v); }
inline void storeu(float* p, vfloat4 a) { _mm_storeu_ps(p, a.v); }
inline void store_first(float* p, vfloat4 a, int n) {
    alignas(16) float t[4];
    _mm_store_ps(t, a.v);
    for (int k = 0; k < n && k < 4; ++k) p[k] = t[k];
}

inline vfloat4 operator+(vfloat4 a, vfloat4 b) { return vfloat4(_mm_add_ps(a.v, b.v)); }
inline vfloat4 operator-(vfloat4 a, vfloat4 b) { return vfloat4(_mm_sub_ps(a.v, b.v)); }
inline vfloat4 operator*(vfloat4 a, vfloat4 b) { return vfloat4(_mm_mul_ps(a.v, b.v)); }
inline vfloat4 operator/(vfloat4 a, vfloat4 b) { return vfloat4(_mm_div_ps(a.v, b.v)); }
inline vfloat4 operator-(vfloat4 a) { return vfloat4(_mm_xor_ps(a.v, _mm_set1_ps(-0.0f))); }
inline vfloat4 fma(vfloat4 a, vfloat4 b, vfloat4 c) {
#if TESSERA_SIMD_FUSED_FMA
    return vfloat4(_mm_fmadd_ps(a.v, b.v, c.v));
#else
    return vfloat4(_mm_add_ps(_mm_mul_ps(a.v, b.v), c.v));
#endif
}
inline vfloat4 min(vfloat4 a, vfloat4 b) { return vfloat4(_mm_min_ps(a.v, b.v)); }
inline vfloat4 max(vfloat4 a, vfloat4 b) { return vfloat4(_mm_max_ps(a.v, b.v)); }
inline vfloat4 abs(vfloat4 a) { return vfloat4(_mm_andnot_ps(_mm_set1_ps(-0.0f), a.v)); }
inline vfloat4 sqrt(vfloat4 a) { return vfloat4(_mm_sqrt_ps(a.v)); }
// Exact (correctly rounded sqrt, then a division), not rsqrtps's 12 bits.
inline vfloat4 rsqrt(vfloat4 a) { return vfloat4(_mm_div_ps(_mm_set1_ps(1.0f), _mm_sqrt_ps(a.v))); }
// rsqrtps: about 12 bits (relative error < 1.5 * 2^-12), CPU-defined bits;
// for DeviceOptions::fast_rsqrt. Same table as the scalar lanes' rsqrtss.
inline vfloat4 rsqrt_approx(vfloat4 a) { return vfloat4(_mm_rsqrt_ps(a.v)); }
inline vfloat4 rcp(vfloat4 a) { return vfloat4(_mm_div_ps(_mm_set1_ps(1.0f), a.v)); }
inline vfloat4 floor(vfloat4 a) { return vfloat4(_mm_floor_ps(a.v)); }

inline vmask4 cmp_eq(vfloat4 a, vfloat4 b) { return vmask4(_mm_cmpeq_ps(a.v, b.v)); }
inline vmask4 cmp_neq(vfloat4 a, vfloat4 b) { return vmask4(_mm_cmpneq_ps(a.v, b.v)); }
inline vmask4 cmp_lt(vfloat4 a, vfloat4 b) { return vmask4(_mm_cmplt_ps(a.v, b.v)); }
inline vmask4 cmp_le(vfloat4 a, vfloat4 b) { return vmask4(_mm_cmple_ps(a.v, b.v)); }
inline vmask4 cmp_gt(vfloat4 a, vfloat4 b) { return vmask4(_mm_cmpgt_ps(a.v, b.v)); }
inline vmask4 cmp_ge(vfloat4 a, vfloat4 b) { return vmask4(_mm_cmpge_ps(a.v, b.v)); }
inline vmask4 is_finite(vfloat4 a) { return cmp_le(abs(a), vfloat4(FLT_MAX)); }  // false for NaN and inf
inline vmask4 is_nan(vfloat4 a) { return vmask4(_mm_cmpunord_ps(a.v, a.v)); }
inline vfloat4 select(vmask4 m, vfloat4 a, vfloat4 b) { return vfloat4(_mm_blendv_ps(b.v, a.v, m.m)); }

// Ties to even (default MXCSR); NaN and out of range give INT_MIN.
inline vint4 round_to_int(vfloat4 a) { return vint4(_mm_cvtps_epi32(a.v)); }
inline vint4 trunc_to_int(vfloat4 a) { return vint4(_mm_cvttps_epi32(a.v)); }
inline vfloat4 to_float(vint4 a) { return vfloat4(_mm_cvtepi32_ps(a.v)); }
inline vint4 as_int(vfloat4 a) { return vint4(_mm_castps_si128(a.v)); }
inline vfloat4 as_float(vint4 a) { return vfloat4(_mm_castsi128_ps(a.v)); }

// Reads 4 consecutive records of 4 floats (p[0..15]) into SoA lanes.
inline void load_aos4(const float* p, vfloat4& x, vfloat4& y, vfloat4& z, vfloat4& w) {
    const __m128 r0 = _mm_loadu_ps(p), r1 = _mm_loadu_ps(p + 4), r2 = _mm_loadu_ps(p + 8), r3 = _mm_loadu_ps(p + 12);
    const __m128 t0 = _mm_unpacklo_ps(r0, r1);  // x0 x1 y0 y1
    const __m128 t1 = _mm_unpackhi_ps(r0, r1);  // z0 z1 w0 w1
    const __m128 t2 = _mm_unpacklo_ps(r2, r3);
    const __m128 t3 = _mm_unpackhi_ps(r2, r3);
    x = vfloat4(_mm_movelh_ps(t0, t2));
    y = vfloat4(_mm_movehl_ps(t2, t0));
    z = vfloat4(_mm_movelh_ps(t1, t3));
    w = vfloat4(_mm_movehl_ps(t3, t1));
}
// Reads 4 consecutive records of 3 floats (p[0..11], nothing beyond).
inline void load_aos3(const float* p, vfloat4& x, vfloat4& y, vfloat4& z) {
    const __m128 a = _mm_loadu_ps(p);      // x0 y0 z0 x1
    const __m128 b = _mm_loadu_ps(p + 4);  // y1 z1 x2 y2
    const __m128 c = _mm_loadu_ps(p + 8);  // z2 x3 y3 z3
    const __m128 tx = _mm_blend_ps(_mm_blend_ps(a, b, 0x4), c, 0x2);  // x0 x3 x2 x1
    const __m128 ty = _mm_blend_ps(_mm_blend_ps(a, b, 0x9), c, 0x4);  // y1 y0 y3 y2
    const __m128 tz = _mm_blend_ps(_mm_blend_ps(a, b, 0x2), c, 0x9);  // z2 z1 z0 z3
    x = vfloat4(_mm_shuffle_ps(tx, tx, _MM_SHUFFLE(1, 2, 3, 0)));
    y = vfloat4(_mm_shuffle_ps(ty, ty, _MM_SHUFFLE(2, 3, 0, 1)));
    z = vfloat4(_mm_shuffle_ps(tz, tz, _MM_SHUFFLE(3, 0, 1, 2)));
}

}  // namespace TESSERA_SIMD_ISA_NS
}  // namespace tessera::simd

#endif  // TESSERA_SIMD_HAS_SSE4
