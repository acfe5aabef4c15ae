// Primitive setup of one assembled triangle (pipeline.md 3-6): drop
// non-finite vertices, trivially reject or accept, clip only against the
// planes that matter, then per resulting triangle: viewport transform,
// snapping, culling by the snapped signed area, two-sided color choice and
// window-space setup into TriangleRecords.
#pragma once

#include "setup/clip.h"
#include "setup/draw_setup.h"
#include "setup/raster_limits.h"
#include "setup/triangle_batch.h"
#include "setup/triangle_record.h"
#include "setup/triangle_setup.h"
#include "vertex/shaded_vertices.h"

#include <tessera/device.h>

#include <cstddef>

namespace tessera::detail {

// Per-draw constants of setup.
struct PrimitiveContext {
    const DrawSetup* draw = nullptr;
    const ShadedVertices* verts = nullptr;
    WindowTransform viewport;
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

// The batch kernels' view of a draw (triangle_batch.h); the context's
// verts need outcodes and window positions.
TriangleBatchInputs make_batch_inputs(const PrimitiveContext& ctx);

}  // namespace tessera::detail
