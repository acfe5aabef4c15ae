// Tile rasterizer kernels (pipeline.md 6), one copy per instruction set
// (raster/tile_raster.isa.cpp), chosen per level and per pixel state.
//
// A kernel draws a run of triangle records of one draw into the pixels of
// one tile: per triangle, the 8x8 blocks of its box inside the tile are
// classified by their corners (outside / fully covered / partial); partial
// blocks get an exact per-pixel coverage mask; covered pixels go through the
// depth test, perspective-correct color, blending and the RGBA8 store. All
// arithmetic is the same IEEE float sequence at every level, so the levels
// give identical bytes.
#pragma once

#include "core/isa.h"
#include "setup/triangle_record.h"

#include <tessera/device.h>
#include <tessera/state.h>

#include <cstddef>
#include <cstdint>

namespace tessera::detail {

// What a draw's pixels do; kernels are specialized on smooth/blend/depth_test.
struct PixelState {
    bool smooth = true;
    bool depth_test = true;  // false: no depth read or write (also without a depth buffer)
    bool depth_write = true;
    CompareFunc depth_func = CompareFunc::Less;
    BlendMode blend = BlendMode::None;
};

// The pixels of one tile: [x0, x1) x [y0, y1), rows bottom first.
struct TileTarget {
    std::uint8_t* color = nullptr;  // row 0 of the framebuffer
    std::size_t color_stride = 0;   // bytes
    float* depth = nullptr;         // row 0, or null
    std::size_t depth_stride = 0;   // floats
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// Draws records[entries[i] & 0xffffffff] for i in [0, count), in order.
// Returns the number of fragments written (pixels_shaded).
using DrawTrianglesFn = std::uint64_t (*)(const TriangleRecord* records, const std::uint64_t* entries,
                                          std::size_t count, const PixelState& ps, const TileTarget& target);

#define TESSERA_DECLARE_RASTER_KERNELS(ns) \
    namespace ns {                         \
    DrawTrianglesFn select_draw_triangles(const PixelState& ps); \
    }
TESSERA_FOR_EACH_ISA(TESSERA_DECLARE_RASTER_KERNELS)
#undef TESSERA_DECLARE_RASTER_KERNELS

// level Auto picks the best the CPU supports.
DrawTrianglesFn select_draw_triangles(SimdLevel level, const PixelState& ps);

}  // namespace tessera::detail
