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

namespace {

WindowParams window_params_of(int clip_plane_count, const WindowTransform& transform) {
    const int width = transform.width, height = transform.height;
    WindowParams p;
    p.viewport = transform;
    // |x_w| reaches width + kGuardBandPixels at x = g * w: g = 1 + 2 G / width.
    p.clip_space.guard_x = float(1.0 + 2.0 * double(kGuardBandPixels) / double(width));
    p.clip_space.guard_y = float(1.0 + 2.0 * double(kGuardBandPixels) / double(height));
    p.clip_space.user_planes = clip_plane_count;
    return p;
}

}  // namespace

WindowParams make_window_params(int clip_plane_count, int width, int height, int subpixel_bits) {
    return window_params_of(clip_plane_count, make_window_transform(width, height, subpixel_bits));
}

WindowParams make_window_params(int clip_plane_count, const Viewport& viewport, int fb_width, int fb_height,
                                int subpixel_bits) {
    return window_params_of(clip_plane_count, make_window_transform(viewport, fb_width, fb_height, subpixel_bits));
}

}  // namespace tessera::detail
