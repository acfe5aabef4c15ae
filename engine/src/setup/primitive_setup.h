// Primitive setup of one assembled triangle (pipeline.md 3-6): drop
// non-finite vertices, trivially reject or accept, clip only against the
// planes that matter, then per resulting triangle: viewport transform,
// snapping, culling by the snapped signed area, two-sided color choice and
// window-space setup into TriangleRecords.
#pragma once

#include "setup/clip.h"
#include "setup/draw_setup.h"
#include "setup/raster_limits.h"
#include "setup/triangle_record.h"
#include "setup/triangle_setup.h"
#include "vertex/shaded_vertices.h"

#include <tessera/device.h>

#include <array>
#include <cstddef>
#include <cstdint>

namespace tessera::detail {

// Per-draw constants of setup.
struct PrimitiveContext {
    const DrawSetup* draw = nullptr;
    const ShadedVertices* verts = nullptr;
    Viewport viewport;
    ClipSpace clip_space;
    bool two_sided = false;  // back-facing triangles take verts->back
    bool smooth = true;
    bool affine = false;  // DrawSetup::affine
    // Phong with two-sided lighting: back faces keep the (unlit) front
    // colors and are marked kTriangleBackFace for the raster to light.
    bool phong_back_faces = false;
};

PrimitiveContext make_primitive_context(const DrawSetup& draw, const ShadedVertices& verts, int width, int height);

// A clipped triangle becomes a fan of at most this many triangles.
inline constexpr int kMaxTrianglesPerPrimitive = kMaxClipVertices - 2;

// Sets up primitive `t` of the draw (points and lines: point_line_setup.h)
// into out[0 .. returned count), and the varying planes of record r into
// out_varyings[r * n .. (r + 1) * n), n = draw->varyings.count (out_varyings
// may be null when n == 0). For a triangle, adds to
// stats: triangles_dropped, _culled, _clipped, _rejected, _drawn (not
// triangles_in). A triangle counts as drawn if at least one of its pieces
// survives culling, even when it covers no pixel center (then no record).
int setup_primitive(const PrimitiveContext& ctx, std::size_t t, TriangleRecord* out, FrameStats& stats,
                    AttributePlane* out_varyings = nullptr);

// A kTriangleSmall triangle of a batch (triangle_batch.h), vertices idx of
// the draw, from twice its signed area and its coverage relative to its box
// origin (x0, y0) (bit 8 r + c: pixel (x0 + c, y0 + r)): the BlockRecords
// of the up to 4 blocks it covers, which draw the same pixels as the record
// setup_primitive gives it (make_block_record). Returns their count (1..4).
// Draws without varyings only.
int setup_small_triangle(const PrimitiveContext& ctx, const std::array<std::uint32_t, 3>& idx, std::int32_t area2,
                         std::uint64_t coverage, int x0, int y0, BlockRecord out[4]);

}  // namespace tessera::detail
