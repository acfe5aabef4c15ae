/// @file
/// tessera: geometry handed to a draw.
///
/// A Mesh is a view of caller-owned arrays (nothing is copied; MeshBuffer
/// below owns copies): the arrays must
/// stay alive and unchanged until the frame that draws them has finished
/// (Device::finish() or the frame's fence has been waited on).
#pragma once

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace tessera {

/// How the vertex (or index) sequence is assembled, as OpenGL does it. An
/// incomplete trailing primitive is ignored, without an error (as OpenGL's
/// glDrawArrays does): a Triangles count that is not a multiple of 3, an odd
/// Lines count, a strip or fan of fewer than 3 or a line strip or loop of
/// fewer than 2 vertices draws what is complete (the scene format rejects
/// such meshes instead). Points and lines use DrawState::point_size and
/// line_width; they are lit with the front material and never culled.
enum class Primitive : std::uint8_t { Triangles, TriangleStrip, TriangleFan, Points, Lines, LineStrip, LineLoop };

struct Mesh {
    Primitive primitive = Primitive::Triangles;
    const glm::vec4* positions = nullptr;  ///< object space, homogeneous; required
    const glm::vec3* normals = nullptr;    ///< optional: missing means (0,0,1), as glNormal3f's default
    const glm::vec4* colors = nullptr;     ///< optional: missing means DrawState::color
    std::size_t vertex_count = 0;
    const std::uint32_t* indices = nullptr;  ///< optional: missing means 0,1,2,...
    std::size_t index_count = 0;             ///< number of indices (when indices != nullptr)
    /// (s, t) per vertex; required by a textured draw, ignored otherwise.
    /// Last, so that positional initializers of the fields above still work.
    const glm::vec2* texcoords = nullptr;
};

/// A mesh that owns copies of its arrays (for callers that don't want to keep
/// their own alive): fill the vectors, then draw `view()`. The MeshBuffer must
/// outlive the frames that draw it, and must not change while they run.
struct MeshBuffer {
    Primitive primitive = Primitive::Triangles;
    std::vector<glm::vec4> positions;
    std::vector<glm::vec3> normals;  ///< empty, or one per position
    std::vector<glm::vec4> colors;   ///< empty, or one per position
    std::vector<std::uint32_t> indices;  ///< empty: vertices in order
    std::vector<glm::vec2> texcoords;    ///< empty, or one per position

    /// Copies a borrowed mesh's arrays.
    static MeshBuffer copy_of(const Mesh& m) {
        MeshBuffer b;
        b.primitive = m.primitive;
        b.positions.assign(m.positions, m.positions + m.vertex_count);
        if (m.normals) b.normals.assign(m.normals, m.normals + m.vertex_count);
        if (m.colors) b.colors.assign(m.colors, m.colors + m.vertex_count);
        if (m.texcoords) b.texcoords.assign(m.texcoords, m.texcoords + m.vertex_count);
        if (m.indices) b.indices.assign(m.indices, m.indices + m.index_count);
        return b;
    }

    Mesh view() const {
        Mesh m;
        m.primitive = primitive;
        m.positions = positions.data();
        m.normals = normals.empty() ? nullptr : normals.data();
        m.colors = colors.empty() ? nullptr : colors.data();
        m.texcoords = texcoords.empty() ? nullptr : texcoords.data();
        m.vertex_count = positions.size();
        m.indices = indices.empty() ? nullptr : indices.data();
        m.index_count = indices.size();
        return m;
    }
};

}  // namespace tessera
