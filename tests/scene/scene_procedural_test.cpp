// The procedural meshes, exactly as scene-format.md fixes them: counts,
// vertex positions and normals computed in double and rounded once, the
// emission order, and counterclockwise winding seen from outside.
#include "scene_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

using namespace scene_test;
using tessera::scene::MeshData;

constexpr double kPi = std::numbers::pi;

glm::vec3 xyz(const glm::vec4& p) { return glm::vec3(p); }

// Every triangle's geometric normal points along its corners' normals (the
// triangles of a procedural mesh are small enough for that to hold at every
// corner), and no triangle is degenerate.
void expect_counterclockwise_from_outside(const MeshData& m) {
    ASSERT_EQ(m.indices.size() % 3, 0u);
    ASSERT_EQ(m.normals.size(), m.positions.size());
    int bad = 0;
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        const glm::dvec3 a(xyz(m.positions[m.indices[t]])), b(xyz(m.positions[m.indices[t + 1]])),
            c(xyz(m.positions[m.indices[t + 2]]));
        const glm::dvec3 g = glm::cross(b - a, c - a);
        ASSERT_GT(glm::length(g), 0) << "degenerate triangle " << t / 3;
        for (int k = 0; k < 3; ++k)
            if (glm::dot(g, glm::dvec3(m.normals[m.indices[t + static_cast<std::size_t>(k)]])) <= 0) ++bad;
    }
    EXPECT_EQ(bad, 0);
}

std::vector<std::uint32_t> tri(std::uint32_t a, std::uint32_t b, std::uint32_t c) { return {a, b, c}; }
std::vector<std::uint32_t> triangle_at(const MeshData& m, std::size_t t) {
    return {m.indices[3 * t], m.indices[3 * t + 1], m.indices[3 * t + 2]};
}

TEST(SceneProcedural, SphereDefaults) {
    const MeshData m = mesh_of(R"({"sphere": {}})");
    EXPECT_EQ(m.positions.size(), 17u * 33u);  // (stacks+1) x (slices+1), seam duplicated
    EXPECT_EQ(m.indices.size() / 3, 2u * 32u * (16u - 1u));  // pole triangles left out
    EXPECT_TRUE(m.colors.empty());
    EXPECT_TRUE(m.texcoords.empty());
    expect_counterclockwise_from_outside(m);
}

TEST(SceneProcedural, SphereVerticesAndOrder) {
    const MeshData m = mesh_of(R"({"sphere": {"radius": 2, "slices": 4, "stacks": 3}})");
    ASSERT_EQ(m.positions.size(), 4u * 5u);
    ASSERT_EQ(m.indices.size(), 3u * 2u * 4u * 2u);
    // Vertex (i, j) at i*(slices+1)+j, computed in double, rounded once.
    for (int i = 0; i <= 3; ++i)
        for (int j = 0; j <= 4; ++j) {
            const double theta = kPi * i / 3, phi = 2 * kPi * j / 4;
            const glm::dvec3 n(std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi));
            const std::size_t v = static_cast<std::size_t>(i * 5 + j);
            EXPECT_EQ(m.positions[v], glm::vec4(glm::vec3(2.0 * n), 1.0f)) << i << "," << j;
            EXPECT_EQ(m.normals[v], glm::vec3(n)) << i << "," << j;
        }
    EXPECT_EQ(m.positions[0], glm::vec4(0, 2, 0, 1));  // the north pole
    // i = 0: only (a,b,c) of each quad; the middle band: both; i = stacks-1:
    // only (a,c,d). a = (i,j), b = (i+1,j), c = (i+1,j+1), d = (i,j+1).
    EXPECT_EQ(triangle_at(m, 0), tri(0, 5, 6));
    EXPECT_EQ(triangle_at(m, 1), tri(1, 6, 7));
    EXPECT_EQ(triangle_at(m, 3), tri(3, 8, 9));
    EXPECT_EQ(triangle_at(m, 4), tri(5, 10, 11));
    EXPECT_EQ(triangle_at(m, 5), tri(5, 11, 6));
    EXPECT_EQ(triangle_at(m, 12), tri(10, 16, 11));  // i = 2: (a,b,c) is left out
    EXPECT_EQ(triangle_at(m, 15), tri(13, 19, 14));
    expect_counterclockwise_from_outside(m);
}

TEST(SceneProcedural, TorusVerticesAndOrder) {
    const MeshData m = mesh_of(R"({"torus": {"major": 2, "minor": 0.5, "rings": 3, "sides": 4}})");
    ASSERT_EQ(m.positions.size(), 4u * 5u);
    ASSERT_EQ(m.indices.size(), 3u * 2u * 3u * 4u);
    for (int i = 0; i <= 3; ++i)
        for (int j = 0; j <= 4; ++j) {
            const double u = 2 * kPi * i / 3, v = 2 * kPi * j / 4;
            const glm::dvec3 p((2 + 0.5 * std::cos(v)) * std::cos(u), (2 + 0.5 * std::cos(v)) * std::sin(u),
                               0.5 * std::sin(v));
            const glm::dvec3 n(std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v));
            const std::size_t k = static_cast<std::size_t>(i * 5 + j);
            EXPECT_EQ(m.positions[k], glm::vec4(glm::vec3(p), 1.0f)) << i << "," << j;
            EXPECT_EQ(m.normals[k], glm::vec3(n)) << i << "," << j;
        }
    EXPECT_EQ(m.positions[0], glm::vec4(2.5f, 0, 0, 1));
    EXPECT_EQ(triangle_at(m, 0), tri(0, 5, 6));
    EXPECT_EQ(triangle_at(m, 1), tri(0, 6, 1));
    EXPECT_EQ(triangle_at(m, 2), tri(1, 6, 7));
    EXPECT_EQ(triangle_at(m, 8), tri(5, 10, 11));
    expect_counterclockwise_from_outside(m);
    const MeshData d = mesh_of(R"({"torus": {}})");
    EXPECT_EQ(d.positions.size(), 49u * 25u);
    EXPECT_EQ(d.indices.size() / 3, 2u * 48u * 24u);
    EXPECT_EQ(d.positions[0], glm::vec4(1.25f, 0, 0, 1));
    expect_counterclockwise_from_outside(d);
}

TEST(SceneProcedural, GridVerticesAndOrder) {
    const MeshData m = mesh_of(R"({"grid": {"size": [4, 2], "divisions": [2, 1]}})");
    ASSERT_EQ(m.positions.size(), 3u * 2u);
    ASSERT_EQ(m.indices.size(), 3u * 2u * 2u);
    // (i, j) at i*(divisions[1]+1)+j: x varies with i.
    const glm::vec4 expected[] = {{-2, -1, 0, 1}, {-2, 1, 0, 1}, {0, -1, 0, 1}, {0, 1, 0, 1}, {2, -1, 0, 1}, {2, 1, 0, 1}};
    for (std::size_t k = 0; k < 6; ++k) {
        EXPECT_EQ(m.positions[k], expected[k]) << k;
        EXPECT_EQ(m.normals[k], glm::vec3(0, 0, 1));
    }
    EXPECT_EQ(triangle_at(m, 0), tri(0, 2, 3));
    EXPECT_EQ(triangle_at(m, 1), tri(0, 3, 1));
    EXPECT_EQ(triangle_at(m, 2), tri(2, 4, 5));
    EXPECT_EQ(triangle_at(m, 3), tri(2, 5, 3));
    expect_counterclockwise_from_outside(m);
    const MeshData d = mesh_of(R"({"grid": {}})");
    EXPECT_EQ(d.positions.size(), 4u);
    EXPECT_EQ(d.positions[3], glm::vec4(1, 1, 0, 1));
    // Thirds are computed as -size/2 + size*i/divisions, rounded once.
    const MeshData t = mesh_of(R"({"grid": {"size": [1, 1], "divisions": [3, 3]}})");
    EXPECT_EQ(t.positions[4].x, static_cast<float>(-0.5 + 1.0 * 1 / 3));
}

TEST(SceneProcedural, CubeCornersAndOrder) {
    const MeshData m = mesh_of(R"({"cube": {"size": 4}})");
    ASSERT_EQ(m.positions.size(), 24u);
    ASSERT_EQ(m.indices.size(), 36u);
    // +x face: axes (y, z), corners n + (-u-v, +u-v, +u+v, -u+v), times size/2.
    EXPECT_EQ(m.positions[0], glm::vec4(2, -2, -2, 1));
    EXPECT_EQ(m.positions[1], glm::vec4(2, 2, -2, 1));
    EXPECT_EQ(m.positions[2], glm::vec4(2, 2, 2, 1));
    EXPECT_EQ(m.positions[3], glm::vec4(2, -2, 2, 1));
    // -x face: axes (z, y).
    EXPECT_EQ(m.positions[4], glm::vec4(-2, -2, -2, 1));
    EXPECT_EQ(m.positions[5], glm::vec4(-2, -2, 2, 1));
    // -z face (the last): axes (y, x).
    EXPECT_EQ(m.positions[20], glm::vec4(-2, -2, -2, 1));
    EXPECT_EQ(m.positions[21], glm::vec4(-2, 2, -2, 1));
    EXPECT_EQ(m.positions[23], glm::vec4(2, -2, -2, 1));
    const glm::vec3 normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (std::size_t f = 0; f < 6; ++f)
        for (std::size_t k = 0; k < 4; ++k) {
            EXPECT_EQ(m.normals[4 * f + k], normals[f]);
            EXPECT_EQ(glm::dot(xyz(m.positions[4 * f + k]), normals[f]), 2.0f);
        }
    for (std::uint32_t f = 0; f < 6; ++f) {
        EXPECT_EQ(triangle_at(m, 2 * f), tri(4 * f, 4 * f + 1, 4 * f + 2));
        EXPECT_EQ(triangle_at(m, 2 * f + 1), tri(4 * f, 4 * f + 2, 4 * f + 3));
    }
    expect_counterclockwise_from_outside(m);
    EXPECT_EQ(mesh_of(R"({"cube": {}})").positions[0], glm::vec4(1, -1, -1, 1));
}

TEST(SceneProcedural, ParameterErrors) {
    const auto err = [](const std::string& mesh) { return error_of(document(object(mesh))); };
    EXPECT_TRUE(starts_with(err(R"({"sphere": {"slices": 2}})"), "objects[0].mesh.sphere.slices: must be an integer in [3, "));
    EXPECT_TRUE(starts_with(err(R"({"sphere": {"stacks": 1}})"), "objects[0].mesh.sphere.stacks: must be an integer in [2, "));
    EXPECT_TRUE(starts_with(err(R"({"sphere": {"stacks": 2.5}})"), "objects[0].mesh.sphere.stacks: must be an integer"));
    EXPECT_TRUE(starts_with(err(R"({"sphere": {"radius": 0}})"), "objects[0].mesh.sphere.radius: must be a finite number > 0"));
    EXPECT_TRUE(starts_with(err(R"({"sphere": {"slices": 100000, "stacks": 100000}})"),
                            "objects[0].mesh.sphere: too many vertices"));
    EXPECT_TRUE(starts_with(err(R"({"torus": {"rings": 2}})"), "objects[0].mesh.torus.rings: must be an integer in [3, "));
    EXPECT_TRUE(starts_with(err(R"({"torus": {"sides": 2}})"), "objects[0].mesh.torus.sides: must be an integer in [3, "));
    EXPECT_TRUE(starts_with(err(R"({"torus": {"minor": -1}})"), "objects[0].mesh.torus.minor: must be a finite number > 0"));
    EXPECT_TRUE(starts_with(err(R"({"torus": {"major": 0}})"), "objects[0].mesh.torus.major: must be a finite number > 0"));
    EXPECT_TRUE(starts_with(err(R"({"grid": {"divisions": [0, 1]}})"), "objects[0].mesh.grid.divisions[0]: must be an integer in [1, "));
    EXPECT_TRUE(starts_with(err(R"({"grid": {"divisions": [1]}})"), "objects[0].mesh.grid.divisions: must be an array of 2"));
    EXPECT_TRUE(starts_with(err(R"({"grid": {"size": [1, 0]}})"), "objects[0].mesh.grid.size[1]: must be a finite number > 0"));
    EXPECT_TRUE(starts_with(err(R"({"cube": {"size": -2}})"), "objects[0].mesh.cube.size: must be a finite number > 0"));
    EXPECT_TRUE(starts_with(err(R"({"cube": 2})"), "objects[0].mesh.cube: must be an object"));
    EXPECT_TRUE(starts_with(err(R"({"cube": {}, "sphere": {}})"), "objects[0].mesh: must have exactly one of"));
    EXPECT_TRUE(starts_with(err(R"({})"), "objects[0].mesh: must have exactly one of"));
    EXPECT_TRUE(starts_with(err(R"({"cone": {}})"), "objects[0].mesh.cone: unknown key"));
}

TEST(SceneProcedural, RegeneratedNormalsDoNotSmoothAcrossTheSeam) {
    // The seam's duplicated vertices are distinct indices: generated normals
    // there differ from the exact ones only slightly, and the sphere stays
    // outward everywhere.
    const MeshData m = mesh_of(R"({"sphere": {"slices": 16, "stacks": 8}})", R"("normals": "area_weighted")");
    const MeshData exact = mesh_of(R"({"sphere": {"slices": 16, "stacks": 8}})");
    ASSERT_EQ(m.positions.size(), exact.positions.size());
    for (std::size_t v = 17; v + 17 < m.positions.size(); ++v)  // poles aside
        EXPECT_GT(glm::dot(m.normals[v], exact.normals[v]), 0.97f) << v;
    expect_counterclockwise_from_outside(m);
}

}  // namespace
