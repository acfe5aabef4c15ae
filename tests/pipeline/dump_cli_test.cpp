// tessera-dump as a user runs it: exit codes, messages, outputs, --stats.
#include "support/stored_image.h"

#include <tessera/scene/scene.h>
#include <tessera/tessera.h>

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace {

namespace fs = std::filesystem;
using tessera::test::read_stored_image;

struct Result {
    int exit_code;
    std::string out;  // stdout and stderr
};

Result run(const std::string& args) {
    const std::string cmd = std::string(TESSERA_DUMP_EXE) + " " + args + " 2>&1";
    FILE* pipe = popen(cmd.c_str(), "r");
    std::string out;
    std::array<char, 4096> buf;
    while (std::size_t n = std::fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
    const int status = pclose(pipe);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

fs::path temp_dir() {
    fs::path dir = fs::temp_directory_path() / ("tessera-dump-test-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir;
}

fs::path write_file(const fs::path& path, const std::string& text) {
    std::ofstream(path) << text;
    return path;
}

const std::string kScenes = TESSERA_SCENES_DIR;

TEST(DumpCli, RendersTheDefaultSceneToPng) {
    const fs::path out = temp_dir() / "default.png";
    const Result r = run(kScenes + "/default.json -o " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.out;
    EXPECT_GT(fs::file_size(out), 1000u);
}

TEST(DumpCli, StatsPrintOneJsonObjectWithEveryCounter) {
    const Result r = run(kScenes + "/default.json --stats --frames 3 --threads 2 --tile-size 32");
    ASSERT_EQ(r.exit_code, 0) << r.out;
    for (const char* key : {"frame_ms_median", "frame_ms_min", "threads", "simd", "triangles_in", "triangles_culled",
                            "triangles_clipped", "triangles_dropped", "triangles_drawn", "pixels_shaded",
                            "draws_rejected", "batches", "batch_bin_bytes_max", "draw_kernels"})
        EXPECT_NE(r.out.find(std::string("\"") + key + "\""), std::string::npos) << key << " in " << r.out;
    EXPECT_NE(r.out.find("\"threads\": 2"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.front(), '{');
    EXPECT_NE(r.out.find("vertex="), std::string::npos) << "kernel variant per draw: " << r.out;
    const Result g = run(kScenes + "/default.json --stats --generic-kernels");
    ASSERT_EQ(g.exit_code, 0) << g.out;
    EXPECT_NE(g.out.find("vertex=generic"), std::string::npos) << g.out;
}

TEST(DumpCli, MissingSceneFileIsBadInput) {
    const Result r = run("/nonexistent/scene.json -o /tmp/x.png");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.out.find("/nonexistent/scene.json"), std::string::npos) << r.out;
}

TEST(DumpCli, MalformedSceneIsBadInputNamingTheProblem) {
    const fs::path dir = temp_dir();
    const fs::path bad = write_file(dir / "bad.json", R"({"format": "tessera-scene/1", "width": 0})");
    const Result r = run(bad.string() + " -o " + (dir / "x.png").string());
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.out.find("width"), std::string::npos) << r.out;
}

TEST(DumpCli, BadOptionsAreBadInput) {
    EXPECT_EQ(run(kScenes + "/default.json -o /tmp/x.png --threads zero").exit_code, 2);
    EXPECT_EQ(run(kScenes + "/default.json -o /tmp/x.png --tile-size 48").exit_code, 2);
    EXPECT_EQ(run(kScenes + "/default.json -o /tmp/x.png --simd avx9").exit_code, 2);
    EXPECT_EQ(run(kScenes + "/default.json -o /tmp/x.unknownext").exit_code, 2);
    EXPECT_EQ(run(kScenes + "/default.json --bogus").exit_code, 2);
    EXPECT_EQ(run("").exit_code, 2);
}

// A scene with one object; `object` is spliced in.
std::string scene_with(const std::string& object) {
    return R"({"format": "tessera-scene/1", "width": 32, "height": 32,
  "camera": {"ortho": {"left": -1, "right": 1, "bottom": -1, "top": 1, "near": -1, "far": 1}},
  "objects": [)" + object + "]}";
}

struct BadScene {
    const char* name;
    std::string text;
    const char* expected;  // must appear in the message
};

TEST(DumpCli, EveryKindOfSceneErrorExitsWithTwoAndNamesTheProblem) {
    const fs::path dir = temp_dir();
    write_file(dir / "bad_face.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n");
    const BadScene cases[] = {
        {"malformed", R"({"format": "tessera-scene/1", "width": )", "malformed JSON"},
        {"unknown_key", scene_with(R"({"mesh": {"cube": {}}, "colour": [1,1,1,1]})"), "objects[0]"},
        {"duplicate_key", scene_with(R"({"mesh": {"cube": {}}, "lighting": true, "lighting": false})"), "objects[0].lighting"},
        {"wrong_type", scene_with(R"({"mesh": {"cube": {"size": "big"}}})"), "objects[0].mesh.cube.size"},
        {"out_of_range", scene_with(R"({"mesh": {"cube": {}}, "material": {"shininess": -1}})"), "objects[0].material.shininess"},
        {"missing_mesh", scene_with(R"({"mesh": {"file": "no_such_mesh.obj"}})"), "no_such_mesh.obj"},
        {"face_out_of_range", scene_with(R"({"mesh": {"file": "bad_face.obj"}})"), "bad_face.obj"},
    };
    for (const BadScene& c : cases) {
        const fs::path scene = write_file(dir / (std::string(c.name) + ".json"), c.text);
        const Result r = run(scene.string() + " -o " + (dir / "x.png").string());
        EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.out;
        EXPECT_NE(r.out.find(c.expected), std::string::npos) << c.name << ": " << r.out;
    }
}

TEST(DumpCli, NonFiniteCoordinatesAreDroppedAndCountedNotAnError) {
    const fs::path dir = temp_dir();
    write_file(dir / "nan.obj", "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv nan 1 0\nf 1 2 3\nf 1 3 4\n");
    const fs::path scene = write_file(dir / "nan.json", scene_with(R"({"mesh": {"file": "nan.obj"}, "lighting": false})"));
    const Result r = run(scene.string() + " --stats -o " + (dir / "nan.png").string());
    ASSERT_EQ(r.exit_code, 0) << r.out;
    EXPECT_NE(r.out.find("\"triangles_dropped\": 1"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"triangles_drawn\": 1"), std::string::npos) << r.out;
}

// A frame with translucent pixels everywhere: a clear color of alpha 0, an
// unblended sphere whose diffuse alpha 0.45 is stored as is, and an
// alpha-blended one (blending blends alpha too: 0.45 * 0.45 over alpha 0).
constexpr const char* kTranslucentScene = R"({"format": "tessera-scene/1", "width": 48, "height": 32,
  "clear": {"color": [0.05, 0.1, 0.2, 0]},
  "camera": {"ortho": {"left": -1.5, "right": 1.5, "bottom": -1, "top": 1, "near": -2, "far": 2}},
  "lights": [{"position": [0.3, 0.5, 1, 0]}],
  "objects": [
    {"mesh": {"sphere": {"radius": 0.7, "slices": 24, "stacks": 12}}, "transform": [{"translate": [-0.75, 0, 0]}],
     "material": {"diffuse": [0.35, 0.3, 0.9, 0.45]}},
    {"mesh": {"sphere": {"radius": 0.7, "slices": 24, "stacks": 12}}, "transform": [{"translate": [0.75, 0, 0]}],
     "material": {"diffuse": [0.35, 0.3, 0.9, 0.45]}, "blend": "alpha"}]})";

// The framebuffer of a scene rendered in this process, top row first.
std::vector<std::uint8_t> render_in_memory(const std::string& scene_text) {
    const tessera::scene::Scene scene = tessera::scene::parse_scene(scene_text, ".");
    tessera::Device device;
    tessera::Framebuffer fb(scene.width, scene.height);
    const tessera::Frame frame = scene.make_frame();
    device.submit(frame, fb).wait();
    return fb.read_rgba8_top_down();
}

// How many of the pixels' bytes differ, and the first differing pixel.
std::string differences(const std::vector<std::uint8_t>& expected, const std::vector<std::uint8_t>& got,
                        int channels) {
    std::size_t count = 0, first = 0;
    for (std::size_t i = 0; i < expected.size(); ++i)
        if (expected[i] != got[i] && count++ == 0) first = i - i % std::size_t(channels);
    if (count == 0) return "none";
    std::ostringstream text;
    text << count << " bytes differ; first at byte " << first << ": expected";
    for (int c = 0; c < channels; ++c) text << ' ' << int(expected[first + std::size_t(c)]);
    text << ", file";
    for (int c = 0; c < channels; ++c) text << ' ' << int(got[first + std::size_t(c)]);
    return text.str();
}

TEST(DumpCli, ImageFilesHoldTheFramebufferBytesAsRendered) {
    const fs::path dir = temp_dir();
    const fs::path scene = write_file(dir / "translucent.json", kTranslucentScene);
    const std::vector<std::uint8_t> framebuffer = render_in_memory(kTranslucentScene);
    std::size_t clear_alpha = 0, partial_alpha = 0;
    for (std::size_t i = 3; i < framebuffer.size(); i += 4) {
        clear_alpha += framebuffer[i] == 0;
        partial_alpha += framebuffer[i] > 0 && framebuffer[i] < 255;
    }
    ASSERT_GT(clear_alpha, 100u) << "the scene must leave pixels of alpha 0";
    ASSERT_GT(partial_alpha, 300u) << "the scene must draw translucent pixels";

    struct Format {
        const char* extension;
        bool records_unassociated_alpha;  // EXR's convention is associated alpha; BMP records neither
    };
    for (const Format f : {Format{"png", true}, Format{"tif", true}, Format{"tga", true}, Format{"bmp", false},
                           Format{"exr", false}}) {
        SCOPED_TRACE(f.extension);
        const fs::path out = dir / (std::string("translucent.") + f.extension);
        const Result r = run(scene.string() + " -o " + out.string());
        ASSERT_EQ(r.exit_code, 0) << r.out;
        const tessera::test::StoredImage image = read_stored_image(out);
        ASSERT_EQ(image.width, 48);
        ASSERT_EQ(image.height, 32);
        ASSERT_EQ(image.channels, 4);
        if (f.records_unassociated_alpha) {
            EXPECT_TRUE(image.says_unassociated_alpha);
        }
        EXPECT_TRUE(image.bytes == framebuffer) << differences(framebuffer, image.bytes, 4);
    }
    // A format without alpha gets the rendered RGB.
    const fs::path ppm = dir / "translucent.ppm";
    const Result r = run(scene.string() + " -o " + ppm.string());
    ASSERT_EQ(r.exit_code, 0) << r.out;
    const tessera::test::StoredImage image = read_stored_image(ppm);
    ASSERT_EQ(image.channels, 3);
    std::vector<std::uint8_t> rgb;
    for (std::size_t i = 0; i < framebuffer.size(); ++i)
        if (i % 4 != 3) rgb.push_back(framebuffer[i]);
    EXPECT_TRUE(image.bytes == rgb) << differences(rgb, image.bytes, 3);
}

}  // namespace
