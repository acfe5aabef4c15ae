// Homogeneous clipping (pipeline.md 5): outcodes for trivial reject/accept
// and Sutherland-Hodgman against only the planes that matter.
//
// Which planes are really clipped:
//  - the user planes, near (z >= -w) and far (z <= w): always, when crossed.
//    The far plane is clipped for real (not reproduced by a depth discard),
//    so every fragment that reaches the rasterizer has z_w in [0, 1] up to
//    float rounding (the rasterizer clamps z_w to [0, 1], as the depth
//    range does).
//  - the eye plane w >= kMinW, so that 1/w is finite after clipping.
//  - the guard-band planes |x|, |y| <= g * w (raster_limits.h), only for
//    triangles leaving the guard band. The x/y frustum planes are used only
//    for trivial reject: inside the band the rasterizer scissors to the
//    viewport, so clipping never changes a pixel inside the viewport.
#pragma once

#include "setup/raster_limits.h"
#include "vertex/shaded_vertices.h"

#include <tessera/state.h>

#include <cstdint>

namespace tessera::detail {

// Clip planes as bits of an outcode; a bit is set when the vertex is outside.
enum ClipPlaneBit : std::uint32_t {
    kClipUser0 = 0,  // .. kClipUser0 + kMaxClipPlanes - 1
    kClipNear = kMaxClipPlanes,
    kClipFar,
    kClipEye,
    kClipGuardLeft,
    kClipGuardRight,
    kClipGuardBottom,
    kClipGuardTop,
    kClipLeft,  // frustum x/y planes: trivial reject only, never clipped
    kClipRight,
    kClipBottom,
    kClipTop,
};
inline constexpr std::uint32_t kFrustumXYMask =
    (1u << kClipLeft) | (1u << kClipRight) | (1u << kClipBottom) | (1u << kClipTop);
static_assert(kClipTop < 32);
// Outcode bits that need a real clip when crossed: all but the frustum x/y
// planes (inside the guard band the rasterizer scissors to the viewport).
inline constexpr std::uint32_t kRealClipMask = ~kFrustumXYMask;

// A vertex during clipping: every attribute that is interpolated linearly in
// clip space when an edge is cut. Varying slot s (shaded_vertices.h) is
// v[kVary + s]; only [0, kVary + ClipSpace::varyings) is interpolated.
struct ClipVertex {
    static constexpr int kPos = 0, kFront = 4, kBack = 8, kDist = 12;
    static constexpr int kVary = kDist + kMaxClipPlanes;
    static constexpr int kFloats = kVary + kMaxVaryings;
    float v[kFloats];
};

struct ClipSpace {
    float guard_x = 1.0f, guard_y = 1.0f;  // g: guard-band planes are |x| <= g * w
    int user_planes = 0;                   // ClipVertex::kDist + [0, user_planes) are valid
    int varyings = 0;                      // ClipVertex::kVary + [0, varyings) are valid
};

// Signed distance of v to a plane: >= 0 is inside (in double, see clip.cpp).
double plane_distance(const ClipVertex& v, int plane, const ClipSpace& cs);

// Outcode of a vertex over every plane (frustum, guard band, eye, user).
std::uint32_t clip_outcode(const ClipVertex& v, const ClipSpace& cs);

// Clips the convex polygon poly[0, n) against the planes in `planes`
// (bits of ClipPlaneBit) in increasing bit order, in place. `scratch` holds
// kMaxClipVertices entries, as does poly. Returns the new vertex count
// (0 if nothing is left). New vertices are computed from the inside endpoint
// of the cut edge, so an edge shared by two triangles is cut identically.
int clip_polygon(ClipVertex* poly, int n, std::uint32_t planes, const ClipSpace& cs, ClipVertex* scratch);

}  // namespace tessera::detail
