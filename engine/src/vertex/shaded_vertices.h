// Hand-off from the vertex stage to primitive setup: shaded vertices of one
// draw in structure-of-arrays form.
#pragma once

#include <tessera/state.h>

#include <cstddef>
#include <cstdint>

namespace tessera::detail {

// Arrays are allocated with room for `count` rounded up to a multiple of
// kVertexPad, so SIMD kernels may load and store whole vectors at the tail.
inline constexpr std::size_t kVertexPad = 16;

inline std::size_t padded_vertex_count(std::size_t n) { return (n + kVertexPad - 1) / kVertexPad * kVertexPad; }

struct ShadedVertices {
    std::size_t count = 0;
    float* clip[4] = {};         // clip-space x, y, z, w
    float* front[4] = {};        // front color r, g, b, a; rgb clamped to [0,1]
    float* back[4] = {};         // back color (two-sided lighting only, else null)
    float* clip_dist[kMaxClipPlanes] = {};  // p . v_e per enabled user plane (others null)

    // Written by window_vertices (setup/window_vertices.h) when not null:
    // the outcode and the snapped window position of each vertex. Null:
    // primitive setup computes them per triangle.
    std::uint32_t* outcode = nullptr;
    std::int32_t* window_x = nullptr;
    std::int32_t* window_y = nullptr;
    float* window_z = nullptr;
};

}  // namespace tessera::detail
