#include "raster/raster_kernels.h"

namespace tessera::detail {

DrawTrianglesFn select_draw_triangles(SimdLevel level, const PixelState& ps) {
    if (level == SimdLevel::Auto) level = detect_simd_level();
    switch (level) {
        case SimdLevel::AVX512: return isa_avx512::select_draw_triangles(ps);
        case SimdLevel::AVX2: return isa_avx2::select_draw_triangles(ps);
        case SimdLevel::SSE4: return isa_sse4::select_draw_triangles(ps);
        case SimdLevel::Scalar:
        case SimdLevel::Auto: break;
    }
    return isa_scalar::select_draw_triangles(ps);
}

}  // namespace tessera::detail
