// The procedural meshes of scene-format.md ("Procedural meshes, exactly"):
// computed in double precision, rounded to float once, vertices (i, j) with
// i in the outer loop, quads (a,b,c,d) emitted as (a,b,c) then (a,c,d).
// Parameters are validated by the caller.
#pragma once

#include "source_mesh.h"

#include <glm/glm.hpp>

namespace tessera::scene::detail {

SourceMesh make_sphere(double radius, int slices, int stacks);
SourceMesh make_torus(double major, double minor, int rings, int sides);
SourceMesh make_grid(glm::dvec2 size, glm::ivec2 divisions);
SourceMesh make_cube(double size);

}  // namespace tessera::scene::detail
