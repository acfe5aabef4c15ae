// A mesh as read from a file, generated or given inline, before its normals
// are chosen and its vertices are built (mesh_builder.h).
#pragma once

#include <tessera/scene/scene.h>

#include <glm/glm.hpp>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace tessera::scene::detail {

inline constexpr std::uint32_t kNoIndex = 0xffffffffu;

struct SourceMesh {
    // Triangles for every triangle mesh: strips, fans and polygons are
    // converted to triangle lists when they are read. Points and lines keep
    // their primitive, and `corners` holds their indices as given (empty:
    // the vertices in order).
    PrimitiveKind primitive = PrimitiveKind::Triangles;

    std::vector<glm::vec4> positions;  // by position index
    std::vector<glm::vec4> colors;     // by position index; empty: no colors
    std::vector<std::uint32_t> corners;  // triangles: position index of each corner, 3 per triangle

    // Normals and texture coordinates, in one of two layouts:
    // - per position (inline, PLY, procedural): normals/texcoords are empty or
    //   have one entry per position; the *_of_corner arrays are empty;
    // - per corner (OBJ): pools indexed by normal_of_corner/texcoord_of_corner,
    //   which are non-empty only if EVERY corner has one.
    std::vector<glm::vec3> normals;
    std::vector<glm::vec2> texcoords;
    std::vector<std::uint32_t> normal_of_corner;
    std::vector<std::uint32_t> texcoord_of_corner;
    bool per_corner_attributes = false;
    bool some_corners_lack_normals = false;    // OBJ: some corners have a vn, some not
    bool some_corners_lack_texcoords = false;  // OBJ: some corners have a vt, some not

    std::size_t triangle_count() const { return primitive == PrimitiveKind::Triangles ? corners.size() / 3 : 0; }
    bool has_normals() const { return per_corner_attributes ? !normal_of_corner.empty() : !normals.empty(); }
    bool has_texcoords() const { return per_corner_attributes ? !texcoord_of_corner.empty() : !texcoords.empty(); }
};

// Errors found while reading a mesh file; the message starts with the file's
// path. The caller prefixes the JSON path.
class MeshFileError : public std::runtime_error {
public:
    explicit MeshFileError(const std::string& what) : std::runtime_error(what) {}
};

// Appends the triangles of a strip / fan of `sequence` (position indices) to
// `corners`, with the provoking vertex last as OpenGL assembles them: strip
// triangle i is (i, i+1, i+2) for even i and (i+1, i, i+2) for odd i; fan
// triangle i is (0, i+1, i+2).
void append_strip_triangles(const std::uint32_t* sequence, std::size_t count, std::vector<std::uint32_t>& corners);
void append_fan_triangles(const std::uint32_t* sequence, std::size_t count, std::vector<std::uint32_t>& corners);

}  // namespace tessera::scene::detail
