// The lanes of an *.isa.cpp copy, chosen by its TESSERA_ISA_LEVEL (1 scalar,
// 2 SSE4.1, 3 AVX2, 4 AVX-512; see cmake/TesseraIsa.cmake), not by whatever
// the compiler would allow: each copy must do what its level promises, and
// the scalar copy must stay scalar even in a build with wider default flags.
//
// Level 4 has 16 lanes. Kernels that want the AVX2 width on the AVX-512
// copy too (256-bit lanes, e.g. to keep a tile layout of 8 pixels) use
// isa_lanes_max8, which is isa_lanes capped at 8.
#pragma once

#include "tessera/simd/simd.h"

namespace tessera::simd {
inline namespace TESSERA_SIMD_ISA_NS {

constexpr int width_for_isa_level(int level) { return level >= 4 ? 16 : level == 3 ? 8 : level == 2 ? 4 : 1; }

template <int Level>
using lanes_for_isa_level = lanes<width_for_isa_level(Level)>;

#if defined(TESSERA_ISA_LEVEL)
static_assert(TESSERA_ISA_LEVEL < 2 || TESSERA_SIMD_HAS_SSE4, "ISA level 2 needs -msse4.1");
static_assert(TESSERA_ISA_LEVEL < 3 || TESSERA_SIMD_HAS_AVX2, "ISA level 3 needs -mavx2 -mfma");
static_assert(TESSERA_ISA_LEVEL < 4 || TESSERA_SIMD_HAS_AVX512, "ISA level 4 needs -mavx512f/vl/bw/dq");
using isa_lanes = lanes_for_isa_level<TESSERA_ISA_LEVEL>;
using isa_lanes_max8 = lanes_for_isa_level<(TESSERA_ISA_LEVEL < 3 ? TESSERA_ISA_LEVEL : 3)>;
#endif

}  // namespace TESSERA_SIMD_ISA_NS
}  // namespace tessera::simd
