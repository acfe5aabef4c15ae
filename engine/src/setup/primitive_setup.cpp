#include "setup/primitive_setup.h"

#include "setup/assembly.h"
#include "setup/point_line_setup.h"
#include "setup/viewport.h"
#include "setup/window_vertices.h"

#include <algorithm>
#include <cmath>

namespace tessera::detail {

namespace {

bool is_finite4(const float* v) {
    return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]) && std::isfinite(v[3]);
}

bool culled(const DrawSetup& d, bool front) {
    switch (d.cull_face) {
        case CullFace::None: return false;
        case CullFace::Back: return !front;
        case CullFace::Front: return front;
        case CullFace::FrontAndBack: return true;
    }
    return false;
}

}  // namespace

PrimitiveContext make_primitive_context(const DrawSetup& draw, const ShadedVertices& verts, int width, int height) {
    PrimitiveContext ctx;
    ctx.draw = &draw;
    ctx.verts = &verts;
    const WindowParams wp = make_window_params(draw.clip_plane_count, resolve_viewport(draw.viewport, width, height),
                                               width, height, draw.subpixel_bits);
    ctx.viewport = wp.viewport;
    ctx.viewport.polygon_offset = draw.polygon_offset.fill;
    ctx.viewport.offset_factor = draw.polygon_offset.factor;
    ctx.viewport.offset_units = draw.polygon_offset.units;
    ctx.clip_space = wp.clip_space;
    ctx.clip_space.varyings = verts.varyings.count;
    if (draw.scissor.enabled)
        apply_scissor(ctx.viewport, draw.scissor.x, draw.scissor.y, draw.scissor.width, draw.scissor.height);
    ctx.two_sided = draw.two_sided && verts.back[0] != nullptr;  // never with Phong (no back colors)
    ctx.smooth = draw.shade_model != ShadeModel::Flat;  // Phong interpolates the (unlit) colors too
    ctx.phong_back_faces = draw.phong && draw.two_sided;
    ctx.affine = draw.affine;
    return ctx;
}

namespace {

// A triangle with no real clip plane crossed, from the vertices' precomputed
// window positions (window_vertices.h): the same records, counts and order
// of decisions as the clip path of setup_primitive gives with n = 3.
int setup_unclipped(const PrimitiveContext& ctx, const std::array<std::uint32_t, 3>& idx, TriangleRecord* out,
                    FrameStats& stats, AttributePlane* out_varyings) {
    const DrawSetup& draw = *ctx.draw;
    const ShadedVertices& sv = *ctx.verts;
    WindowVertex tri[3];
    for (int i = 0; i < 3; ++i) {
        const std::size_t k = idx[i];
        // Affine interpolation weighs every vertex 1 (as on the clip path below).
        tri[i] = WindowVertex{sv.window_x[k], sv.window_y[k], sv.window_z[k], ctx.affine ? 1.0f : sv.clip[3][k]};
    }
    const std::int64_t area2 = signed_area2(tri[0], tri[1], tri[2]);
    const bool front = (area2 > 0) != (draw.front_face == FrontFace::CW);
    if (area2 == 0 || culled(draw, front)) {  // zero area: no pixels (pipeline.md 4)
        ++stats.triangles_culled;
        return 0;
    }
    ++stats.triangles_drawn;
    float* const* side = ctx.two_sided && !front ? sv.back : sv.front;
    // Flat shading takes the provoking (last) vertex.
    float rgba[3][4];
    const float* colors[3] = {rgba[0], rgba[1], rgba[2]};
    if (ctx.smooth) {
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 4; ++j) rgba[i][j] = side[j][idx[i]];
    } else {
        for (int j = 0; j < 4; ++j) rgba[2][j] = side[j][idx[2]];
    }
    const int nv = ctx.clip_space.varyings;
    float vary[3][kMaxVaryings];
    const float* varyings[3] = {vary[0], vary[1], vary[2]};
    for (int s = 0; s < nv; ++s)
        for (int i = 0; i < 3; ++i) vary[i][s] = sv.varying[s][idx[i]];
    if (!setup_triangle(tri, area2, colors, rgba[2], ctx.smooth, ctx.viewport, out[0], varyings, nv, out_varyings))
        return 0;
    if (ctx.phong_back_faces && !front) out[0].flags |= kTriangleBackFace;
    return 1;
}

}  // namespace

TriangleBatchInputs make_batch_inputs(const PrimitiveContext& ctx) {
    const DrawSetup& draw = *ctx.draw;
    const ShadedVertices& v = *ctx.verts;
    TriangleBatchInputs in;
    in.outcode = v.outcode;
    in.window_x = v.window_x;
    in.window_y = v.window_y;
    in.window_z = v.window_z;
    in.clip_w = v.clip[3];
    in.front = v.front;
    in.back = v.back;
    in.x0 = ctx.viewport.x0;
    in.y0 = ctx.viewport.y0;
    in.x1 = ctx.viewport.x1;
    in.y1 = ctx.viewport.y1;
    in.cull_front = draw.cull_face == CullFace::Front || draw.cull_face == CullFace::FrontAndBack;
    in.cull_back = draw.cull_face == CullFace::Back || draw.cull_face == CullFace::FrontAndBack;
    in.clockwise_front = draw.front_face == FrontFace::CW;
    in.two_sided = ctx.two_sided;
    in.smooth = ctx.smooth;
    in.affine = ctx.affine;
    return in;
}

int setup_primitive(const PrimitiveContext& ctx, std::size_t t, TriangleRecord* out, FrameStats& stats,
                    AttributePlane* out_varyings) {
    const DrawSetup& draw = *ctx.draw;
    if (!is_triangle_primitive(draw.primitives.primitive)) return setup_point_or_line(ctx, t, out, stats, out_varyings);
    const ShadedVertices& sv = *ctx.verts;
    const std::array<std::uint32_t, 3> idx = triangle_vertices(draw.primitives, t);
    if (sv.outcode) {
        const std::uint32_t c0 = sv.outcode[idx[0]], c1 = sv.outcode[idx[1]], c2 = sv.outcode[idx[2]];
        const std::uint32_t code_or = c0 | c1 | c2;
        if (code_or & kClipNonFinite) {  // pipeline.md 3: dropped and counted
            ++stats.triangles_dropped;
            return 0;
        }
        if ((c0 & c1 & c2) != 0) {  // entirely outside one plane
            ++stats.triangles_clipped;
            ++stats.triangles_rejected;
            return 0;
        }
        if ((code_or & kRealClipMask) == 0) return setup_unclipped(ctx, idx, out, stats, out_varyings);
    }

    ClipVertex poly[kMaxClipVertices];
    std::uint32_t code_and = ~0u, code_or = 0;
    for (int i = 0; i < 3; ++i) {
        ClipVertex& c = poly[i];
        const std::size_t k = idx[i];
        std::fill(c.v, c.v + ClipVertex::kVary, 0.0f);
        for (int j = 0; j < 4; ++j) c.v[ClipVertex::kPos + j] = sv.clip[j][k];
        if (!is_finite4(c.v + ClipVertex::kPos)) {  // pipeline.md 3: dropped and counted
            ++stats.triangles_dropped;
            return 0;
        }
        for (int j = 0; j < 4; ++j) c.v[ClipVertex::kFront + j] = sv.front[j][k];
        if (ctx.two_sided)
            for (int j = 0; j < 4; ++j) c.v[ClipVertex::kBack + j] = sv.back[j][k];
        for (int p = 0; p < ctx.clip_space.user_planes; ++p) c.v[ClipVertex::kDist + p] = sv.clip_dist[p][k];
        for (int s = 0; s < ctx.clip_space.varyings; ++s) c.v[ClipVertex::kVary + s] = sv.varying[s][k];
        const std::uint32_t code = clip_outcode(c, ctx.clip_space);
        code_and &= code;
        code_or |= code;
    }
    if (code_and != 0) {  // entirely outside one plane
        ++stats.triangles_clipped;
        ++stats.triangles_rejected;
        return 0;
    }

    // Flat shading takes the provoking (last) vertex of the ORIGINAL triangle.
    float flat_front[4], flat_back[4];
    for (int j = 0; j < 4; ++j) {
        flat_front[j] = poly[2].v[ClipVertex::kFront + j];
        flat_back[j] = poly[2].v[ClipVertex::kBack + j];
    }

    int n = 3;
    const std::uint32_t planes = code_or & kRealClipMask;
    if (planes != 0) {
        ++stats.triangles_clipped;
        ClipVertex scratch[kMaxClipVertices];
        n = clip_polygon(poly, n, planes, ctx.clip_space, scratch);
        if (n < 3) {  // nothing left inside: as if rejected
            ++stats.triangles_rejected;
            return 0;
        }
    }

    WindowVertex wv[kMaxClipVertices];
    for (int i = 0; i < n; ++i) {
        const float* p = poly[i].v + ClipVertex::kPos;
        if (!(p[3] >= kMinW)) {  // rounding in a degenerate clip: nothing sensible to draw
            ++stats.triangles_culled;
            return 0;
        }
        wv[i] = to_window(p[0], p[1], p[2], p[3], ctx.viewport);
        // Affine interpolation: every vertex weighs the same (q = 1), so the
        // planes are linear in window space (the kernel skips the division).
        if (ctx.affine) wv[i].w = 1.0f;
    }

    // The polygon is convex: a fan from vertex 0 keeps its winding.
    int records = 0;
    bool any_kept = false;
    for (int i = 1; i + 1 < n; ++i) {
        const WindowVertex tri[3] = {wv[0], wv[i], wv[i + 1]};
        const std::int64_t area2 = signed_area2(tri[0], tri[1], tri[2]);
        if (area2 == 0) continue;  // zero area: no pixels (pipeline.md 4)
        const bool front = (area2 > 0) != (draw.front_face == FrontFace::CW);
        if (culled(draw, front)) continue;
        any_kept = true;
        const bool back_colors = ctx.two_sided && !front;
        const int base = back_colors ? ClipVertex::kBack : ClipVertex::kFront;
        const float* colors[3] = {poly[0].v + base, poly[i].v + base, poly[i + 1].v + base};
        const int nv = ctx.clip_space.varyings;
        const float* varyings[3] = {poly[0].v + ClipVertex::kVary, poly[i].v + ClipVertex::kVary,
                                    poly[i + 1].v + ClipVertex::kVary};
        if (setup_triangle(tri, area2, colors, back_colors ? flat_back : flat_front, ctx.smooth, ctx.viewport,
                           out[records], varyings, nv, nv ? out_varyings + records * nv : nullptr)) {
            if (ctx.phong_back_faces && !front) out[records].flags |= kTriangleBackFace;
            ++records;
        }
    }
    if (any_kept)
        ++stats.triangles_drawn;
    else
        ++stats.triangles_culled;
    return records;
}

}  // namespace tessera::detail
