// Setup of points and lines (pipeline.md 3-6, scene-format.md "Points,
// lines, ..."): clipping as OpenGL does it, then expansion into screen-space
// quads that are handed to the tile workers as ordinary TriangleRecords (two
// per quad, through setup_triangle), so the binner, the rasterizer and the
// fill rule are shared with triangles.
//
//  - A point is kept or dropped by its center (view volume, near/far, user
//    planes). Size s (whole pixels) covers the s x s pixel centers of the
//    square of side s centered on it; a square edge exactly through a row or
//    column of centers takes the right/top one, as OpenGL's formula does
//    (odd s: centered on pixel floor(x_w); even s: on corner floor(x_w + 1/2)).
//  - A line is clipped in homogeneous space to a shorter line (parametric,
//    attributes interpolated in clip space), then snapped like a triangle.
//    Its pixels are columns along the major axis (x when |dx| >= |dy|):
//    the columns of the diamond-exit rule (GL ES 1.1 3.4.1, a fragment is
//    produced where the segment meets the pixel's diamond |x - x_c| + |y -
//    y_c| < 1/2, except the diamond holding the end point), decided exactly
//    on the 1/256 grid. In each column, the `width` pixels whose centers lie
//    within width/2 of the line along the minor axis: a parallelogram with
//    edges at pixel boundaries across the major axis. Attributes vary along
//    the major axis only (as llvmpipe interpolates lines): depth linearly,
//    colors perspective-correctly; flat shading takes the last vertex.
#pragma once

#include "setup/primitive_setup.h"

#include <cstddef>

namespace tessera::detail {

// Records one point or line can give: a parallelogram and two single
// columns, each two triangles.
inline constexpr int kMaxPointLineRecords = 6;
static_assert(kMaxPointLineRecords <= kMaxTrianglesPerPrimitive);

// Quads reach at most this far beyond a clipped line's end points or a
// point's center (half of the largest width, plus one added column).
inline constexpr std::int64_t kMaxWidePixels = 64 / 2 + 1;
static_assert(kMaxWidePixels < kGuardBandSlack, "wide points and lines stay within the snapped bound");

// Sets up point or line `t` of the draw (its primitive is Points, Lines,
// LineStrip or LineLoop) into out[0 .. returned count). Adds to stats, with
// a point or a line counted as one "triangle": triangles_dropped (non-finite
// position), _clipped and _rejected (outside the view volume: a point by its
// center, a line entirely outside one plane or clipped to nothing),
// _clipped alone (a line that needed a real clip), _culled (a zero-length
// line after snapping), _drawn (the rest, even when no pixel center is hit).
// Varying planes go to out_varyings as for setup_primitive (null when the
// draw has none).
int setup_point_or_line(const PrimitiveContext& ctx, std::size_t t, TriangleRecord* out, FrameStats& stats,
                        AttributePlane* out_varyings);

}  // namespace tessera::detail
