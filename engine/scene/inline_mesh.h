// The `inline` mesh: primitive, positions, optional normals, colors,
// texcoords and indices, with the count and range checks of the format.
#pragma once

#include "json_reader.h"
#include "source_mesh.h"

namespace tessera::scene::detail {

// Triangle strips and fans become triangle lists (provoking vertex kept
// last); points and lines keep their primitive and indices.
SourceMesh parse_inline_mesh(const Value& v);

}  // namespace tessera::scene::detail
