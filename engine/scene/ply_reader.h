// Stanford PLY (ascii, binary_little_endian, binary_big_endian): vertices
// with x y z, optional nx ny nz and red green blue [alpha]; `face` lists
// (fan-triangulated) or `tristrips` (-1 restarts). Other elements and
// properties are skipped. Every read is bounds-checked: a truncated file, a
// malformed header or a vertex index out of range throws MeshFileError.
#pragma once

#include "source_mesh.h"

#include <string>
#include <string_view>

namespace tessera::scene::detail {

// `bytes`: the whole (decompressed) file; `name`: used in messages.
SourceMesh read_ply(std::string_view bytes, const std::string& name);

}  // namespace tessera::scene::detail
