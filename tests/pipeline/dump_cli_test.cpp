// tessera-dump as a user runs it: exit codes, messages, outputs, --stats.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>

namespace {

namespace fs = std::filesystem;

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

}  // namespace
