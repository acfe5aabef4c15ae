// Which varyings (shaded_vertices.h) a draw uses: decided once per draw.
#pragma once

#include "vertex/shaded_vertices.h"

#include <tessera/state.h>

#include <cstdint>

namespace tessera::detail {

// VaryingKind bits the draw's state needs. Add a line per new varying.
std::uint32_t varying_kinds_of(const DrawState& state);

inline VaryingLayout varying_layout_of(const DrawState& state) {
    return make_varying_layout(varying_kinds_of(state));
}

}  // namespace tessera::detail
