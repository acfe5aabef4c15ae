// Primitive assembly (pipeline.md section 3): the vertex indices of triangle
// t of a draw, in an order that keeps the provoking vertex (flat shading)
// last, as OpenGL does.
#pragma once

#include <tessera/mesh.h>

#include <array>
#include <cstddef>
#include <cstdint>

namespace tessera::detail {

struct PrimitiveStream {
    Primitive primitive = Primitive::Triangles;
    const std::uint32_t* indices = nullptr;  // null: 0, 1, 2, ...
    std::size_t element_count = 0;           // indices (or vertices when indices is null)
};

inline std::size_t triangle_count(const PrimitiveStream& s) {
    switch (s.primitive) {
        case Primitive::Triangles: return s.element_count / 3;
        case Primitive::TriangleStrip:
        case Primitive::TriangleFan: return s.element_count >= 3 ? s.element_count - 2 : 0;
    }
    return 0;
}

inline std::array<std::uint32_t, 3> triangle_vertices(const PrimitiveStream& s, std::size_t t) {
    std::size_t e[3] = {0, 0, 0};
    switch (s.primitive) {
        case Primitive::Triangles: e[0] = 3 * t; e[1] = 3 * t + 1; e[2] = 3 * t + 2; break;
        case Primitive::TriangleStrip:
            // Odd triangles are (i+1, i, i+2): same winding, provoking vertex last.
            if (t & 1) { e[0] = t + 1; e[1] = t; } else { e[0] = t; e[1] = t + 1; }
            e[2] = t + 2;
            break;
        case Primitive::TriangleFan: e[0] = 0; e[1] = t + 1; e[2] = t + 2; break;
    }
    if (!s.indices) return {std::uint32_t(e[0]), std::uint32_t(e[1]), std::uint32_t(e[2])};
    return {s.indices[e[0]], s.indices[e[1]], s.indices[e[2]]};
}

}  // namespace tessera::detail
