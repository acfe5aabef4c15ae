#include "setup/triangle_setup.h"

#include "setup/block_planes.h"
#include "setup/raster_limits.h"
#include "setup/viewport.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <utility>

namespace tessera::detail {

WindowTransform make_window_transform(int width, int height, int subpixel_bits) {
    WindowTransform vp;
    vp.subpixel_bits = subpixel_bits;
    vp.width = width;
    vp.height = height;
    vp.half_width = float(width) * 0.5f;
    vp.half_height = float(height) * 0.5f;
    vp.x1 = width;
    vp.y1 = height;
    return vp;
}

WindowTransform make_window_transform(const Viewport& viewport, int fb_width, int fb_height, int subpixel_bits) {
    WindowTransform vp = make_window_transform(viewport.width, viewport.height, subpixel_bits);
    vp.offset_x = float(viewport.x);
    vp.offset_y = float(viewport.y);
    vp.depth_near = viewport.depth_near;
    vp.depth_scale = viewport.depth_far - viewport.depth_near;
    const PixelRect r = viewport_pixels(viewport, fb_width, fb_height);
    vp.x0 = r.x0;
    vp.y0 = r.y0;
    vp.x1 = r.x1;
    vp.y1 = r.y1;
    return vp;
}

void apply_scissor(WindowTransform& vp, int x, int y, int width, int height) {
    // In 64 bits: x + width may exceed INT_MAX.
    vp.x0 = int(std::clamp<std::int64_t>(x, vp.x0, vp.x1));
    vp.y0 = int(std::clamp<std::int64_t>(y, vp.y0, vp.y1));
    vp.x1 = int(std::clamp<std::int64_t>(std::int64_t(x) + width, vp.x0, vp.x1));
    vp.y1 = int(std::clamp<std::int64_t>(std::int64_t(y) + height, vp.y0, vp.y1));
}

namespace {

// llvmpipe's subpixel snap with its 0.5 pixel offset: pixel centers land on
// integer multiples of 256. Default FP rounding = nearest, ties to even.
// The clamp is a safety net only: vertices within the guard band are far
// inside it (raster_limits.h), but it keeps a numerically degenerate clip
// result from overflowing the conversion. With fewer subpixel bits the
// coordinate is rounded to that coarser grid and kept in 1/256 units.
std::int32_t snap(float window_coord, int subpixel_bits) {
    const int coarse = kSubpixelBits - subpixel_bits;  // 0 or 4
    const float limit = float(kMaxSnapped >> coarse);
    const float s = std::nearbyint((window_coord - 0.5f) * float(1 << subpixel_bits));
    return static_cast<std::int32_t>(std::clamp(s, -limit, limit)) * (1 << coarse);
}

// Plane through three (x, y, value) points, in pixel units, with its origin
// at point 0. Double precision: setup is per triangle, and the guard band
// reaches 2^21 pixels.
AttributePlane make_plane(const double px[3], const double py[3], const double val[3], double inv_area2) {
    const double dx1 = px[1] - px[0], dy1 = py[1] - py[0];
    const double dx2 = px[2] - px[0], dy2 = py[2] - py[0];
    const double da1 = val[1] - val[0], da2 = val[2] - val[0];
    const double ddx = (da1 * dy2 - da2 * dy1) * inv_area2;
    const double ddy = (da2 * dx1 - da1 * dx2) * inv_area2;
    return AttributePlane{val[0], ddx, ddy, float(ddx), float(ddy)};
}

// Exact coverage of the pixel box (inside one aligned 8x8 block) by the
// record's edges: bit 8 r + c is pixel (bx + c, by + r).
// Branch-free: whether a center is covered is data, not control flow.
std::uint64_t block_coverage(const TriangleRecord& t) {
    const int bx = t.x0 & ~7, by = t.y0 & ~7;
    std::uint64_t mask = 0;
    const std::int64_t step[3] = {std::int64_t(t.edge[0].a) * kSubpixelOne, std::int64_t(t.edge[1].a) * kSubpixelOne,
                                  std::int64_t(t.edge[2].a) * kSubpixelOne};
    for (int y = t.y0; y < t.y1; ++y) {
        std::int64_t e[3];
        for (int i = 0; i < 3; ++i)
            e[i] = edge_at(t.edge[i], std::int64_t(t.x0) * kSubpixelOne, std::int64_t(y) * kSubpixelOne);
        std::uint64_t row = 0;
        for (int x = t.x0 - bx; x < t.x1 - bx; ++x) {
            // The sign bit of e0 | e1 | e2 is set iff some edge is negative.
            row |= (~std::uint64_t(e[0] | e[1] | e[2]) >> 63) << x;
            for (int i = 0; i < 3; ++i) e[i] += step[i];
        }
        mask |= row << (8 * (y - by));
    }
    return mask;
}

AttributePlane constant_plane(float v) { return AttributePlane{v, 0.0, 0.0, 0.0f, 0.0f}; }

}  // namespace

double polygon_offset_unit(float max_abs_z) {
    const int e = max_abs_z >= FLT_MIN ? std::ilogb(max_abs_z) : std::ilogb(FLT_MIN);
    return std::ldexp(1.0, e - 23);
}

WindowVertex to_window(float x, float y, float z, float w, const WindowTransform& vp) {
    // pipeline.md 6: x_w = (x_ndc + 1) * width/2, in float.
    const float xw = (x / w + 1.0f) * vp.half_width + vp.offset_x;
    const float yw = (y / w + 1.0f) * vp.half_height + vp.offset_y;
    const float zw = ((z / w + 1.0f) * 0.5f) * vp.depth_scale + vp.depth_near;
    return WindowVertex{snap(xw, vp.subpixel_bits), snap(yw, vp.subpixel_bits), zw, w};
}

EdgeFunction make_edge(std::int32_t px, std::int32_t py, std::int32_t qx, std::int32_t qy) {
    EdgeFunction e;
    e.a = py - qy;
    e.b = qx - px;
    e.c = -(std::int64_t(e.a) * px + std::int64_t(e.b) * py);
    const bool inclusive = e.a > 0 || (e.a == 0 && e.b > 0);
    if (!inclusive) e.c -= 1;  // E_raw > 0  <=>  E_raw - 1 >= 0 (integers)
    return e;
}

bool setup_triangle(const WindowVertex v_in[3], std::int64_t area2, const float* const colors_in[3],
                    const float* flat_color, bool smooth, const WindowTransform& vp, TriangleRecord& out,
                    const float* const varyings_in[3], int varying_count, AttributePlane* varying_out) {
    WindowVertex v[3] = {v_in[0], v_in[1], v_in[2]};
    const float* colors[3] = {colors_in[0], colors_in[1], colors_in[2]};
    const float* varyings[3] = {nullptr, nullptr, nullptr};
    if (varying_count > 0)
        for (int i = 0; i < 3; ++i) varyings[i] = varyings_in[i];
    if (area2 < 0) {  // make it counterclockwise: coverage does not depend on the winding
        std::swap(v[1], v[2]);
        std::swap(colors[1], colors[2]);
        std::swap(varyings[1], varyings[2]);
        area2 = -area2;
    }

    // Pixels (i, j) with min <= 256 i <= max: ceil and floor by arithmetic shifts.
    const std::int32_t min_x = std::min({v[0].x, v[1].x, v[2].x}), max_x = std::max({v[0].x, v[1].x, v[2].x});
    const std::int32_t min_y = std::min({v[0].y, v[1].y, v[2].y}), max_y = std::max({v[0].y, v[1].y, v[2].y});
    out.x0 = std::max((min_x + kSubpixelOne - 1) >> kSubpixelBits, vp.x0);
    out.y0 = std::max((min_y + kSubpixelOne - 1) >> kSubpixelBits, vp.y0);
    out.x1 = std::min((max_x >> kSubpixelBits) + 1, vp.x1);
    out.y1 = std::min((max_y >> kSubpixelBits) + 1, vp.y1);
    if (out.x0 >= out.x1 || out.y0 >= out.y1) return false;

    out.flags = 0;
    bool small = true;
    for (int i = 0; i < 3; ++i) {
        const WindowVertex& p = v[i];
        const WindowVertex& q = v[i == 2 ? 0 : i + 1];
        out.edge[i] = make_edge(p.x, p.y, q.x, q.y);
        small = small && std::int64_t(std::abs(out.edge[i].a)) + std::abs(out.edge[i].b) <= kMaxEdgeSum32;
    }
    if (small) out.flags |= kTriangleSmallEdges;

    // A box inside one aligned 8x8 block (most triangles of dense meshes):
    // coverage is decided here, once, so the rasterizer tests no edge, and a
    // triangle that covers no pixel center costs nothing further.
    if ((out.x0 >> 3) == ((out.x1 - 1) >> 3) && (out.y0 >> 3) == ((out.y1 - 1) >> 3)) {
        out.block_mask = block_coverage(out);
        if (out.block_mask == 0) return false;
        out.flags |= kTriangleBlockMask;
    }

    double px[3], py[3];
    for (int i = 0; i < 3; ++i) {
        px[i] = double(v[i].x) / kSubpixelOne;
        py[i] = double(v[i].y) / kSubpixelOne;
    }
    out.origin_x = px[0];
    out.origin_y = py[0];
    const double inv_area2 = double(kSubpixelOne) * double(kSubpixelOne) / double(area2);

    const double z[3] = {v[0].z, v[1].z, v[2].z};
    out.z = make_plane(px, py, z, inv_area2);
    if (vp.polygon_offset) {
        // glPolygonOffset: the slope is the plane's own (the window z of the
        // snapped vertices), per pixel.
        const double slope = std::max(std::abs(out.z.ddx), std::abs(out.z.ddy));
        const float max_abs_z = std::max({std::abs(v[0].z), std::abs(v[1].z), std::abs(v[2].z)});
        out.z.v0 += double(vp.offset_factor) * slope + double(vp.offset_units) * polygon_offset_unit(max_abs_z);
    }

    if (!smooth && varying_count == 0) {
        out.q = constant_plane(1.0f);
        for (int k = 0; k < 4; ++k) out.color[k] = constant_plane(flat_color[k]);
        return true;
    }
    // Perspective-correct colors and varyings: interpolate a/w and 1/w
    // linearly in window space. Both are scaled by w_min so they stay near 1
    // (no overflow for tiny w; the scale cancels in the per-pixel division).
    const double w_min = std::min({double(v[0].w), double(v[1].w), double(v[2].w)});
    double q[3];
    for (int i = 0; i < 3; ++i) q[i] = w_min / double(v[i].w);
    out.q = make_plane(px, py, q, inv_area2);
    for (int k = 0; k < varying_count; ++k) {
        const double aq[3] = {varyings[0][k] * q[0], varyings[1][k] * q[1], varyings[2][k] * q[2]};
        varying_out[k] = make_plane(px, py, aq, inv_area2);
    }
    if (!smooth) {
        for (int k = 0; k < 4; ++k) out.color[k] = constant_plane(flat_color[k]);
        return true;
    }
    for (int k = 0; k < 4; ++k) {
        const double cq[3] = {colors[0][k] * q[0], colors[1][k] * q[1], colors[2][k] * q[2]};
        out.color[k] = make_plane(px, py, cq, inv_area2);
    }
    return true;
}

BlockRecord make_block_record(const TriangleRecord& t) {
    return make_block_record(t, t.x0 & ~int(kBlockSize - 1), t.y0 & ~int(kBlockSize - 1), t.block_mask);
}

BlockRecord make_block_record(const TriangleRecord& t, int bx, int by, std::uint64_t mask) {
    BlockRecord r;
    r.mask = mask;
    r.bx = static_cast<std::int16_t>(bx);
    r.by = static_cast<std::int16_t>(by);
    r.reserved = 0;
    r.planes = block_planes(t, bx, by);
    const double z_at = plane_value(t.z, double(bx) - t.origin_x, double(by) - t.origin_y);
    const DepthBounds zb = block_depth_bounds(t.z, z_at, std::abs(double(r.planes.v[BlockPlanes::kZ]) - z_at));
    r.z_lo = zb.lo;
    r.z_hi = zb.hi;
    return r;
}

}  // namespace tessera::detail
