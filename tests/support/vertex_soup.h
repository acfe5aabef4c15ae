// Shaded vertices built by hand and run through setup and binning, for the
// white-box raster tests (tests/raster) and the setup benchmark
// (bench/setup_bench.cpp): the same arrays, window positions and chunked
// setup as the frame processor uses, in one place.
#pragma once

#include "binner/frame_bins.h"
#include "setup/draw_setup.h"
#include "setup/window_vertices.h"
#include "vertex/shaded_vertices.h"

#include <tessera/device.h>

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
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

// Owned arrays for the per-vertex outcodes and window positions that
// window_vertices() fills after vertex shading (padded like the vertices).
struct WindowVertexArrays {
    std::vector<std::uint32_t> outcode;
    std::vector<std::int32_t> x, y;
    std::vector<float> z;

    // Points v's window arrays here; window_vertices_for(level)(...) fills them.
    void attach(detail::ShadedVertices& v) {
        const std::size_t n = std::max<std::size_t>(detail::padded_vertex_count(v.count), 1);
        outcode.resize(n), x.resize(n), y.resize(n), z.resize(n);
        v.outcode = outcode.data();
        v.window_x = x.data();
        v.window_y = y.data();
        v.window_z = z.data();
    }
};

// `primitive`s over `indices`, or over the vertices 0, 1, 2, ... of a draw of
// `vertex_count` when there are none.
inline detail::PrimitiveStream primitive_stream(Primitive primitive, const std::vector<std::uint32_t>& indices,
                                                std::size_t vertex_count) {
    return {primitive, indices.empty() ? nullptr : indices.data(), indices.empty() ? vertex_count : indices.size()};
}

// Sets up and bins one draw in chunks of `chunk_triangles` triangles, as the
// frame processor hands them out (a FrameBins frame must have begun).
inline void setup_in_chunks(detail::FrameBins& bins, const detail::DrawSetup& draw,
                            const detail::ShadedVertices& verts, std::size_t chunk_triangles, FrameStats& stats) {
    const std::size_t triangles = detail::primitive_count(draw.primitives);
    const std::size_t chunks = (triangles + chunk_triangles - 1) / chunk_triangles;
    const std::size_t first = bins.add_chunks(chunks);
    for (std::size_t c = 0; c < chunks; ++c)
        bins.setup_chunk(first + c, draw, verts, c * chunk_triangles, std::min(triangles, (c + 1) * chunk_triangles),
                         stats);
}

}  // namespace tessera::test
