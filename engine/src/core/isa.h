// Per-instruction-set compilation (see cmake/TesseraIsa.cmake).
//
// A file named *.isa.cpp is compiled four times, with TESSERA_ISA_NS set to
// isa_scalar, isa_sse4, isa_avx2, isa_avx512 and TESSERA_ISA_LEVEL to 1..4; it puts
// its code in namespace tessera::detail::TESSERA_ISA_NS. TESSERA_FOR_EACH_ISA
// declares the four copies of a kernel for the dispatchers.
#pragma once

#define TESSERA_FOR_EACH_ISA(X) X(isa_scalar) X(isa_sse4) X(isa_avx2) X(isa_avx512)
