// Wavefront OBJ through tinyobjloader: v (with optional r g b), vt, vn and
// f; polygons fan-triangulated from their first corner. A face of fewer
// than 3 corners or referencing a missing v/vt/vn is a MeshFileError.
#pragma once

#include "source_mesh.h"

#include <string>
#include <string_view>

namespace tessera::scene::detail {

// `text`: the whole (decompressed) file; `name`: used in messages.
// The result uses per-corner attributes (SourceMesh::per_corner_attributes).
SourceMesh read_obj(std::string_view text, const std::string& name);

}  // namespace tessera::scene::detail
