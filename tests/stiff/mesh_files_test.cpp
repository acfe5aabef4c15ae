// Non-finite positions and normals in mesh files (OBJ, ASCII and binary
// PLY): triangles with a non-finite position are dropped and counted, the
// others drawn exactly as if the bad ones were absent.
#include "stiff_harness.h"

#include <tessera/scene/scene.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace stiff {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir() {
    const fs::path d = fs::temp_directory_path() /
                       ("tessera_stiff_" + std::to_string(::getpid()) + "_" +
                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(d);
    return d;
}

void write_file(const fs::path& p, const std::string& bytes) {
    std::ofstream(p, std::ios::binary) << bytes;
}

std::string scene_with(const std::string& file, const std::string& extra = "") {
    return R"({"format": "tessera-scene/1", "width": 32, "height": 32,
      "camera": {"ortho": {"left": -0.5, "right": 1.5, "bottom": -0.5, "top": 1.5, "near": -1, "far": 1}},
      "objects": [{"mesh": {"file": ")" + file + R"("}, "lighting": false)" + extra + "}]}";
}

Result render_scene(const tessera::scene::Scene& s) {
    Device device;
    Framebuffer fb(s.width, s.height);
    Result r;
    const tessera::Frame frame = s.make_frame();
    device.submit(frame, fb, &r.stats).wait();
    r.width = s.width;
    r.height = s.height;
    r.rgba = fb.read_rgba8_top_down();
    return r;
}

// Vertices 1-3 and 2,6,3 make the unit square; 4 and 5 are non-finite.
const char* kObjVertices = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv nan 0 0\nv inf 1 0\nv 1 1 0\nv 0.5 -inf 0\n";
const char* kGoodFaces = "f 1 2 3\nf 2 6 3\n";
const char* kBadFaces = "f 1 2 4\nf 2 5 6\nf 7 2 6\nf 4 5 7\n";

TEST(MeshFiles, ObjNonFinitePositionsAreDroppedAndCounted) {
    const fs::path d = temp_dir();
    write_file(d / "bad.obj", std::string(kObjVertices) + kGoodFaces + kBadFaces);
    write_file(d / "good.obj", std::string(kObjVertices) + kGoodFaces);
    const Result bad = render_scene(tessera::scene::parse_scene(scene_with("bad.obj"), d));
    const Result good = render_scene(tessera::scene::parse_scene(scene_with("good.obj"), d));
    EXPECT_EQ(bad.stats.triangles_in, 6u);
    EXPECT_EQ(bad.stats.triangles_dropped, 4u);
    EXPECT_EQ(bad.stats.triangles_drawn, 2u);
    EXPECT_EQ(good.count_red(255), 16u * 16u);  // the square covers half the image's width and height
    EXPECT_EQ(differing_pixels(bad, good), 0u);
    fs::remove_all(d);
}

std::string ply_header(const char* format, int vertices, int faces) {
    return std::string("ply\nformat ") + format + " 1.0\nelement vertex " + std::to_string(vertices) +
           "\nproperty float x\nproperty float y\nproperty float z\nelement face " + std::to_string(faces) +
           "\nproperty list uchar int vertex_indices\nend_header\n";
}

TEST(MeshFiles, AsciiPlyNonFinitePositionsAreDroppedAndCounted) {
    const fs::path d = temp_dir();
    const std::string verts = "0 0 0\n1 0 0\n0 1 0\nnan 0 0\ninf 1 0\n1 1 0\n0.5 -inf 0\n";
    const std::string good = "3 0 1 2\n3 1 5 2\n", bad_faces = "3 0 1 3\n3 1 4 5\n3 6 1 5\n3 3 4 6\n";
    write_file(d / "bad.ply", ply_header("ascii", 7, 6) + verts + good + bad_faces);
    write_file(d / "good.ply", ply_header("ascii", 7, 2) + verts + good);
    const Result bad = render_scene(tessera::scene::parse_scene(scene_with("bad.ply"), d));
    const Result ok = render_scene(tessera::scene::parse_scene(scene_with("good.ply"), d));
    EXPECT_EQ(bad.stats.triangles_dropped, 4u);
    EXPECT_EQ(bad.stats.triangles_drawn, 2u);
    EXPECT_EQ(ok.count_red(255), 16u * 16u);
    EXPECT_EQ(differing_pixels(bad, ok), 0u);
    fs::remove_all(d);
}

TEST(MeshFiles, BinaryPlyNaNBitPatternsAreDroppedAndCounted) {
    const fs::path d = temp_dir();
    std::string body;
    auto put_float = [&](float f) { body.append(reinterpret_cast<const char*>(&f), 4); };  // little endian host
    const float qnan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    std::uint32_t snan_bits = 0x7f800001u, neg_nan_bits = 0xffc00000u;
    float snan, neg_nan;
    std::memcpy(&snan, &snan_bits, 4);
    std::memcpy(&neg_nan, &neg_nan_bits, 4);
    for (glm::vec3 v : {glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(qnan, 0, 0),
                        glm::vec3(inf, 1, 0), glm::vec3(1, 1, 0), glm::vec3(0.5f, snan, neg_nan)})
        for (int k = 0; k < 3; ++k) put_float(v[k]);
    auto put_face = [&](int a, int b, int c) {
        body.push_back(3);
        for (int i : {a, b, c}) body.append(reinterpret_cast<const char*>(&i), 4);
    };
    put_face(0, 1, 2);
    put_face(1, 5, 2);
    put_face(0, 1, 3);
    put_face(1, 4, 5);
    put_face(6, 1, 5);
    write_file(d / "bad.ply", ply_header("binary_little_endian", 7, 5) + body);
    const Result bad = render_scene(tessera::scene::parse_scene(scene_with("bad.ply"), d));
    EXPECT_EQ(bad.stats.triangles_dropped, 3u);
    EXPECT_EQ(bad.stats.triangles_drawn, 2u);
    EXPECT_EQ(bad.count_red(255), 16u * 16u);
    fs::remove_all(d);
}

// Non-finite normals are not a reason to drop a triangle (pipeline.md 3 drops
// only non-finite positions), but they must not break the other triangles,
// nor reach the image as anything but a clamped color. The square's pixels
// with finite normals keep their exact lit color.
TEST(MeshFiles, ObjNonFiniteNormalsKeepOtherTrianglesExact) {
    const fs::path d = temp_dir();
    const std::string base = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 2 2 0\nvn 0 0 1\nvn nan 0 1\nvn 0 inf 0\n";
    write_file(d / "normals.obj", base + "f 1//1 2//1 3//1\nf 2//1 4//1 3//1\nf 4//2 5//3 2//2\n");
    write_file(d / "good.obj", base + "f 1//1 2//1 3//1\nf 2//1 4//1 3//1\n");
    const std::string lit = R"(, "lighting": true, "normals": "file")";
    auto doc = [&](const std::string& f) {
        std::string s = scene_with(f, lit);
        return s.replace(s.find(R"("lighting": false, )"), 19, "");
    };
    const Result bad = render_scene(tessera::scene::parse_scene(doc("normals.obj"), d));
    const Result good = render_scene(tessera::scene::parse_scene(doc("good.obj"), d));
    EXPECT_EQ(bad.stats.triangles_dropped, 0u);
    EXPECT_EQ(bad.stats.triangles_drawn, 3u);
    // The square (x, y in [0, 1] -> pixels 8..23) is identical; the third
    // triangle lies outside it (x + y >= 2 side of the diagonal 4-2).
    for (int y = 8; y < 24; ++y)
        for (int x = 8; x < 24; ++x)
            for (int c = 0; c < 4; ++c) ASSERT_EQ(bad.at(x, y)[c], good.at(x, y)[c]) << x << "," << y;
    fs::remove_all(d);
}

// Found by fuzz_ply_reader (tests/fuzz): a PLY element without properties
// and a huge count makes PlyReader::skip_element loop `count` times without
// consuming a byte, so this 180-byte file never finishes loading. Expected: a
// MeshFileError (count larger than the file can hold), at once.
// Found by fuzz_ply_reader: an element without properties and a count of
// 1e15 used to be skipped one (empty) item at a time, hanging the loader. It
// holds no bytes, so it is skipped at once and the file loads. (A hang would
// show as the ctest timeout.)
TEST(MeshFiles, PlyElementWithoutPropertiesAndHugeCountIsSkippedAtOnce) {
    const fs::path d = temp_dir();
    fs::copy_file(fs::path(TESSERA_TEST_DATA_DIR) / "fuzz/reproducers/ply_empty_element_hang.ply", d / "hang.ply");
    const tessera::scene::Scene scene = tessera::scene::parse_scene(scene_with("hang.ply"), d);
    ASSERT_EQ(scene.objects.size(), 1u);
    EXPECT_EQ(scene.objects[0].mesh.indices.size(), 3u);
    fs::remove_all(d);
}

}  // namespace
}  // namespace stiff
