#include "vertex/varyings.h"

namespace tessera::detail {

std::uint32_t varying_kinds_of(const DrawState& state) {
    std::uint32_t kinds = 0;
    if (state.fog.enabled) kinds |= 1u << kVaryingFogDepth;
    if (state.lighting && state.shade_model == ShadeModel::Phong)  // per-pixel lighting (raster/pixel_phong.h)
        for (VaryingKind k : {kVaryingNormalX, kVaryingNormalY, kVaryingNormalZ, kVaryingEyeX, kVaryingEyeY,
                              kVaryingEyeZ})
            kinds |= 1u << k;
    if (state.texture_unit.texture) kinds |= (1u << kVaryingTexS) | (1u << kVaryingTexT);
    return kinds;
}

void write_texcoords(const VertexInput& in, std::size_t first, std::size_t count, ShadedVertices& out) {
    const VaryingLayout& l = out.varyings;
    if (!l.has(kVaryingTexS) || !in.texcoords) return;
    float* s = out.varying[l.slot[kVaryingTexS]];
    float* t = out.varying[l.slot[kVaryingTexT]];
    for (std::size_t i = first; i < first + count; ++i) {
        s[i] = in.texcoords[i].x;
        t[i] = in.texcoords[i].y;
    }
}

}  // namespace tessera::detail
