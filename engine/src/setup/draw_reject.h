// Whole-draw rejection before vertex shading: a draw whose object-space
// bounding box lies entirely outside one view-volume plane (or one user clip
// plane) draws nothing, so its vertices need not be shaded at all.
#pragma once

#include <tessera/device.h>

namespace tessera::detail {

// True if every vertex of draw.mesh is certainly outside one plane of the
// view volume (-w <= x, y, z <= w, w > 0) or one user clip plane. The test
// transforms the corners of the positions' bounding box (a box in all four
// homogeneous coordinates) by P * V * M in double precision: a plane that
// is negative at every corner is negative at every vertex (it is linear).
// A small relative margin keeps the answer the same as the per-triangle
// float outcodes would give. Draws with non-finite positions are never
// rejected here (their triangles must be counted as dropped).
bool draw_outside_view(const Draw& draw);

// True if the draw's viewport (DrawState::viewport) has no pixel inside a
// width x height framebuffer (also when it is empty).
bool draw_outside_viewport(const Draw& draw, int width, int height);

// True if the draw's scissor is enabled and no pixel center of a
// width x height framebuffer inside the scissor rectangle can be covered:
// the rectangle misses the framebuffer (or is empty), or the window-space
// box of the projected bounding-box corners (when all of them have w > 0)
// misses it by more than a pixel (through the draw's viewport transform).
bool draw_outside_scissor(const Draw& draw, int width, int height);

}  // namespace tessera::detail
