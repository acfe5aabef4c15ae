// Which varyings (shaded_vertices.h) a draw uses: decided once per draw.
#pragma once

#include "vertex/shaded_vertices.h"
#include "vertex/vertex_uniforms.h"

#include <tessera/state.h>

#include <cstddef>
#include <cstdint>

namespace tessera::detail {

// VaryingKind bits the draw's state needs. Add a line per new varying.
std::uint32_t varying_kinds_of(const DrawState& state);

// The texture coordinates of vertices [first, first + count) into their
// varyings (no texture matrix: s and t pass through unchanged). Nothing
// unless the layout has kVaryingTexS/T and the input has texcoords.
void write_texcoords(const VertexInput& in, std::size_t first, std::size_t count, ShadedVertices& out);

inline VaryingLayout varying_layout_of(const DrawState& state) {
    return make_varying_layout(varying_kinds_of(state));
}

}  // namespace tessera::detail
