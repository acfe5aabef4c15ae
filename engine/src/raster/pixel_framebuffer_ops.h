// The GL ES 1.1 framebuffer stages that only the generic kernel runs
// (PixelState::needs_generic): the stencil test and its operations, blending
// with any pair of factors, the logic op and the color mask. Each works on
// the lanes of one row group, on 8-bit values.
// Include ONLY from *.isa.cpp files (it uses TESSERA_ISA_NS's Lanes).
#pragma once

#include "raster/pixel_lanes.h"
#include "raster/raster_kernels.h"

#include <cstdint>

namespace tessera::detail::TESSERA_ISA_NS {

// x * y / 255 for 8-bit x, y, rounded: llvmpipe's lp_build_mul_norm for
// 8-bit unorms, (t + (t >> 8) + 128) >> 8 with t = x * y. Exact for y = 255
// (x) and y = 0 (0).
inline Lanes::I mul8(Lanes::I x, Lanes::I y) {
    using L = Lanes;
    const L::I t = L::imul(x, y);
    return L::shr<8>(L::iadd(L::iadd(t, L::shr<8>(t)), L::isplat(128)));
}

inline Lanes::I inot(Lanes::I a) { return Lanes::ixor(a, Lanes::isplat(-1)); }

// What StencilOp `op` makes of the stored values s (0..255).
inline Lanes::I stencil_op(StencilOp op, Lanes::I s, int ref) {
    using L = Lanes;
    switch (op) {
        case StencilOp::Keep: return s;
        case StencilOp::Zero: return L::isplat(0);
        case StencilOp::Replace: return L::isplat(ref);
        case StencilOp::Incr: return L::imin(L::iadd(s, L::isplat(1)), L::isplat(255));  // clamped
        case StencilOp::Decr: return L::isub(s, L::imin(s, L::isplat(1)));             // clamped at 0
        case StencilOp::Invert: return L::ixor(s, L::isplat(255));
    }
    return s;
}

// The stencil test of the fragments `live` against the stored bytes
// stencil[0, N) and its update (state.h, Stencil): fail for those that fail
// it, depth_fail for those that pass it but not the depth test
// (`depth_pass`), pass for the others, in the bits of write_mask. Returns
// the fragments that pass both tests.
inline Lanes::I stencil_test(const PixelStencil& st, std::uint8_t* stencil, Lanes::I live, Lanes::I depth_pass) {
    using L = Lanes;
    std::uint32_t words[L::N];
    for (int i = 0; i < L::N; ++i) words[i] = stencil[i];
    const L::I stored = L::iload(words);
    const L::I value_mask = L::isplat(st.value_mask);
    // 8-bit integers are exact in float: the depth test's comparisons serve.
    const L::I pass = L::compare(st.func, L::to_float(L::isplat(st.ref & st.value_mask)),
                                 L::to_float(L::iand(stored, value_mask)));
    const L::I failed = L::iand(live, inot(pass));
    const L::I depth_failed = L::iand(L::iand(live, pass), inot(depth_pass));
    const L::I passed = L::iand(L::iand(live, pass), depth_pass);
    L::I next = L::iselect(failed, stencil_op(st.fail, stored, st.ref), stored);
    next = L::iselect(depth_failed, stencil_op(st.depth_fail, stored, st.ref), next);
    next = L::iselect(passed, stencil_op(st.pass, stored, st.ref), next);
    // Only the bits of the write mask change.
    next = L::ixor(stored, L::iand(L::ixor(stored, next), L::isplat(st.write_mask)));
    L::istore(words, next);
    for (int i = 0; i < L::N; ++i) stencil[i] = std::uint8_t(words[i]);
    return passed;
}

// Blend factor f for channel k of source s and destination d (8-bit).
inline Lanes::I blend_factor(BlendFactor f, int k, const Lanes::I s[4], const Lanes::I d[4]) {
    using L = Lanes;
    const L::I one = L::isplat(255);
    switch (f) {
        case BlendFactor::Zero: return L::isplat(0);
        case BlendFactor::One: return one;
        case BlendFactor::SrcColor: return s[k];
        case BlendFactor::OneMinusSrcColor: return L::isub(one, s[k]);
        case BlendFactor::DstColor: return d[k];
        case BlendFactor::OneMinusDstColor: return L::isub(one, d[k]);
        case BlendFactor::SrcAlpha: return s[3];
        case BlendFactor::OneMinusSrcAlpha: return L::isub(one, s[3]);
        case BlendFactor::DstAlpha: return d[3];
        case BlendFactor::OneMinusDstAlpha: return L::isub(one, d[3]);
        case BlendFactor::SrcAlphaSaturate: return k == 3 ? one : L::imin(s[3], L::isub(one, d[3]));
    }
    return one;
}

// BlendMode::Factors: channel = min(255, mul8(s, f_src) + mul8(d, f_dst)),
// the rounding of BlendMode::Alpha (the same bytes for SrcAlpha,
// OneMinusSrcAlpha).
inline void blend_with_factors(const PixelState& ps, Lanes::I channel[4], const Lanes::I d[4]) {
    using L = Lanes;
    const L::I s[4] = {channel[0], channel[1], channel[2], channel[3]};
    for (int k = 0; k < 4; ++k)
        channel[k] = L::imin(L::iadd(mul8(s[k], blend_factor(ps.blend_src, k, s, d)),
                                     mul8(d[k], blend_factor(ps.blend_dst, k, s, d))),
                             L::isplat(255));
}

// LogicOp `op` of the packed RGBA8 source s and destination d (bitwise, so
// per channel too).
inline Lanes::I logic_op(LogicOp op, Lanes::I s, Lanes::I d) {
    using L = Lanes;
    switch (op) {
        case LogicOp::Clear: return L::isplat(0);
        case LogicOp::And: return L::iand(s, d);
        case LogicOp::AndReverse: return L::iand(s, inot(d));
        case LogicOp::Copy: return s;
        case LogicOp::AndInverted: return L::iand(inot(s), d);
        case LogicOp::Noop: return d;
        case LogicOp::Xor: return L::ixor(s, d);
        case LogicOp::Or: return L::ior(s, d);
        case LogicOp::Nor: return inot(L::ior(s, d));
        case LogicOp::Equiv: return inot(L::ixor(s, d));
        case LogicOp::Invert: return inot(d);
        case LogicOp::OrReverse: return L::ior(s, inot(d));
        case LogicOp::CopyInverted: return inot(s);
        case LogicOp::OrInverted: return L::ior(inot(s), d);
        case LogicOp::Nand: return inot(L::iand(s, d));
        case LogicOp::Set: return L::isplat(-1);
    }
    return s;
}

}  // namespace tessera::detail::TESSERA_ISA_NS
