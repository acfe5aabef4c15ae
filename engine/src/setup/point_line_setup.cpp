#include "setup/point_line_setup.h"

#include "setup/assembly.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace tessera::detail {

namespace {

constexpr std::int64_t kS = kSubpixelOne;       // one pixel in snapped units
constexpr std::int64_t kHalf = kSubpixelOne / 2;  // half a pixel


std::int64_t floor_div(std::int64_t a, std::int64_t b) {  // b > 0
    const std::int64_t q = a / b;
    return (a % b != 0 && a < 0) ? q - 1 : q;
}
std::int64_t ceil_div(std::int64_t a, std::int64_t b) { return -floor_div(-a, b); }

// Loads vertex k (position, front color, user clip distances); false if its
// clip position is not finite.
bool load_vertex(const PrimitiveContext& ctx, std::uint32_t k, ClipVertex& c) {
    const ShadedVertices& sv = *ctx.verts;
    for (float& f : c.v) f = 0.0f;
    for (int j = 0; j < 4; ++j) c.v[ClipVertex::kPos + j] = sv.clip[j][k];
    for (int j = 0; j < 4; ++j)
        if (!std::isfinite(c.v[ClipVertex::kPos + j])) return false;
    for (int j = 0; j < 4; ++j) c.v[ClipVertex::kFront + j] = sv.front[j][k];
    for (int p = 0; p < ctx.clip_space.user_planes; ++p) c.v[ClipVertex::kDist + p] = sv.clip_dist[p][k];
    for (int s = 0; s < ctx.clip_space.varyings; ++s) c.v[ClipVertex::kVary + s] = sv.varying[s][k];
    return true;
}

// A snapped point in major/minor axis coordinates (u along the major axis).
struct AxisPoint {
    std::int64_t u, v;
};

WindowVertex to_xy(bool x_major, std::int64_t u, std::int64_t v, const WindowVertex& attrs) {
    WindowVertex r = attrs;
    r.x = std::int32_t(x_major ? u : v);
    r.y = std::int32_t(x_major ? v : u);
    return r;
}

// The two triangles of quad q[0..3] (a convex quad, either winding), with
// constant colors: records out[0 .. returned count).
int emit_quad(const WindowVertex q[4], const float* color, const WindowTransform& vp, TriangleRecord* out) {
    int n = 0;
    const float* colors[3] = {color, color, color};
    const WindowVertex tris[2][3] = {{q[0], q[1], q[2]}, {q[0], q[2], q[3]}};
    for (const auto& tri : tris) {
        const std::int64_t area2 = signed_area2(tri[0], tri[1], tri[2]);
        if (area2 != 0 && setup_triangle(tri, area2, colors, color, false, vp, out[n])) ++n;
    }
    return n;
}

// Keeps only pixels whose major-axis index is in [lo, hi) (a box cut: the
// rasterizer scissors to the box); false if nothing is left.
bool restrict_major(TriangleRecord& r, bool x_major, std::int64_t lo, std::int64_t hi) {
    std::int32_t& a0 = x_major ? r.x0 : r.y0;
    std::int32_t& a1 = x_major ? r.x1 : r.y1;
    a0 = std::int32_t(std::max<std::int64_t>(a0, lo));
    a1 = std::int32_t(std::min<std::int64_t>(a1, hi));
    if (a0 >= a1) return false;
    if (r.flags & kTriangleBlockMask) {  // the box only shrank: still within the same 8x8 block
        const int bx = r.x0 & ~7, by = r.y0 & ~7;
        std::uint64_t keep = 0;
        for (int y = r.y0; y < r.y1; ++y)
            for (int x = r.x0; x < r.x1; ++x) keep |= std::uint64_t(1) << (8 * (y - by) + (x - bx));
        r.block_mask &= keep;
        if (r.block_mask == 0) return false;
    }
    return true;
}

// An attribute that varies along the major axis only, a0 at the line's
// start and a1 at its end, du_pixels = (end - start) along the major axis.
AttributePlane along_major(double a0, double a1, double du_pixels, bool x_major) {
    const double g = (a1 - a0) / du_pixels;
    return x_major ? AttributePlane{a0, g, 0.0, float(g), 0.0f} : AttributePlane{a0, 0.0, g, 0.0f, float(g)};
}

// Strictly inside the diamond of the pixel in column c (major axis) nearest
// to p along the minor axis.
bool in_diamond(AxisPoint p, std::int64_t c) {
    const std::int64_t r = floor_div(p.v + kHalf, kS);
    return std::abs(p.u - c * kS) + std::abs(p.v - r * kS) < kHalf;
}

int setup_point(const PrimitiveContext& ctx, std::size_t t, TriangleRecord* out, FrameStats& stats,
                AttributePlane* out_varyings) {
    ClipVertex c;
    if (!load_vertex(ctx, element_vertex(ctx.draw->primitives, t), c)) {
        ++stats.triangles_dropped;
        return 0;
    }
    if (clip_outcode(c, ctx.clip_space) != 0) {  // kept or dropped by its center
        ++stats.triangles_clipped;
        ++stats.triangles_rejected;
        return 0;
    }
    ++stats.triangles_drawn;
    const float* p = c.v + ClipVertex::kPos;
    const WindowVertex center = to_window(p[0], p[1], p[2], p[3], ctx.viewport);
    // Snapped x = (x_w - 1/2) * 256: floor(x_w) = (x + 128) >> 8, floor(x_w + 1/2) = (x >> 8) + 1.
    const std::int64_t s = ctx.draw->point_size;
    const auto first = [s](std::int64_t q) {
        return (s & 1) ? floor_div(q + kHalf, kS) - (s - 1) / 2 : floor_div(q, kS) + 1 - s / 2;
    };
    const std::int64_t x0 = first(center.x) * kS - kHalf, y0 = first(center.y) * kS - kHalf;
    const std::int64_t x1 = x0 + s * kS, y1 = y0 + s * kS;
    const WindowVertex quad[4] = {to_xy(true, x0, y0, center), to_xy(true, x1, y0, center),
                                  to_xy(true, x1, y1, center), to_xy(true, x0, y1, center)};
    const int n = emit_quad(quad, c.v + ClipVertex::kFront, ctx.viewport, out);
    // Varyings are constant over a point (its q plane is the constant 1).
    const int nv = ctx.clip_space.varyings;
    for (int i = 0; i < n; ++i)
        for (int k = 0; k < nv; ++k)
            out_varyings[i * nv + k] = AttributePlane{c.v[ClipVertex::kVary + k], 0.0, 0.0, 0.0f, 0.0f};
    return n;
}

int setup_line(const PrimitiveContext& ctx, std::size_t t, TriangleRecord* out, FrameStats& stats,
               AttributePlane* out_varyings) {
    const std::array<std::uint32_t, 2> idx = line_vertices(ctx.draw->primitives, t);
    ClipVertex end[2];
    for (int i = 0; i < 2; ++i)
        if (!load_vertex(ctx, idx[i], end[i])) {
            ++stats.triangles_dropped;
            return 0;
        }
    const std::uint32_t code0 = clip_outcode(end[0], ctx.clip_space), code1 = clip_outcode(end[1], ctx.clip_space);
    if ((code0 & code1) != 0) {
        ++stats.triangles_clipped;
        ++stats.triangles_rejected;
        return 0;
    }
    float flat[4];  // the provoking (last) vertex of the unclipped line
    for (int j = 0; j < 4; ++j) flat[j] = end[1].v[ClipVertex::kFront + j];

    // Parametric clip: both new end points come from the original ones.
    std::uint32_t planes = (code0 | code1) & kRealClipMask;
    if (planes != 0) {
        ++stats.triangles_clipped;
        double t0 = 0.0, t1 = 1.0;
        for (int plane = 0; planes != 0; ++plane, planes >>= 1) {
            if (!(planes & 1u)) continue;
            const double d0 = plane_distance(end[0], plane, ctx.clip_space);
            const double d1 = plane_distance(end[1], plane, ctx.clip_space);
            if (d0 < 0.0) t0 = std::max(t0, d0 / (d0 - d1));
            if (d1 < 0.0) t1 = std::min(t1, d0 / (d0 - d1));
        }
        if (!(t0 < t1)) {
            ++stats.triangles_rejected;
            return 0;
        }
        const ClipVertex a = end[0], b = end[1];
        const double ts[2] = {t0, t1};
        for (int i = 0; i < 2; ++i)
            for (int k = 0; k < ClipVertex::kFloats; ++k)
                end[i].v[k] = float(double(a.v[k]) + ts[i] * (double(b.v[k]) - double(a.v[k])));
    }

    WindowVertex wv[2];
    for (int i = 0; i < 2; ++i) {
        const float* p = end[i].v + ClipVertex::kPos;
        if (!(p[3] >= kMinW)) {  // rounding in a degenerate clip
            ++stats.triangles_culled;
            return 0;
        }
        wv[i] = to_window(p[0], p[1], p[2], p[3], ctx.viewport);
        if (ctx.affine) wv[i].w = 1.0f;  // DeviceOptions: screen-linear colors
    }
    const std::int64_t dx = std::int64_t(wv[1].x) - wv[0].x, dy = std::int64_t(wv[1].y) - wv[0].y;
    if (dx == 0 && dy == 0) {  // zero length: no pixels
        ++stats.triangles_culled;
        return 0;
    }
    ++stats.triangles_drawn;

    const bool x_major = std::abs(dx) >= std::abs(dy);
    const AxisPoint a = x_major ? AxisPoint{wv[0].x, wv[0].y} : AxisPoint{wv[0].y, wv[0].x};
    const AxisPoint b = x_major ? AxisPoint{wv[1].x, wv[1].y} : AxisPoint{wv[1].y, wv[1].x};
    const std::int64_t dir = b.u > a.u ? 1 : -1;

    // Diamond-exit columns, walked from a to b: those whose center the
    // segment passes (center at or after a, before b), plus the column
    // behind a when a lies inside its diamond, minus the last one when b
    // lies inside its diamond.
    std::int64_t first = dir > 0 ? ceil_div(a.u, kS) : floor_div(a.u, kS);
    std::int64_t last = dir > 0 ? ceil_div(b.u, kS) - 1 : floor_div(b.u, kS) + 1;
    if (in_diamond(a, first - dir)) first -= dir;
    if ((last - first) * dir >= 0 && in_diamond(b, last)) last -= dir;
    if ((last - first) * dir < 0) return 0;
    const std::int64_t c_lo = std::min(first, last), c_hi = std::max(first, last);

    // The parallelogram, its ends across the major axis at l.u and r.u
    // (covering the centers in [l.u, r.u)), cut to [c_lo, c_hi].
    const AxisPoint l = dir > 0 ? a : b, r = dir > 0 ? b : a;
    const std::int64_t h = std::int64_t(ctx.draw->line_width) * kHalf;
    const WindowVertex& attrs = wv[0];
    int n = 0;
    const WindowVertex quad[4] = {to_xy(x_major, l.u, l.v - h, attrs), to_xy(x_major, r.u, r.v - h, attrs),
                                  to_xy(x_major, r.u, r.v + h, attrs), to_xy(x_major, l.u, l.v + h, attrs)};
    const int made = emit_quad(quad, flat, ctx.viewport, out);
    for (int i = 0; i < made; ++i)
        if (restrict_major(out[i], x_major, c_lo, c_hi + 1)) out[n++] = out[i];

    // A column the parallelogram misses (at most one at each end): the
    // `width` centers nearest the line there, within [v - h, v + h).
    const std::int64_t par_lo = ceil_div(l.u, kS), par_hi = ceil_div(r.u, kS) - 1;
    const std::int64_t du = r.u - l.u, dv = r.v - l.v;
    const auto add_column = [&](std::int64_t c) {
        const std::int64_t num = l.v * du + (c * kS - l.u) * dv;  // v at the column's center, times du
        const std::int64_t row = ceil_div(num - h * du, kS * du);
        const std::int64_t u0 = c * kS - kHalf, u1 = u0 + kS;
        const std::int64_t v0 = row * kS - kHalf, v1 = v0 + std::int64_t(ctx.draw->line_width) * kS;
        const WindowVertex column[4] = {to_xy(x_major, u0, v0, attrs), to_xy(x_major, u1, v0, attrs),
                                        to_xy(x_major, u1, v1, attrs), to_xy(x_major, u0, v1, attrs)};
        n += emit_quad(column, flat, ctx.viewport, out + n);
    };
    if (c_lo < par_lo) add_column(c_lo);
    if (c_hi > par_hi && !(c_hi == c_lo && c_lo < par_lo)) add_column(c_hi);

    // Attribute planes of the whole line, shared by all its records.
    const double du_pixels = double(b.u - a.u) / double(kS);
    const AttributePlane z = along_major(wv[0].z, wv[1].z, du_pixels, x_major);
    AttributePlane q, color[4];
    // Varyings (fog depth, ...) are perspective-correct even under flat
    // shading, so q is then a real plane, as for triangles.
    const int nv = ctx.clip_space.varyings;
    const double w_min = std::min(double(wv[0].w), double(wv[1].w));
    const double q0 = w_min / double(wv[0].w), q1 = w_min / double(wv[1].w);
    if (ctx.smooth || nv > 0) q = along_major(q0, q1, du_pixels, x_major);
    else q = AttributePlane{1.0, 0.0, 0.0, 0.0f, 0.0f};
    if (ctx.smooth) {
        for (int k = 0; k < 4; ++k)
            color[k] = along_major(end[0].v[ClipVertex::kFront + k] * q0, end[1].v[ClipVertex::kFront + k] * q1,
                                   du_pixels, x_major);
    } else {
        for (int k = 0; k < 4; ++k) color[k] = AttributePlane{flat[k], 0.0, 0.0, 0.0f, 0.0f};
    }
    for (int i = 0; i < n; ++i) {
        out[i].origin_x = double(wv[0].x) / double(kS);
        out[i].origin_y = double(wv[0].y) / double(kS);
        out[i].z = z;
        out[i].q = q;
        for (int k = 0; k < 4; ++k) out[i].color[k] = color[k];
        for (int s = 0; s < nv; ++s)
            out_varyings[i * nv + s] = along_major(end[0].v[ClipVertex::kVary + s] * q0,
                                                   end[1].v[ClipVertex::kVary + s] * q1, du_pixels, x_major);
    }
    return n;
}

}  // namespace

int setup_point_or_line(const PrimitiveContext& ctx, std::size_t t, TriangleRecord* out, FrameStats& stats,
                        AttributePlane* out_varyings) {
    return ctx.draw->primitives.primitive == Primitive::Points ? setup_point(ctx, t, out, stats, out_varyings)
                                                               : setup_line(ctx, t, out, stats, out_varyings);
}

}  // namespace tessera::detail
