// Per-draw state that primitive setup and the rasterizer need, derived once
// per draw from DrawState by the frontend and kept in the frame arena until
// the frame's tiles are done.
#pragma once

#include "setup/assembly.h"
#include "texture/sampler_uniforms.h"
#include "vertex/shaded_vertices.h"

#include <tessera/state.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace tessera::detail {

struct VertexUniforms;  // vertex/vertex_uniforms.h

// A point size or line width (validated: finite, in [1, 64]) rounded to
// whole pixels, halves up, as OpenGL rounds non-antialiased sizes.
inline int whole_pixels(float size) { return std::clamp(int(std::floor(size + 0.5f)), 1, 64); }

struct DrawSetup {
    std::uint32_t draw_index = 0;  // position of the draw in the frame
    PrimitiveStream primitives;

    CullFace cull_face = CullFace::None;
    FrontFace front_face = FrontFace::CCW;
    ShadeModel shade_model = ShadeModel::Smooth;
    bool two_sided = false;        // back-facing triangles take ShadedVertices::back
    int clip_plane_count = 0;      // ShadedVertices::clip_dist[0 .. n) are valid

    bool depth_test = true;
    CompareFunc depth_func = CompareFunc::Less;
    bool depth_write = true;
    BlendMode blend = BlendMode::None;
    BlendFactor blend_src = BlendFactor::One, blend_dst = BlendFactor::Zero;
    ColorMask color_mask;
    bool logic_op_enabled = false;
    LogicOp logic_op = LogicOp::Copy;
    Stencil stencil;               // ref clamped to [0, 255]
    PolygonOffset polygon_offset;  // fill only for triangle primitives
    Viewport viewport;             // as DrawState's (-1: resolved per target by make_window_params)

    // Device knobs (DeviceOptions): screen-linear instead of perspective-
    // correct attributes; the snap grid (raster_limits.h).
    bool affine = false;
    int subpixel_bits = 8;
    VaryingLayout varyings;  // the draw's varyings (ShadedVertices::varyings)
    // ShadeModel::Phong with lighting: the draw's uniforms, for the raster's
    // per-pixel lighting (in the frame arena with the draw); null otherwise.
    const VertexUniforms* phong = nullptr;
    Fog fog;                 // color already clamped to [0, 1]
    AlphaTest alpha_test;
    Scissor scissor;         // validated: width, height >= 0
    int point_size = 1, line_width = 1;  // whole pixels (point_line_setup.h)
    // Texturing: null when off, else made once per draw (in the frame
    // arena) from DrawState::texture_unit; s, t are varyings.
    const SamplerUniforms* sampler = nullptr;
};

}  // namespace tessera::detail
