// White-box harness for the setup/binner/raster stages: shaded vertices
// built by hand, run through FrameBins and rasterize_tile into a Framebuffer.
#pragma once

#include "binner/frame_bins.h"
#include "setup/draw_setup.h"
#include "setup/window_vertices.h"
#include "vertex/shaded_vertices.h"

#include <tessera/device.h>
#include <tessera/framebuffer.h>

#include <glm/glm.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

namespace tessera::test {

// Shaded vertices of one draw, owned (SoA, padded as the contract asks).
struct VertexSoup {
    std::vector<float> a[4 + 4 + 4 + kMaxClipPlanes];  // clip xyzw, front rgba, back rgba, clip distances
    bool two_sided = false;
    int planes = 0;
    std::size_t count = 0;

    std::uint32_t add(glm::vec4 clip, glm::vec4 front, glm::vec4 back = glm::vec4(0),
                      std::array<float, kMaxClipPlanes> dist = {}) {
        for (int i = 0; i < 4; ++i) {
            a[i].push_back(clip[i]);
            a[4 + i].push_back(front[i]);
            a[8 + i].push_back(back[i]);
        }
        for (int i = 0; i < kMaxClipPlanes; ++i) a[12 + i].push_back(dist[std::size_t(i)]);
        return std::uint32_t(count++);
    }
    // A vertex given in window pixels (x_w, y_w) and depth z_w, with clip w.
    std::uint32_t add_window(float xw, float yw, float zw, float w, int width, int height, glm::vec4 color) {
        const float x = (xw / (float(width) * 0.5f) - 1.0f) * w;
        const float y = (yw / (float(height) * 0.5f) - 1.0f) * w;
        return add({x, y, (2.0f * zw - 1.0f) * w, w}, color);
    }
    detail::ShadedVertices view() {
        const std::size_t n = detail::padded_vertex_count(count);
        for (auto& v : a) v.resize(std::max<std::size_t>(n, 1), 0.0f);
        detail::ShadedVertices s;
        s.count = count;
        for (int i = 0; i < 4; ++i) {
            s.clip[i] = a[i].data();
            s.front[i] = a[4 + i].data();
            s.back[i] = two_sided ? a[8 + i].data() : nullptr;
        }
        for (int i = 0; i < planes; ++i) s.clip_dist[i] = a[12 + i].data();
        return s;
    }
};

struct TestDraw {
    VertexSoup* verts = nullptr;
    std::vector<std::uint32_t> indices;  // empty: 0, 1, 2, ...
    detail::DrawSetup setup;             // primitives are filled in by render()
};

struct RenderOptions {
    int tile_size = 64;
    SimdLevel level = SimdLevel::Auto;
    std::size_t chunk_triangles = 5;  // small, to exercise many chunks
    bool reverse_tiles = false;
    bool generic_kernels = false;  // DeviceOptions::generic_kernels
    // Precompute outcodes and window positions per vertex (window_vertices.h),
    // as the Device does; false: setup computes them per triangle.
    bool window_vertices = true;
    detail::ClearState clear{true, {0, 0, 0, 0}, 1.0f};
};

inline FrameStats render(Framebuffer& fb, std::vector<TestDraw>& draws, const RenderOptions& o = {}) {
    detail::FrameBins bins;
    bins.begin_frame(detail::TargetInfo{fb.width(), fb.height(), o.tile_size});
    FrameStats stats;
    std::vector<detail::ShadedVertices> views;
    views.reserve(draws.size());
    struct WindowStorage {
        std::vector<std::uint32_t> code;
        std::vector<std::int32_t> x, y;
        std::vector<float> z;
    };
    std::vector<WindowStorage> window_storage(draws.size());
    for (std::size_t d = 0; d < draws.size(); ++d) {
        TestDraw& td = draws[d];
        views.push_back(td.verts->view());
        if (o.window_vertices) {
            detail::ShadedVertices& v = views.back();
            const std::size_t n = std::max<std::size_t>(detail::padded_vertex_count(v.count), 1);
            WindowStorage& ws = window_storage[d];
            ws.code.resize(n), ws.x.resize(n), ws.y.resize(n), ws.z.resize(n);
            v.outcode = ws.code.data();
            v.window_x = ws.x.data();
            v.window_y = ws.y.data();
            v.window_z = ws.z.data();
            const SimdLevel level = o.level == SimdLevel::Auto ? detect_simd_level() : o.level;
            detail::window_vertices_for(level)(
                detail::make_window_params(td.verts->planes, fb.width(), fb.height(), td.setup.subpixel_bits), 0,
                v.count, v);
        }
        td.setup.draw_index = std::uint32_t(d);
        td.setup.two_sided = td.verts->two_sided;
        td.setup.clip_plane_count = td.verts->planes;
        td.setup.primitives.indices = td.indices.empty() ? nullptr : td.indices.data();
        td.setup.primitives.element_count = td.indices.empty() ? td.verts->count : td.indices.size();
        const std::size_t tris = detail::primitive_count(td.setup.primitives);
        const std::size_t chunks = (tris + o.chunk_triangles - 1) / o.chunk_triangles;
        const std::size_t first = bins.add_chunks(chunks);
        for (std::size_t c = 0; c < chunks; ++c)
            bins.setup_chunk(first + c, td.setup, views.back(), c * o.chunk_triangles,
                             std::min(tris, (c + 1) * o.chunk_triangles), stats);
    }
    const int tiles = bins.tiles_x() * bins.tiles_y();
    for (int i = 0; i < tiles; ++i)
        detail::rasterize_tile(bins, o.reverse_tiles ? tiles - 1 - i : i, o.clear, fb, o.level, stats,
                               o.generic_kernels);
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

inline std::vector<SimdLevel> supported_levels() {
    std::vector<SimdLevel> v{SimdLevel::Scalar};
    const SimdLevel best = detect_simd_level();
    for (SimdLevel l : {SimdLevel::SSE4, SimdLevel::AVX2, SimdLevel::AVX512})
        if (static_cast<int>(l) <= static_cast<int>(best)) v.push_back(l);
    return v;
}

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
