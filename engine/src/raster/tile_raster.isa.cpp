// Tile rasterizer kernels (see raster_kernels.h), compiled once per ISA.
//
// Per triangle: its pixel box clipped to the tile, walked in 8x8 blocks
// aligned to multiples of 8 (so the blocks, and every result, are the same
// for every tile size). Each block is classified per edge by the corner
// values of the edge function: outside (skip), inside (edge ignored) or
// straddling. A block with straddling edges gets an exact coverage mask: in
// 32-bit lanes when the triangle's edges are short enough (raster_limits.h),
// else in scalar 64-bit. Covered pixels are shaded a row at a time.
#include "raster/raster_kernels.h"
#include "raster/pixel_lanes.h"
#include "setup/raster_limits.h"

#include <bit>
#include <cstdint>

// The same float operation sequence at every level: no fused multiply-add.
#if defined(__clang__)
#pragma clang fp contract(off)
#elif defined(__GNUC__)
#pragma GCC optimize("fp-contract=off")
#endif

namespace tessera::detail::TESSERA_ISA_NS {

namespace {

using L = Lanes;
constexpr int kB = int(kBlockSize);  // 8
constexpr std::uint64_t kAllPixels = ~std::uint64_t(0);

// Bits of the block's columns [c0, c1) in every row [r0, r1).
std::uint64_t rect_mask(int c0, int c1, int r0, int r1) {
    const std::uint64_t row = ((1u << c1) - 1u) & ~((1u << c0) - 1u);
    std::uint64_t m = 0;
    for (int r = r0; r < r1; ++r) m |= row << (8 * r);
    return m;
}

// Exact coverage of the straddling edges `edges` (bit i = edge i) in the block
// whose pixel (0, 0) has edge values e0[i]; bit 8 r + c is pixel (c, r).
std::uint64_t coverage_64(const TriangleRecord& t, unsigned edges, const std::int64_t e0[3]) {
    std::uint64_t covered = 0;
    for (int r = 0; r < kB; ++r)
        for (int c = 0; c < kB; ++c) {
            bool in = true;
            for (int i = 0; i < 3; ++i)
                if (edges & (1u << i)) {
                    const EdgeFunction& e = t.edge[i];
                    const std::int64_t v = e0[i] + std::int64_t(e.a) * (c * kSubpixelOne) +
                                           std::int64_t(e.b) * (r * kSubpixelOne);
                    in = in && v >= 0;
                }
            if (in) covered |= std::uint64_t(1) << (8 * r + c);
        }
    return covered;
}

// The same in 32-bit lanes; valid for kTriangleSmallEdges triangles, where
// every value of a straddling edge inside the block fits int32.
std::uint64_t coverage_32(const TriangleRecord& t, unsigned edges, const std::int64_t e0[3]) {
    int n = 0;
    std::int32_t base[3], step_y[3];
    L::I offset[3][kB / L::N];  // c * a * 256 for the lanes of each group
    for (int i = 0; i < 3; ++i) {
        if (!(edges & (1u << i))) continue;
        const EdgeFunction& e = t.edge[i];
        base[n] = std::int32_t(e0[i]);
        step_y[n] = e.b * kSubpixelOne;
        for (int g = 0; g < kB / L::N; ++g)
            offset[n][g] = L::iadd(L::isplat(g * L::N * e.a * kSubpixelOne), L::iota_times(e.a * kSubpixelOne));
        ++n;
    }
    std::uint64_t outside = 0;
    for (int r = 0; r < kB; ++r) {
        for (int g = 0; g < kB / L::N; ++g) {
            L::I any_negative = L::iadd(L::isplat(base[0] + r * step_y[0]), offset[0][g]);
            for (int k = 1; k < n; ++k)
                any_negative = L::ior(any_negative, L::iadd(L::isplat(base[k] + r * step_y[k]), offset[k][g]));
            outside |= std::uint64_t(L::sign_bits(any_negative)) << (8 * r + g * L::N);
        }
    }
    return ~outside;
}

// Plane values at a block's first pixel (triangle_record.h).
struct BlockValues {
    float z, q, color[4];
};

// (v + fdy * r) + fdx * c: the in-block step, the same at every level.
inline L::F plane_at(float v, const AttributePlane& p, L::F fr, L::F fc) {
    return L::add(L::add(L::fsplat(v), L::mul(L::fsplat(p.fdy), fr)), L::mul(L::fsplat(p.fdx), fc));
}

// Shades the pixels `bits` (bit c = column c) of row r of a block.
template <bool Smooth, BlendMode Blend, bool DepthTest>
std::uint64_t shade_row(const TriangleRecord& t, const PixelState& ps, const BlockValues& bv, std::uint32_t* color,
                        float* depth, int r, unsigned bits) {
    std::uint64_t written = 0;
    const L::F fr = L::fsplat(float(r));
    for (int g = 0; g < kB / L::N; ++g) {
        const unsigned lane_bits = (bits >> (g * L::N)) & ((1u << L::N) - 1u);
        if (!lane_bits) continue;
        const int o = g * L::N;
        const L::F fc = L::add(L::fsplat(float(o)), L::iota());
        L::I live = L::from_bits(lane_bits);
        if constexpr (DepthTest) {
            // pipeline.md 6: z_w linear in window space; clamped to the depth range.
            L::F z = plane_at(bv.z, t.z, fr, fc);
            z = L::clamp01(z);
            const L::F d = L::fload(depth + o);
            live = L::iand(live, L::compare(ps.depth_func, z, d));
            if (!L::sign_bits(live)) continue;
            if (ps.depth_write) L::fstore(depth + o, L::fselect(live, z, d));
        }
        L::F c[4];
        if constexpr (Smooth) {
            // Perspective-correct: (c q) / q with q = w_min / w linear in window space.
            const L::F inv_q = L::div(L::fsplat(1.0f), plane_at(bv.q, t.q, fr, fc));
            for (int k = 0; k < 4; ++k) c[k] = L::clamp01(L::mul(plane_at(bv.color[k], t.color[k], fr, fc), inv_q));
        } else {
            for (int k = 0; k < 4; ++k) c[k] = L::clamp01(L::fsplat(bv.color[k]));
        }
        const L::I dst = L::iload(color + o);
        const L::I byte_mask = L::isplat(255);
        const L::F scale = L::fsplat(255.0f);
        L::I channel[4];
        if constexpr (Blend == BlendMode::Alpha) {
            // src * a_s + dst * (1 - a_s), dst = stored / 255, for all four channels.
            const L::F a = c[3];
            const L::F one_minus_a = L::sub(L::fsplat(1.0f), a);
            const L::I d[4] = {L::iand(dst, byte_mask), L::iand(L::shr<8>(dst), byte_mask),
                               L::iand(L::shr<16>(dst), byte_mask), L::shr<24>(dst)};
            for (int k = 0; k < 4; ++k) {
                const L::F dk = L::div(L::to_float(d[k]), scale);
                const L::F v = L::clamp01(L::add(L::mul(c[k], a), L::mul(dk, one_minus_a)));
                channel[k] = L::round_to_int(L::mul(v, scale));
            }
        } else if constexpr (Blend == BlendMode::Add) {
            // Saturating add of the RGBA8 source to the stored value.
            const L::I d[4] = {L::iand(dst, byte_mask), L::iand(L::shr<8>(dst), byte_mask),
                               L::iand(L::shr<16>(dst), byte_mask), L::shr<24>(dst)};
            for (int k = 0; k < 4; ++k)
                channel[k] = L::imin(L::iadd(L::round_to_int(L::mul(c[k], scale)), d[k]), byte_mask);
        } else {
            // clamp(c, 0, 1) * 255 rounded to nearest even (pipeline.md 6).
            for (int k = 0; k < 4; ++k) channel[k] = L::round_to_int(L::mul(c[k], scale));
        }
        const L::I packed = L::ior(L::ior(channel[0], L::shl<8>(channel[1])),
                                   L::ior(L::shl<16>(channel[2]), L::shl<24>(channel[3])));
        L::istore(color + o, L::iselect(live, packed, dst));
        written += unsigned(std::popcount(L::sign_bits(live)));
    }
    return written;
}

template <bool Smooth, BlendMode Blend, bool DepthTest>
std::uint64_t shade_block(const TriangleRecord& t, const PixelState& ps, const TileTarget& tt, int bx, int by,
                          std::uint64_t mask) {
    const double dx = double(bx) - t.origin_x, dy = double(by) - t.origin_y;
    const auto at = [dx, dy](const AttributePlane& p) { return float(p.v0 + p.ddx * dx + p.ddy * dy); };
    BlockValues bv;
    bv.z = DepthTest ? at(t.z) : 0.0f;
    bv.q = Smooth ? at(t.q) : 1.0f;
    for (int k = 0; k < 4; ++k) bv.color[k] = Smooth ? at(t.color[k]) : float(t.color[k].v0);
    std::uint64_t written = 0;
    const bool full_width = bx + kB <= tt.x1;
    for (int r = 0; r < kB && mask; ++r, mask >>= 8) {
        const unsigned bits = unsigned(mask & 0xffu);
        if (!bits) continue;
        const int y = by + r;
        auto* color = reinterpret_cast<std::uint32_t*>(tt.color + std::size_t(y) * tt.color_stride) + bx;
        float* depth = DepthTest ? tt.depth + std::size_t(y) * tt.depth_stride + bx : nullptr;
        if (full_width) {
            written += shade_row<Smooth, Blend, DepthTest>(t, ps, bv, color, depth, r, bits);
            continue;
        }
        // The block sticks out of the framebuffer's right edge: work on a
        // copy so whole-vector loads and stores stay inside the row.
        const int n = tt.x1 - bx;
        std::uint32_t color_copy[kB] = {};
        float depth_copy[kB] = {};
        for (int i = 0; i < n; ++i) {
            color_copy[i] = color[i];
            if (DepthTest) depth_copy[i] = depth[i];
        }
        written += shade_row<Smooth, Blend, DepthTest>(t, ps, bv, color_copy, depth_copy, r, bits);
        for (int i = 0; i < n; ++i) {
            color[i] = color_copy[i];
            if (DepthTest) depth[i] = depth_copy[i];
        }
    }
    return written;
}

template <bool Smooth, BlendMode Blend, bool DepthTest>
std::uint64_t draw_triangle(const TriangleRecord& t, const PixelState& ps, const TileTarget& tt) {
    const int x0 = t.x0 > tt.x0 ? t.x0 : tt.x0, x1 = t.x1 < tt.x1 ? t.x1 : tt.x1;
    const int y0 = t.y0 > tt.y0 ? t.y0 : tt.y0, y1 = t.y1 < tt.y1 ? t.y1 : tt.y1;
    if (x0 >= x1 || y0 >= y1) return 0;
    const int bx0 = x0 & ~(kB - 1), by0 = y0 & ~(kB - 1);
    const bool small = (t.flags & kTriangleSmallEdges) != 0;

    // Edge values at pixel (bx0, by0) and their steps per pixel and per block.
    std::int64_t row_start[3], step_x[3], step_y[3], corner_max[3], corner_min[3];
    for (int i = 0; i < 3; ++i) {
        const EdgeFunction& e = t.edge[i];
        row_start[i] = std::int64_t(e.a) * (std::int64_t(bx0) * kSubpixelOne) +
                       std::int64_t(e.b) * (std::int64_t(by0) * kSubpixelOne) + e.c;
        step_x[i] = std::int64_t(e.a) * kSubpixelOne;
        step_y[i] = std::int64_t(e.b) * kSubpixelOne;
        const std::int64_t span_x = step_x[i] * (kB - 1), span_y = step_y[i] * (kB - 1);
        corner_max[i] = (span_x > 0 ? span_x : 0) + (span_y > 0 ? span_y : 0);
        corner_min[i] = (span_x < 0 ? span_x : 0) + (span_y < 0 ? span_y : 0);
    }

    std::uint64_t written = 0;
    for (int by = by0; by < y1; by += kB) {
        std::int64_t e0[3] = {row_start[0], row_start[1], row_start[2]};
        const int r0 = y0 > by ? y0 - by : 0, r1 = y1 - by < kB ? y1 - by : kB;
        for (int bx = bx0; bx < x1; bx += kB) {
            unsigned straddling = 0;
            bool outside = false;
            for (int i = 0; i < 3; ++i) {
                if (e0[i] + corner_max[i] < 0) outside = true;
                else if (e0[i] + corner_min[i] < 0) straddling |= 1u << i;
            }
            if (!outside) {
                const int c0 = x0 > bx ? x0 - bx : 0, c1 = x1 - bx < kB ? x1 - bx : kB;
                std::uint64_t mask = (c0 == 0 && c1 == kB && r0 == 0 && r1 == kB) ? kAllPixels : rect_mask(c0, c1, r0, r1);
                if (straddling) mask &= small ? coverage_32(t, straddling, e0) : coverage_64(t, straddling, e0);
                if (mask) written += shade_block<Smooth, Blend, DepthTest>(t, ps, tt, bx, by, mask);
            }
            for (int i = 0; i < 3; ++i) e0[i] += step_x[i] * kB;
        }
        for (int i = 0; i < 3; ++i) row_start[i] += step_y[i] * kB;
    }
    return written;
}

template <bool Smooth, BlendMode Blend, bool DepthTest>
std::uint64_t draw_triangles(const TriangleRecord* records, const std::uint64_t* entries, std::size_t count,
                             const PixelState& ps, const TileTarget& tt) {
    std::uint64_t written = 0;
    for (std::size_t i = 0; i < count; ++i)
        written += draw_triangle<Smooth, Blend, DepthTest>(records[entries[i] & 0xffffffffu], ps, tt);
    return written;
}

template <bool Smooth, BlendMode Blend>
DrawTrianglesFn select_depth(const PixelState& ps) {
    return ps.depth_test ? &draw_triangles<Smooth, Blend, true> : &draw_triangles<Smooth, Blend, false>;
}

template <bool Smooth>
DrawTrianglesFn select_blend(const PixelState& ps) {
    switch (ps.blend) {
        case BlendMode::Alpha: return select_depth<Smooth, BlendMode::Alpha>(ps);
        case BlendMode::Add: return select_depth<Smooth, BlendMode::Add>(ps);
        case BlendMode::None: break;
    }
    return select_depth<Smooth, BlendMode::None>(ps);
}

}  // namespace

DrawTrianglesFn select_draw_triangles(const PixelState& ps) {
    return ps.smooth ? select_blend<true>(ps) : select_blend<false>(ps);
}

}  // namespace tessera::detail::TESSERA_ISA_NS
