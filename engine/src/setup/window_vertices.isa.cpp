// window_vertices (window_vertices.h), compiled once per instruction set.
// The window transform runs in SIMD lanes; the outcodes in double, as
// clip_outcode computes them, in a plain loop the compiler may vectorize
// (the same IEEE double operations either way).
//
// ODR safety: compiled four times with different -m flags, so it calls no
// inline function outside an ISA namespace (no STL).
#include "setup/raster_limits.h"
#include "setup/window_vertices.h"

#include <tessera/simd/isa_lanes.h>

// The same float operation sequence at every level: cmake/TesseraIsa.cmake
// compiles every *.isa.cpp with -ffp-contract=off (no fused multiply-add).

namespace tessera::detail::TESSERA_ISA_NS {

namespace {

using VF = simd::isa_lanes::vfloat;
using VI = simd::isa_lanes::vint;
constexpr int N = VF::width;
static_assert(kVertexPad % N == 0);

// snap() of triangle_setup.cpp: round to nearest even of (c - 0.5) * 2^bits,
// clamped to +-kMaxSnapped >> coarse (an integer, so clamping before rounding
// is the same), in 1/256 units: shifted left by coarse = 8 - bits.
VI snap(VF window_coord, int bits) {
    const int coarse = kSubpixelBits - bits;
    const VF limit{float(kMaxSnapped >> coarse)}, neg_limit{-float(kMaxSnapped >> coarse)};
    const VF s = (window_coord - VF{0.5f}) * VF{float(1 << bits)};
    return round_to_int(min(max(s, neg_limit), limit)) << coarse;
}

}  // namespace

void window_vertices(const WindowParams& p, std::size_t first, std::size_t count, ShadedVertices& out) {
    const std::size_t end = padded_vertex_count(first + count);
    const ClipSpace& cs = p.clip_space;
    const double gx = cs.guard_x, gy = cs.guard_y, min_w = double(kMinW);
    constexpr std::uint32_t kNeedsClip = (1u << kClipEye) | (1u << kClipGuardLeft) | (1u << kClipGuardRight) |
                                         (1u << kClipGuardBottom) | (1u << kClipGuardTop);
    for (std::size_t i = first; i < end; ++i) {
        const float xf = out.clip[0][i], yf = out.clip[1][i], zf = out.clip[2][i], wf = out.clip[3][i];
        const double x = xf, y = yf, z = zf, w = wf;
        std::uint32_t code = 0;
        for (int k = 0; k < cs.user_planes; ++k) code |= std::uint32_t(out.clip_dist[k][i] < 0.0f) << k;
        // plane_distance() of clip.cpp, plane by plane.
        code |= std::uint32_t(z + w < 0.0) << kClipNear;
        code |= std::uint32_t(w - z < 0.0) << kClipFar;
        code |= std::uint32_t(w - min_w < 0.0) << kClipEye;
        code |= std::uint32_t(x + gx * w < 0.0) << kClipGuardLeft;
        code |= std::uint32_t(gx * w - x < 0.0) << kClipGuardRight;
        code |= std::uint32_t(y + gy * w < 0.0) << kClipGuardBottom;
        code |= std::uint32_t(gy * w - y < 0.0) << kClipGuardTop;
        code |= std::uint32_t(x + w < 0.0) << kClipLeft;
        code |= std::uint32_t(w - x < 0.0) << kClipRight;
        code |= std::uint32_t(y + w < 0.0) << kClipBottom;
        code |= std::uint32_t(w - y < 0.0) << kClipTop;
        // x - x is 0 exactly for finite x (NaN for inf and NaN).
        const bool finite = (xf - xf == 0.0f) & (yf - yf == 0.0f) & (zf - zf == 0.0f) & (wf - wf == 0.0f);
        out.outcode[i] = finite ? code : code | kClipNonFinite;
    }

    // to_window() of triangle_setup.cpp; vertices outside its precondition
    // get position (0, 0, 0, 1) instead, so no conversion overflows.
    const WindowTransform& vp = p.viewport;
    const VF hw(vp.half_width), hh(vp.half_height), one(1.0f), half(0.5f), zero(0.0f);
    const VF ox(vp.offset_x), oy(vp.offset_y), depth_near(vp.depth_near), depth_scale(vp.depth_scale);
    for (std::size_t i = first; i < end; i += N) {
        const VI code = VI::loadu(reinterpret_cast<const std::int32_t*>(out.outcode) + i);
        const auto valid = simd::cmp_eq(code & VI(std::int32_t(kNeedsClip | kClipNonFinite)), VI(0));
        const VF x = select(valid, VF::loadu(out.clip[0] + i), zero);
        const VF y = select(valid, VF::loadu(out.clip[1] + i), zero);
        const VF z = select(valid, VF::loadu(out.clip[2] + i), zero);
        const VF w = select(valid, VF::loadu(out.clip[3] + i), one);
        storeu(out.window_x + i, snap((x / w + one) * hw + ox, vp.subpixel_bits));
        storeu(out.window_y + i, snap((y / w + one) * hh + oy, vp.subpixel_bits));
        storeu(out.window_z + i, ((z / w + one) * half) * depth_scale + depth_near);
    }
}

}  // namespace tessera::detail::TESSERA_ISA_NS
