// 8-wide AVX2 + FMA lanes: vfloat8, vint8, vmask8. Defined only when the
// translation unit is compiled for AVX2 and FMA (TESSERA_SIMD_HAS_AVX2).
// fma() is fused here, so results may differ from the SSE4 and scalar lanes
// by rounding; every other operation is bit-identical to them.
#pragma once

#include "tessera/simd/isa_namespace.h"

#if TESSERA_SIMD_HAS_AVX2

#include <immintrin.h>

#include <cfloat>
#include <cstdint>

namespace tessera::simd {
inline namespace TESSERA_SIMD_ISA_NS {

struct vmask8 {
    static constexpr int width = 8;
    __m256 m;
    vmask8() = default;
    explicit vmask8(__m256 x) : m(x) {}
    explicit vmask8(__m256i x) : m(_mm256_castsi256_ps(x)) {}
    explicit vmask8(bool b) : m(_mm256_castsi256_ps(_mm256_set1_epi32(b ? -1 : 0))) {}
    __m256i as_int() const { return _mm256_castps_si256(m); }
};
inline vmask8 operator&(vmask8 a, vmask8 b) { return vmask8(_mm256_and_ps(a.m, b.m)); }
inline vmask8 operator|(vmask8 a, vmask8 b) { return vmask8(_mm256_or_ps(a.m, b.m)); }
inline vmask8 operator^(vmask8 a, vmask8 b) { return vmask8(_mm256_xor_ps(a.m, b.m)); }
inline vmask8 operator~(vmask8 a) { return vmask8(_mm256_xor_ps(a.m, _mm256_castsi256_ps(_mm256_set1_epi32(-1)))); }
inline int movemask(vmask8 a) { return _mm256_movemask_ps(a.m); }  // bit k = lane k
inline bool any(vmask8 a) { return movemask(a) != 0; }
inline bool all(vmask8 a) { return movemask(a) == 0xff; }
inline bool none(vmask8 a) { return movemask(a) == 0; }

// Lanes [0, n) set: the mask of maskload/maskstore for a tail of n elements.
inline __m256i first_lanes8(int n) {
    return _mm256_cmpgt_epi32(_mm256_set1_epi32(n), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
}

struct vint8 {
    using value_type = std::int32_t;
    using mask_type = vmask8;
    static constexpr int width = 8;
    __m256i v;

    vint8() = default;
    explicit vint8(__m256i x) : v(x) {}
    vint8(std::int32_t x) : v(_mm256_set1_epi32(x)) {}  // broadcast
    vint8(std::int32_t a, std::int32_t b, std::int32_t c, std::int32_t d, std::int32_t e, std::int32_t f,
          std::int32_t g, std::int32_t h)
        : v(_mm256_setr_epi32(a, b, c, d, e, f, g, h)) {}
    static vint8 load(const std::int32_t* p) { return vint8(_mm256_load_si256(reinterpret_cast<const __m256i*>(p))); }
    static vint8 loadu(const std::int32_t* p) {
        return vint8(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(p)));
    }
    // Lanes [0, n) from p, the others 0; masked lanes are never read (no fault).
    static vint8 load_first(const std::int32_t* p, int n) {
        return vint8(_mm256_maskload_epi32(reinterpret_cast<const int*>(p), first_lanes8(n)));
    }
};
inline void store(std::int32_t* p, vint8 a) { _mm256_store_si256(reinterpret_cast<__m256i*>(p), a.v); }
inline void storeu(std::int32_t* p, vint8 a) { _mm256_storeu_si256(reinterpret_cast<__m256i*>(p), a.v); }
inline void store_first(std::int32_t* p, vint8 a, int n) {
    _mm256_maskstore_epi32(reinterpret_cast<int*>(p), first_lanes8(n), a.v);
}
inline vint8 operator+(vint8 a, vint8 b) { return vint8(_mm256_add_epi32(a.v, b.v)); }
inline vint8 operator-(vint8 a, vint8 b) { return vint8(_mm256_sub_epi32(a.v, b.v)); }
inline vint8 operator-(vint8 a) { return vint8(_mm256_sub_epi32(_mm256_setzero_si256(), a.v)); }
inline vint8 operator*(vint8 a, vint8 b) { return vint8(_mm256_mullo_epi32(a.v, b.v)); }
inline vint8 operator&(vint8 a, vint8 b) { return vint8(_mm256_and_si256(a.v, b.v)); }
inline vint8 operator|(vint8 a, vint8 b) { return vint8(_mm256_or_si256(a.v, b.v)); }
inline vint8 operator^(vint8 a, vint8 b) { return vint8(_mm256_xor_si256(a.v, b.v)); }
// Shift counts must be in [0, 31].
inline vint8 operator<<(vint8 a, int n) { return vint8(_mm256_sll_epi32(a.v, _mm_cvtsi32_si128(n))); }
inline vint8 operator>>(vint8 a, int n) { return vint8(_mm256_sra_epi32(a.v, _mm_cvtsi32_si128(n))); }
inline vint8 shr_logical(vint8 a, int n) { return vint8(_mm256_srl_epi32(a.v, _mm_cvtsi32_si128(n))); }
inline vint8 min(vint8 a, vint8 b) { return vint8(_mm256_min_epi32(a.v, b.v)); }
inline vint8 max(vint8 a, vint8 b) { return vint8(_mm256_max_epi32(a.v, b.v)); }
inline vmask8 cmp_eq(vint8 a, vint8 b) { return vmask8(_mm256_cmpeq_epi32(a.v, b.v)); }
inline vmask8 cmp_neq(vint8 a, vint8 b) { return ~cmp_eq(a, b); }
inline vmask8 cmp_gt(vint8 a, vint8 b) { return vmask8(_mm256_cmpgt_epi32(a.v, b.v)); }
inline vmask8 cmp_lt(vint8 a, vint8 b) { return vmask8(_mm256_cmpgt_epi32(b.v, a.v)); }
inline vmask8 cmp_le(vint8 a, vint8 b) { return ~cmp_gt(a, b); }
inline vmask8 cmp_ge(vint8 a, vint8 b) { return ~cmp_lt(a, b); }
inline vint8 select(vmask8 m, vint8 a, vint8 b) { return vint8(_mm256_blendv_epi8(b.v, a.v, m.as_int())); }
// Lane k = base[index[k]] (indices must be in range).
inline vint8 gather(const std::int32_t* base, vint8 index) {
    return vint8(_mm256_i32gather_epi32(reinterpret_cast<const int*>(base), index.v, 4));
}

struct vfloat8 {
    using value_type = float;
    using mask_type = vmask8;
    using int_type = vint8;
    static constexpr int width = 8;
    __m256 v;

    vfloat8() = default;
    explicit vfloat8(__m256 x) : v(x) {}
    vfloat8(float x) : v(_mm256_set1_ps(x)) {}  // broadcast
    vfloat8(float a, float b, float c, float d, float e, float f, float g, float h)
        : v(_mm256_setr_ps(a, b, c, d, e, f, g, h)) {}
    static vfloat8 load(const float* p) { return vfloat8(_mm256_load_ps(p)); }
    static vfloat8 loadu(const float* p) { return vfloat8(_mm256_loadu_ps(p)); }
    // Lanes [0, n) from p, the others 0; masked lanes are never read (no fault).
    static vfloat8 load_first(const float* p, int n) { return vfloat8(_mm256_maskload_ps(p, first_lanes8(n))); }
    // Lane k = base[k * stride + component]: one field of consecutive AoS records.
    static vfloat8 load_soa(const float* base, int stride, int component) {
        const __m256i index = _mm256_mullo_epi32(_mm256_set1_epi32(stride), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
        return vfloat8(_mm256_i32gather_ps(base + component, index, 4));
    }
    vfloat8& operator+=(vfloat8 b) { return *this = vfloat8(_mm256_add_ps(v, b.v)); }
    vfloat8& operator-=(vfloat8 b) { return *this = vfloat8(_mm256_sub_ps(v, b.v)); }
    vfloat8& operator*=(vfloat8 b) { return *this = vfloat8(_mm256_mul_ps(v, b.v)); }
};
inline void store(float* p, vfloat8 a) { _mm256_store_ps(p, a.v); }
inline void storeu(float* p, vfloat8 a) { _mm256_storeu_ps(p, a.v); }
inline void store_first(float* p, vfloat8 a, int n) { _mm256_maskstore_ps(p, first_lanes8(n), a.v); }

inline vfloat8 operator+(vfloat8 a, vfloat8 b) { return vfloat8(_mm256_add_ps(a.v, b.v)); }
inline vfloat8 operator-(vfloat8 a, vfloat8 b) { return vfloat8(_mm256_sub_ps(a.v, b.v)); }
inline vfloat8 operator*(vfloat8 a, vfloat8 b) { return vfloat8(_mm256_mul_ps(a.v, b.v)); }
inline vfloat8 operator/(vfloat8 a, vfloat8 b) { return vfloat8(_mm256_div_ps(a.v, b.v)); }
inline vfloat8 operator-(vfloat8 a) { return vfloat8(_mm256_xor_ps(a.v, _mm256_set1_ps(-0.0f))); }
inline vfloat8 fma(vfloat8 a, vfloat8 b, vfloat8 c) { return vfloat8(_mm256_fmadd_ps(a.v, b.v, c.v)); }
inline vfloat8 min(vfloat8 a, vfloat8 b) { return vfloat8(_mm256_min_ps(a.v, b.v)); }
inline vfloat8 max(vfloat8 a, vfloat8 b) { return vfloat8(_mm256_max_ps(a.v, b.v)); }
inline vfloat8 abs(vfloat8 a) { return vfloat8(_mm256_andnot_ps(_mm256_set1_ps(-0.0f), a.v)); }
inline vfloat8 sqrt(vfloat8 a) { return vfloat8(_mm256_sqrt_ps(a.v)); }
// Exact (correctly rounded sqrt, then a division), not rsqrtps's 12 bits.
inline vfloat8 rsqrt(vfloat8 a) { return vfloat8(_mm256_div_ps(_mm256_set1_ps(1.0f), _mm256_sqrt_ps(a.v))); }
// rsqrtps: about 12 bits, the same table as the SSE4 and scalar lanes.
inline vfloat8 rsqrt_approx(vfloat8 a) { return vfloat8(_mm256_rsqrt_ps(a.v)); }
inline vfloat8 rcp(vfloat8 a) { return vfloat8(_mm256_div_ps(_mm256_set1_ps(1.0f), a.v)); }
inline vfloat8 floor(vfloat8 a) { return vfloat8(_mm256_floor_ps(a.v)); }

// Ordered, non-signalling predicates, the same as the SSE compares (cmpneq unordered).
inline vmask8 cmp_eq(vfloat8 a, vfloat8 b) { return vmask8(_mm256_cmp_ps(a.v, b.v, _CMP_EQ_OQ)); }
inline vmask8 cmp_neq(vfloat8 a, vfloat8 b) { return vmask8(_mm256_cmp_ps(a.v, b.v, _CMP_NEQ_UQ)); }
inline vmask8 cmp_lt(vfloat8 a, vfloat8 b) { return vmask8(_mm256_cmp_ps(a.v, b.v, _CMP_LT_OQ)); }
inline vmask8 cmp_le(vfloat8 a, vfloat8 b) { return vmask8(_mm256_cmp_ps(a.v, b.v, _CMP_LE_OQ)); }
inline vmask8 cmp_gt(vfloat8 a, vfloat8 b) { return vmask8(_mm256_cmp_ps(a.v, b.v, _CMP_GT_OQ)); }
inline vmask8 cmp_ge(vfloat8 a, vfloat8 b) { return vmask8(_mm256_cmp_ps(a.v, b.v, _CMP_GE_OQ)); }
inline vmask8 is_finite(vfloat8 a) { return cmp_le(abs(a), vfloat8(FLT_MAX)); }  // false for NaN and inf
inline vmask8 is_nan(vfloat8 a) { return vmask8(_mm256_cmp_ps(a.v, a.v, _CMP_UNORD_Q)); }
inline vfloat8 select(vmask8 m, vfloat8 a, vfloat8 b) { return vfloat8(_mm256_blendv_ps(b.v, a.v, m.m)); }

// Ties to even (default MXCSR); NaN and out of range give INT_MIN.
inline vint8 round_to_int(vfloat8 a) { return vint8(_mm256_cvtps_epi32(a.v)); }
inline vint8 trunc_to_int(vfloat8 a) { return vint8(_mm256_cvttps_epi32(a.v)); }
inline vfloat8 to_float(vint8 a) { return vfloat8(_mm256_cvtepi32_ps(a.v)); }
inline vint8 as_int(vfloat8 a) { return vint8(_mm256_castps_si256(a.v)); }
inline vfloat8 as_float(vint8 a) { return vfloat8(_mm256_castsi256_ps(a.v)); }

// Two 128-bit loads into the halves of one 256-bit register.
inline __m256 load_halves(const float* lo, const float* hi) {
    return _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(lo)), _mm_loadu_ps(hi), 1);
}

// Reads 8 consecutive records of 4 floats (p[0..31]) into SoA lanes: the
// SSE 4x4 transpose, done in both 128-bit halves at once (records 0-3 in the
// low half, 4-7 in the high half).
inline void load_aos4(const float* p, vfloat8& x, vfloat8& y, vfloat8& z, vfloat8& w) {
    const __m256 r0 = load_halves(p, p + 16), r1 = load_halves(p + 4, p + 20);
    const __m256 r2 = load_halves(p + 8, p + 24), r3 = load_halves(p + 12, p + 28);
    const __m256 t0 = _mm256_unpacklo_ps(r0, r1);  // x0 x1 y0 y1 | x4 x5 y4 y5
    const __m256 t1 = _mm256_unpackhi_ps(r0, r1);  // z0 z1 w0 w1 | ...
    const __m256 t2 = _mm256_unpacklo_ps(r2, r3);
    const __m256 t3 = _mm256_unpackhi_ps(r2, r3);
    x = vfloat8(_mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(1, 0, 1, 0)));
    y = vfloat8(_mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(3, 2, 3, 2)));
    z = vfloat8(_mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(1, 0, 1, 0)));
    w = vfloat8(_mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(3, 2, 3, 2)));
}
// Reads 8 consecutive records of 3 floats (p[0..23], nothing beyond): the
// SSE blend/shuffle of sse4.h in both halves (records 0-3 low, 4-7 high).
inline void load_aos3(const float* p, vfloat8& x, vfloat8& y, vfloat8& z) {
    const __m256 a = load_halves(p, p + 12);
    const __m256 b = load_halves(p + 4, p + 16);
    const __m256 c = load_halves(p + 8, p + 20);
    const __m256 tx = _mm256_blend_ps(_mm256_blend_ps(a, b, 0x44), c, 0x22);
    const __m256 ty = _mm256_blend_ps(_mm256_blend_ps(a, b, 0x99), c, 0x44);
    const __m256 tz = _mm256_blend_ps(_mm256_blend_ps(a, b, 0x22), c, 0x99);
    x = vfloat8(_mm256_permute_ps(tx, _MM_SHUFFLE(1, 2, 3, 0)));
    y = vfloat8(_mm256_permute_ps(ty, _MM_SHUFFLE(2, 3, 0, 1)));
    z = vfloat8(_mm256_permute_ps(tz, _MM_SHUFFLE(3, 0, 1, 2)));
}

}  // namespace TESSERA_SIMD_ISA_NS
}  // namespace tessera::simd

#endif  // TESSERA_SIMD_HAS_AVX2
