// The lane operations the tile rasterizer needs, for the instruction set
// this translation unit is compiled for: 8 lanes (AVX2), 4 (SSE4.1) or 1.
// Include ONLY from *.isa.cpp files (its types live in TESSERA_ISA_NS).
//
// Every operation is one IEEE single-precision operation per lane (no FMA,
// no approximate reciprocal), so all levels compute bit-identical values.
#pragma once

#ifndef TESSERA_ISA_NS
#error "pixel_lanes.h is for *.isa.cpp files only"
#endif

#include <tessera/simd/isa_lanes.h>
#include <tessera/state.h>

#include <cmath>
#include <cstdint>
#include <cstring>

#if TESSERA_ISA_LEVEL >= 2
#include <immintrin.h>
#endif

namespace tessera::detail::TESSERA_ISA_NS {

#if TESSERA_ISA_LEVEL >= 3

struct Lanes {
    static constexpr int N = 8;
    using F = __m256;
    using I = __m256i;  // also the mask type: all ones or zero per lane

    static F fsplat(float v) { return _mm256_set1_ps(v); }
    static F iota() { return _mm256_setr_ps(0, 1, 2, 3, 4, 5, 6, 7); }
    static F add(F a, F b) { return _mm256_add_ps(a, b); }
    static F sub(F a, F b) { return _mm256_sub_ps(a, b); }
    static F mul(F a, F b) { return _mm256_mul_ps(a, b); }
    static F div(F a, F b) { return _mm256_div_ps(a, b); }
    static F clamp01(F a) { return _mm256_min_ps(_mm256_max_ps(a, _mm256_setzero_ps()), _mm256_set1_ps(1.0f)); }
    static F fload(const float* p) { return _mm256_loadu_ps(p); }
    static void fstore(float* p, F v) { _mm256_storeu_ps(p, v); }
    static F fselect(I m, F a, F b) { return _mm256_blendv_ps(b, a, _mm256_castsi256_ps(m)); }
    static F fmin(F a, F b) { return _mm256_min_ps(a, b); }
    static F fmax(F a, F b) { return _mm256_max_ps(a, b); }
    static F bits_to_float(I a) { return _mm256_castsi256_ps(a); }
    static F fabs(F a) { return _mm256_andnot_ps(_mm256_set1_ps(-0.0f), a); }

    static I isplat(std::int32_t v) { return _mm256_set1_epi32(v); }
    static I iota_times(std::int32_t step) {
        return _mm256_mullo_epi32(_mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7), _mm256_set1_epi32(step));
    }
    static I iload(const std::uint32_t* p) { return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p)); }
    static void istore(std::uint32_t* p, I v) { _mm256_storeu_si256(reinterpret_cast<__m256i*>(p), v); }
    static I iadd(I a, I b) { return _mm256_add_epi32(a, b); }
    static I ior(I a, I b) { return _mm256_or_si256(a, b); }
    static I iand(I a, I b) { return _mm256_and_si256(a, b); }
    static I ixor(I a, I b) { return _mm256_xor_si256(a, b); }
    static I imin(I a, I b) { return _mm256_min_epi32(a, b); }
    static I imul(I a, I b) { return _mm256_mullo_epi32(a, b); }
    static I isub(I a, I b) { return _mm256_sub_epi32(a, b); }
    template <int k> static I shl(I a) { return _mm256_slli_epi32(a, k); }
    template <int k> static I shr(I a) { return _mm256_srli_epi32(a, k); }
    static I iselect(I m, I a, I b) { return _mm256_blendv_epi8(b, a, m); }
    static I round_to_int(F a) { return _mm256_cvtps_epi32(a); }  // nearest, ties to even
    static F to_float(I a) { return _mm256_cvtepi32_ps(a); }

    static I compare(CompareFunc f, F a, F b) {
        __m256 m;
        switch (f) {
            case CompareFunc::Never: return _mm256_setzero_si256();
            case CompareFunc::Less: m = _mm256_cmp_ps(a, b, _CMP_LT_OQ); break;
            case CompareFunc::Equal: m = _mm256_cmp_ps(a, b, _CMP_EQ_OQ); break;
            case CompareFunc::LEqual: m = _mm256_cmp_ps(a, b, _CMP_LE_OQ); break;
            case CompareFunc::Greater: m = _mm256_cmp_ps(a, b, _CMP_GT_OQ); break;
            case CompareFunc::NotEqual: m = _mm256_cmp_ps(a, b, _CMP_NEQ_UQ); break;
            case CompareFunc::GEqual: m = _mm256_cmp_ps(a, b, _CMP_GE_OQ); break;
            default: return _mm256_set1_epi32(-1);
        }
        return _mm256_castps_si256(m);
    }
    static I from_bits(unsigned bits) {
        const __m256i lane_bit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
        return _mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32(int(bits)), lane_bit), lane_bit);
    }
    static unsigned sign_bits(I a) { return unsigned(_mm256_movemask_ps(_mm256_castsi256_ps(a))); }
};

#elif TESSERA_ISA_LEVEL == 2

struct Lanes {
    static constexpr int N = 4;
    using F = __m128;
    using I = __m128i;

    static F fsplat(float v) { return _mm_set1_ps(v); }
    static F iota() { return _mm_setr_ps(0, 1, 2, 3); }
    static F add(F a, F b) { return _mm_add_ps(a, b); }
    static F sub(F a, F b) { return _mm_sub_ps(a, b); }
    static F mul(F a, F b) { return _mm_mul_ps(a, b); }
    static F div(F a, F b) { return _mm_div_ps(a, b); }
    static F clamp01(F a) { return _mm_min_ps(_mm_max_ps(a, _mm_setzero_ps()), _mm_set1_ps(1.0f)); }
    static F fload(const float* p) { return _mm_loadu_ps(p); }
    static void fstore(float* p, F v) { _mm_storeu_ps(p, v); }
    static F fselect(I m, F a, F b) { return _mm_blendv_ps(b, a, _mm_castsi128_ps(m)); }
    static F fmin(F a, F b) { return _mm_min_ps(a, b); }
    static F fmax(F a, F b) { return _mm_max_ps(a, b); }
    static F bits_to_float(I a) { return _mm_castsi128_ps(a); }
    static F fabs(F a) { return _mm_andnot_ps(_mm_set1_ps(-0.0f), a); }

    static I isplat(std::int32_t v) { return _mm_set1_epi32(v); }
    static I iota_times(std::int32_t step) {
        return _mm_mullo_epi32(_mm_setr_epi32(0, 1, 2, 3), _mm_set1_epi32(step));
    }
    static I iload(const std::uint32_t* p) { return _mm_loadu_si128(reinterpret_cast<const __m128i*>(p)); }
    static void istore(std::uint32_t* p, I v) { _mm_storeu_si128(reinterpret_cast<__m128i*>(p), v); }
    static I iadd(I a, I b) { return _mm_add_epi32(a, b); }
    static I ior(I a, I b) { return _mm_or_si128(a, b); }
    static I iand(I a, I b) { return _mm_and_si128(a, b); }
    static I ixor(I a, I b) { return _mm_xor_si128(a, b); }
    static I imin(I a, I b) { return _mm_min_epi32(a, b); }
    static I imul(I a, I b) { return _mm_mullo_epi32(a, b); }
    static I isub(I a, I b) { return _mm_sub_epi32(a, b); }
    template <int k> static I shl(I a) { return _mm_slli_epi32(a, k); }
    template <int k> static I shr(I a) { return _mm_srli_epi32(a, k); }
    static I iselect(I m, I a, I b) { return _mm_blendv_epi8(b, a, m); }
    static I round_to_int(F a) { return _mm_cvtps_epi32(a); }
    static F to_float(I a) { return _mm_cvtepi32_ps(a); }

    static I compare(CompareFunc f, F a, F b) {
        __m128 m;
        switch (f) {
            case CompareFunc::Never: return _mm_setzero_si128();
            case CompareFunc::Less: m = _mm_cmplt_ps(a, b); break;
            case CompareFunc::Equal: m = _mm_cmpeq_ps(a, b); break;
            case CompareFunc::LEqual: m = _mm_cmple_ps(a, b); break;
            case CompareFunc::Greater: m = _mm_cmpgt_ps(a, b); break;
            case CompareFunc::NotEqual: m = _mm_cmpneq_ps(a, b); break;
            case CompareFunc::GEqual: m = _mm_cmpge_ps(a, b); break;
            default: return _mm_set1_epi32(-1);
        }
        return _mm_castps_si128(m);
    }
    static I from_bits(unsigned bits) {
        const __m128i lane_bit = _mm_setr_epi32(1, 2, 4, 8);
        return _mm_cmpeq_epi32(_mm_and_si128(_mm_set1_epi32(int(bits)), lane_bit), lane_bit);
    }
    static unsigned sign_bits(I a) { return unsigned(_mm_movemask_ps(_mm_castsi128_ps(a))); }
};

#else

struct Lanes {
    static constexpr int N = 1;
    using F = float;
    using I = std::int32_t;  // masks are 0 or -1

    static F fsplat(float v) { return v; }
    static F iota() { return 0.0f; }
    static F add(F a, F b) { return a + b; }
    static F sub(F a, F b) { return a - b; }
    static F mul(F a, F b) { return a * b; }
    static F div(F a, F b) { return a / b; }
    static F clamp01(F a) {
        // Same results as min(max(a, 0), 1) of SSE for every non-NaN a.
        a = a > 0.0f ? a : 0.0f;
        return a < 1.0f ? a : 1.0f;
    }
    static F fload(const float* p) { return *p; }
    static void fstore(float* p, F v) { *p = v; }
    static F fselect(I m, F a, F b) { return m ? a : b; }
    // As SSE's min/max: the second operand when either is NaN.
    static F fmin(F a, F b) { return a < b ? a : b; }
    static F fmax(F a, F b) { return a > b ? a : b; }
    static F fabs(F a) { return std::fabs(a); }
    static F bits_to_float(I a) {
        F f;
        std::memcpy(&f, &a, sizeof f);
        return f;
    }

    static I isplat(std::int32_t v) { return v; }
    static I iota_times(std::int32_t) { return 0; }
    static I iload(const std::uint32_t* p) { return std::int32_t(*p); }
    static void istore(std::uint32_t* p, I v) { *p = std::uint32_t(v); }
    static I iadd(I a, I b) { return std::int32_t(std::uint32_t(a) + std::uint32_t(b)); }
    static I ior(I a, I b) { return a | b; }
    static I iand(I a, I b) { return a & b; }
    static I ixor(I a, I b) { return a ^ b; }
    static I imin(I a, I b) { return a < b ? a : b; }
    static I imul(I a, I b) { return std::int32_t(std::uint32_t(a) * std::uint32_t(b)); }
    static I isub(I a, I b) { return std::int32_t(std::uint32_t(a) - std::uint32_t(b)); }
    template <int k> static I shl(I a) { return std::int32_t(std::uint32_t(a) << k); }
    template <int k> static I shr(I a) { return std::int32_t(std::uint32_t(a) >> k); }
    static I iselect(I m, I a, I b) { return m ? a : b; }
    static I round_to_int(F a) { return std::int32_t(std::nearbyint(a)); }  // default mode: ties to even
    static F to_float(I a) { return float(a); }

    static I compare(CompareFunc f, F a, F b) {
        bool r;
        switch (f) {
            case CompareFunc::Never: r = false; break;
            case CompareFunc::Less: r = a < b; break;
            case CompareFunc::Equal: r = a == b; break;
            case CompareFunc::LEqual: r = a <= b; break;
            case CompareFunc::Greater: r = a > b; break;
            case CompareFunc::NotEqual: r = a != b; break;
            case CompareFunc::GEqual: r = a >= b; break;
            default: r = true; break;
        }
        return r ? -1 : 0;
    }
    static I from_bits(unsigned bits) { return (bits & 1u) ? -1 : 0; }
    static unsigned sign_bits(I a) { return a < 0 ? 1u : 0u; }
};

#endif

// The simd library's float lanes of the same width (8 on AVX2 and AVX-512,
// 4 on SSE4.1, 1 scalar): what code written over simd/'s lane types
// (vertex/lighting.h, texture/texture_sampling.h, simd/math.h) runs on in
// the kernels; SimdFloat(l) and .v convert, at no cost.
using SimdFloat = simd::isa_lanes_max8::vfloat;
static_assert(SimdFloat::width == Lanes::N, "the simd lanes are the raster's lanes");

}  // namespace tessera::detail::TESSERA_ISA_NS
