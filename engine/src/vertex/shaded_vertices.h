// Hand-off from the vertex stage to primitive setup: shaded vertices of one
// draw in structure-of-arrays form, with its optional varyings.
#pragma once

#include <tessera/state.h>

#include <cstddef>
#include <cstdint>

namespace tessera::detail {

// Arrays are allocated with room for `count` rounded up to a multiple of
// kVertexPad, so SIMD kernels may load and store whole vectors at the tail.
inline constexpr std::size_t kVertexPad = 16;

inline std::size_t padded_vertex_count(std::size_t n) { return (n + kVertexPad - 1) / kVertexPad * kVertexPad; }

// Varyings: per-vertex floats besides position and color that every
// fragment receives interpolated perspective-correctly (pipeline.md 6), e.g.
// the fog depth, texture coordinates, Phong's normal and eye position.
// A draw uses a set of kinds (VaryingLayout::kinds, decided once per draw by
// varying_kinds_of() in vertex/varyings.cpp); the used kinds are packed in
// kind order into slots 0 .. count-1, and only those cost anything: a draw
// without varyings allocates, clips, sets up and rasterizes exactly as
// before (its TriangleRecord stays 288 bytes, the planes of varyings live in
// a side array, binner/frame_bins_impl.h).
//
// The path of a varying, slot s:
//   vertex stage  ShadedVertices::varying[s][i]   (shade_vertices.isa.cpp)
//   clipping      ClipVertex::v[kVary + s]        (setup/clip.h, interpolated like colors)
//   setup         AttributePlane of value * q     (setup/triangle_setup.cpp, side array)
//   raster        PixelVaryings::at(s): lane values, (v q) / q per pixel (raster/pixel_varyings.h)
// Flat shading does not apply to varyings (OpenGL flat-shades colors only).
//
// To add a varying (say texture coordinates s, t from Mesh::texcoords):
//   1. its kinds exist below (kVaryingTexS, kVaryingTexT); add one if not;
//   2. varying_kinds_of(): set its bits when the draw needs it;
//   3. shade_vertices.isa.cpp, write_varyings(): store its value for each
//      vertex in out.varying[layout.slot[kind]] (input arrays in VertexInput);
//   4. in the pixel stage, read it as pv.at(ps.varyings.slot[kind]).
// Clipping, setup and binning need no change.
enum VaryingKind : int {
    kVaryingFogDepth = 0,   // z_e / w_e, signed: the fog stage takes |.| per fragment
    kVaryingTexS,           // texture coordinates
    kVaryingTexT,
    kVaryingNormalX,        // eye-space normal (per-pixel lighting)
    kVaryingNormalY,
    kVaryingNormalZ,
    kVaryingEyeX,           // eye-space position / w (per-pixel lighting)
    kVaryingEyeY,
    kVaryingEyeZ,
    kVaryingKinds,
};
inline constexpr int kMaxVaryings = kVaryingKinds;

struct VaryingLayout {
    std::uint32_t kinds = 0;  // bit k: VaryingKind k is used
    int count = 0;            // popcount(kinds): slots 0 .. count-1
    std::int8_t slot[kVaryingKinds] = {-1, -1, -1, -1, -1, -1, -1, -1, -1};  // -1: not used

    bool has(VaryingKind k) const { return (kinds >> k) & 1u; }
};

// Packs the kinds in kind order.
inline VaryingLayout make_varying_layout(std::uint32_t kinds) {
    VaryingLayout l;
    l.kinds = kinds;
    for (int k = 0; k < kVaryingKinds; ++k)
        if ((kinds >> k) & 1u) l.slot[k] = std::int8_t(l.count++);
    return l;
}

struct ShadedVertices {
    std::size_t count = 0;
    float* clip[4] = {};         // clip-space x, y, z, w
    float* front[4] = {};        // front color r, g, b, a; rgb clamped to [0,1] (Phong: the unlit vertex color)
    float* back[4] = {};         // back color (two-sided lighting only, not Phong; else null)
    float* clip_dist[kMaxClipPlanes] = {};  // p . v_e per enabled user plane (others null)

    // Written by window_vertices (setup/window_vertices.h) when not null:
    // the outcode and the snapped window position of each vertex. Null:
    // primitive setup computes them per triangle.
    std::uint32_t* outcode = nullptr;
    std::int32_t* window_x = nullptr;
    std::int32_t* window_y = nullptr;
    float* window_z = nullptr;
    VaryingLayout varyings;
    float* varying[kMaxVaryings] = {};      // slots 0 .. varyings.count-1 (others null)
};

}  // namespace tessera::detail
