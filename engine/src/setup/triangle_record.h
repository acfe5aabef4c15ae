// Hand-off from primitive setup to the tile rasterizer: one set-up triangle
// in window space (pipeline.md 6), ready for coverage and interpolation.
#pragma once

#include <cstdint>

namespace tessera::detail {

// E(P) = a * Px + b * Py + c for a snapped point P (1/256 pixel units).
// A pixel center P is on the inner side of the edge iff E(P) >= 0; the fill
// rule is folded into c (exclusive edges carry -1), so no tie test remains.
struct EdgeFunction {
    std::int64_t c;
    std::int32_t a, b;
};

// A float attribute plane in pixel units relative to the triangle's reference
// pixel (ref_x, ref_y): value(i, j) = (v0 + ddy * (j - ref_y)) + ddx * (i - ref_x),
// evaluated in exactly that order by every kernel (SIMD levels agree bitwise,
// and the result depends only on the pixel, not on tiles or blocks).
struct AttributePlane {
    float v0, ddx, ddy;
};

enum TriangleFlags : std::uint32_t {
    kTriangleSmallEdges = 1u << 0,  // every edge has |a| + |b| <= kMaxEdgeSum32
};

struct TriangleRecord {
    EdgeFunction edge[3];           // counterclockwise (interior on the left)
    std::int32_t x0, y0, x1, y1;    // pixels whose centers may be covered: [x0, x1) x [y0, y1), in the viewport
    std::int32_t ref_x, ref_y;      // reference pixel of the planes (= x0, y0)
    std::uint32_t flags;
    AttributePlane z;               // window depth z_w (linear in window space)
    AttributePlane q;               // w_min / w (perspective: color = (color*q) / q)
    AttributePlane color[4];        // color * q per channel; flat: v0 = color, ddx = ddy = 0
};

}  // namespace tessera::detail
