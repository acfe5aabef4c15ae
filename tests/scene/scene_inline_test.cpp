// `inline` meshes: attributes, indices, strips and fans (converted to
// triangle lists with the provoking vertex last), points and lines, errors.
#include "scene_test_util.h"

#include <gtest/gtest.h>

namespace {

using namespace scene_test;
using tessera::scene::MeshData;
using tessera::scene::PrimitiveKind;

std::string inline_mesh(const std::string& members) { return R"({"inline": {)" + members + "}}"; }

std::string inline_error(const std::string& members, const std::string& keys = "") {
    return error_of(document(object(inline_mesh(members), keys)));
}

const std::string kSquare = R"("positions": [[0,0,0],[1,0,0],[1,1,0],[0,1,0]])";

TEST(SceneInline, TrianglesWithAttributes) {
    const MeshData m = mesh_of(inline_mesh(R"("primitive": "triangles", "positions": [[0,0,0],[1,0,0,2],[0,1,0]],
        "normals": [[0,0,1],[0,0,2],[1,0,0]], "colors": [[1,0,0,1],[0,2,0,1],[0,0,-1,0.5]],
        "texcoords": [[0,0],[1,0],[0.5,1]])"));
    EXPECT_EQ(m.primitive, PrimitiveKind::Triangles);
    ASSERT_EQ(m.positions.size(), 3u);
    EXPECT_EQ(m.positions[1], glm::vec4(1, 0, 0, 2));  // w kept
    EXPECT_EQ(m.positions[2], glm::vec4(0, 1, 0, 1));  // w defaults to 1
    EXPECT_EQ(m.normals[1], glm::vec3(0, 0, 2));  // the file's normals as given ("auto")
    EXPECT_EQ(m.colors[1], glm::vec4(0, 2, 0, 1));  // unclamped: the engine clamps per vertex
    EXPECT_EQ(m.texcoords[2], glm::vec2(0.5f, 1));
    EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2}));
}

TEST(SceneInline, IndexedTrianglesGenerateNormalsByDefault) {
    const MeshData m = mesh_of(inline_mesh(R"("primitive": "triangles", )" + kSquare + R"(, "indices": [0,1,2, 0,2,3])"));
    EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
    ASSERT_EQ(m.normals.size(), 4u);
    for (const glm::vec3& n : m.normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));
}

TEST(SceneInline, StripBecomesTrianglesWithProvokingVertexLast) {
    const MeshData m = mesh_of(inline_mesh(R"("primitive": "triangle_strip", "positions": [[0,0,0],[1,0,0],[0,1,0],[1,1,0],[0,2,0]])"));
    EXPECT_EQ(m.primitive, PrimitiveKind::Triangles);
    // Triangle i odd is (i+1, i, i+2): the winding stays and i+2 is last.
    EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2, 2, 1, 3, 2, 3, 4}));
    EXPECT_EQ(m.positions.size(), 5u);
    for (const glm::vec3& n : m.normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));  // consistent winding
    const MeshData indexed = mesh_of(inline_mesh(R"("primitive": "triangle_strip", )" + kSquare + R"(, "indices": [3, 0, 2, 1])"));
    EXPECT_EQ(indexed.indices, (std::vector<std::uint32_t>{3, 0, 2, 2, 0, 1}));
}

TEST(SceneInline, FanBecomesTriangles) {
    const MeshData m = mesh_of(inline_mesh(R"("primitive": "triangle_fan", )" + kSquare));
    EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
    const MeshData indexed = mesh_of(inline_mesh(R"("primitive": "triangle_fan", )" + kSquare + R"(, "indices": [1, 2, 3, 0])"));
    EXPECT_EQ(indexed.indices, (std::vector<std::uint32_t>{1, 2, 3, 1, 3, 0}));
}

TEST(SceneInline, PointsAndLinesKeepTheirPrimitive) {
    const MeshData p = mesh_of(inline_mesh(R"("primitive": "points", "positions": [[0,0,0]], "colors": [[1,0,0,1]])"));
    EXPECT_EQ(p.primitive, PrimitiveKind::Points);
    EXPECT_TRUE(p.indices.empty());
    EXPECT_EQ(p.normals, (std::vector<glm::vec3>{{0, 0, 1}}));  // nothing to generate from
    const MeshData l = mesh_of(inline_mesh(R"("primitive": "lines", )" + kSquare + R"(, "normals": [[1,0,0],[1,0,0],[0,1,0],[0,1,0]])"));
    EXPECT_EQ(l.primitive, PrimitiveKind::Lines);
    EXPECT_EQ(l.normals[2], glm::vec3(0, 1, 0));
    const MeshData s = mesh_of(inline_mesh(R"("primitive": "line_strip", )" + kSquare + R"(, "indices": [0, 3])"));
    EXPECT_EQ(s.primitive, PrimitiveKind::LineStrip);
    EXPECT_EQ(s.indices, (std::vector<std::uint32_t>{0, 3}));
    EXPECT_EQ(mesh_of(inline_mesh(R"("primitive": "line_loop", )" + kSquare)).primitive, PrimitiveKind::LineLoop);
}

TEST(SceneInline, CountAndRangeErrors) {
    EXPECT_TRUE(starts_with(inline_error(R"("primitive": "triangles", )" + kSquare),
                            "objects[0].mesh.inline.positions: a triangle list needs a multiple of 3 vertices, got 4 positions"));
    EXPECT_TRUE(starts_with(inline_error(R"("primitive": "triangles", )" + kSquare + R"(, "indices": [0, 1, 2, 3])"),
                            "objects[0].mesh.inline.indices: a triangle list needs a multiple of 3 vertices, got 4 indices"));
    EXPECT_TRUE(starts_with(inline_error(R"("primitive": "triangle_strip", "positions": [[0,0,0],[1,0,0]])"),
                            "objects[0].mesh.inline.positions: a triangle strip or fan needs at least 3 vertices"));
    EXPECT_TRUE(starts_with(inline_error(R"("primitive": "triangle_fan", )" + kSquare + R"(, "indices": [0, 1])"),
                            "objects[0].mesh.inline.indices: a triangle strip or fan needs at least 3 vertices"));
    EXPECT_TRUE(starts_with(inline_error(R"("primitive": "lines", "positions": [[0,0,0],[1,0,0],[1,1,0]])"),
                            "objects[0].mesh.inline.positions: a line list needs an even number of vertices"));
    EXPECT_TRUE(starts_with(inline_error(R"("primitive": "line_loop", "positions": [[0,0,0]])"),
                            "objects[0].mesh.inline.positions: a line strip or loop needs at least 2 vertices"));
    EXPECT_TRUE(starts_with(inline_error(R"("primitive": "triangles", )" + kSquare + R"(, "indices": [0, 1, 4])"),
                            "objects[0].mesh.inline.indices[2]: must be an integer in [0, 4)"));
    EXPECT_TRUE(starts_with(inline_error(R"("primitive": "triangles", )" + kSquare + R"(, "indices": [0, -1, 2])"),
                            "objects[0].mesh.inline.indices[1]: must be an integer in [0, 4)"));
    EXPECT_TRUE(starts_with(inline_error(R"("primitive": "triangles", )" + kSquare + R"(, "indices": [0, 1.5, 2])"),
                            "objects[0].mesh.inline.indices[1]: must be an integer"));
}

TEST(SceneInline, AttributeErrors) {
    const std::string tri = R"("primitive": "triangles", "positions": [[0,0,0],[1,0,0],[0,1,0]])";
    EXPECT_TRUE(starts_with(inline_error(R"("positions": [[0,0,0],[1,0,0],[0,1,0]])"),
                            "objects[0].mesh.inline.primitive: missing (required)"));
    EXPECT_TRUE(starts_with(inline_error(R"("primitive": "quads", "positions": [])"),
                            "objects[0].mesh.inline.primitive: must be one of \"triangles\""));
    EXPECT_TRUE(starts_with(inline_error(R"("primitive": "triangles")"), "objects[0].mesh.inline.positions: missing (required)"));
    EXPECT_TRUE(starts_with(inline_error(R"("primitive": "triangles", "positions": [[0,0,0],[1,0],[0,1,0]])"),
                            "objects[0].mesh.inline.positions[1]: must be [x, y, z] or [x, y, z, w]"));
    EXPECT_TRUE(starts_with(inline_error(R"("primitive": "triangles", "positions": [[0,0,0],[1,0,"0"],[0,1,0]])"),
                            "objects[0].mesh.inline.positions[1][2]: must be a finite number"));
    EXPECT_TRUE(starts_with(inline_error(tri + R"(, "normals": [[0,0,1],[0,0,1]])"),
                            "objects[0].mesh.inline.normals: must have one entry per position (3), got 2"));
    EXPECT_TRUE(starts_with(inline_error(tri + R"(, "colors": [[1,1,1],[1,1,1],[1,1,1]])"),
                            "objects[0].mesh.inline.colors[0]: must be [r, g, b, a]"));
    EXPECT_TRUE(starts_with(inline_error(tri + R"(, "texcoords": [[0,0],[1,0],[0,1],[1,1]])"),
                            "objects[0].mesh.inline.texcoords: must have one entry per position (3), got 4"));
    EXPECT_TRUE(starts_with(inline_error(tri + R"(, "uv": [])"), "objects[0].mesh.inline.uv: unknown key"));
    EXPECT_TRUE(starts_with(inline_error(tri, R"("normals": "file")"),
                            "objects[0].normals: \"file\": the mesh has no normals"));
}

}  // namespace
