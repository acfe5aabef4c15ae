#include "procedural.h"

#include <cmath>
#include <numbers>

namespace tessera::scene::detail {

namespace {

constexpr double kPi = std::numbers::pi;

void add_vertex(SourceMesh& m, const glm::dvec3& p, const glm::dvec3& n) {
    m.positions.emplace_back(glm::vec3(p), 1.0f);
    m.normals.emplace_back(n);
}

// Quads ((i,j), (i+1,j), (i+1,j+1), (i,j+1)) of a (rows+1) x (columns+1)
// vertex lattice, vertex (i,j) at index i*(columns+1)+j. skip_pole_triangles:
// the sphere's rule, leaving out (a,c,d) for i = 0 and (a,b,c) for
// i = rows-1, the triangles that touch a pole twice.
void add_lattice_quads(SourceMesh& m, int rows, int columns, bool skip_pole_triangles) {
    const auto index = [columns](int i, int j) { return static_cast<std::uint32_t>(i * (columns + 1) + j); };
    for (int i = 0; i < rows; ++i)
        for (int j = 0; j < columns; ++j) {
            const std::uint32_t a = index(i, j), b = index(i + 1, j), c = index(i + 1, j + 1), d = index(i, j + 1);
            if (!(skip_pole_triangles && i == rows - 1)) m.corners.insert(m.corners.end(), {a, b, c});
            if (!(skip_pole_triangles && i == 0)) m.corners.insert(m.corners.end(), {a, c, d});
        }
}

}  // namespace

SourceMesh make_sphere(double radius, int slices, int stacks) {
    SourceMesh m;
    for (int i = 0; i <= stacks; ++i)
        for (int j = 0; j <= slices; ++j) {
            const double theta = kPi * i / stacks, phi = 2 * kPi * j / slices;
            const glm::dvec3 n(std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi));
            add_vertex(m, radius * n, n);
        }
    add_lattice_quads(m, stacks, slices, /*skip_pole_triangles=*/true);
    return m;
}

SourceMesh make_torus(double major, double minor, int rings, int sides) {
    SourceMesh m;
    for (int i = 0; i <= rings; ++i)
        for (int j = 0; j <= sides; ++j) {
            const double u = 2 * kPi * i / rings, v = 2 * kPi * j / sides;
            const double r = major + minor * std::cos(v);
            const glm::dvec3 p(r * std::cos(u), r * std::sin(u), minor * std::sin(v));
            const glm::dvec3 n(std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v));
            add_vertex(m, p, n);
        }
    add_lattice_quads(m, rings, sides, false);
    return m;
}

SourceMesh make_grid(glm::dvec2 size, glm::ivec2 divisions) {
    SourceMesh m;
    for (int i = 0; i <= divisions.x; ++i)
        for (int j = 0; j <= divisions.y; ++j) {
            const glm::dvec3 p(-size.x / 2 + size.x * i / divisions.x, -size.y / 2 + size.y * j / divisions.y, 0.0);
            add_vertex(m, p, glm::dvec3(0, 0, 1));
        }
    add_lattice_quads(m, divisions.x, divisions.y, false);
    return m;
}

SourceMesh make_cube(double size) {
    struct Face {
        glm::dvec3 n, u, v;  // u x v = n
    };
    const glm::dvec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
    const Face faces[6] = {{x, y, z}, {-x, z, y}, {y, z, x}, {-y, x, z}, {z, x, y}, {-z, y, x}};
    SourceMesh m;
    const double h = size / 2;
    for (const Face& f : faces) {
        const std::uint32_t first = static_cast<std::uint32_t>(m.positions.size());
        for (const glm::dvec3& offset : {-f.u - f.v, f.u - f.v, f.u + f.v, -f.u + f.v}) add_vertex(m, f.n * h + offset * h, f.n);
        m.corners.insert(m.corners.end(), {first, first + 1, first + 2, first, first + 2, first + 3});
    }
    return m;
}

}  // namespace tessera::scene::detail
