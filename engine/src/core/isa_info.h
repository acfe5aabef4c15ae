#pragma once

#include "core/isa.h"

namespace tessera::detail {

// 1 scalar (baseline x86-64), 2 SSE4.1, 3 AVX2+FMA, 4 AVX-512: what the compiler targeted.
#define TESSERA_DECLARE_ISA_INFO(ns) namespace ns { int compiled_isa_level(); }
TESSERA_FOR_EACH_ISA(TESSERA_DECLARE_ISA_INFO)
#undef TESSERA_DECLARE_ISA_INFO

}  // namespace tessera::detail
