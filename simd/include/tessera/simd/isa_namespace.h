// The instruction-set-dependent inline namespace that holds ALL lane code.
//
// Why: inline functions are emitted as weak symbols in every translation
// unit that uses them, and the linker keeps one copy. If an AVX2 translation
// unit and a baseline one both used `tessera::simd::vfloat4::operator+`, the
// linker could keep the VEX-encoded copy for both, and the baseline code
// would die on an SSE4-only CPU. Naming the namespace after the target
// macros (what Highway does with HWY_NAMESPACE) gives every instruction-set
// group its own mangled names, so no such merge is possible.
//
// The groups are ordered from widest to narrowest; a translation unit lands
// in the first group whose macros it defines. The two project groups
// (target_avx2, target_sse4) are exactly the flag sets of
// cmake/TesseraIsa.cmake; near misses get their own names so that a copy
// compiled with fewer features is never replaced by one that needs more.
#pragma once

#if defined(__AVX512F__)
#define TESSERA_SIMD_ISA_NS target_avx512
#elif defined(__AVX2__) && defined(__FMA__) && defined(__BMI__) && defined(__BMI2__) && defined(__F16C__) && \
    defined(__LZCNT__) && defined(__POPCNT__)
#define TESSERA_SIMD_ISA_NS target_avx2
#elif defined(__AVX2__) && defined(__FMA__)
#define TESSERA_SIMD_ISA_NS target_avx2_fma_only
#elif defined(__AVX__)
#define TESSERA_SIMD_ISA_NS target_avx
#elif defined(__SSE4_2__) && defined(__POPCNT__)
#define TESSERA_SIMD_ISA_NS target_sse4
#elif defined(__SSE4_1__)
#define TESSERA_SIMD_ISA_NS target_sse41_only
#else
#define TESSERA_SIMD_ISA_NS target_base
#endif

// Which lane widths this translation unit can use.
#if defined(__SSE4_1__)
#define TESSERA_SIMD_HAS_SSE4 1
#else
#define TESSERA_SIMD_HAS_SSE4 0
#endif
#if defined(__AVX2__) && defined(__FMA__)
#define TESSERA_SIMD_HAS_AVX2 1
#else
#define TESSERA_SIMD_HAS_AVX2 0
#endif
// The isa_avx512 copy's set (cmake/TesseraIsa.cmake): F, VL, BW, DQ on top of AVX2+FMA.
#if TESSERA_SIMD_HAS_AVX2 && defined(__AVX512F__) && defined(__AVX512VL__) && defined(__AVX512BW__) && \
    defined(__AVX512DQ__)
#define TESSERA_SIMD_HAS_AVX512 1
#else
#define TESSERA_SIMD_HAS_AVX512 0
#endif
// fma() is a single-rounding fused multiply-add exactly when the target has
// FMA; elsewhere it is a*b+c with two roundings (results differ by rounding).
#if defined(__FMA__)
#define TESSERA_SIMD_FUSED_FMA 1
#else
#define TESSERA_SIMD_FUSED_FMA 0
#endif
