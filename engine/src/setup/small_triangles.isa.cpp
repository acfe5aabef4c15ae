// small_triangle_blocks (triangle_batch.h), compiled once per instruction
// set: the BlockRecords of several small triangles at once. Their planes
// are those of setup_triangle and make_block_record (triangle_setup.cpp,
// block_planes.h): the same IEEE double operations in the same order, so
// the same bits, in double lanes (GCC/Clang vector extensions: simd/ has
// float and int lanes only), half as many as the level's float lanes (one
// at the scalar level).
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
inline VD load_int(const std::int32_t* p) { return double(*p); }
inline VD load_float(const float* p) { return double(*p); }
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
// Lanes from int32 / float arrays, converted exactly to double.
inline VD load_int(const std::int32_t* p) {
    typedef std::int32_t ints __attribute__((vector_size(4 * D)));
    ints v;
    __builtin_memcpy(&v, p, sizeof v);
    return __builtin_convertvector(v, VD);
}
inline VD load_float(const float* p) {
    DoubleLanes<D>::narrow v;
    __builtin_memcpy(&v, p, sizeof v);
    return __builtin_convertvector(v, VD);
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

// The small triangles of a batch, counterclockwise (slot j = the j-th small
// triangle), as stored: the lanes convert to double.
struct Inputs {
    alignas(64) std::int32_t x[3][K], y[3][K];  // snapped window positions
    alignas(64) float val[kPlanes][3][K];       // z, (q: unused), colors, as ShadedVertices has them
    alignas(64) float w[3][K];
    alignas(64) float flat[4][K];  // the provoking vertex's color
    alignas(64) double area2[K];
    alignas(64) std::int32_t corner_x[kCorners][K], corner_y[kCorners][K];  // each block's first pixel
};
// The BlockRecord fields, as floats (rounded to nearest as float(double)).
struct Outputs {
    alignas(64) float fdx[kPlanes][K], fdy[kPlanes][K];
    alignas(64) float at[kCorners][kPlanes][K];  // plane values at each corner's block
    alignas(64) float z_lo[kCorners][K], z_hi[kCorners][K];
};

// setup_triangle's planes and make_block_record for slots [j, j + D).
void planes(const Inputs& in, bool smooth, Outputs& out, int j) {
    // double(snapped) / 256, as setup_triangle.
    const auto pixels = [&](const std::int32_t* p) { return load_int(p + j) / double(kSubpixelOne); };
    const VD px0 = pixels(in.x[0]), py0 = pixels(in.y[0]);
    const VD dx1 = pixels(in.x[1]) - px0, dy1 = pixels(in.y[1]) - py0;
    const VD dx2 = pixels(in.x[2]) - px0, dy2 = pixels(in.y[2]) - py0;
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
    plane(BlockPlanes::kZ, load_float(in.val[0][0] + j), load_float(in.val[0][1] + j), load_float(in.val[0][2] + j));
    if (!smooth) {
        constant(BlockPlanes::kQ, broadcast(1.0));
        for (int c = 0; c < 4; ++c) constant(BlockPlanes::kColor + c, load_float(in.flat[c] + j));
    } else {
        const VD w0 = load_float(in.w[0] + j), w1 = load_float(in.w[1] + j), w2 = load_float(in.w[2] + j);
        VD w_min = w0;  // std::min({w0, w1, w2}): the first smallest
        w_min = lt_select(w1, w_min, w1, w_min);
        w_min = lt_select(w2, w_min, w2, w_min);
        const VD q0 = w_min / w0, q1 = w_min / w1, q2 = w_min / w2;
        plane(BlockPlanes::kQ, q0, q1, q2);
        for (int c = 0; c < 4; ++c) {
            const float (*v)[K] = in.val[BlockPlanes::kColor + c];
            plane(BlockPlanes::kColor + c, load_float(v[0] + j) * q0, load_float(v[1] + j) * q1,
                  load_float(v[2] + j) * q2);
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
        const VD ox = load_int(in.corner_x[b] + j) - px0, oy = load_int(in.corner_y[b] + j) - py0;
        for (int k = 0; k < kPlanes; ++k) store_float(out.at[b][k] + j, v0[k] + ddx[k] * ox + ddy[k] * oy);
        const VD at = v0[BlockPlanes::kZ] + ddx[BlockPlanes::kZ] * ox + ddy[BlockPlanes::kZ] * oy;
        const VD step = abs(through_float(at) - at);
        const VD margin = broadcast(1e-6) * (abs(at) + abs(sx) + abs(sy)) + broadcast(1e-30);
        store_float(out.z_lo[b] + j, std_clamp01(at + std_min(sx, zero) + std_min(sy, zero) - margin - step));
        store_float(out.z_hi[b] + j, std_clamp01(at + std_max(sx, zero) + std_max(sy, zero) + margin + step));
    }
}

}  // namespace

int small_triangle_blocks(const TriangleBatchInputs& in, int count, TriangleBatch& b, BlockRecord* out) {
    static_assert(sizeof(Inputs) + sizeof(Outputs) < 200 * 1024, "scratch on the stack");
    Inputs s;
    Outputs o;
    int slot[K];
    std::uint64_t corner_mask[kCorners][K];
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
            s.x[k][j] = in.window_x[v[k]];
            s.y[k][j] = in.window_y[v[k]];
            s.val[BlockPlanes::kZ][k][j] = in.window_z[v[k]];
            if (!in.smooth) continue;  // flat: constant colors, q = 1
            s.w[k][j] = in.affine ? 1.0f : in.clip_w[v[k]];
            for (int c = 0; c < 4; ++c) s.val[BlockPlanes::kColor + c][k][j] = side[c][v[k]];
        }
        if (!in.smooth)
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
                s.corner_x[2 * h + t][j] = x0 - sx + 8 * h;
                s.corner_y[2 * h + t][j] = y0 - sy + 8 * t;
            }
        }
    }
    // Lanes past m compute on a copy of slot 0 (finite), and are not read.
    const int padded = (m + D - 1) / D * D;
    for (int j = m; j < padded; ++j) {
        for (int k = 0; k < 3; ++k) {
            s.x[k][j] = s.x[k][0], s.y[k][j] = s.y[k][0];
            s.val[BlockPlanes::kZ][k][j] = s.val[BlockPlanes::kZ][k][0];
            if (!in.smooth) continue;
            s.w[k][j] = s.w[k][0];
            for (int c = 0; c < 4; ++c) s.val[BlockPlanes::kColor + c][k][j] = s.val[BlockPlanes::kColor + c][k][0];
        }
        if (!in.smooth)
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
            r.bx = static_cast<std::int16_t>(s.corner_x[c][j]);
            r.by = static_cast<std::int16_t>(s.corner_y[c][j]);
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
