// Per-vertex part of primitive setup, done once per vertex right after
// vertex shading instead of three times per triangle: the clip outcode and
// the window position (viewport transform and 1/256-pixel snap). Primitive
// setup reads them for triangles that need no real clip (most of them);
// the others take the clip path, which recomputes the same values from the
// clip positions (clip.h, triangle_setup.h).
#pragma once

#include "core/isa.h"
#include "setup/clip.h"
#include "setup/triangle_setup.h"
#include "vertex/shaded_vertices.h"

#include <tessera/device.h>

#include <cstddef>
#include <cstdint>

namespace tessera::detail {

// Outcode bit of a vertex with a non-finite clip position (pipeline.md 3:
// its triangles are dropped and counted). Not a plane of ClipPlaneBit.
inline constexpr std::uint32_t kClipNonFinite = 1u << 31;
static_assert(kClipTop < 31);

struct WindowParams {
    WindowTransform viewport;
    ClipSpace clip_space;
};

// Fills out.outcode, window_x, window_y, window_z for vertices
// [first, first + count) (first a multiple of kVertexPad; whole vectors up to
// padded_vertex_count(first + count) may be written). outcode is
// clip_outcode() of the vertex (| kClipNonFinite when x, y, z or w is not
// finite); window_* is to_window() of the vertex when no eye or guard-band
// bit is set (the precondition of to_window), else 0. Bit-identical at every
// instruction set: the same IEEE operations as clip_outcode and to_window.
using WindowVerticesFn = void (*)(const WindowParams& p, std::size_t first, std::size_t count,
                                  ShadedVertices& out);

#define TESSERA_DECLARE_WINDOW_KERNELS(ns)                                                       \
    namespace ns {                                                                               \
    void window_vertices(const WindowParams& p, std::size_t first, std::size_t count, ShadedVertices& out); \
    }
TESSERA_FOR_EACH_ISA(TESSERA_DECLARE_WINDOW_KERNELS)
#undef TESSERA_DECLARE_WINDOW_KERNELS

// level must not be Auto.
WindowVerticesFn window_vertices_for(SimdLevel level);

// The parameters for a draw drawn into a width x height viewport, snapped
// to subpixel_bits (DeviceOptions::subpixel_bits).
WindowParams make_window_params(int clip_plane_count, int width, int height, int subpixel_bits = kSubpixelBits);
// The same for `viewport` (resolved, overlapping the framebuffer: see
// make_window_transform) in a fb_width x fb_height framebuffer: the guard
// band is the viewport's.
WindowParams make_window_params(int clip_plane_count, const Viewport& viewport, int fb_width, int fb_height,
                                int subpixel_bits = kSubpixelBits);

}  // namespace tessera::detail
