// Top level of tessera-scene/1: format, sizes, clear, JSON syntax, unknown
// and duplicate keys, types; the example scenes.
#include "scene_test_util.h"

#include <tessera/scene/scene.h>

#include <gtest/gtest.h>

namespace {

using namespace scene_test;

TEST(SceneDocument, MinimalSceneTakesTheDefaults) {
    const Scene s = parse(document(object(kTriangle)));
    EXPECT_EQ(s.width, 64);
    EXPECT_EQ(s.height, 48);
    EXPECT_EQ(s.clear_color, glm::vec4(0, 0, 0, 1));
    EXPECT_EQ(s.clear_depth, 1.0f);
    EXPECT_EQ(s.view, glm::mat4(1.0f));
    EXPECT_EQ(s.light_model.ambient, glm::vec4(0.2f, 0.2f, 0.2f, 1));
    EXPECT_FALSE(s.light_model.local_viewer);
    EXPECT_FALSE(s.light_model.two_sided);
    EXPECT_TRUE(s.world_lights.empty());
    ASSERT_EQ(s.objects.size(), 1u);
    EXPECT_EQ(s.objects[0].state.light_count, 0);
}

TEST(SceneDocument, EmptyObjectListIsValid) {
    EXPECT_TRUE(parse(document("")).objects.empty());
}

TEST(SceneDocument, ClearColorIsClampedAndDepthRead) {
    const Scene s = parse(document("", R"("clear": {"color": [-1, 0.5, 2, 1.5], "depth": 0.25}, )"));
    EXPECT_EQ(s.clear_color, glm::vec4(0, 0.5f, 1, 1));
    EXPECT_EQ(s.clear_depth, 0.25f);
    const Scene only_depth = parse(document("", R"("clear": {"depth": 0}, )"));
    EXPECT_EQ(only_depth.clear_color, glm::vec4(0, 0, 0, 1));
    EXPECT_EQ(only_depth.clear_depth, 0.0f);
}

TEST(SceneDocument, ClearErrors) {
    EXPECT_SCENE_ERROR(document("", R"("clear": {"depth": 1.5}, )"), "clear.depth: must be a finite number in [0, 1]");
    EXPECT_SCENE_ERROR(document("", R"("clear": {"depth": -0.1}, )"), "clear.depth: ");
    EXPECT_SCENE_ERROR(document("", R"("clear": {"color": [1, 1, 1]}, )"), "clear.color: must be an array of 4");
    EXPECT_SCENE_ERROR(document("", R"("clear": {"color": [1, "1", 1, 1]}, )"), "clear.color[1]: must be a finite number");
    EXPECT_SCENE_ERROR(document("", R"("clear": {"colour": [1, 1, 1, 1]}, )"), "clear.colour: unknown key");
    EXPECT_SCENE_ERROR(document("", R"("clear": [0, 0, 0, 1], )"), "clear: must be an object");
}

TEST(SceneDocument, FormatIsRequiredAndExact) {
    EXPECT_SCENE_ERROR(R"({"width": 4, "height": 4, "camera": {"projection": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]},
                          "objects": []})",
                       "format: missing (required)");
    std::string json = document("");
    json.replace(json.find("tessera-scene/1"), 15, "tessera-scene/2");
    EXPECT_SCENE_ERROR(json, "format: must be \"tessera-scene/1\"");
}

TEST(SceneDocument, RequiredTopLevelKeys) {
    EXPECT_SCENE_ERROR(R"({"format": "tessera-scene/1", "height": 4, "camera": {}, "objects": []})",
                       "width: missing (required)");
    EXPECT_SCENE_ERROR(R"({"format": "tessera-scene/1", "width": 4, "camera": {}, "objects": []})",
                       "height: missing (required)");
    EXPECT_SCENE_ERROR(R"({"format": "tessera-scene/1", "width": 4, "height": 4, "objects": []})",
                       "camera: missing (required)");
    EXPECT_SCENE_ERROR(R"({"format": "tessera-scene/1", "width": 4, "height": 4,
                          "camera": {"perspective": {"fovy": 45, "near": 1, "far": 10}}})",
                       "objects: missing (required)");
    EXPECT_SCENE_ERROR("[1, 2]", "(root): must be an object");
}

TEST(SceneDocument, SizesAreIntegersInRange) {
    const auto with_width = [](const std::string& w) {
        std::string json = document("");
        json.replace(json.find("\"width\": 64"), 11, "\"width\": " + w);
        return json;
    };
    EXPECT_EQ(parse(with_width("1")).width, 1);
    EXPECT_EQ(parse(with_width("16384")).width, 16384);
    EXPECT_EQ(parse(with_width("64.0")).width, 64);  // an integer written as a float
    EXPECT_SCENE_ERROR(with_width("64.5"), "width: must be an integer in [1, 16384]");
    EXPECT_SCENE_ERROR(with_width("0"), "width: must be an integer in [1, 16384]");
    EXPECT_SCENE_ERROR(with_width("16385"), "width: must be an integer in [1, 16384]");
    EXPECT_SCENE_ERROR(with_width("-3"), "width: must be an integer in [1, 16384]");
    EXPECT_SCENE_ERROR(with_width("\"64\""), "width: must be an integer in [1, 16384]");
    EXPECT_SCENE_ERROR(with_width("true"), "width: must be an integer in [1, 16384]");
    EXPECT_SCENE_ERROR(with_width("18446744073709551615"), "width: must be an integer in [1, 16384]");
    EXPECT_SCENE_ERROR(with_width("1e300"), "width: must be an integer in [1, 16384]");
}

TEST(SceneDocument, UnknownKeysAreErrorsWithTheirPath) {
    EXPECT_SCENE_ERROR(document("", R"("widht": 3, )"), "widht: unknown key");
    EXPECT_SCENE_ERROR(document(object(kTriangle, R"("materail": {})")), "objects[0].materail: unknown key");
    EXPECT_SCENE_ERROR(document(object(kTriangle) + "," + object(kTriangle, R"("material": {"shine": 3})")),
                       "objects[1].material.shine: unknown key");
    EXPECT_SCENE_ERROR(document(object(R"({"sphere": {"radius": 1, "slice": 8}})")),
                       "objects[0].mesh.sphere.slice: unknown key");
}

TEST(SceneDocument, DuplicateKeysAreErrorsWithTheirPath) {
    EXPECT_SCENE_ERROR(document("", R"("width": 32, )"), "width: duplicate key");
    EXPECT_SCENE_ERROR(document(object(kTriangle) + "," + object(kTriangle) + "," +
                                object(kTriangle, R"("material": {"shininess": 1, "shininess": 2})")),
                       "objects[2].material.shininess: duplicate key");
    // Nested arrays and objects: the index counts elements of every kind.
    EXPECT_SCENE_ERROR(document(object(kTriangle, R"("clip_planes": [[0,0,1,0]])") + "," +
                                object(R"({"inline": {"primitive": "triangles", "positions": [[0,0,0],[1,0,0],[0,1,0]],
                                          "colors": [[1,1,1,1],[1,1,1,1],[1,1,1,1]], "positions": []}})")),
                       "objects[1].mesh.inline.positions: duplicate key");
    EXPECT_SCENE_ERROR(document("", R"("lights": [{}, {"position": [0,0,1,0], "diffuse": [1,1,1,1], "diffuse": [1,1,1,1]}], )"),
                       "lights[1].diffuse: duplicate key");
    // The same key in sibling objects is fine.
    EXPECT_NO_THROW(parse(document("", R"("lights": [{"diffuse": [1,1,1,1]}, {"diffuse": [1,1,1,1]}], )")));
}

TEST(SceneDocument, MalformedJsonNamesTheSourceLineAndColumn) {
    const std::string message = error_of("{\"format\": \"tessera-scene/1\",\n  \"width\": }");
    EXPECT_TRUE(starts_with(message, "<scene text>: malformed JSON at line 2, column 12")) << message;
    EXPECT_TRUE(starts_with(error_of(""), "<scene text>: malformed JSON at line 1, column 1"));
    EXPECT_TRUE(starts_with(error_of("{\"a\": 1e999}"), "<scene text>: malformed JSON: number overflow"));
    // Comments and trailing commas are not JSON.
    EXPECT_TRUE(starts_with(error_of("{\"a\": 1, // c\n}"), "<scene text>: malformed JSON at line 1"));
    EXPECT_TRUE(starts_with(error_of("{\"a\": [1, 2,]}"), "<scene text>: malformed JSON at line 1"));
}

TEST(SceneDocument, LoadSceneNamesTheFileInSyntaxErrors) {
    TempDir dir;
    const fs::path file = dir.write("broken.json", "{\n\n   \"width\" 3}");
    try {
        tessera::scene::load_scene(file);
        FAIL() << "no error";
    } catch (const SceneError& e) {
        EXPECT_TRUE(starts_with(e.what(), file.string() + ": malformed JSON at line 3, column 12")) << e.what();
    }
    EXPECT_THROW(tessera::scene::load_scene(dir.path() / "missing.json"), SceneError);
}

TEST(SceneDocument, LoadSceneResolvesMeshPathsAgainstTheSceneFolder) {
    TempDir dir;
    fs::create_directories(dir.path() / "scenes");
    dir.write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    const fs::path file = dir.write("scenes/s.json", document(object(R"({"file": "../tri.obj"})")));
    const Scene s = tessera::scene::load_scene(file);
    EXPECT_EQ(s.objects.at(0).mesh.positions.size(), 3u);
}

TEST(SceneDocument, WrongTypesNameTheValue) {
    EXPECT_SCENE_ERROR(document(object(kTriangle, R"("lighting": 1)")), "objects[0].lighting: must be true or false");
    EXPECT_SCENE_ERROR(document(object(kTriangle, R"("shade_model": "gouraud")")),
                       "objects[0].shade_model: must be one of \"smooth\", \"flat\" or \"phong\"");
    EXPECT_SCENE_ERROR(document(object(kTriangle, R"("cull_face": 0)")), "objects[0].cull_face: must be one of");
    EXPECT_SCENE_ERROR(document("7"), "objects[0]: must be an object");
    EXPECT_SCENE_ERROR(document("", R"("lights": {}, )"), "lights: must be an array");
    EXPECT_SCENE_ERROR(R"({"format": "tessera-scene/1", "width": 4, "height": 4,
                          "camera": {"perspective": {"fovy": 45, "near": 1, "far": 10}}, "objects": {}})",
                       "objects: must be an array");
}

// Every scene of the repository loads: the examples and the conformance
// scenes, with the meshes and textures of models/.
void expect_scenes_in_folder_load(const fs::path& dir) {
    if (!fs::exists(dir)) GTEST_SKIP() << "no scenes folder " << dir;
    int loaded = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
        if (entry.path().extension() != ".json") continue;
        SCOPED_TRACE(entry.path().string());
        try {
            const Scene s = tessera::scene::load_scene(entry.path());
            EXPECT_FALSE(s.objects.empty());
            ++loaded;
        } catch (const SceneError& e) {
            ADD_FAILURE() << e.what();
        }
    }
    EXPECT_GT(loaded, 0);
}

TEST(SceneDocument, ExampleScenesLoad) { expect_scenes_in_folder_load(TESSERA_SCENES_DIR); }

TEST(SceneDocument, ConformanceScenesLoad) {
    expect_scenes_in_folder_load(fs::path(TESSERA_TEST_DATA_DIR) / "conformance");
}

}  // namespace
