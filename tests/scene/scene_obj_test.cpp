// OBJ files through tinyobjloader: polygons fanned from their first corner,
// v colors, vt, vn, negative indices, w ignored, non-finite coordinates,
// vertices distinct per (v, vt, vn); errors; gzip.
#include "scene_test_util.h"
#include "texture_image_util.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>

namespace {

using namespace scene_test;
using tessera::scene::MeshData;

std::vector<std::uint32_t> indices(std::initializer_list<std::uint32_t> i) { return i; }

// A unit square as a quad, and a pentagon next to it, in the z = 0 plane.
const std::string kQuadAndPentagon =
    "# comment\nmtllib none.mtl\no shape\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
    "v 2 0 0\nv 3 0 0\nv 3 1 0\nv 2.5 2 0\nv 2 1 0\n"
    "usemtl none\nf 1 2 3 4\ng second\nf 5 6 7 8 9\n";

TEST(SceneObj, PolygonsAreFannedFromTheirFirstCorner) {
    TempDir dir;
    dir.write("p.obj", kQuadAndPentagon);
    const MeshData m = mesh_file(dir, "p.obj");
    EXPECT_EQ(m.primitive, tessera::scene::PrimitiveKind::Triangles);
    ASSERT_EQ(m.positions.size(), 9u);  // vertices in order of first use
    EXPECT_EQ(m.positions[7], glm::vec4(2.5f, 2, 0, 1));
    EXPECT_EQ(m.indices, indices({0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7, 4, 7, 8}));
    for (const glm::vec3& n : m.normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));
    EXPECT_TRUE(m.colors.empty());
    EXPECT_TRUE(m.texcoords.empty());
}

TEST(SceneObj, VertexColorsWAndNegativeIndices) {
    TempDir dir;
    dir.write("c.obj", "v 0 0 0 1 0 0\nv 1 0 0 0 2 0\nv 0 1 0 0 0 -1\nf -3 -2 -1\nv 5 5 5 7\nv 6 5 5 2\nv 5 6 5 0.5\nf 4 5 6\n");
    const MeshData m = mesh_file(dir, "c.obj");
    ASSERT_EQ(m.positions.size(), 6u);
    EXPECT_EQ(m.positions[3], glm::vec4(5, 5, 5, 1));  // w is ignored
    ASSERT_EQ(m.colors.size(), 6u);
    EXPECT_EQ(m.colors[1], glm::vec4(0, 2, 0, 1));  // as in the file: clamping is the engine's
    EXPECT_EQ(m.colors[2], glm::vec4(0, 0, -1, 1));
    EXPECT_EQ(m.colors[4], glm::vec4(1, 1, 1, 1));  // a v line without a color: white
    EXPECT_EQ(m.indices, indices({0, 1, 2, 3, 4, 5}));
}

TEST(SceneObj, TexcoordsAndNormalsMakeDistinctVertices) {
    TempDir dir;
    // Two triangles sharing the edge 2-3, with different vt on one side (a
    // seam) and the file's normals.
    dir.write("t.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                       "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.5 0.5\n"
                       "vn 0 0 1\nvn 0 0.6 0.8\n"
                       "f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/5/2 4/4/1\n");
    const MeshData m = mesh_file(dir, "t.obj");
    // (v,vt,vn): (1,1,1) (2,2,1) (3,3,1) then (1,1,1) again, (3,5,2) new, (4,4,1).
    ASSERT_EQ(m.positions.size(), 5u);
    EXPECT_EQ(m.indices, indices({0, 1, 2, 0, 3, 4}));
    EXPECT_EQ(m.positions[3], glm::vec4(1, 1, 0, 1));
    EXPECT_EQ(m.texcoords[3], glm::vec2(0.5f, 0.5f));
    EXPECT_EQ(m.normals[3], glm::vec3(0, 0.6f, 0.8f));  // "auto": the file's normals
    EXPECT_EQ(m.texcoords[1], glm::vec2(1, 0));

    // Generated normals: vertices split only by vt share the v's normal.
    const MeshData g = mesh_file(dir, "t.obj", R"("normals": "area_weighted")");
    ASSERT_EQ(g.positions.size(), 5u);  // distinct per (v, vt)
    EXPECT_EQ(g.normals[2], glm::vec3(0, 0, 1));
    EXPECT_EQ(g.normals[3], g.normals[2]);
}

TEST(SceneObj, NormalsCountOnlyIfEveryCornerHasOne) {
    TempDir dir;
    dir.write("n.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 1 0 0\nf 1//1 2//1 3//1\nf 2 4 3\n");
    const MeshData m = mesh_file(dir, "n.obj");
    for (const glm::vec3& n : m.normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));  // generated
    EXPECT_EQ(m.positions.size(), 4u);
    EXPECT_TRUE(starts_with(mesh_file_error(dir, "n.obj", R"("normals": "file")"),
                            "objects[0].normals: \"file\": not every face corner of the mesh has a normal"));
    dir.write("none.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    EXPECT_TRUE(starts_with(mesh_file_error(dir, "none.obj", R"("normals": "file")"),
                            "objects[0].normals: \"file\": the mesh has no normals"));
    dir.write("all.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 1 0 0\nf 1//1 2//1 3//1\n");
    EXPECT_EQ(mesh_file(dir, "all.obj", R"("normals": "file")").normals[0], glm::vec3(1, 0, 0));
}

TEST(SceneObj, TexturedObjectNeedsTexcoordsOnEveryCorner) {
    TempDir dir;
    write_png_2x2(dir.path() / "tex.png");
    dir.write("part.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1\nf 1 3 2\n");
    EXPECT_TRUE(starts_with(mesh_file_error(dir, "part.obj", R"("texture": {"file": "tex.png"})"),
                            "objects[0].texture: the mesh has texture coordinates on some face corners only"));
    EXPECT_TRUE(mesh_file(dir, "part.obj").texcoords.empty());
}

TEST(SceneObj, NonFiniteCoordinatesAreAccepted) {
    TempDir dir;
    dir.write("nan.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv nan 0 0\nv 1 1 +inf\nv -Infinity 2 3\nv 1e39 0 0\n"
                         "f 1 2 3\nf 1 4 2\nf 2 5 3\nf 6 1 2\nf 7 1 2\n");
    const MeshData m = mesh_file(dir, "nan.obj");
    ASSERT_EQ(m.positions.size(), 7u);
    EXPECT_TRUE(std::isnan(m.positions[3].x));
    EXPECT_EQ(m.positions[4].z, INFINITY);
    EXPECT_EQ(m.positions[5].x, -INFINITY);
    EXPECT_EQ(m.positions[6].x, INFINITY);  // beyond float range
    EXPECT_EQ(m.indices.size(), 15u);
    // The one finite triangle keeps its normal at all three corners.
    for (std::size_t v : {0u, 1u, 2u}) EXPECT_EQ(m.normals[v], glm::vec3(0, 0, 1)) << v;
    // The same under crease and faceted.
    for (const char* mode : {R"("faceted")", R"({"crease": 45})", R"("average")"}) {
        const MeshData c = mesh_file(dir, "nan.obj", std::string(R"("normals": )") + mode);
        EXPECT_EQ(c.normals[c.indices[0]], glm::vec3(0, 0, 1)) << mode;
        EXPECT_EQ(c.normals[c.indices[1]], glm::vec3(0, 0, 1)) << mode;
        EXPECT_EQ(c.normals[c.indices[2]], glm::vec3(0, 0, 1)) << mode;
    }
}

TEST(SceneObj, CoordinatesAreRoundedOnce) {
    TempDir dir;
    // Decimal values whose nearest float differs from a naive digit-by-digit
    // accumulation; from_chars rounds them exactly.
    dir.write("r.obj", "v 0.1 0.7 3.4028234e38\nv 1.00000006 16777217 -0.3\nv 1e-45 0 0\nf 1 2 3\n");
    const MeshData m = mesh_file(dir, "r.obj");
    EXPECT_EQ(m.positions[0], glm::vec4(0.1f, 0.7f, 3.4028234e38f, 1));
    EXPECT_EQ(m.positions[1], glm::vec4(1.00000006f, 16777217.0f, -0.3f, 1));
    EXPECT_EQ(m.positions[2].x, 1e-45f);
}

TEST(SceneObj, Errors) {
    TempDir dir;
    struct BadFile {
        const char* name;
        const char* text;
        const char* error;  // after mesh_file_error_prefix
    };
    const BadFile bad[] = {
        {"range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 4\n", "face 2 references vertex 4, but the file has 3"},
        {"neg.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n", "face 1 references vertex 0"},
        {"vt.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/2 3/1\n",
         "face 1 references texture coordinate 2, but the file has 1"},
        {"vn.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//1 2//1 3//1\n", "face 1 references normal 1, but the file has 0"},
        {"two.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n", "a face has fewer than 3 vertices"},
        {"zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "malformed OBJ"},
        {"word.obj", "v 0 0 zero\nf 1 1 1\n", "line 1: bad number 'zero'"},
        {"short.obj", "v 0 0\n", "line 1: a vertex needs x, y and z"},
    };
    for (const BadFile& b : bad) {
        dir.write(b.name, b.text);
        EXPECT_TRUE(starts_with(mesh_file_error(dir, b.name), mesh_file_error_prefix(dir, b.name) + b.error)) << b.name;
    }
    EXPECT_TRUE(starts_with(mesh_file_error(dir, "missing.obj"),
                            "objects[0].mesh.file: cannot open '" + (dir.path() / "missing.obj").string() + "'"));
}

TEST(SceneObj, GzipCompressedAndSharedBetweenObjects) {
    TempDir dir;
    gzFile f = gzopen((dir.path() / "p.obj.gz").c_str(), "wb");
    ASSERT_NE(f, nullptr);
    gzwrite(f, kQuadAndPentagon.data(), static_cast<unsigned>(kQuadAndPentagon.size()));
    gzclose(f);
    const std::string mesh = R"({"file": "p.obj.gz"})";
    const Scene s = parse(document(object(mesh) + "," + object(mesh, R"("normals": "faceted")")), dir.path());
    EXPECT_EQ(s.objects[0].mesh.indices, indices({0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7, 4, 7, 8}));
    EXPECT_EQ(s.objects[1].mesh.positions.size(), 9u);  // planar: faceted shares every vertex
}

}  // namespace
