// tessera's SIMD lane library: everything the compile flags of this
// translation unit allow, and `native`, the widest of it.
//
//   width 1: vfloat1, vint1, vmask1 (and vdouble1 for reference pipelines)
//   width 4: vfloat4, vint4, vmask4   (SSE4.1, TESSERA_SIMD_HAS_SSE4)
//   width 8: vfloat8, vint8, vmask8   (AVX2+FMA, TESSERA_SIMD_HAS_AVX2)
//   width 16: vfloat16, vint16, vmask16 (AVX-512 F/VL/BW/DQ, TESSERA_SIMD_HAS_AVX512;
//             vmask16 is a mask register, __mmask16)
//
// Every lane type has the same operations: arithmetic operators, fma, min,
// max, abs, sqrt, rsqrt (exact), rsqrt_approx (the rsqrt instruction), rcp, floor, conversions (round_to_int ties to
// even, trunc_to_int, to_float, as_int/as_float bit casts), named
// comparisons returning masks (cmp_lt, cmp_le, cmp_gt, cmp_ge, cmp_eq,
// cmp_neq), select(mask, a, b), is_finite, is_nan, mask & | ^ ~, any/all/none,
// movemask, load/loadu/load_first/load_soa, gather (int lanes), store/storeu/store_first,
// load_aos3/load_aos4 (AoS records to SoA lanes), and log2/exp2/pow (math.h).
//
// All of it lives in an inline namespace named after the instruction set
// (isa_namespace.h), so translation units compiled with different flags
// never share an inline function.
#pragma once

#include "tessera/simd/isa_namespace.h"
#include "tessera/simd/scalar.h"
#include "tessera/simd/sse4.h"
#include "tessera/simd/avx2.h"
#include "tessera/simd/avx512.h"
#include "tessera/simd/math.h"

namespace tessera::simd {
inline namespace TESSERA_SIMD_ISA_NS {

// The lane types of one width, for kernels templated on the width.
template <int Width>
struct lanes;
template <>
struct lanes<1> {
    static constexpr int width = 1;
    using vfloat = vfloat1;
    using vint = vint1;
    using vmask = vmask1;
};
#if TESSERA_SIMD_HAS_SSE4
template <>
struct lanes<4> {
    static constexpr int width = 4;
    using vfloat = vfloat4;
    using vint = vint4;
    using vmask = vmask4;
};
#endif
#if TESSERA_SIMD_HAS_AVX2
template <>
struct lanes<8> {
    static constexpr int width = 8;
    using vfloat = vfloat8;
    using vint = vint8;
    using vmask = vmask8;
};
#endif
#if TESSERA_SIMD_HAS_AVX512
template <>
struct lanes<16> {
    static constexpr int width = 16;
    using vfloat = vfloat16;
    using vint = vint16;
    using vmask = vmask16;
};
#endif

// The widest lanes the compile flags allow.
#if TESSERA_SIMD_HAS_AVX512
using native = lanes<16>;
#elif TESSERA_SIMD_HAS_AVX2
using native = lanes<8>;
#elif TESSERA_SIMD_HAS_SSE4
using native = lanes<4>;
#else
using native = lanes<1>;
#endif

}  // namespace TESSERA_SIMD_ISA_NS
}  // namespace tessera::simd
