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
                            "triangles_clipped", "triangles_dropped", "triangles_drawn", "pixels_shaded"})
        EXPECT_NE(r.out.find(std::string("\"") + key + "\""), std::string::npos) << key << " in " << r.out;
    EXPECT_NE(r.out.find("\"threads\": 2"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.front(), '{');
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

}  // namespace
