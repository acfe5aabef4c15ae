// Per-pixel work of the tile kernels (pipeline.md 6): depth test, perspective-
// correct color (or per-pixel lighting), the per-pixel stages (each in its
// own header: Phong, texture, fog, alpha test), blending and the RGBA8 store
// of one row of an 8x8 block.
// Include ONLY from *.isa.cpp files (it uses TESSERA_ISA_NS's Lanes).
#pragma once

#include "raster/pixel_alpha_test.h"
#include "raster/pixel_fog.h"
#include "raster/pixel_framebuffer_ops.h"
#include "raster/pixel_lanes.h"
#include "raster/pixel_phong.h"
#include "raster/pixel_texture.h"
#include "raster/pixel_varyings.h"
#include "raster/raster_kernels.h"
#include "setup/raster_limits.h"

#include <bit>
#include <cstdint>

namespace tessera::detail::TESSERA_ISA_NS {

inline constexpr int kB = int(kBlockSize);  // 8

// The state of kernel V: compile-time constants, or PixelState's run-time
// values for the generic kernel and for the run-time depth variant.
template <KernelVariant V>
struct State {
    static bool smooth(const PixelState& ps) {
        if constexpr (V.generic) return ps.smooth;
        else return V.smooth;
    }
    static bool perspective(const PixelState& ps) {
        if constexpr (V.generic) return ps.perspective;
        else return V.perspective;
    }
    static BlendMode blend(const PixelState& ps) {
        if constexpr (V.generic) return ps.blend;
        else return V.blend;
    }
    static bool depth_test(const PixelState& ps) {
        if constexpr (V.generic || V.depth == DepthVariant::Runtime) return ps.depth_test;
        else return V.depth != DepthVariant::Off;
    }
    static CompareFunc depth_func(const PixelState& ps) {
        if constexpr (!V.generic && V.depth == DepthVariant::LessWrite) return CompareFunc::Less;
        else if constexpr (!V.generic && V.depth == DepthVariant::LEqualWrite) return CompareFunc::LEqual;
        else return ps.depth_func;
    }
    static bool depth_write(const PixelState& ps) {
        if constexpr (!V.generic && (V.depth == DepthVariant::LessWrite || V.depth == DepthVariant::LEqualWrite))
            return true;
        else return ps.depth_write;
    }
    // Phong and textured kernels read fog and the alpha test at run time.
    static bool fog(const PixelState& ps) {
        if constexpr (V.generic || V.phong || V.texture) return ps.fog.enabled;
        else return V.fog;
    }
    static bool alpha_test(const PixelState& ps) {
        if constexpr (V.generic || V.phong || V.texture) return ps.alpha_test.enabled;
        else return V.alpha_test;
    }
    // Phong kernels read texturing at run time too.
    static bool texture(const PixelState& ps) {
        if constexpr (V.generic || V.phong) return ps.texture.sampler != nullptr;
        else return V.texture;
    }
    // The draw has varyings (compile-time false for kernels of no stage that reads them).
    static bool varyings(const PixelState& ps) {
        if constexpr (V.generic) return ps.varying_count > 0;
        else return V.fog || V.phong || V.texture;
    }
    // Per-pixel lighting (compile-time false outside the Phong and generic kernels).
    static bool phong(const PixelState& ps) {
        if constexpr (V.generic) return ps.phong.uniforms != nullptr;
        else return V.phong;
    }
    // The stages of PixelState::needs_generic (compile-time off elsewhere).
    static bool stencil(const PixelState& ps) {
        if constexpr (V.generic) return ps.stencil.enabled;
        else return false;
    }
    static bool logic_op(const PixelState& ps) {
        if constexpr (V.generic) return ps.logic_op;
        else return false;
    }
    static bool color_mask(const PixelState& ps) {
        if constexpr (V.generic) return ps.color_write_mask != 0xFFFFFFFFu;
        else return false;
    }
};

// Shades the pixels `bits` (bit c = column c) of row r of a block. Always
// inlined into the block loop, so what is the same for every row (the
// block's planes, a flat color's bytes) is computed once per block.
// back_face: the triangle's kTriangleBackFace (Phong only). stencil: the
// row's stencil bytes (null unless S::stencil).
template <KernelVariant V>
[[gnu::always_inline]] inline std::uint64_t shade_row(const BlockPlanes& bp, const BlockVaryings& bvary,
                                                     const PixelState& ps, std::uint32_t* color, float* depth,
                                                     std::uint8_t* stencil, int r, unsigned bits, bool back_face) {
    using L = Lanes;
    using S = State<V>;
    std::uint64_t written = 0;
    const L::F fr = L::fsplat(float(r));
    for (int g = 0; g < kB / L::N; ++g) {
        const unsigned lane_bits = (bits >> (g * L::N)) & ((1u << L::N) - 1u);
        if (!lane_bits) continue;
        const int o = g * L::N;
        const L::F fc = L::add(L::fsplat(float(o)), L::iota());
        L::I live = L::from_bits(lane_bits);
        L::F z = L::fsplat(0.0f), stored_z = L::fsplat(0.0f);
        L::I depth_pass = L::isplat(-1);  // for the stencil test, which runs first
        if (S::depth_test(ps)) {
            // pipeline.md 6: z_w linear in window space; clamped to the depth range.
            z = L::clamp01(plane_at(bp, BlockPlanes::kZ, fr, fc));
            stored_z = L::fload(depth + o);
            const L::I z_pass = L::compare(S::depth_func(ps), z, stored_z);
            if (S::stencil(ps)) {
                depth_pass = z_pass;  // fragments failing it still update the stencil
            } else {
                live = L::iand(live, z_pass);
                if (!L::sign_bits(live)) continue;
                // With the alpha test, depth is written after it.
                if (S::depth_write(ps) && !S::alpha_test(ps)) L::fstore(depth + o, L::fselect(live, z, stored_z));
            }
        }
        // Perspective-correct: (a q) / q with q = w_min / w linear in window
        // space (affine: setup made q = 1, divided only for varyings: exact).
        L::F inv_q = L::fsplat(1.0f);
        if ((S::smooth(ps) && S::perspective(ps)) || S::varyings(ps))
            inv_q = L::div(L::fsplat(1.0f), plane_at(bp, BlockPlanes::kQ, fr, fc));
        [[maybe_unused]] const PixelVaryings pv{bvary, fr, fc, inv_q};
        L::F c[4];
        if (S::phong(ps)) {
            // The vertex color, unclamped, lit per pixel.
            for (int k = 0; k < 4; ++k) c[k] = L::mul(plane_at(bp, BlockPlanes::kColor + k, fr, fc), inv_q);
            phong_shade(ps.phong, pv, back_face, c);
        } else if (S::smooth(ps) && S::perspective(ps)) {
            for (int k = 0; k < 4; ++k)
                c[k] = L::clamp01(L::mul(plane_at(bp, BlockPlanes::kColor + k, fr, fc), inv_q));
        } else if (S::smooth(ps)) {
            // Affine: setup made q = 1, so c itself is linear in window space
            // (the same bytes as dividing by 1, without the division).
            for (int k = 0; k < 4; ++k) c[k] = L::clamp01(plane_at(bp, BlockPlanes::kColor + k, fr, fc));
        } else {
            for (int k = 0; k < 4; ++k) c[k] = L::clamp01(L::fsplat(bp.v[BlockPlanes::kColor + k]));
        }
        // The per-pixel stages, in OpenGL's order: texturing, fog, alpha test.
        if (S::texture(ps)) apply_texture(ps.texture, bp, bvary, pv, r, o, c);
        if (S::fog(ps)) apply_fog(ps.fog, L::fabs(pv.at(ps.fog.slot)), c);
        L::I channel[4];
        // clamp(c, 0, 1) * 255 rounded to nearest even (pipeline.md 6).
        const L::F scale = L::fsplat(255.0f);
        for (int k = 0; k < 4; ++k) channel[k] = L::round_to_int(L::mul(c[k], scale));
        if (S::alpha_test(ps)) {
            live = L::iand(live, alpha_test_pass(ps.alpha_test, channel[3]));
            if (S::depth_test(ps) && S::depth_write(ps) && !S::stencil(ps))
                L::fstore(depth + o, L::fselect(live, z, stored_z));
            if (!L::sign_bits(live)) continue;
        }
        // GL's order: alpha test, stencil test, depth test.
        if (S::stencil(ps)) {
            live = stencil_test(ps.stencil, stencil + o, live, depth_pass);
            if (S::depth_test(ps) && S::depth_write(ps)) L::fstore(depth + o, L::fselect(live, z, stored_z));
            if (!L::sign_bits(live)) continue;
        }
        const L::I dst = L::iload(color + o);
        const L::I byte_mask = L::isplat(255);
        // The logic op replaces blending (GL).
        const BlendMode blend = S::logic_op(ps) ? BlendMode::None : S::blend(ps);
        if (blend != BlendMode::None) {
            const L::I d[4] = {L::iand(dst, byte_mask), L::iand(L::shr<8>(dst), byte_mask),
                               L::iand(L::shr<16>(dst), byte_mask), L::shr<24>(dst)};
            if (blend == BlendMode::Alpha) {
                // pipeline.md 6: blending works on the stored 8-bit destination.
                // As llvmpipe (our conformance oracle) does it: source color and
                // alpha rounded to 8 bits first, then per channel (alpha too)
                // min(255, mul8(s, a) + mul8(d, 255 - a)), mul8 rounding each
                // product of 8-bit values (bit-exact against llvmpipe on 16384
                // random channels).
                const L::I a = channel[3];
                const L::I one_minus_a = L::isub(byte_mask, a);
                for (int k = 0; k < 4; ++k)
                    channel[k] = L::imin(L::iadd(mul8(channel[k], a), mul8(d[k], one_minus_a)), byte_mask);
            } else if (blend == BlendMode::Add) {
                // Saturating add of the RGBA8 source to the stored value.
                for (int k = 0; k < 4; ++k) channel[k] = L::imin(L::iadd(channel[k], d[k]), byte_mask);
            } else {
                blend_with_factors(ps, channel, d);
            }
        }
        L::I packed = L::ior(L::ior(channel[0], L::shl<8>(channel[1])),
                             L::ior(L::shl<16>(channel[2]), L::shl<24>(channel[3])));
        if (S::logic_op(ps)) packed = logic_op(ps.logic_op_mode, packed, dst);
        if (S::color_mask(ps)) {
            const L::I write = L::isplat(std::int32_t(ps.color_write_mask));
            packed = L::ior(L::iand(packed, write), L::iand(dst, inot(write)));
        }
        L::istore(color + o, L::iselect(live, packed, dst));
        written += unsigned(std::popcount(L::sign_bits(live)));
    }
    return written;
}

}  // namespace tessera::detail::TESSERA_ISA_NS
