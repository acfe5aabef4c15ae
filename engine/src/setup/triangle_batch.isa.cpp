// classify_triangles (triangle_batch.h), compiled once per instruction set:
// the decisions of setup_unclipped and setup_triangle (primitive_setup.cpp,
// triangle_setup.cpp) for one triangle per lane, in exact int32 arithmetic.
//
// ODR safety: compiled four times with different -m flags, so it calls no
// inline function outside an ISA namespace (no STL).
#include "setup/triangle_batch.h"

#include "setup/clip.h"
#include "setup/window_vertices.h"

#include <tessera/simd/isa_lanes.h>

namespace tessera::detail::TESSERA_ISA_NS {

namespace {

using VI = simd::isa_lanes::vint;
using VM = simd::isa_lanes::vmask;
constexpr int N = VI::width;
static_assert(kTriangleBatch % N == 0);

struct Edge {
    VI a, b, bias;  // E(P) = a (Px - px) + b (Py - py) + bias, bias = -1 on exclusive edges
    VI px, py;
};

// make_edge of triangle_setup.cpp, relative to p (the same integer).
Edge make_edge(VI px, VI py, VI qx, VI qy) {
    Edge e;
    e.a = py - qy;
    e.b = qx - px;
    const VM inclusive = cmp_gt(e.a, VI(0)) | (cmp_eq(e.a, VI(0)) & cmp_gt(e.b, VI(0)));
    e.bias = select(inclusive, VI(0), VI(-1));
    e.px = px;
    e.py = py;
    return e;
}

int max_lane(VI v) {
    alignas(64) std::int32_t lane[N];
    store(lane, v);
    int m = lane[0];
    for (int i = 1; i < N; ++i) m = lane[i] > m ? lane[i] : m;
    return m;
}

void classify(const TriangleBatchInputs& p, TriangleBatch& b, int first) {
    const VI i0 = VI::load(b.v[0] + first), i1 = VI::load(b.v[1] + first), i2 = VI::load(b.v[2] + first);
    const auto* codes = reinterpret_cast<const std::int32_t*>(p.outcode);
    const VI c0 = gather(codes, i0), c1 = gather(codes, i1), c2 = gather(codes, i2);
    const VI x0 = gather(p.window_x, i0), x1 = gather(p.window_x, i1), x2 = gather(p.window_x, i2);
    const VI y0 = gather(p.window_y, i0), y1 = gather(p.window_y, i1), y2 = gather(p.window_y, i2);

    // setup_primitive's trivial decisions go to the per-triangle path: a
    // real clip plane or a non-finite vertex (kClipNonFinite is in
    // kRealClipMask), or all three outside one plane.
    static_assert((kRealClipMask & kClipNonFinite) != 0);
    const VM plain = cmp_eq((c0 | c1 | c2) & VI(std::int32_t(kRealClipMask)), VI(0)) &
                     cmp_eq(c0 & c1 & c2, VI(0));
    const VI min_x = min(min(x0, x1), x2), max_x = max(max(x0, x1), x2);
    const VI min_y = min(min(y0, y1), y2), max_y = max(max(y0, y1), y2);
    const VM small = cmp_lt(max_x - min_x, VI(kMaxBatchExtent)) & cmp_lt(max_y - min_y, VI(kMaxBatchExtent));
    VM undecided = ~(plain & small);

    // Culling by the snapped signed area (exact: see kMaxBatchExtent).
    const VI area2 = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
    const VM ccw = cmp_gt(area2, VI(0));
    const VM front = p.clockwise_front ? ~ccw : ccw;
    VM culled = cmp_eq(area2, VI(0));
    if (p.cull_back) culled = culled | ~front;
    if (p.cull_front) culled = culled | front;
    culled = culled & ~undecided;

    // The pixel box of setup_triangle, clipped to the draw's rectangle.
    const VI bx0 = max((min_x + VI(kSubpixelOne - 1)) >> kSubpixelBits, VI(p.x0));
    const VI by0 = max((min_y + VI(kSubpixelOne - 1)) >> kSubpixelBits, VI(p.y0));
    const VI bx1 = min((max_x >> kSubpixelBits) + VI(1), VI(p.x1));
    const VI by1 = min((max_y >> kSubpixelBits) + VI(1), VI(p.y1));
    const VM drawn = ~undecided & ~culled;
    const VM empty = drawn & (cmp_ge(bx0, bx1) | cmp_ge(by0, by1));
    const VM small_box = cmp_le(bx1 - bx0, VI(std::int32_t(kBlockSize))) & cmp_le(by1 - by0, VI(std::int32_t(kBlockSize)));
    VM small_lanes = drawn & ~empty & small_box;
    undecided = undecided | (drawn & ~empty & ~small_box);  // a bigger box: a full TriangleRecord

    // Exact coverage of small lanes (block_coverage of triangle_setup.cpp):
    // counterclockwise edges, pixel (bx0 + c, by0 + r) at bit 8 r + c.
    VI mask_lo(0), mask_hi(0);
    if (any(small_lanes)) {
        const VI zero(0);
        const VM cw = ~ccw;
        // Other lanes get a degenerate triangle at the origin (no overflow).
        const VI ax = select(small_lanes, x0, zero), ay = select(small_lanes, y0, zero);
        const VI bxv = select(small_lanes, select(cw, x2, x1), zero), byv = select(small_lanes, select(cw, y2, y1), zero);
        const VI cx = select(small_lanes, select(cw, x1, x2), zero), cy = select(small_lanes, select(cw, y1, y2), zero);
        const Edge e[3] = {make_edge(ax, ay, bxv, byv), make_edge(bxv, byv, cx, cy), make_edge(cx, cy, ax, ay)};
        const VI ox = select(small_lanes, bx0, zero) << kSubpixelBits, oy = select(small_lanes, by0, zero) << kSubpixelBits;
        const VI w = select(small_lanes, bx1 - bx0, zero), h = select(small_lanes, by1 - by0, zero);
        const int cols = max_lane(w), rows = max_lane(h);
        VI row_start[3], step[3];
        for (int k = 0; k < 3; ++k) {
            row_start[k] = e[k].a * (ox - e[k].px) + e[k].b * (oy - e[k].py) + e[k].bias;
            step[k] = e[k].a << kSubpixelBits;
        }
        for (int r = 0; r < rows; ++r) {
            const VM row_in = cmp_gt(h, VI(r));
            VI ev[3] = {row_start[0], row_start[1], row_start[2]};
            VI bits(0);
            for (int c = 0; c < cols; ++c) {
                // The sign bit of e0 | e1 | e2 is clear iff no edge is negative.
                const VM covered = cmp_ge(ev[0] | ev[1] | ev[2], VI(0)) & cmp_gt(w, VI(c)) & row_in;
                bits = bits | select(covered, VI(std::int32_t(1u << ((r & 3) * 8 + c))), VI(0));
                for (int k = 0; k < 3; ++k) ev[k] = ev[k] + step[k];
            }
            if (r < 4)
                mask_lo = mask_lo | bits;
            else
                mask_hi = mask_hi | bits;
            for (int k = 0; k < 3; ++k) row_start[k] = row_start[k] + (e[k].b << kSubpixelBits);
        }
        small_lanes = small_lanes & cmp_neq(mask_lo | mask_hi, VI(0));  // covering no center: no pixels
    }

    VI kind = select(undecided, VI(kTrianglePerTriangle), VI(kTriangleNoPixels));
    kind = select(culled, VI(kTriangleCulled), kind);
    kind = select(small_lanes, VI(kTriangleSmall), kind);
    store(b.kind + first, kind);
    store(b.area2 + first, area2);
    store(b.x0 + first, bx0);
    store(b.y0 + first, by0);
    store(b.mask_lo + first, mask_lo);
    store(b.mask_hi + first, mask_hi);
}

}  // namespace

void classify_triangles(const TriangleBatchInputs& p, int count, TriangleBatch& b) {
    // Whole vectors: lanes past count repeat vertex 0 of triangle 0 (valid
    // indices) and are ignored by the caller.
    for (int i = count; i < (count + N - 1) / N * N; ++i)
        for (int k = 0; k < 3; ++k) b.v[k][i] = b.v[k][0];
    for (int first = 0; first < count; first += N) classify(p, b, first);
}

}  // namespace tessera::detail::TESSERA_ISA_NS
