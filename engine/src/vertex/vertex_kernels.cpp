// Dispatch of the vertex-stage kernels: one copy per instruction set.
#include "vertex/vertex_kernels.h"

namespace tessera::detail {

VertexKernels vertex_kernels_for(SimdLevel level) {
    switch (level) {
        case SimdLevel::AVX512: return {&isa_avx512::shade_vertices};
        case SimdLevel::AVX2: return {&isa_avx2::shade_vertices};
        case SimdLevel::SSE4: return {&isa_sse4::shade_vertices};
        case SimdLevel::Scalar:
        case SimdLevel::Auto: break;  // Auto is a caller error; scalar runs everywhere
    }
    return {&isa_scalar::shade_vertices};
}

}  // namespace tessera::detail
