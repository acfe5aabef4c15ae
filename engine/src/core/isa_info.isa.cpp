// Which instruction set each per-ISA copy was really compiled for: lets tests
// check that the build flags of cmake/TesseraIsa.cmake took effect.
#include "core/isa_info.h"

namespace tessera::detail::TESSERA_ISA_NS {

int compiled_isa_level() {
#if defined(__AVX512F__) && defined(__AVX512VL__) && defined(__AVX512BW__) && defined(__AVX512DQ__)
    return 4;
#elif defined(__AVX2__) && defined(__FMA__)
    return 3;
#elif defined(__SSE4_1__)
    return 2;
#else
    return 1;
#endif
}

}  // namespace tessera::detail::TESSERA_ISA_NS
