// small_triangle_blocks (triangle_batch.h), compiled once per instruction
// set: the BlockRecords of several small triangles at once. The planes are the double-precision planes of set_triangle_planes
// and make_block_record (triangle_setup.cpp, block_planes.h): the same IEEE
// operations in the same order, so the same bits, computed in double lanes
// (GCC/Clang vector extensions: simd/ has float and int lanes only), half
// as many as the level's float lanes (one at the scalar level).
//
// ODR safety: compiled four times with different -m flags, so it calls no
// inline function outside an ISA namespace (no STL).
#include "setup/raster_limits.h"
#include "setup/triangle_batch.h"

#include <tessera/simd/isa_lanes.h>

#include <cstdint>

namespace tessera::detail::TESSERA_ISA_NS {

namespace {

constexpr int kFloatLanes = simd::isa_lanes::vfloat::width;
constexpr int D = kFloatLanes == 1 ? 1 : kFloatLanes / 2;  // doubles per vector

// The double lanes: plain double at width 1, else a vector extension type.
template <int W>
struct DoubleLanes {
    typedef double type __attribute__((vector_size(8 * W)));
    typedef std::int64_t bits __attribute__((vector_size(8 * W)));
    typedef float narrow __attribute__((vector_size(4 * W)));
};
template <>
struct DoubleLanes<1> {
    using type = double;
};
using VD = DoubleLanes<D>::type;

inline VD load(const double* p) {
    VD v;
    __builtin_memcpy(&v, p, sizeof v);
    return v;
}
inline VD broadcast(double x) { return VD{} + x; }

// std::min / std::max semantics ((b < a) ? b : a, (a < b) ? b : a) and
// std::abs, |x| by the sign bit, lane by lane.
#if TESSERA_ISA_LEVEL == 1
inline VD lt_select(VD a, VD b, VD x, VD y) { return a < b ? x : y; }
inline VD abs(VD a) { return __builtin_fabs(a); }
inline VD through_float(VD a) { return double(float(a)); }
inline void store_float(float* p, VD a) { *p = float(a); }
#else
using Bits = DoubleLanes<D>::bits;
inline VD lt_select(VD a, VD b, VD x, VD y) {
    const Bits m = a < b;
    return (VD)(((Bits)x & m) | ((Bits)y & ~m));
}
inline VD abs(VD a) { return (VD)((Bits)a & (Bits{} + 0x7fffffffffffffffll)); }
inline VD through_float(VD a) {
    return __builtin_convertvector(__builtin_convertvector(a, DoubleLanes<D>::narrow), VD);
}
inline void store_float(float* p, VD a) {
    const DoubleLanes<D>::narrow f = __builtin_convertvector(a, DoubleLanes<D>::narrow);
    __builtin_memcpy(p, &f, sizeof f);
}
#endif
inline VD std_min(VD a, VD b) { return lt_select(b, a, b, a); }
inline VD std_max(VD a, VD b) { return lt_select(a, b, b, a); }
inline VD std_clamp01(VD v) {  // std::clamp(v, 0.0, 1.0): v < 0 ? 0 : (1 < v ? 1 : v)
    const VD zero = broadcast(0.0), one = broadcast(1.0);
    return lt_select(v, zero, zero, lt_select(one, v, one, v));
}

constexpr int K = kTriangleBatch;
constexpr int kPlanes = BlockPlanes::kCount;  // z, q, 4 colors
constexpr int kCorners = 4;                   // the blocks a small box may overlap

// The small triangles of a batch, counterclockwise, in double lanes' input
// form (slot j = the j-th small triangle).
struct Inputs {
    alignas(64) double px[3][K], py[3][K];  // pixel units (snapped / 256)
    alignas(64) double val[kPlanes][3][K];  // z, q (filled below), colors * q
    alignas(64) double w[3][K];
    alignas(64) double flat[4][K];  // the provoking vertex's color
    alignas(64) double area2[K];
    alignas(64) double corner_x[kCorners][K], corner_y[kCorners][K];  // double(bx) - origin_x, ...
};
// The BlockRecord fields, as floats (rounded to nearest as float(double)).
struct Outputs {
    alignas(64) float fdx[kPlanes][K], fdy[kPlanes][K];
    alignas(64) float at[kCorners][kPlanes][K];  // plane values at each corner's block
    alignas(64) float z_lo[kCorners][K], z_hi[kCorners][K];
};

// set_triangle_planes and make_block_record for slots [j, j + D).
void planes(const Inputs& in, bool smooth, Outputs& out, int j) {
    const VD px0 = load(in.px[0] + j), py0 = load(in.py[0] + j);
    const VD dx1 = load(in.px[1] + j) - px0, dy1 = load(in.py[1] + j) - py0;
    const VD dx2 = load(in.px[2] + j) - px0, dy2 = load(in.py[2] + j) - py0;
    const VD inv_area2 = broadcast(double(kSubpixelOne) * double(kSubpixelOne)) / load(in.area2 + j);
    VD v0[kPlanes], ddx[kPlanes], ddy[kPlanes];
    const auto plane = [&](int k, VD a0, VD a1, VD a2) {  // make_plane
        const VD da1 = a1 - a0, da2 = a2 - a0;
        v0[k] = a0;
        ddx[k] = (da1 * dy2 - da2 * dy1) * inv_area2;
        ddy[k] = (da2 * dx1 - da1 * dx2) * inv_area2;
    };
    const auto constant = [&](int k, VD a) {
        v0[k] = a;
        ddx[k] = broadcast(0.0);
        ddy[k] = broadcast(0.0);
    };
    plane(BlockPlanes::kZ, load(in.val[0][0] + j), load(in.val[0][1] + j), load(in.val[0][2] + j));
    if (!smooth) {
        constant(BlockPlanes::kQ, broadcast(1.0));
        for (int c = 0; c < 4; ++c) constant(BlockPlanes::kColor + c, load(in.flat[c] + j));
    } else {
        const VD w0 = load(in.w[0] + j), w1 = load(in.w[1] + j), w2 = load(in.w[2] + j);
        VD w_min = w0;  // std::min({w0, w1, w2}): the first smallest
        w_min = lt_select(w1, w_min, w1, w_min);
        w_min = lt_select(w2, w_min, w2, w_min);
        const VD q0 = w_min / w0, q1 = w_min / w1, q2 = w_min / w2;
        plane(BlockPlanes::kQ, q0, q1, q2);
        for (int c = 0; c < 4; ++c) {
            const double (*v)[K] = in.val[BlockPlanes::kColor + c];
            plane(BlockPlanes::kColor + c, load(v[0] + j) * q0, load(v[1] + j) * q1, load(v[2] + j) * q2);
        }
    }
    for (int k = 0; k < kPlanes; ++k) {
        store_float(out.fdx[k] + j, ddx[k]);
        store_float(out.fdy[k] + j, ddy[k]);
    }
    // The blocks: plane_value at each corner, and block_depth_bounds.
    const VD span = broadcast(double(kBlockSize - 1)), zero = broadcast(0.0);
    const VD sx = ddx[BlockPlanes::kZ] * span, sy = ddy[BlockPlanes::kZ] * span;
    for (int b = 0; b < kCorners; ++b) {
        const VD ox = load(in.corner_x[b] + j), oy = load(in.corner_y[b] + j);
        for (int k = 0; k < kPlanes; ++k) store_float(out.at[b][k] + j, v0[k] + ddx[k] * ox + ddy[k] * oy);
        const VD at = v0[BlockPlanes::kZ] + ddx[BlockPlanes::kZ] * ox + ddy[BlockPlanes::kZ] * oy;
        const VD step = abs(through_float(at) - at);
        const VD margin = broadcast(1e-6) * (abs(at) + abs(sx) + abs(sy)) + broadcast(1e-30);
        store_float(out.z_lo[b] + j, std_clamp01(at + std_min(sx, zero) + std_min(sy, zero) - margin - step));
        store_float(out.z_hi[b] + j, std_clamp01(at + std_max(sx, zero) + std_max(sy, zero) + margin + step));
    }
}

}  // namespace

int small_triangle_blocks(const SmallTriangleInputs& in, int count, TriangleBatch& b, BlockRecord* out) {
    static_assert(sizeof(Inputs) + sizeof(Outputs) < 200 * 1024, "scratch on the stack");
    Inputs s;
    Outputs o;
    int slot[K];
    std::uint64_t corner_mask[kCorners][K];
    std::int32_t corner_bx[kCorners][K], corner_by[kCorners][K];
    int m = 0;
    for (int i = 0; i < count; ++i) {
        b.blocks[i] = 0;
        if (b.kind[i] != kTriangleSmall) continue;
        const int j = m++;
        slot[j] = i;
        const std::int32_t area2 = b.area2[i];
        const bool front = (area2 > 0) != in.clockwise_front;
        const float* const* side = in.two_sided && !front ? in.back : in.front;
        // Counterclockwise, as setup_triangle makes it: swap vertices 1 and 2.
        const std::int32_t v[3] = {b.v[0][i], area2 < 0 ? b.v[2][i] : b.v[1][i], area2 < 0 ? b.v[1][i] : b.v[2][i]};
        for (int k = 0; k < 3; ++k) {
            s.px[k][j] = double(in.window_x[v[k]]) / kSubpixelOne;
            s.py[k][j] = double(in.window_y[v[k]]) / kSubpixelOne;
            s.val[BlockPlanes::kZ][k][j] = in.window_z[v[k]];
            if (!in.smooth) continue;  // flat: constant colors, q = 1
            s.w[k][j] = in.affine ? 1.0 : double(in.clip_w[v[k]]);
            for (int c = 0; c < 4; ++c) s.val[BlockPlanes::kColor + c][k][j] = side[c][v[k]];
        }
        for (int c = 0; c < 4; ++c) s.flat[c][j] = side[c][b.v[2][i]];  // the provoking vertex
        s.area2[j] = double(area2 < 0 ? -area2 : area2);

        // The box's 8x8 window at (x0, y0) over the up to 2 x 2 aligned
        // blocks it overlaps: columns c < 8 - sx stay in the left blocks
        // (shifted right by sx within each row), the others go to the right
        // ones; rows split likewise at 8 - sy.
        const int x0 = b.x0[i], y0 = b.y0[i];
        const int sx = x0 & int(kBlockSize - 1), sy = y0 & int(kBlockSize - 1);
        const std::uint64_t coverage = (std::uint64_t(std::uint32_t(b.mask_hi[i])) << 32) | std::uint32_t(b.mask_lo[i]);
        const std::uint64_t left_columns = 0x0101010101010101ull * ((1u << (8 - sx)) - 1);
        const std::uint64_t halves[2] = {(coverage & left_columns) << sx, (coverage & ~left_columns) >> (8 - sx)};
        for (int h = 0; h < 2; ++h) {
            corner_mask[2 * h][j] = halves[h] << (8 * sy);
            corner_mask[2 * h + 1][j] = sy ? halves[h] >> (8 * (8 - sy)) : 0;
            for (int t = 0; t < 2; ++t) {
                const int c = 2 * h + t;
                corner_bx[c][j] = x0 - sx + 8 * h;
                corner_by[c][j] = y0 - sy + 8 * t;
                s.corner_x[c][j] = double(corner_bx[c][j]) - s.px[0][j];
                s.corner_y[c][j] = double(corner_by[c][j]) - s.py[0][j];
            }
        }
    }
    // Lanes past m compute on a copy of slot 0 (finite), and are not read.
    const int padded = (m + D - 1) / D * D;
    for (int j = m; j < padded; ++j) {
        for (int k = 0; k < 3; ++k) {
            s.px[k][j] = s.px[k][0], s.py[k][j] = s.py[k][0];
            s.val[BlockPlanes::kZ][k][j] = s.val[BlockPlanes::kZ][k][0];
            if (!in.smooth) continue;
            s.w[k][j] = s.w[k][0];
            for (int c = 0; c < 4; ++c) s.val[BlockPlanes::kColor + c][k][j] = s.val[BlockPlanes::kColor + c][k][0];
        }
        for (int c = 0; c < 4; ++c) s.flat[c][j] = s.flat[c][0];
        s.area2[j] = s.area2[0];
        for (int c = 0; c < kCorners; ++c) s.corner_x[c][j] = s.corner_x[c][0], s.corner_y[c][j] = s.corner_y[c][0];
    }
    for (int j = 0; j < m; j += D) planes(s, in.smooth, o, j);

    int n = 0;
    for (int j = 0; j < m; ++j) {
        int made = 0;
        for (int c = 0; c < kCorners; ++c) {
            if (!corner_mask[c][j]) continue;
            BlockRecord& r = out[n++];
            ++made;
            r.mask = corner_mask[c][j];
            r.bx = static_cast<std::int16_t>(corner_bx[c][j]);
            r.by = static_cast<std::int16_t>(corner_by[c][j]);
            r.reserved = 0;
            for (int k = 0; k < kPlanes; ++k) {
                r.planes.v[k] = o.at[c][k][j];
                r.planes.dx[k] = o.fdx[k][j];
                r.planes.dy[k] = o.fdy[k][j];
            }
            r.z_lo = o.z_lo[c][j];
            r.z_hi = o.z_hi[c][j];
        }
        b.blocks[slot[j]] = static_cast<std::uint8_t>(made);
    }
    return n;
}

}  // namespace tessera::detail::TESSERA_ISA_NS
