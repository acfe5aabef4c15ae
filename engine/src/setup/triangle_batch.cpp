// Dispatch of the batch kernels (triangle_batch.h).
#include "setup/triangle_batch.h"

namespace tessera::detail {

TriangleBatchKernels triangle_batch_kernels_for(SimdLevel level) {
#define TESSERA_BATCH_KERNELS(ns) TriangleBatchKernels{&ns::classify_triangles, &ns::small_triangle_blocks}
    switch (level) {
        case SimdLevel::AVX512: return TESSERA_BATCH_KERNELS(isa_avx512);
        case SimdLevel::AVX2: return TESSERA_BATCH_KERNELS(isa_avx2);
        case SimdLevel::SSE4: return TESSERA_BATCH_KERNELS(isa_sse4);
        case SimdLevel::Scalar:
        case SimdLevel::Auto: break;  // Auto is a caller error; scalar runs everywhere
    }
    return TESSERA_BATCH_KERNELS(isa_scalar);
#undef TESSERA_BATCH_KERNELS
}

}  // namespace tessera::detail
