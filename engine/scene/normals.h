// Normal generation (scene-format.md, "Normal generation"): on triangles and
// position indices. Triangles sharing a position index are adjacent there;
// positions are divided by w; a triangle with zero area or a non-finite
// corner contributes nothing; a vertex (or corner) with no contributing
// triangle gets (0,0,1). Sums are taken in double precision, in triangle
// order, and rounded to float once.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace tessera::scene::detail {

enum class NormalWeighting { Unweighted, Area };

// One normal per position index: the normalized sum of the (unit or
// area-weighted) normals of the triangles using it.
std::vector<glm::vec3> smooth_normals(const std::vector<glm::vec4>& positions,
                                      const std::vector<std::uint32_t>& corners, NormalWeighting weighting);

// One normal per corner: its triangle's own normal.
std::vector<glm::vec3> faceted_normals(const std::vector<glm::vec4>& positions,
                                       const std::vector<std::uint32_t>& corners);

// One normal per corner: the area-weighted mean of the triangles around the
// corner's position whose normal is within crease_deg of the corner's
// triangle's normal (the triangle itself always counts).
std::vector<glm::vec3> crease_normals(const std::vector<glm::vec4>& positions,
                                      const std::vector<std::uint32_t>& corners, double crease_deg);

}  // namespace tessera::scene::detail
