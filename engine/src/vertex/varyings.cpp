#include "vertex/varyings.h"

namespace tessera::detail {

std::uint32_t varying_kinds_of(const DrawState& state) {
    std::uint32_t kinds = 0;
    if (state.fog.enabled) kinds |= 1u << kVaryingFogDepth;
    return kinds;
}

}  // namespace tessera::detail
