// Primitive assembly (pipeline.md section 3): the vertex indices of
// primitive t of a draw (a triangle, a line or a point), in an order that
// keeps the provoking vertex (flat shading) last, as OpenGL does. An
// incomplete trailing primitive is not counted (mesh.h).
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

inline bool is_triangle_primitive(Primitive p) {
    return p == Primitive::Triangles || p == Primitive::TriangleStrip || p == Primitive::TriangleFan;
}

inline std::size_t primitive_count(const PrimitiveStream& s) {
    const std::size_t n = s.element_count;
    switch (s.primitive) {
        case Primitive::Triangles: return n / 3;
        case Primitive::TriangleStrip:
        case Primitive::TriangleFan: return n >= 3 ? n - 2 : 0;
        case Primitive::Points: return n;
        case Primitive::Lines: return n / 2;
        case Primitive::LineStrip: return n >= 2 ? n - 1 : 0;
        case Primitive::LineLoop: return n >= 2 ? n : 0;
    }
    return 0;
}

inline std::uint32_t element_vertex(const PrimitiveStream& s, std::size_t e) {
    return s.indices ? s.indices[e] : std::uint32_t(e);
}

// Line t: (first, last); the last vertex is the provoking one. The closing
// line of a loop is (n-1, 0), so its provoking vertex is the loop's first,
// as in OpenGL.
inline std::array<std::uint32_t, 2> line_vertices(const PrimitiveStream& s, std::size_t t) {
    std::size_t a = t, b = t + 1;
    if (s.primitive == Primitive::Lines) {
        a = 2 * t;
        b = 2 * t + 1;
    } else if (s.primitive == Primitive::LineLoop && b == s.element_count) {
        b = 0;
    }
    return {element_vertex(s, a), element_vertex(s, b)};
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
        default: break;  // not a triangle primitive: see line_vertices, element_vertex
    }
    if (!s.indices) return {std::uint32_t(e[0]), std::uint32_t(e[1]), std::uint32_t(e[2])};
    return {s.indices[e[0]], s.indices[e[1]], s.indices[e[2]]};
}

}  // namespace tessera::detail
