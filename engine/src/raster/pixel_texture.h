// Texturing in the tile kernels (OpenGL ES 1.1 3.8, 3.9.2): the texture
// coordinates of a lane group (varyings kVaryingTexS/T), the level of
// detail of each pixel's 2x2 quad, the sample and the texture environment
// (texture/texture_sampling.h), applied to the fragment color before fog,
// alpha test and blending.
// Include ONLY from *.isa.cpp files (it uses TESSERA_ISA_NS's Lanes).
#pragma once

#include "raster/pixel_lanes.h"
#include "raster/pixel_varyings.h"
#include "raster/raster_kernels.h"
#include "texture/texture_sampling.h"

namespace tessera::detail::TESSERA_ISA_NS {

using TexF = SimdFloat;  // the sampler is written over simd/ lanes

// s and t at the pixels (fc, fr) of the block, perspective-correct.
struct TexCoords {
    TexF s, t;
};
inline TexCoords texcoords_at(const PixelTexture& pt, const BlockPlanes& bp, const BlockVaryings& bvary, Lanes::F fr,
                              Lanes::F fc) {
    using L = Lanes;
    const L::F inv_q = L::div(L::fsplat(1.0f), plane_at(bp, BlockPlanes::kQ, fr, fc));
    const PixelVaryings pv{bvary, fr, fc, inv_q};
    return {TexF(pv.at(pt.slot_s)), TexF(pv.at(pt.slot_t))};
}

// Replaces c[0..3], the fragment colors of the lanes at row r, columns
// o .. o + N - 1 of the block (coordinates `pv`), by the texture
// environment's result. Not inlined: one copy of the sampler per
// instruction set, whatever the number of textured kernels.
[[gnu::noinline]] inline void apply_texture(const PixelTexture& pt, const BlockPlanes& bp, const BlockVaryings& bvary,
                                            const PixelVaryings& pv, int r, int o, Lanes::F* c) {
    using L = Lanes;
    const SamplerUniforms& u = *pt.sampler;
    const TexF s(pv.at(pt.slot_s)), t(pv.at(pt.slot_t));
    TexF lambda(0.0f);
    if (needs_lambda(u)) {
        // Lambda per 2x2 quad (blocks start at multiples of 8, so quads are
        // aligned in the framebuffer), from the differences of s and t from
        // its upper-left pixel to the right and to the lower one: every
        // pixel of a quad gets the same lambda. Upper-left is llvmpipe's
        // choice (its quads run top-down); on a receding plane the upper
        // and the lower row differ in lambda by up to ~0.1.
        alignas(32) static constexpr float kQuadColumn[8] = {0, 0, 2, 2, 4, 4, 6, 6};
        const L::F c0 = L::add(L::fsplat(float(o & ~1)), L::fload(kQuadColumn));
        const L::F c1 = L::add(c0, L::fsplat(1.0f));
        const L::F r0 = L::fsplat(float(r & ~1)), r1 = L::fsplat(float((r & ~1) + 1));
        const TexCoords p00 = texcoords_at(pt, bp, bvary, r1, c0), p10 = texcoords_at(pt, bp, bvary, r1, c1),
                        p01 = texcoords_at(pt, bp, bvary, r0, c0);
        lambda = quad_lambda(u, p00.s, p00.t, p10.s, p10.t, p01.s, p01.t);
    }
    TexF tex[4], color[4];
    sample_texture(u, s, t, lambda, tex);
    for (int k = 0; k < 4; ++k) color[k] = TexF(c[k]);
    apply_texture_env(u, tex, color);
    for (int k = 0; k < 4; ++k) c[k] = color[k].v;
}

}  // namespace tessera::detail::TESSERA_ISA_NS
