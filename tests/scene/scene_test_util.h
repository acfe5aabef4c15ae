// Helpers of the scene loader tests: scene documents around a few objects,
// error capture, and per-test temporary folders for mesh files.
#pragma once

#include <tessera/scene/scene.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace scene_test {

namespace fs = std::filesystem;
using tessera::scene::Scene;
using tessera::scene::SceneError;

inline const std::string kDefaultCamera = R"({"perspective": {"fovy": 45, "near": 1, "far": 10}})";

// A valid document: 64x48, a camera, `objects` (a JSON array's contents)
// and extra top-level members (`extra`, each followed by a comma).
inline std::string document(const std::string& objects, const std::string& extra = "",
                            const std::string& camera = kDefaultCamera) {
    return R"({"format": "tessera-scene/1", "width": 64, "height": 48, )" + extra + R"("camera": )" + camera +
           R"(, "objects": [)" + objects + "]}";
}

// One object with `mesh` and further keys (`keys`: JSON members, no
// leading comma).
inline std::string object(const std::string& mesh, const std::string& keys = "") {
    return R"({"mesh": )" + mesh + (keys.empty() ? "" : ", " + keys) + "}";
}

inline const std::string kTriangle =
    R"({"inline": {"primitive": "triangles", "positions": [[0,0,0],[1,0,0],[0,1,0]]}})";

inline Scene parse(const std::string& json, const fs::path& base = fs::current_path()) {
    return tessera::scene::parse_scene(json, base);
}

// The message of the SceneError that parsing throws ("" and a test failure
// if it does not throw).
inline std::string error_of(const std::string& json, const fs::path& base = fs::current_path()) {
    try {
        tessera::scene::parse_scene(json, base);
    } catch (const SceneError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no SceneError for: " << json;
    return "";
}

inline ::testing::AssertionResult starts_with(const std::string& text, const std::string& prefix) {
    if (text.rfind(prefix, 0) == 0) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "'" << text << "' does not start with '" << prefix << "'";
}

#define EXPECT_SCENE_ERROR(json, prefix) EXPECT_TRUE(::scene_test::starts_with(::scene_test::error_of(json), prefix))

// A fresh folder for the running test, removed at the end.
class TempDir {
public:
    TempDir() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        std::string name = "tessera-scene-test-" + std::to_string(::getpid()) + "-" + info->test_suite_name() + "-" +
                           info->name();
        for (char& c : name)
            if (c == '/') c = '_';  // parameterized tests
        path_ = fs::temp_directory_path() / name;
        fs::remove_all(path_);
        fs::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    const fs::path& path() const { return path_; }
    fs::path write(const std::string& name, const std::string& bytes) const {
        const fs::path p = path_ / name;
        std::ofstream out(p, std::ios::binary);
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        return p;
    }

private:
    fs::path path_;
};

// The single object's mesh of a document holding one object.
inline tessera::scene::MeshData mesh_of(const std::string& mesh_json, const std::string& keys = "",
                                        const fs::path& base = fs::current_path()) {
    const Scene s = parse(document(object(mesh_json, keys)), base);
    return s.objects.at(0).mesh;
}

// The single object's mesh read from `file` in `dir` ({"file": file}), the
// object's further keys `keys`; and the error of loading it.
inline tessera::scene::MeshData mesh_file(const TempDir& dir, const std::string& file, const std::string& keys = "") {
    return mesh_of(R"({"file": ")" + file + R"("})", keys, dir.path());
}
inline std::string mesh_file_error(const TempDir& dir, const std::string& file, const std::string& keys = "") {
    return error_of(document(object(R"({"file": ")" + file + R"("})", keys)), dir.path());
}
// How the error about the contents of `file` in `dir` begins.
inline std::string mesh_file_error_prefix(const TempDir& dir, const std::string& file) {
    return "objects[0].mesh.file: " + (dir.path() / file).string() + ": ";
}

}  // namespace scene_test
