// Dispatch of classify_triangles (triangle_batch.h).
#include "setup/triangle_batch.h"

namespace tessera::detail {

ClassifyTrianglesFn classify_triangles_for(SimdLevel level) {
    switch (level) {
        case SimdLevel::AVX512: return &isa_avx512::classify_triangles;
        case SimdLevel::AVX2: return &isa_avx2::classify_triangles;
        case SimdLevel::SSE4: return &isa_sse4::classify_triangles;
        case SimdLevel::Scalar:
        case SimdLevel::Auto: break;  // Auto is a caller error; scalar runs everywhere
    }
    return &isa_scalar::classify_triangles;
}

}  // namespace tessera::detail
