// Dispatch of window_vertices (window_vertices.h) and its parameters.
#include "setup/window_vertices.h"

namespace tessera::detail {

WindowVerticesFn window_vertices_for(SimdLevel level) {
    switch (level) {
        case SimdLevel::AVX512: return &isa_avx512::window_vertices;
        case SimdLevel::AVX2: return &isa_avx2::window_vertices;
        case SimdLevel::SSE4: return &isa_sse4::window_vertices;
        case SimdLevel::Scalar:
        case SimdLevel::Auto: break;  // Auto is a caller error; scalar runs everywhere
    }
    return &isa_scalar::window_vertices;
}

WindowParams make_window_params(int clip_plane_count, int width, int height, int subpixel_bits) {
    WindowParams p;
    p.viewport = make_viewport(width, height, subpixel_bits);
    // |x_w| reaches width + kGuardBandPixels at x = g * w: g = 1 + 2 G / width.
    p.clip_space.guard_x = float(1.0 + 2.0 * double(kGuardBandPixels) / double(width));
    p.clip_space.guard_y = float(1.0 + 2.0 * double(kGuardBandPixels) / double(height));
    p.clip_space.user_planes = clip_plane_count;
    return p;
}

}  // namespace tessera::detail
