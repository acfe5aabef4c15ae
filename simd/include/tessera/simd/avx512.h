// 16-wide AVX-512 lanes: vfloat16, vint16, vmask16. Defined only when the
// translation unit is compiled for AVX-512 F/VL/BW/DQ with AVX2 and FMA
// (TESSERA_SIMD_HAS_AVX512, the isa_avx512 copy of cmake/TesseraIsa.cmake).
//
// A vmask16 is a mask register (__mmask16, bit k = lane k), not a vector of
// all-ones lanes: compares write it directly and select() is a masked blend.
// As in avx2.h, fma() is fused; every other operation is bit-identical to
// the scalar and SSE4 lanes (vminps/vmaxps, the compare predicates and the
// conversions have the same IEEE semantics at every width).
#pragma once

#include "tessera/simd/isa_namespace.h"

#if TESSERA_SIMD_HAS_AVX512

#include <immintrin.h>

#include <cfloat>
#include <cstdint>

namespace tessera::simd {
inline namespace TESSERA_SIMD_ISA_NS {

struct vmask16 {
    static constexpr int width = 16;
    __mmask16 m;
    vmask16() = default;
    explicit vmask16(__mmask16 x) : m(x) {}
    explicit vmask16(bool b) : m(__mmask16(b ? 0xffff : 0)) {}
};
inline vmask16 operator&(vmask16 a, vmask16 b) { return vmask16(__mmask16(a.m & b.m)); }
inline vmask16 operator|(vmask16 a, vmask16 b) { return vmask16(__mmask16(a.m | b.m)); }
inline vmask16 operator^(vmask16 a, vmask16 b) { return vmask16(__mmask16(a.m ^ b.m)); }
inline vmask16 operator~(vmask16 a) { return vmask16(__mmask16(~a.m)); }
inline int movemask(vmask16 a) { return int(a.m); }  // bit k = lane k
inline bool any(vmask16 a) { return a.m != 0; }
inline bool all(vmask16 a) { return a.m == 0xffff; }
inline bool none(vmask16 a) { return a.m == 0; }

// All lanes. Many of GCC 12's unmasked AVX-512 intrinsics (min, max, sqrt,
// shifts, conversions, shuffles, gathers) pass _mm512_undefined_*() as their
// merge source, which -Wuninitialized flags (GCC bug 105593); their maskz
// forms with every lane set compile to the same unmasked instructions.
inline constexpr __mmask16 kAllLanes16 = 0xffff;

// Lanes [0, n) set: the mask of a masked load or store of a tail of n elements.
inline __mmask16 first_lanes16(int n) {
    return n <= 0 ? __mmask16(0) : n >= 16 ? __mmask16(0xffff) : __mmask16((1u << n) - 1u);
}

struct vint16 {
    using value_type = std::int32_t;
    using mask_type = vmask16;
    static constexpr int width = 16;
    __m512i v;

    vint16() = default;
    explicit vint16(__m512i x) : v(x) {}
    vint16(std::int32_t x) : v(_mm512_set1_epi32(x)) {}  // broadcast
    static vint16 load(const std::int32_t* p) { return vint16(_mm512_load_si512(p)); }
    static vint16 loadu(const std::int32_t* p) { return vint16(_mm512_loadu_si512(p)); }
    // Lanes [0, n) from p, the others 0; masked lanes are never read (no fault).
    static vint16 load_first(const std::int32_t* p, int n) {
        return vint16(_mm512_maskz_loadu_epi32(first_lanes16(n), p));
    }
};
inline void store(std::int32_t* p, vint16 a) { _mm512_store_si512(p, a.v); }
inline void storeu(std::int32_t* p, vint16 a) { _mm512_storeu_si512(p, a.v); }
inline void store_first(std::int32_t* p, vint16 a, int n) { _mm512_mask_storeu_epi32(p, first_lanes16(n), a.v); }
inline vint16 operator+(vint16 a, vint16 b) { return vint16(_mm512_add_epi32(a.v, b.v)); }
inline vint16 operator-(vint16 a, vint16 b) { return vint16(_mm512_sub_epi32(a.v, b.v)); }
inline vint16 operator-(vint16 a) { return vint16(_mm512_sub_epi32(_mm512_setzero_si512(), a.v)); }
inline vint16 operator*(vint16 a, vint16 b) { return vint16(_mm512_mullo_epi32(a.v, b.v)); }
inline vint16 operator&(vint16 a, vint16 b) { return vint16(_mm512_and_si512(a.v, b.v)); }
inline vint16 operator|(vint16 a, vint16 b) { return vint16(_mm512_or_si512(a.v, b.v)); }
inline vint16 operator^(vint16 a, vint16 b) { return vint16(_mm512_xor_si512(a.v, b.v)); }
// Shift counts must be in [0, 31].
inline vint16 operator<<(vint16 a, int n) { return vint16(_mm512_maskz_sll_epi32(kAllLanes16, a.v, _mm_cvtsi32_si128(n))); }
inline vint16 operator>>(vint16 a, int n) { return vint16(_mm512_maskz_sra_epi32(kAllLanes16, a.v, _mm_cvtsi32_si128(n))); }
inline vint16 shr_logical(vint16 a, int n) { return vint16(_mm512_maskz_srl_epi32(kAllLanes16, a.v, _mm_cvtsi32_si128(n))); }
inline vint16 min(vint16 a, vint16 b) { return vint16(_mm512_maskz_min_epi32(kAllLanes16, a.v, b.v)); }
inline vint16 max(vint16 a, vint16 b) { return vint16(_mm512_maskz_max_epi32(kAllLanes16, a.v, b.v)); }
inline vmask16 cmp_eq(vint16 a, vint16 b) { return vmask16(_mm512_cmpeq_epi32_mask(a.v, b.v)); }
inline vmask16 cmp_neq(vint16 a, vint16 b) { return vmask16(_mm512_cmpneq_epi32_mask(a.v, b.v)); }
inline vmask16 cmp_lt(vint16 a, vint16 b) { return vmask16(_mm512_cmplt_epi32_mask(a.v, b.v)); }
inline vmask16 cmp_le(vint16 a, vint16 b) { return vmask16(_mm512_cmple_epi32_mask(a.v, b.v)); }
inline vmask16 cmp_gt(vint16 a, vint16 b) { return vmask16(_mm512_cmpgt_epi32_mask(a.v, b.v)); }
inline vmask16 cmp_ge(vint16 a, vint16 b) { return vmask16(_mm512_cmpge_epi32_mask(a.v, b.v)); }
inline vint16 select(vmask16 m, vint16 a, vint16 b) { return vint16(_mm512_mask_blend_epi32(m.m, b.v, a.v)); }
// Lane k = base[index[k]] (indices must be in range).
inline vint16 gather(const std::int32_t* base, vint16 index) {
    return vint16(_mm512_mask_i32gather_epi32(_mm512_setzero_si512(), kAllLanes16, index.v, base, 4));
}

struct vfloat16 {
    using value_type = float;
    using mask_type = vmask16;
    using int_type = vint16;
    static constexpr int width = 16;
    __m512 v;

    vfloat16() = default;
    explicit vfloat16(__m512 x) : v(x) {}
    vfloat16(float x) : v(_mm512_set1_ps(x)) {}  // broadcast
    static vfloat16 load(const float* p) { return vfloat16(_mm512_load_ps(p)); }
    static vfloat16 loadu(const float* p) { return vfloat16(_mm512_loadu_ps(p)); }
    // Lanes [0, n) from p, the others 0; masked lanes are never read (no fault).
    static vfloat16 load_first(const float* p, int n) { return vfloat16(_mm512_maskz_loadu_ps(first_lanes16(n), p)); }
    // Lane k = base[k * stride + component]: one field of consecutive AoS records.
    static vfloat16 load_soa(const float* base, int stride, int component) {
        const __m512i index = _mm512_mullo_epi32(
            _mm512_set1_epi32(stride), _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15));
        return vfloat16(_mm512_mask_i32gather_ps(_mm512_setzero_ps(), kAllLanes16, index, base + component, 4));
    }
    vfloat16& operator+=(vfloat16 b) { return *this = vfloat16(_mm512_add_ps(v, b.v)); }
    vfloat16& operator-=(vfloat16 b) { return *this = vfloat16(_mm512_sub_ps(v, b.v)); }
    vfloat16& operator*=(vfloat16 b) { return *this = vfloat16(_mm512_mul_ps(v, b.v)); }
};
inline void store(float* p, vfloat16 a) { _mm512_store_ps(p, a.v); }
inline void storeu(float* p, vfloat16 a) { _mm512_storeu_ps(p, a.v); }
inline void store_first(float* p, vfloat16 a, int n) { _mm512_mask_storeu_ps(p, first_lanes16(n), a.v); }

inline vfloat16 operator+(vfloat16 a, vfloat16 b) { return vfloat16(_mm512_add_ps(a.v, b.v)); }
inline vfloat16 operator-(vfloat16 a, vfloat16 b) { return vfloat16(_mm512_sub_ps(a.v, b.v)); }
inline vfloat16 operator*(vfloat16 a, vfloat16 b) { return vfloat16(_mm512_mul_ps(a.v, b.v)); }
inline vfloat16 operator/(vfloat16 a, vfloat16 b) { return vfloat16(_mm512_div_ps(a.v, b.v)); }
inline vfloat16 operator-(vfloat16 a) { return vfloat16(_mm512_xor_ps(a.v, _mm512_set1_ps(-0.0f))); }
inline vfloat16 fma(vfloat16 a, vfloat16 b, vfloat16 c) { return vfloat16(_mm512_fmadd_ps(a.v, b.v, c.v)); }
inline vfloat16 min(vfloat16 a, vfloat16 b) { return vfloat16(_mm512_maskz_min_ps(kAllLanes16, a.v, b.v)); }
inline vfloat16 max(vfloat16 a, vfloat16 b) { return vfloat16(_mm512_maskz_max_ps(kAllLanes16, a.v, b.v)); }
inline vfloat16 abs(vfloat16 a) { return vfloat16(_mm512_andnot_ps(_mm512_set1_ps(-0.0f), a.v)); }
inline vfloat16 sqrt(vfloat16 a) { return vfloat16(_mm512_maskz_sqrt_ps(kAllLanes16, a.v)); }
// Exact (correctly rounded sqrt, then a division), not rsqrt14ps's 14 bits.
inline vfloat16 rsqrt(vfloat16 a) { return vfloat16(_mm512_div_ps(_mm512_set1_ps(1.0f), _mm512_maskz_sqrt_ps(kAllLanes16, a.v))); }
// rsqrt14ps: relative error < 2^-14 (Intel-specified bits), finer than the
// 12-bit rsqrtps of the narrower lanes.
inline vfloat16 rsqrt_approx(vfloat16 a) { return vfloat16(_mm512_maskz_rsqrt14_ps(kAllLanes16, a.v)); }
inline vfloat16 rcp(vfloat16 a) { return vfloat16(_mm512_div_ps(_mm512_set1_ps(1.0f), a.v)); }
inline vfloat16 floor(vfloat16 a) {
    return vfloat16(_mm512_maskz_roundscale_ps(kAllLanes16, a.v, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC));
}

// Ordered, non-signalling predicates, the same as the SSE compares (cmpneq unordered).
inline vmask16 cmp_eq(vfloat16 a, vfloat16 b) { return vmask16(_mm512_cmp_ps_mask(a.v, b.v, _CMP_EQ_OQ)); }
inline vmask16 cmp_neq(vfloat16 a, vfloat16 b) { return vmask16(_mm512_cmp_ps_mask(a.v, b.v, _CMP_NEQ_UQ)); }
inline vmask16 cmp_lt(vfloat16 a, vfloat16 b) { return vmask16(_mm512_cmp_ps_mask(a.v, b.v, _CMP_LT_OQ)); }
inline vmask16 cmp_le(vfloat16 a, vfloat16 b) { return vmask16(_mm512_cmp_ps_mask(a.v, b.v, _CMP_LE_OQ)); }
inline vmask16 cmp_gt(vfloat16 a, vfloat16 b) { return vmask16(_mm512_cmp_ps_mask(a.v, b.v, _CMP_GT_OQ)); }
inline vmask16 cmp_ge(vfloat16 a, vfloat16 b) { return vmask16(_mm512_cmp_ps_mask(a.v, b.v, _CMP_GE_OQ)); }
inline vmask16 is_finite(vfloat16 a) { return cmp_le(abs(a), vfloat16(FLT_MAX)); }  // false for NaN and inf
inline vmask16 is_nan(vfloat16 a) { return vmask16(_mm512_cmp_ps_mask(a.v, a.v, _CMP_UNORD_Q)); }
inline vfloat16 select(vmask16 m, vfloat16 a, vfloat16 b) { return vfloat16(_mm512_mask_blend_ps(m.m, b.v, a.v)); }

// Ties to even (default MXCSR); NaN and out of range give INT_MIN.
inline vint16 round_to_int(vfloat16 a) { return vint16(_mm512_maskz_cvtps_epi32(kAllLanes16, a.v)); }
inline vint16 trunc_to_int(vfloat16 a) { return vint16(_mm512_maskz_cvttps_epi32(kAllLanes16, a.v)); }
inline vfloat16 to_float(vint16 a) { return vfloat16(_mm512_maskz_cvtepi32_ps(kAllLanes16, a.v)); }
inline vint16 as_int(vfloat16 a) { return vint16(_mm512_castps_si512(a.v)); }
inline vfloat16 as_float(vint16 a) { return vfloat16(_mm512_castsi512_ps(a.v)); }

// Reads 16 consecutive records of 4 floats (p[0..63]) into SoA lanes. Each
// pair of 8 records becomes [x0..7 | y0..7] and [z0..7 | w0..7] by two-source
// permutes; the 256-bit halves of the two pairs are then joined.
inline void load_aos4(const float* p, vfloat16& x, vfloat16& y, vfloat16& z, vfloat16& w) {
    const __m512i even = _mm512_setr_epi32(0, 4, 8, 12, 16, 20, 24, 28, 1, 5, 9, 13, 17, 21, 25, 29);
    const __m512i odd = _mm512_setr_epi32(2, 6, 10, 14, 18, 22, 26, 30, 3, 7, 11, 15, 19, 23, 27, 31);
    const __m512 r0 = _mm512_loadu_ps(p), r1 = _mm512_loadu_ps(p + 16);
    const __m512 r2 = _mm512_loadu_ps(p + 32), r3 = _mm512_loadu_ps(p + 48);
    const __m512 xy_lo = _mm512_permutex2var_ps(r0, even, r1);  // x0..x7 y0..y7
    const __m512 zw_lo = _mm512_permutex2var_ps(r0, odd, r1);   // z0..z7 w0..w7
    const __m512 xy_hi = _mm512_permutex2var_ps(r2, even, r3);  // x8..x15 y8..y15
    const __m512 zw_hi = _mm512_permutex2var_ps(r2, odd, r3);
    x = vfloat16(_mm512_maskz_shuffle_f32x4(kAllLanes16, xy_lo, xy_hi, _MM_SHUFFLE(1, 0, 1, 0)));
    y = vfloat16(_mm512_maskz_shuffle_f32x4(kAllLanes16, xy_lo, xy_hi, _MM_SHUFFLE(3, 2, 3, 2)));
    z = vfloat16(_mm512_maskz_shuffle_f32x4(kAllLanes16, zw_lo, zw_hi, _MM_SHUFFLE(1, 0, 1, 0)));
    w = vfloat16(_mm512_maskz_shuffle_f32x4(kAllLanes16, zw_lo, zw_hi, _MM_SHUFFLE(3, 2, 3, 2)));
}
// Reads 16 consecutive records of 3 floats (p[0..47], nothing beyond).
// Component c of record k is element 3k + c of the 48: lanes whose element
// lies in the first 32 come from one two-source permute of the first two
// registers, the rest from a masked permute of the third.
inline void load_aos3(const float* p, vfloat16& x, vfloat16& y, vfloat16& z) {
    const __m512 r0 = _mm512_loadu_ps(p), r1 = _mm512_loadu_ps(p + 16), r2 = _mm512_loadu_ps(p + 32);
    auto component = [&](int c) {
        // Element 3k + c; permutex2var takes its index mod 32, permutexvar mod 16.
        const __m512i index = _mm512_add_epi32(
            _mm512_setr_epi32(0, 3, 6, 9, 12, 15, 18, 21, 24, 27, 30, 33, 36, 39, 42, 45), _mm512_set1_epi32(c));
        const __m512 low = _mm512_permutex2var_ps(r0, index, r1);
        const __mmask16 from_r2 = _mm512_cmpge_epi32_mask(index, _mm512_set1_epi32(32));
        return vfloat16(_mm512_mask_permutexvar_ps(low, from_r2, index, r2));
    };
    x = component(0);
    y = component(1);
    z = component(2);
}

}  // namespace TESSERA_SIMD_ISA_NS
}  // namespace tessera::simd

#endif  // TESSERA_SIMD_HAS_AVX512
