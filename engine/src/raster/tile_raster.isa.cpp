// Tile rasterizer kernels (see raster_kernels.h), compiled once per ISA.
//
// Per triangle: its pixel box clipped to the tile, walked in 8x8 blocks
// aligned to multiples of 8 (so the blocks, and every result, are the same
// for every tile size). Each block is classified per edge by the corner
// values of the edge function: outside (skip), inside (edge ignored) or
// straddling. A block with straddling edges gets an exact coverage mask: in
// 32-bit lanes when the triangle's edges are short enough (raster_limits.h),
// else in scalar 64-bit. Covered pixels are shaded a row at a time.
#include "raster/pixel_shading.h"
#include "raster/raster_kernels.h"
#include "setup/block_planes.h"
#include "setup/raster_limits.h"
#include "setup/triangle_setup.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

// The same float operation sequence at every level: cmake/TesseraIsa.cmake
// compiles every *.isa.cpp with -ffp-contract=off (no fused multiply-add).

namespace tessera::detail::TESSERA_ISA_NS {

namespace {

using L = Lanes;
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

template <KernelVariant V>
std::uint64_t shade_block(const BlockPlanes& bp, const BlockVaryings& bvary, const PixelState& ps,
                          const TileTarget& tt, int bx, int by, std::uint64_t mask, bool back_face) {
    using S = State<V>;
    const bool depth_test = S::depth_test(ps);
    std::uint64_t written = 0;
    const bool full_width = bx + kB <= tt.x1;
    for (int r = 0; r < kB && mask; ++r, mask >>= 8) {
        const unsigned bits = unsigned(mask & 0xffu);
        if (!bits) continue;
        const int y = by + r;
        auto* color = reinterpret_cast<std::uint32_t*>(tt.color + std::size_t(y) * tt.color_stride) + bx;
        float* depth = depth_test ? tt.depth + std::size_t(y) * tt.depth_stride + bx : nullptr;
        std::uint8_t* stencil = S::stencil(ps) ? tt.stencil + std::size_t(y) * tt.stencil_stride + bx : nullptr;
        if (full_width) {
            written += shade_row<V>(bp, bvary, ps, color, depth, stencil, r, bits, back_face);
            continue;
        }
        // The block sticks out of the framebuffer's right edge: work on a
        // copy so whole-vector loads and stores stay inside the row.
        const int n = tt.x1 - bx;
        std::uint32_t color_copy[kB] = {};
        float depth_copy[kB] = {};
        std::uint8_t stencil_copy[kB] = {};
        for (int i = 0; i < n; ++i) {
            color_copy[i] = color[i];
            if (depth_test) depth_copy[i] = depth[i];
            if (stencil) stencil_copy[i] = stencil[i];
        }
        written += shade_row<V>(bp, bvary, ps, color_copy, depth_copy, stencil_copy, r, bits, back_face);
        for (int i = 0; i < n; ++i) {
            color[i] = color_copy[i];
            if (depth_test) depth[i] = depth_copy[i];
            if (stencil) stencil[i] = stencil_copy[i];
        }
    }
    return written;
}

// True if the block's colors are the same at every pixel and q is 1: then
// (c q) / q is c exactly ((c + 0 r) + 0 c = c, 1 / 1 = 1, c * 1 = c), so the
// flat kernel gives the same bytes without the per-pixel division (an
// orthographic or unlit draw with one color: the fill-bound case).
inline bool constant_color(const BlockPlanes& b) {
    bool constant = b.v[BlockPlanes::kQ] == 1.0f;
    for (int k = BlockPlanes::kQ; k < BlockPlanes::kCount; ++k) constant = constant && b.dx[k] == 0.0f && b.dy[k] == 0.0f;
    return constant;
}

// shade_block, through the flat variant of V where that gives the same bytes
// (not for Phong: its colors are lit per pixel).
template <KernelVariant V>
std::uint64_t shade_block_any(const BlockPlanes& bp, const BlockVaryings& bvary, const PixelState& ps,
                              const TileTarget& tt, int bx, int by, std::uint64_t mask, bool back_face = false) {
    if constexpr (!V.generic && V.smooth && !V.phong) {
        constexpr KernelVariant kFlat{.smooth = false, .perspective = false, .blend = V.blend, .depth = V.depth,
                                       .fog = V.fog, .alpha_test = V.alpha_test, .texture = V.texture};
        if (constant_color(bp)) return shade_block<kFlat>(bp, bvary, ps, tt, bx, by, mask, false);
    }
    return shade_block<V>(bp, bvary, ps, tt, bx, by, mask, back_face);
}

// Hierarchical depth (TileTarget::block_zmax): true if no pixel of the block
// can pass the test. `zmax` bounds the stored depth of the block from above.
inline bool block_occluded(CompareFunc f, float lo, float zmax) {
    if (f == CompareFunc::Less) return lo >= zmax;
    if (f == CompareFunc::LEqual) return lo > zmax;
    return false;
}

// Keeps zmax an upper bound after the block's pixels were drawn: Less and
// LEqual only lower the stored depth (and a fully written block is at most
// the triangle's bound), Equal keeps it, the others may raise it.
inline void update_zmax(CompareFunc f, bool write, bool all_written, float hi, float& zmax) {
    if (!write || f == CompareFunc::Never || f == CompareFunc::Equal) return;
    if (f == CompareFunc::Less || f == CompareFunc::LEqual) {
        if (all_written && hi < zmax) zmax = hi;
        return;
    }
    zmax = INFINITY;
}

// A triangle whose coverage and planes setup already decided (BlockRecord):
// one block, no edge test. Its block lies in the tile that it is binned to.
template <KernelVariant V>
std::uint64_t draw_block_record(const BlockRecord& b, const PixelState& ps, const TileTarget& tt) {
    using S = State<V>;
    const int bx = b.bx, by = b.by;
    if (bx < tt.x0 || bx >= tt.x1 || by < tt.y0 || by >= tt.y1) return 0;
    float* zmax = S::depth_test(ps) && tt.block_zmax
                      ? tt.block_zmax + ((by - tt.y0) >> 3) * tt.block_zmax_stride + ((bx - tt.x0) >> 3)
                      : nullptr;
    // With the stencil test, fragments failing the depth test still count.
    if (zmax && !S::stencil(ps) && block_occluded(S::depth_func(ps), b.z_lo, *zmax)) return 0;
    static constexpr BlockVaryings kNone{};  // draws with varyings (Phong too) make no BlockRecords
    const std::uint64_t n = shade_block_any<V>(b.planes, kNone, ps, tt, bx, by, b.mask);
    if (zmax) update_zmax(S::depth_func(ps), S::depth_write(ps), n == 64, b.z_hi, *zmax);
    return n;
}

template <KernelVariant V>
std::uint64_t draw_triangle(const TriangleRecord& t, const AttributePlane* vp, const PixelState& ps,
                            const TileTarget& tt) {
    using S = State<V>;
    const int x0 = t.x0 > tt.x0 ? t.x0 : tt.x0, x1 = t.x1 < tt.x1 ? t.x1 : tt.x1;
    const int y0 = t.y0 > tt.y0 ? t.y0 : tt.y0, y1 = t.y1 < tt.y1 ? t.y1 : tt.y1;
    if (x0 >= x1 || y0 >= y1) return 0;
    const int bx0 = x0 & ~(kB - 1), by0 = y0 & ~(kB - 1);
    const bool small = (t.flags & kTriangleSmallEdges) != 0;
    const bool depth_test = S::depth_test(ps);
    const CompareFunc depth_func = S::depth_func(ps);
    float* const zmax_grid = depth_test ? tt.block_zmax : nullptr;

    // Edge values at pixel (bx0, by0) and their steps per pixel and per block.
    // Trivial accept: when the box's corner that minimizes an edge is inside
    // it, no block of the box straddles that edge.
    std::int64_t row_start[3], step_x[3], step_y[3], corner_max[3], corner_min[3];
    unsigned box_straddles = 0;
    for (int i = 0; i < 3; ++i) {
        const EdgeFunction& e = t.edge[i];
        row_start[i] = std::int64_t(e.a) * (std::int64_t(bx0) * kSubpixelOne) +
                       std::int64_t(e.b) * (std::int64_t(by0) * kSubpixelOne) + e.c;
        step_x[i] = std::int64_t(e.a) * kSubpixelOne;
        step_y[i] = std::int64_t(e.b) * kSubpixelOne;
        const std::int64_t span_x = step_x[i] * (kB - 1), span_y = step_y[i] * (kB - 1);
        corner_max[i] = (span_x > 0 ? span_x : 0) + (span_y > 0 ? span_y : 0);
        corner_min[i] = (span_x < 0 ? span_x : 0) + (span_y < 0 ? span_y : 0);
        const std::int64_t mx = e.a < 0 ? x1 - 1 : x0, my = e.b < 0 ? y1 - 1 : y0;
        if (edge_at(e, mx * kSubpixelOne, my * kSubpixelOne) < 0) box_straddles |= 1u << i;
    }

    std::uint64_t written = 0;
    for (int by = by0; by < y1; by += kB) {
        std::int64_t e0[3] = {row_start[0], row_start[1], row_start[2]};
        const int r0 = y0 > by ? y0 - by : 0, r1 = y1 - by < kB ? y1 - by : kB;
        for (int bx = bx0; bx < x1; bx += kB) {
            unsigned straddling = 0;
            bool outside = false;
            if (box_straddles) {
                for (int i = 0; i < 3; ++i) {
                    if (!(box_straddles & (1u << i))) continue;
                    if (e0[i] + corner_max[i] < 0) outside = true;
                    else if (e0[i] + corner_min[i] < 0) straddling |= 1u << i;
                }
            }
            if (!outside) {
                const int c0 = x0 > bx ? x0 - bx : 0, c1 = x1 - bx < kB ? x1 - bx : kB;
                const bool full_rect = c0 == 0 && c1 == kB && r0 == 0 && r1 == kB;
                std::uint64_t mask = full_rect ? kAllPixels : rect_mask(c0, c1, r0, r1);
                if (straddling) mask &= small ? coverage_32(t, straddling, e0) : coverage_64(t, straddling, e0);
                if (mask) {
                    const BlockPlanes bp = block_planes(t, bx, by);
                    BlockVaryings bvary;
                    if (S::varyings(ps))
                        bvary = block_varyings(vp, ps.varying_count, double(bx) - t.origin_x, double(by) - t.origin_y);
                    float* zmax = zmax_grid ? zmax_grid + ((by - tt.y0) >> 3) * tt.block_zmax_stride +
                                                  ((bx - tt.x0) >> 3)
                                            : nullptr;
                    DepthBounds zb{0.0f, 1.0f};
                    if (zmax) {
                        // The float rounding of the block's z itself is part of the margin.
                        const double z_at = plane_value(t.z, double(bx) - t.origin_x, double(by) - t.origin_y);
                        zb = block_depth_bounds(t.z, z_at, std::abs(double(bp.v[BlockPlanes::kZ]) - z_at));
                        if (!S::stencil(ps) && block_occluded(depth_func, zb.lo, *zmax)) {
                            for (int i = 0; i < 3; ++i) e0[i] += step_x[i] * kB;
                            continue;
                        }
                    }
                    const std::uint64_t n =
                        shade_block_any<V>(bp, bvary, ps, tt, bx, by, mask, (t.flags & kTriangleBackFace) != 0);
                    written += n;
                    if (zmax) update_zmax(depth_func, S::depth_write(ps), n == 64, zb.hi, *zmax);
                }
            }
            for (int i = 0; i < 3; ++i) e0[i] += step_x[i] * kB;
        }
        for (int i = 0; i < 3; ++i) row_start[i] += step_y[i] * kB;
    }
    return written;
}

template <KernelVariant V>
std::uint64_t draw_triangles(const ChunkRecords& records, const std::uint64_t* entries, std::size_t count,
                             const PixelState& ps, const TileTarget& tt) {
    using S = State<V>;
    std::uint64_t written = 0;
    for (std::size_t i = 0; i < count; ++i) {
        const std::uint32_t index = std::uint32_t(entries[i]);
        if (index & kBlockRecordIndex)
            written += draw_block_record<V>(records.blocks[index & ~kBlockRecordIndex], ps, tt);
        else
            written += draw_triangle<V>(records.triangles[index],
                                        S::varyings(ps) ? records.varying_planes + std::size_t(index) *
                                                                                  std::size_t(ps.varying_count)
                                                        : nullptr,
                                        ps, tt);
    }
    return written;
}

// The per-pixel stages (texture, fog, alpha test): only with run-time
// depth state; textured kernels also read fog and alpha test at run time.
template <bool Smooth, bool Perspective, BlendMode Blend>
DrawTrianglesFn select_stages(const KernelVariant& v) {
    constexpr auto variant = [](bool fog, bool alpha_test) {
        return KernelVariant{.smooth = Smooth, .perspective = Perspective, .blend = Blend, .depth = DepthVariant::Runtime,
                             .fog = fog, .alpha_test = alpha_test};
    };
    if (v.texture)
        return &draw_triangles<KernelVariant{.smooth = Smooth, .perspective = Perspective, .blend = Blend,
                                             .depth = DepthVariant::Runtime, .texture = true}>;
    if (v.fog && v.alpha_test) return &draw_triangles<variant(true, true)>;
    if (v.fog) return &draw_triangles<variant(true, false)>;
    return &draw_triangles<variant(false, true)>;
}

template <bool Smooth, bool Perspective, BlendMode Blend>
DrawTrianglesFn select_depth(const KernelVariant& v) {
    if (v.fog || v.alpha_test || v.texture) return select_stages<Smooth, Perspective, Blend>(v);
    constexpr auto variant = [](DepthVariant depth) {
        return KernelVariant{.smooth = Smooth, .perspective = Perspective, .blend = Blend, .depth = depth};
    };
    switch (v.depth) {
        case DepthVariant::Off: return &draw_triangles<variant(DepthVariant::Off)>;
        case DepthVariant::LessWrite: return &draw_triangles<variant(DepthVariant::LessWrite)>;
        case DepthVariant::LEqualWrite: return &draw_triangles<variant(DepthVariant::LEqualWrite)>;
        case DepthVariant::Runtime: break;
    }
    return &draw_triangles<variant(DepthVariant::Runtime)>;
}

template <bool Smooth, bool Perspective>
DrawTrianglesFn select_blend(const KernelVariant& v) {
    switch (v.blend) {
        case BlendMode::Alpha: return select_depth<Smooth, Perspective, BlendMode::Alpha>(v);
        case BlendMode::Add: return select_depth<Smooth, Perspective, BlendMode::Add>(v);
        case BlendMode::None:
        case BlendMode::Factors: break;  // only the generic kernel blends with factors (kernel_variant)
    }
    return select_depth<Smooth, Perspective, BlendMode::None>(v);
}

// Phong: one kernel per blend mode (the rest is read at run time).
DrawTrianglesFn select_phong(const KernelVariant& v) {
    constexpr auto variant = [](BlendMode b) {
        return KernelVariant{.blend = b, .depth = DepthVariant::Runtime, .phong = true};
    };
    switch (v.blend) {
        case BlendMode::Alpha: return &draw_triangles<variant(BlendMode::Alpha)>;
        case BlendMode::Add: return &draw_triangles<variant(BlendMode::Add)>;
        case BlendMode::None:
        case BlendMode::Factors: break;  // generic kernel only
    }
    return &draw_triangles<variant(BlendMode::None)>;
}

}  // namespace

DrawTrianglesFn select_draw_triangles(const KernelVariant& v) {
    if (v.phong) return select_phong(v);
    if (v.generic) return &draw_triangles<KernelVariant{.generic = true, .depth = DepthVariant::Runtime}>;
    if (!v.smooth) return select_blend<false, false>(v);
    return v.perspective ? select_blend<true, true>(v) : select_blend<true, false>(v);
}

}  // namespace tessera::detail::TESSERA_ISA_NS
