/// @file
/// tessera: geometry handed to a draw.
///
/// A Mesh is a view of caller-owned arrays (nothing is copied): the arrays must
/// stay alive and unchanged until the frame that draws them has finished
/// (Device::finish() or the frame's fence has been waited on).
#pragma once

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>

namespace tessera {

enum class Primitive : std::uint8_t { Triangles, TriangleStrip, TriangleFan };

struct Mesh {
    Primitive primitive = Primitive::Triangles;
    const glm::vec4* positions = nullptr;  ///< object space, homogeneous; required
    const glm::vec3* normals = nullptr;    ///< optional: missing means (0,0,1), as glNormal3f's default
    const glm::vec4* colors = nullptr;     ///< optional: missing means DrawState::color
    std::size_t vertex_count = 0;
    const std::uint32_t* indices = nullptr;  ///< optional: missing means 0,1,2,...
    std::size_t index_count = 0;             ///< number of indices (when indices != nullptr)
};

}  // namespace tessera
