// A record's planes inside one 8x8 block, in the float form the kernels
// step them in (triangle_record.h), and the block's depth bounds for
// hierarchical depth. Used by setup (make_block_record) and by the tile
// kernels (*.isa.cpp), which must compute the same bits: the functions have
// internal linkage, so each translation unit keeps its own copy, compiled
// with its own flags (no ODR merging across instruction sets).
#pragma once

#include "setup/raster_limits.h"
#include "setup/triangle_record.h"

#include <algorithm>
#include <cmath>

namespace tessera::detail {

// v0 + ddx * dx + ddy * dy with (dx, dy) = pixel - origin, in double.
static inline double plane_value(const AttributePlane& p, double dx, double dy) { return p.v0 + p.ddx * dx + p.ddy * dy; }

// The planes of `t` in the block whose first pixel is (bx, by).
static inline BlockPlanes block_planes(const TriangleRecord& t, int bx, int by) {
    const double dx = double(bx) - t.origin_x, dy = double(by) - t.origin_y;
    BlockPlanes b;
    const auto put = [&](int k, const AttributePlane& p) {
        b.v[k] = float(plane_value(p, dx, dy));
        b.dx[k] = p.fdx;
        b.dy[k] = p.fdy;
    };
    put(BlockPlanes::kZ, t.z);
    put(BlockPlanes::kQ, t.q);
    for (int k = 0; k < 4; ++k) put(BlockPlanes::kColor + k, t.color[k]);
    return b;
}

// Bounds of the triangle's clamped depth over the pixels of an 8x8 block,
// as the kernels compute it in float: the double plane bounds (`at` = depth
// at the block's first pixel) widened by a relative margin far above the
// float rounding of the in-block steps (a few 2^-24) and by `step`, the
// rounding of `at` to float.
struct DepthBounds {
    float lo, hi;
};
static inline DepthBounds block_depth_bounds(const AttributePlane& z, double at, double step) {
    constexpr double kSpan = double(kBlockSize - 1);
    const double sx = z.ddx * kSpan, sy = z.ddy * kSpan;
    const double margin = 1e-6 * (std::abs(at) + std::abs(sx) + std::abs(sy)) + 1e-30;
    const double lo = at + std::min(sx, 0.0) + std::min(sy, 0.0) - margin - step;
    const double hi = at + std::max(sx, 0.0) + std::max(sy, 0.0) + margin + step;
    return DepthBounds{float(std::clamp(lo, 0.0, 1.0)), float(std::clamp(hi, 0.0, 1.0))};
}

}  // namespace tessera::detail
