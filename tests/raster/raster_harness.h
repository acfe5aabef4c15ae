// White-box harness for the setup/binner/raster stages: shaded vertices
// built by hand (support/vertex_soup.h), run through FrameBins and
// rasterize_tile into a Framebuffer.
#pragma once

#include "support/simd_levels.h"
#include "support/vertex_soup.h"

#include <tessera/device.h>
#include <tessera/framebuffer.h>

#include <glm/glm.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

namespace tessera::test {

struct TestDraw {
    VertexSoup* verts = nullptr;
    std::vector<std::uint32_t> indices;  // empty: 0, 1, 2, ...
    detail::DrawSetup setup;             // primitives are filled in by render()
};

// A frame of one draw: `verts` as `primitive`, the rest of the setup at its defaults.
inline std::vector<TestDraw> single_draw(VertexSoup& verts, Primitive primitive = Primitive::Triangles) {
    std::vector<TestDraw> d(1);
    d[0].verts = &verts;
    d[0].setup.primitives.primitive = primitive;
    return d;
}

struct RenderOptions {
    int tile_size = 64;
    SimdLevel level = SimdLevel::Auto;
    std::size_t chunk_triangles = 5;  // small, to exercise many chunks
    bool reverse_tiles = false;
    bool generic_kernels = false;  // DeviceOptions::generic_kernels
    bool early_depth_rejection = true;  // false: the kernels skip no 8x8 block
    // Precompute outcodes and window positions per vertex (window_vertices.h),
    // as the Device does; false: setup computes them per triangle.
    bool window_vertices = true;
    // Classify triangles in SIMD batches (triangle_batch.h); false: every
    // triangle takes setup_primitive. o.level is also setup's level.
    bool triangle_batches = true;
    detail::ClearState clear{true, {0, 0, 0, 0}, 1.0f};
};

inline FrameStats render(Framebuffer& fb, std::vector<TestDraw>& draws, const RenderOptions& o = {}) {
    detail::FrameBins bins;
    bins.begin_batch(detail::TargetInfo{fb.width(), fb.height(), o.tile_size, o.level, o.triangle_batches});
    FrameStats stats;
    std::vector<detail::ShadedVertices> views;
    views.reserve(draws.size());
    std::vector<WindowVertexArrays> window_arrays(draws.size());
    for (std::size_t d = 0; d < draws.size(); ++d) {
        TestDraw& td = draws[d];
        views.push_back(td.verts->view());
        if (o.window_vertices) {
            detail::ShadedVertices& v = views.back();
            window_arrays[d].attach(v);
            const SimdLevel level = o.level == SimdLevel::Auto ? detect_simd_level() : o.level;
            detail::window_vertices_for(level)(
                detail::make_window_params(td.verts->planes, fb.width(), fb.height(), td.setup.subpixel_bits), 0,
                v.count, v);
        }
        td.setup.draw_index = std::uint32_t(d);
        td.setup.two_sided = td.verts->two_sided;
        td.setup.clip_plane_count = td.verts->planes;
        td.setup.primitives = primitive_stream(td.setup.primitives.primitive, td.indices, td.verts->count);
        setup_in_chunks(bins, td.setup, views.back(), o.chunk_triangles, stats);
    }
    const int tiles = bins.tiles_x() * bins.tiles_y();
    for (int i = 0; i < tiles; ++i)
        detail::rasterize_tile(bins, o.reverse_tiles ? tiles - 1 - i : i, o.clear, fb, o.level, stats,
                               o.generic_kernels, nullptr, o.early_depth_rejection);
    return stats;
}

struct Rgba {
    std::uint8_t r, g, b, a;
    bool operator==(const Rgba&) const = default;
};

inline Rgba pixel(const Framebuffer& fb, int x, int y) {  // window coordinates, y up
    const std::uint8_t* p = fb.color_row(y) + 4 * x;
    return Rgba{p[0], p[1], p[2], p[3]};
}

inline std::vector<std::uint8_t> bytes(const Framebuffer& fb) { return fb.read_rgba8_top_down(); }

// The spec's rule, written independently of the engine (pipeline.md 6):
// snap (x_w - 0.5) * 256 to nearest, pixel center (i, j) at (256 i, 256 j);
// a center is covered if strictly inside, or exactly on a left edge or a
// horizontal bottom edge.
struct Snapped {
    std::int64_t x, y;
};

inline Snapped snap_window(glm::vec4 clip, int width, int height) {
    const float xw = (clip.x / clip.w + 1.0f) * (float(width) * 0.5f);
    const float yw = (clip.y / clip.w + 1.0f) * (float(height) * 0.5f);
    return Snapped{std::int64_t(std::nearbyint((xw - 0.5f) * 256.0f)), std::int64_t(std::nearbyint((yw - 0.5f) * 256.0f))};
}

inline bool reference_covers(Snapped v0, Snapped v1, Snapped v2, int i, int j) {
    const auto cross = [](Snapped a, Snapped b, std::int64_t px, std::int64_t py) {
        return (b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x);
    };
    std::int64_t area = cross(v0, v1, v2.x, v2.y);
    if (area == 0) return false;
    if (area < 0) std::swap(v1, v2);  // counterclockwise: interior left of each edge
    const std::int64_t px = std::int64_t(i) * 256, py = std::int64_t(j) * 256;
    const Snapped v[3] = {v0, v1, v2};
    for (int e = 0; e < 3; ++e) {
        const Snapped a = v[e], b = v[(e + 1) % 3];
        const std::int64_t s = cross(a, b, px, py);
        if (s > 0) continue;
        if (s < 0) return false;
        // On the edge. Walking counterclockwise, a left edge goes down and a
        // bottom edge goes right.
        const bool left = b.y < a.y;
        const bool bottom = b.y == a.y && b.x > a.x;
        if (!(left || bottom)) return false;
    }
    return true;
}

}  // namespace tessera::test
