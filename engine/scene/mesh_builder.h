// From a SourceMesh and the object's `normals` key to the MeshData the
// engine draws: normals chosen or generated, vertices made distinct per
// (position, normal, texture coordinate).
#pragma once

#include "source_mesh.h"

#include <string>

namespace tessera::scene::detail {

struct NormalsSpec {
    enum class Mode { Auto, File, Average, AreaWeighted, Faceted, Crease };
    Mode mode = Mode::Auto;
    double crease_deg = 0;
};

// `normals_path`: JSON path of the object's `normals` key, for the error of
// "file" on a mesh without normals.
MeshData build_mesh(const SourceMesh& source, const NormalsSpec& normals, const std::string& normals_path);

}  // namespace tessera::scene::detail
