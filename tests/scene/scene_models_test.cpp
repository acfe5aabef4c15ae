// The real meshes of models/ (TESSERA_MODELS_DIR) load with the counts and
// bounds their sources give (models/README.md). A missing file is a failure.
#include "scene_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <ostream>

namespace {

using namespace scene_test;
using tessera::scene::MeshData;

struct Model {
    const char* file;
    std::size_t file_vertices;  // positions in the file (v lines / PLY vertices)
    std::size_t triangles;
    glm::vec3 box_min, box_max;  // over the vertices that faces use, 4 digits
    bool has_normals, has_texcoords;
};

// MeshData from the file, with the default "auto" normals.
MeshData load_model(const std::string& file) {
    return mesh_of(R"({"file": ")" + file + R"("})", "", fs::path(TESSERA_MODELS_DIR));
}

// GoogleTest names a failing case by its file.
void PrintTo(const Model& model, std::ostream* os) { *os << model.file; }

class SceneModels : public ::testing::TestWithParam<Model> {};

TEST_P(SceneModels, LoadsWithTheReadmeCounts) {
    const Model& model = GetParam();
    ASSERT_TRUE(fs::exists(fs::path(TESSERA_MODELS_DIR) / model.file))
        << "no " << model.file << " in " << TESSERA_MODELS_DIR << " (models/ of the repository)";
    const MeshData m = load_model(model.file);
    EXPECT_EQ(m.indices.size(), 3 * model.triangles);
    EXPECT_EQ(m.normals.size(), m.positions.size());
    EXPECT_EQ(m.texcoords.empty(), !model.has_texcoords);
    EXPECT_TRUE(m.colors.empty());
    // OBJ vertices are made per (v, vt, vn) used; PLY keeps the file's.
    if (model.has_texcoords) EXPECT_GE(m.positions.size(), model.file_vertices);
    else EXPECT_LE(m.positions.size(), model.file_vertices);
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (std::uint32_t i : m.indices) {
        ASSERT_LT(i, m.positions.size());
        lo = glm::min(lo, glm::vec3(m.positions[i]));
        hi = glm::max(hi, glm::vec3(m.positions[i]));
    }
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(lo[k], model.box_min[k], 5e-4 * std::abs(model.box_min[k]) + 1e-6) << k;
        EXPECT_NEAR(hi[k], model.box_max[k], 5e-4 * std::abs(model.box_max[k]) + 1e-6) << k;
    }
    for (const glm::vec3& n : m.normals) ASSERT_NEAR(glm::length(n), 1.0f, 1e-3);
}

INSTANTIATE_TEST_SUITE_P(
    Readme, SceneModels,
    ::testing::Values(
        Model{"spot_control_mesh.obj.gz", 188, 372, {-0.586f, -0.7591f, -0.6962f}, {0.586f, 0.984f, 1.078f}, false, true},
        Model{"spot_control_mesh_tri.obj.gz", 188, 372, {-0.586f, -0.7591f, -0.6962f}, {0.586f, 0.984f, 1.078f}, false, true},
        Model{"suzanne.obj.gz", 507, 968, {-3.861f, 0.2673f, 3.252f}, {-1.127f, 2.236f, 4.955f}, true, false},
        Model{"bunny-npm.obj.gz", 1839, 3674, {-4.958f, -0.003149f, -3.73f}, {4.949f, 9.655f, 3.811f}, false, false},
        Model{"spot.obj.gz", 2930, 5856, {-0.4716f, -0.7368f, -0.6689f}, {0.4716f, 0.9536f, 1.049f}, false, true},
        Model{"teapot.obj.gz", 3644, 6320, {-3, 0, -2}, {3.434f, 3.15f, 2}, false, false},
        Model{"stanford-bunny.obj.gz", 35947, 69451, {-0.09469f, 0.03299f, -0.06187f}, {0.06101f, 0.1873f, 0.0588f}, false, false},
        Model{"nefertiti.obj.gz", 49971, 99938, {-119.3f, -181.3f, -247.3f}, {119.4f, 181.2f, 247.3f}, false, false},
        // igea.obj.gz: checked against igea.ply.gz below (the largest file, read once).
        Model{"igea.ply.gz", 134345, 268686, {-0.03456f, -0.04967f, -0.04954f}, {0.03456f, 0.04967f, 0.04954f}, false, false}),
    [](const ::testing::TestParamInfo<Model>& param_info) {
        std::string name = param_info.param.file;
        for (char& c : name)
            if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
        return name;
    });

TEST(SceneModelDetails, SuzanneUsesItsNormalsAndSplitsNothing) {
    const MeshData m = load_model("suzanne.obj.gz");
    EXPECT_EQ(m.positions.size(), 507u);  // one normal per vertex in the file
}

TEST(SceneModelDetails, StanfordBunnyDropsUnusedVertices) {
    EXPECT_EQ(load_model("stanford-bunny.obj.gz").positions.size(), 34834u);
}

TEST(SceneModelDetails, IgeaObjMatchesIgeaPly) {
    const MeshData ply = load_model("igea.ply.gz");
    const MeshData obj = load_model("igea.obj.gz");
    EXPECT_EQ(ply.positions.size(), 134345u);
    EXPECT_EQ(obj.positions.size(), 134345u);
    EXPECT_EQ(obj.indices.size(), 3u * 268686u);
    ASSERT_EQ(ply.indices.size(), obj.indices.size());
    // The same float32 positions, triangle for triangle (the OBJ was written
    // from the PLY's strips with the same winding).
    std::size_t mismatches = 0;
    for (std::size_t c = 0; c < ply.indices.size(); ++c)
        if (ply.positions[ply.indices[c]] != obj.positions[obj.indices[c]]) ++mismatches;
    EXPECT_EQ(mismatches, 0u);
    // Both generate area-weighted normals over the same triangles.
    std::size_t normal_mismatches = 0;
    for (std::size_t c = 0; c < ply.indices.size(); ++c)
        if (ply.normals[ply.indices[c]] != obj.normals[obj.indices[c]]) ++normal_mismatches;
    EXPECT_EQ(normal_mismatches, 0u);
}

}  // namespace
