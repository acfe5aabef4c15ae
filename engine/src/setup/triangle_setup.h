// Window-space triangle setup (pipeline.md 6): viewport transform, snapping
// to the 1/256-pixel grid, signed area, edge functions with the fill rule,
// bounding box and attribute planes.
#pragma once

#include "setup/raster_limits.h"
#include "setup/triangle_record.h"

#include <tessera/state.h>

#include <cstdint>

namespace tessera::detail {

// The viewport transform of a draw (DrawState::viewport, resolved) and the
// pixels it may touch.
struct WindowTransform {
    int width = 0, height = 0;                    // the viewport's size
    float half_width = 0.0f, half_height = 0.0f;  // width / 2, height / 2 (exact in float)
    float offset_x = 0.0f, offset_y = 0.0f;       // the viewport's corner (exact: |x| <= 2^24)
    float depth_near = 0.0f, depth_scale = 1.0f;  // z_w = depth_near + depth_scale * (z_ndc + 1) / 2
    int subpixel_bits = kSubpixelBits;            // snap grid: 8, or 4 (DeviceOptions::subpixel_bits)
    // The pixels a draw may touch: [x0, x1) x [y0, y1), the viewport inside
    // the framebuffer, intersected with the draw's scissor. Triangle boxes
    // are clipped to it, so viewport and scissor cost nothing per pixel.
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    // Polygon offset (DrawState::polygon_offset, triangles only): setup_triangle
    // adds factor * max depth slope + units * r to z (r: polygon_offset_unit).
    bool polygon_offset = false;
    float offset_factor = 0.0f, offset_units = 0.0f;
};

// The whole width x height framebuffer as viewport, depth range [0, 1].
WindowTransform make_window_transform(int width, int height, int subpixel_bits = kSubpixelBits);
// `viewport` (resolved: width, height >= 1; it must overlap the framebuffer,
// so that |x|, |y| < 16384 and the guard band's bounds hold, raster_limits.h)
// in a fb_width x fb_height framebuffer.
WindowTransform make_window_transform(const Viewport& viewport, int fb_width, int fb_height,
                                      int subpixel_bits = kSubpixelBits);
// vp's pixel rectangle intersected with the scissor rectangle (x, y, w, h);
// empty (x0 >= x1 or y0 >= y1) when they do not overlap.
void apply_scissor(WindowTransform& vp, int x, int y, int width, int height);

// A vertex after perspective division and snapping.
struct WindowVertex {
    std::int32_t x, y;  // snapped: round_to_nearest_even((x_w - 0.5) * 256), pixel centers are integers * 256
                        // (4 subpixel bits: round_to_nearest_even((x_w - 0.5) * 16) * 16)
    float z;            // z_w = depth_near + depth_scale * ((z_ndc + 1) / 2)
    float w;            // clip w (> 0 after clipping)
};

// The minimum resolvable difference r of PolygonOffset (state.h) for a
// triangle whose largest window |z| is max_abs_z: 2^(e - 23), e its exponent
// (e of FLT_MIN for 0 and denormals).
double polygon_offset_unit(float max_abs_z);

// x_w = (x/w + 1) * width/2 + offset_x etc., computed in float as pipeline.md
// 6 writes it (the offsets and depth range added after: with the defaults the
// same bits), then snapped as llvmpipe does. Precondition: w >= kMinW and the vertex
// within the guard band (raster_limits.h), so the snapped values fit.
WindowVertex to_window(float x, float y, float z, float w, const WindowTransform& vp);

// Twice the signed area in snapped units (exact): > 0 counterclockwise.
inline std::int64_t signed_area2(const WindowVertex& a, const WindowVertex& b, const WindowVertex& c) {
    return std::int64_t(b.x - a.x) * std::int64_t(c.y - a.y) - std::int64_t(c.x - a.x) * std::int64_t(b.y - a.y);
}

// The inner side of edge p -> q of a counterclockwise triangle, with the
// fill rule folded in: a center exactly on the edge is inside only for a
// left edge (interior at larger x: a > 0) or a horizontal bottom edge
// (interior at larger y: a == 0, b > 0).
EdgeFunction make_edge(std::int32_t px, std::int32_t py, std::int32_t qx, std::int32_t qy);

inline std::int64_t edge_at(const EdgeFunction& e, std::int64_t x, std::int64_t y) {
    return std::int64_t(e.a) * x + std::int64_t(e.b) * y + e.c;
}

// Fills `out` for the triangle v[0..2] (area2 != 0, either winding) with
// per-vertex colors colors[i][0..3] (smooth) or the constant flat_color,
// and, when varying_count > 0, varying_out[0 .. varying_count) with the
// planes of varyings[i][0 .. varying_count) times q (always perspective-
// correct, also for flat shading). Returns false if no pixel center of the
// viewport's pixel rectangle is covered (the bounding box is empty, or it
// lies in one 8x8 block and no center in it is covered), in which case the
// outputs are not usable.
bool setup_triangle(const WindowVertex v[3], std::int64_t area2, const float* const colors[3],
                    const float* flat_color, bool smooth, const WindowTransform& vp, TriangleRecord& out,
                    const float* const varyings[3] = nullptr, int varying_count = 0,
                    AttributePlane* varying_out = nullptr);

// The compact form of a kTriangleBlockMask record (triangle_record.h).
BlockRecord make_block_record(const TriangleRecord& t);
// The part of record t's pixels `mask` inside the block whose first pixel is
// (bx, by): what the kernels compute for that block from t (its planes and
// depth bounds), so drawing it draws the same pixels as t does there.
BlockRecord make_block_record(const TriangleRecord& t, int bx, int by, std::uint64_t mask);

}  // namespace tessera::detail
