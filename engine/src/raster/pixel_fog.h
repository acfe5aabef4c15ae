// Fog per fragment (state.h Fog; scene-format.md "fog"), after texturing and
// before the alpha test. Include ONLY from *.isa.cpp files.
#pragma once

#include "raster/pixel_lanes.h"
#include "raster/raster_kernels.h"

#include <tessera/simd/math.h>

namespace tessera::detail::TESSERA_ISA_NS {

// exp(-x) for x >= 0 (inf and NaN give 2^-126): simd::exp2 of
// y = -x log2(e) clamped to [-126, 0], with unfused multiply-adds so that
// every level computes the same bits. Relative error a few 1e-7 plus the
// rounding of y (|y| 2^-24): far below the 1/255 of the stored color.
inline Lanes::F exp_neg(Lanes::F x) {
    using L = Lanes;
    L::F y = L::mul(x, L::fsplat(-1.4426950408889634f));
    y = L::fmin(L::fmax(y, L::fsplat(-126.0f)), L::fsplat(0.0f));
    return simd::exp2<SimdFloat, simd::UnfusedMulAdd>(SimdFloat(y)).v;
}

// The fog factor f in [0, 1] of eye depths z (>= 0).
inline Lanes::F fog_factor(const PixelFog& fog, Lanes::F z) {
    using L = Lanes;
    L::F f;
    switch (fog.mode) {
        case FogMode::Linear:
            // (end - z) / (end - start); start == end: +-inf or NaN, which
            // clamp01 turns into 1 (z < end) or 0.
            f = L::div(L::sub(L::fsplat(fog.end), z), L::fsplat(fog.end - fog.start));
            break;
        case FogMode::Exp: f = exp_neg(L::mul(L::fsplat(fog.density), z)); break;
        case FogMode::Exp2: {
            const L::F dz = L::mul(L::fsplat(fog.density), z);
            f = exp_neg(L::mul(dz, dz));
            break;
        }
        default: f = L::fsplat(1.0f); break;
    }
    return L::clamp01(f);
}

// c = f c + (1 - f) fog.color for r, g, b (alpha untouched). c in [0, 1].
inline void apply_fog(const PixelFog& fog, Lanes::F z, Lanes::F c[4]) {
    using L = Lanes;
    const L::F f = fog_factor(fog, z);
    const L::F one_minus_f = L::sub(L::fsplat(1.0f), f);
    for (int k = 0; k < 3; ++k) c[k] = L::add(L::mul(f, c[k]), L::mul(one_minus_f, L::fsplat(fog.color[k])));
}

}  // namespace tessera::detail::TESSERA_ISA_NS
