// PLY files: ascii, binary little and big endian; face lists of any count
// and index types, tristrips with -1 restarts, normals and colors, skipped
// elements and properties; truncation and range errors; gzip.
#include "scene_test_util.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <bit>
#include <cmath>
#include <cstring>

namespace {

using namespace scene_test;
using tessera::scene::MeshData;

// Appends v in the file's byte order.
template <class T>
void put(std::string& out, T v, bool little_endian) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    if (little_endian != (std::endian::native == std::endian::little)) std::reverse(b, b + sizeof(T));
    out.append(b, sizeof(T));
}

// A binary PLY: 5 vertices (x y z, a float "confidence", uchar colors), an
// "edge" element to skip, and a quad + a triangle as faces with a ushort
// count, uint indices and a trailing int "flags" property.
std::string binary_ply(bool little) {
    std::string s = std::string("ply\nformat ") + (little ? "binary_little_endian" : "binary_big_endian") +
                    " 1.0\ncomment made by a test\nelement vertex 5\nproperty float x\nproperty float y\n"
                    "property float z\nproperty float confidence\nproperty uchar red\nproperty uchar green\n"
                    "property uchar blue\nelement edge 1\nproperty list uchar int vertex_pair\n"
                    "element face 2\nproperty list ushort uint vertex_indices\nproperty int flags\nend_header\n";
    const float p[5][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}};
    for (int v = 0; v < 5; ++v) {
        for (float c : p[v]) put(s, c, little);
        put(s, 0.5f, little);
        put<std::uint8_t>(s, static_cast<std::uint8_t>(v * 50), little);
        put<std::uint8_t>(s, 255, little);
        put<std::uint8_t>(s, 0, little);
    }
    put<std::uint8_t>(s, 2, little);  // the edge
    put<std::int32_t>(s, 0, little);
    put<std::int32_t>(s, 1, little);
    put<std::uint16_t>(s, 4, little);  // the quad
    for (std::uint32_t i : {0u, 1u, 2u, 3u}) put(s, i, little);
    put<std::int32_t>(s, 7, little);
    put<std::uint16_t>(s, 3, little);  // the triangle
    for (std::uint32_t i : {1u, 4u, 2u}) put(s, i, little);
    put<std::int32_t>(s, 7, little);
    return s;
}

void expect_binary_ply_mesh(const MeshData& m) {
    ASSERT_EQ(m.positions.size(), 5u);
    EXPECT_EQ(m.positions[4], glm::vec4(2, 0, 0, 1));
    // The quad fanned from its first vertex, then the triangle.
    EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3, 1, 4, 2}));
    ASSERT_EQ(m.colors.size(), 5u);
    EXPECT_EQ(m.colors[1], glm::vec4(50.0f / 255.0f, 1, 0, 1));
    EXPECT_EQ(m.colors[4], glm::vec4(200.0f / 255.0f, 1, 0, 1));
    for (const glm::vec3& n : m.normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));
}

TEST(ScenePly, BinaryLittleEndianFaces) {
    TempDir dir;
    dir.write("m.ply", binary_ply(true));
    expect_binary_ply_mesh(mesh_file(dir, "m.ply"));
}

TEST(ScenePly, BinaryBigEndianFaces) {
    TempDir dir;
    dir.write("m.ply", binary_ply(false));
    expect_binary_ply_mesh(mesh_file(dir, "m.ply"));
}

TEST(ScenePly, AsciiWithNormalsAndFloatColors) {
    TempDir dir;
    dir.write("m.ply",
              "ply\r\nformat ascii 1.0\r\nelement vertex 4\r\nproperty double x\r\nproperty double y\r\n"
              "property double z\r\nproperty float nx\r\nproperty float ny\r\nproperty float nz\r\n"
              "property float red\r\nproperty float green\r\nproperty float blue\r\nproperty float alpha\r\n"
              "element face 1\r\nproperty list uchar int vertex_index\r\nend_header\r\n"
              "0 0 0  0 0 1  1 0 0 0.5\r\n1 0 0  0 0 1  0 1 0 1\r\n+1 1 0  0 0.5 1  0 0 1 1\r\n"
              "0 1e0 0  0 0 1  2 2 2 2\r\n4 0 1 2 3\r\n");
    const MeshData m = mesh_file(dir, "m.ply");
    ASSERT_EQ(m.positions.size(), 4u);
    EXPECT_EQ(m.positions[2], glm::vec4(1, 1, 0, 1));
    EXPECT_EQ(m.normals[2], glm::vec3(0, 0.5f, 1));  // the file's normals ("auto")
    EXPECT_EQ(m.colors[0], glm::vec4(1, 0, 0, 0.5f));
    EXPECT_EQ(m.colors[3], glm::vec4(2, 2, 2, 2));  // float colors as they are
    EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
    // Generated instead: the file's normals are ignored.
    const MeshData g = mesh_file(dir, "m.ply", R"("normals": "average")");
    EXPECT_EQ(g.normals[2], glm::vec3(0, 0, 1));
}

TEST(ScenePly, TristripsWithRestarts) {
    TempDir dir;
    // Strip 0 1 2 3, restart, strip 4 5 6; a lone "7 -1" restart is no triangle.
    dir.write("s.ply",
              "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
              "element tristrips 1\nproperty list int int vertex_indices\nend_header\n"
              "0 0 0\n1 0 0\n0 1 0\n1 1 0\n5 0 0\n6 0 0\n5 1 0\n9 9 9\n"
              "11 0 1 2 3 -1 4 5 6 -1 7 -1\n");
    const MeshData m = mesh_file(dir, "s.ply");
    EXPECT_EQ(m.primitive, tessera::scene::PrimitiveKind::Triangles);
    // Odd strip triangles are (i+1, i, i+2): same winding, provoking vertex last.
    EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2, 2, 1, 3, 4, 5, 6}));
    for (std::size_t v = 0; v < 7; ++v) EXPECT_EQ(m.normals[v], glm::vec3(0, 0, 1)) << v;
    EXPECT_EQ(m.normals[7], glm::vec3(0, 0, 1));  // used by no triangle

    // The same strips in binary big endian, with a uchar count type.
    std::string b = "ply\nformat binary_big_endian 1.0\nelement vertex 7\nproperty float x\nproperty float y\n"
                    "property float z\nelement tristrips 2\nproperty list uchar short vertex_indices\nend_header\n";
    const float p[7][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {5, 0, 0}, {6, 0, 0}, {5, 1, 0}};
    for (const auto& v : p)
        for (float c : v) put(b, c, false);
    put<std::uint8_t>(b, 4, false);
    for (std::int16_t i : {0, 1, 2, 3}) put(b, i, false);
    put<std::uint8_t>(b, 4, false);
    for (std::int16_t i : {-1, 4, 5, 6}) put(b, i, false);
    dir.write("b.ply", b);
    EXPECT_EQ(mesh_file(dir, "b.ply").indices, m.indices);
}

TEST(ScenePly, TruncatedFilesAreErrorsNamingTheFile) {
    TempDir dir;
    std::string ply = binary_ply(true);
    dir.write("cut.ply", ply.substr(0, ply.size() - 3));
    const std::string e = mesh_file_error(dir, "cut.ply");
    EXPECT_TRUE(starts_with(e, mesh_file_error_prefix(dir, "cut.ply") + "truncated PLY data (in face 1)"))
        << e;
    dir.write("cut2.ply", ply.substr(0, ply.find("end_header") + 11 + 30));
    EXPECT_TRUE(starts_with(mesh_file_error(dir, "cut2.ply"), mesh_file_error_prefix(dir, "cut2.ply") + "truncated PLY data (in vertex 1)"));
    dir.write("cut3.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                          "end_header\n0 0 0\n1 0 0\n0 1\n");
    EXPECT_TRUE(starts_with(mesh_file_error(dir, "cut3.ply"), mesh_file_error_prefix(dir, "cut3.ply") + "truncated PLY data (in vertex 2)"));
    // A header that promises far more than the file holds.
    dir.write("lie.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\n"
                         "property float y\nproperty float z\nend_header\n0000");
    EXPECT_TRUE(starts_with(mesh_file_error(dir, "lie.ply"), "objects[0].mesh.file: "));
}

TEST(ScenePly, IndexAndFaceErrors) {
    TempDir dir;
    const std::string header = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                               "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n"
                               "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    dir.write("range.ply", header + "3 0 1 3\n");
    EXPECT_TRUE(starts_with(mesh_file_error(dir, "range.ply"), mesh_file_error_prefix(dir, "range.ply") + "face 1 references vertex 3, but the file has 3 vertices"));
    dir.write("negative.ply", header + "3 0 -1 2\n");
    EXPECT_TRUE(starts_with(mesh_file_error(dir, "negative.ply"), mesh_file_error_prefix(dir, "negative.ply") + "face 1 references vertex -1"));
    dir.write("two.ply", header + "2 0 1\n");
    EXPECT_TRUE(starts_with(mesh_file_error(dir, "two.ply"), mesh_file_error_prefix(dir, "two.ply") + "face 1 has 2 vertices (at least 3 needed)"));
    dir.write("word.ply", header + "3 0 one 2\n");
    EXPECT_TRUE(starts_with(mesh_file_error(dir, "word.ply"), mesh_file_error_prefix(dir, "word.ply") + "bad PLY number 'one'"));
}

TEST(ScenePly, HeaderErrors) {
    TempDir dir;
    const auto error_for = [&](const std::string& text) {
        dir.write("h.ply", text);
        return mesh_file_error(dir, "h.ply");
    };
    const std::string prefix = mesh_file_error_prefix(dir, "h.ply");
    EXPECT_TRUE(starts_with(error_for("plx\n"), prefix + "not a PLY file"));
    EXPECT_TRUE(starts_with(error_for("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"),
                            prefix + "malformed PLY header: no end_header line"));
    EXPECT_TRUE(starts_with(error_for("ply\nformat binary_middle_endian 1.0\nend_header\n"),
                            prefix + "malformed PLY header: line 2: unknown format"));
    EXPECT_TRUE(starts_with(error_for("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n0 0\n"),
                            prefix + "PLY vertices need x, y and z"));
    EXPECT_TRUE(starts_with(error_for("ply\nformat ascii 1.0\nelement vertex 1\nproperty half x\nend_header\n"),
                            prefix + "malformed PLY header: line 4: unknown property type 'half'"));
    EXPECT_TRUE(starts_with(error_for("ply\nformat ascii 1.0\nelement face 0\nproperty list uchar int vertex_indices\nend_header\n"),
                            prefix + "PLY file has no vertex element"));
    EXPECT_TRUE(starts_with(error_for("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                                      "property float z\nproperty float nx\nend_header\n0 0 0 1\n"),
                            prefix + "PLY vertices have some of nx, ny, nz but not all"));
    EXPECT_TRUE(starts_with(error_for("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                      "property float z\nelement face 1\nproperty list uchar int corners\nend_header\n"
                                      "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
                            prefix + "PLY element 'face' has no list property 'vertex_indices'"));
}

TEST(ScenePly, NonFiniteCoordinatesAreAccepted) {
    TempDir dir;
    // Triangle 0 has a NaN corner, triangle 1 an infinite one; triangles 2
    // and 3 are finite and share vertices with them.
    dir.write("nan.ply", "ply\nformat ascii 1.0\nelement vertex 6\nproperty float x\nproperty float y\nproperty float z\n"
                         "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
                         "0 0 0\n1 0 0\n0 1 0\nnan 5 5\n1 1 0\n-inf 0 0\n"
                         "3 0 1 3\n3 0 5 2\n3 0 1 2\n3 1 4 2\n");
    const MeshData m = mesh_file(dir, "nan.ply");
    EXPECT_TRUE(std::isnan(m.positions[3].x));
    EXPECT_EQ(m.positions[5].x, -INFINITY);
    EXPECT_EQ(m.indices.size(), 12u);
    // The finite triangles keep their normal; the vertices used only by
    // non-finite triangles get (0,0,1).
    for (std::size_t v : {0u, 1u, 2u, 4u}) EXPECT_EQ(m.normals[v], glm::vec3(0, 0, 1)) << v;
    for (std::size_t v : {3u, 5u}) EXPECT_EQ(m.normals[v], glm::vec3(0, 0, 1)) << v;
    for (const glm::vec3& n : m.normals) EXPECT_FALSE(std::isnan(n.x) || std::isnan(n.y) || std::isnan(n.z));
    // The same with a binary NaN.
    std::string b = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                    "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
    for (float c : {NAN, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f}) put(b, c, true);
    put<std::uint8_t>(b, 3, true);
    for (std::int32_t i : {0, 1, 2}) put(b, i, true);
    dir.write("nanb.ply", b);
    EXPECT_TRUE(std::isnan(mesh_file(dir, "nanb.ply").positions[0].x));
}

void write_gzip(const fs::path& path, const std::string& bytes) {
    gzFile f = gzopen(path.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    ASSERT_EQ(gzwrite(f, bytes.data(), static_cast<unsigned>(bytes.size())), static_cast<int>(bytes.size()));
    gzclose(f);
}

TEST(ScenePly, GzipCompressed) {
    TempDir dir;
    write_gzip(dir.path() / "m.ply.gz", binary_ply(false));
    expect_binary_ply_mesh(mesh_file(dir, "m.ply.gz"));
    // A damaged gzip stream is an error naming the file.
    std::ifstream in(dir.path() / "m.ply.gz", std::ios::binary);
    std::string gz((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    dir.write("cut.ply.gz", gz.substr(0, gz.size() / 2));
    EXPECT_TRUE(starts_with(mesh_file_error(dir, "cut.ply.gz"), "objects[0].mesh.file: '" + (dir.path() / "cut.ply.gz").string() +
                                                               "': corrupt gzip data"))
        << mesh_file_error(dir, "cut.ply.gz");
}

TEST(ScenePly, MissingFileOrUnknownTypeNamesBothPaths) {
    TempDir dir;
    const std::string e = mesh_file_error(dir, "sub/../nothing.ply");
    EXPECT_TRUE(starts_with(e, "objects[0].mesh.file: cannot open '" + (dir.path() / "nothing.ply").string() +
                                   "': no such file"))
        << e;
    dir.write("m.stl", "solid");
    EXPECT_TRUE(starts_with(mesh_file_error(dir, "m.stl"), "objects[0].mesh.file: '" + (dir.path() / "m.stl").string() +
                                                          "': unknown mesh file type"));
    EXPECT_TRUE(starts_with(error_of(document(object(R"({"file": 3})")), dir.path()),
                            "objects[0].mesh.file: must be a string"));
}

}  // namespace
