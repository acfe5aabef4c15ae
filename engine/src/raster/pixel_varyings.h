// Per-pixel lane values of a block's planes (setup/block_planes.h) and of the
// varyings (vertex/shaded_vertices.h) for the tile kernels, in the
// block-value scheme of triangle_record.h.
// Include ONLY from *.isa.cpp files (it uses TESSERA_ISA_NS's Lanes).
#pragma once

#include "raster/pixel_lanes.h"
#include "setup/block_planes.h"
#include "setup/triangle_record.h"
#include "vertex/shaded_vertices.h"

namespace tessera::detail::TESSERA_ISA_NS {

// (v + fdy * r) + fdx * c of plane k of a block (BlockPlanes): the in-block
// step, the same at every level.
inline Lanes::F plane_at(const BlockPlanes& b, int k, Lanes::F fr, Lanes::F fc) {
    using L = Lanes;
    return L::add(L::add(L::fsplat(b.v[k]), L::mul(L::fsplat(b.dy[k]), fr)), L::mul(L::fsplat(b.dx[k]), fc));
}

// The varyings' planes (value * q) inside one 8x8 block, as BlockPlanes holds
// the others: float value at the block's first pixel (evaluated in double),
// float steps. Slots [0, n) of the draw are set.
struct BlockVaryings {
    float v[kMaxVaryings], dx[kMaxVaryings], dy[kMaxVaryings];
};

// The n planes vp[0, n) at offset (dx, dy) = block pixel - plane origin.
inline BlockVaryings block_varyings(const AttributePlane* vp, int n, double dx, double dy) {
    BlockVaryings b;
    for (int k = 0; k < n; ++k) {
        b.v[k] = float(vp[k].v0 + vp[k].ddx * dx + vp[k].ddy * dy);
        b.dx[k] = vp[k].fdx;
        b.dy[k] = vp[k].fdy;
    }
    return b;
}

// The varyings of the pixels of one lane group: row fr, columns fc, with
// inv_q = 1 / q of those pixels. at(s) is slot s, perspective-correct:
// ((v + dy r) + dx c) / q, the same order at every level; computed on
// demand, so a stage pays for the slots it reads.
struct PixelVaryings {
    const BlockVaryings& b;
    Lanes::F fr, fc, inv_q;

    Lanes::F at(int slot) const {
        using L = Lanes;
        const L::F v = L::add(L::add(L::fsplat(b.v[slot]), L::mul(L::fsplat(b.dy[slot]), fr)),
                              L::mul(L::fsplat(b.dx[slot]), fc));
        return L::mul(v, inv_q);
    }
};

}  // namespace tessera::detail::TESSERA_ISA_NS
