#include "vertex/varyings.h"

namespace tessera::detail {

std::uint32_t varying_kinds_of(const DrawState& state) {
    std::uint32_t kinds = 0;
    if (state.fog.enabled) kinds |= 1u << kVaryingFogDepth;
    if (state.lighting && state.shade_model == ShadeModel::Phong)  // per-pixel lighting (raster/pixel_phong.h)
        for (VaryingKind k : {kVaryingNormalX, kVaryingNormalY, kVaryingNormalZ, kVaryingEyeX, kVaryingEyeY,
                              kVaryingEyeZ})
            kinds |= 1u << k;
    return kinds;
}

}  // namespace tessera::detail
