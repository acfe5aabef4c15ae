// Normal generation: average vs area-weighted, faceted, crease per corner
// (vertices split only where the normals differ), zero-area and non-finite
// triangles, positions divided by w, adjacency by index.
#include "scene_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <tuple>

namespace {

using namespace scene_test;
using tessera::scene::MeshData;

// A "tent" of two triangles sharing position 0: A in the z = 0 plane (area
// 2, normal +z), B in the x = 0 plane (area 1/2, normal +x), at 90 degrees.
const std::string kTent = R"({"inline": {"primitive": "triangles",
    "positions": [[0,0,0], [2,0,0], [0,2,0], [0,1,0], [0,0,1]], "indices": [0,1,2, 0,3,4]}})";

MeshData tent(const std::string& normals) { return mesh_of(kTent, R"("normals": )" + normals); }

void expect_vec_near(const glm::vec3& a, const glm::vec3& b) {
    EXPECT_NEAR(a.x, b.x, 1e-6);
    EXPECT_NEAR(a.y, b.y, 1e-6);
    EXPECT_NEAR(a.z, b.z, 1e-6);
}

TEST(SceneNormals, AreaWeightedVersusAverage) {
    const MeshData area = tent(R"("area_weighted")");
    ASSERT_EQ(area.positions.size(), 5u);  // no split
    expect_vec_near(area.normals[0], glm::normalize(glm::vec3(1, 0, 4)));
    EXPECT_EQ(area.normals[1], glm::vec3(0, 0, 1));
    EXPECT_EQ(area.normals[3], glm::vec3(1, 0, 0));
    const MeshData average = tent(R"("average")");
    expect_vec_near(average.normals[0], glm::normalize(glm::vec3(1, 0, 1)));
    EXPECT_EQ(average.normals[2], glm::vec3(0, 0, 1));
    // "auto" without normals is area-weighted.
    EXPECT_EQ(tent(R"("auto")").normals, area.normals);
}

TEST(SceneNormals, CreaseIsDecidedPerCorner) {
    // 45 degrees: each triangle keeps its own normal at position 0, which
    // becomes two vertices.
    const MeshData sharp = tent(R"({"crease": 45})");
    ASSERT_EQ(sharp.positions.size(), 6u);
    ASSERT_EQ(sharp.indices.size(), 6u);
    EXPECT_NE(sharp.indices[0], sharp.indices[3]);
    EXPECT_EQ(sharp.positions[sharp.indices[0]], sharp.positions[sharp.indices[3]]);
    EXPECT_EQ(sharp.normals[sharp.indices[0]], glm::vec3(0, 0, 1));
    EXPECT_EQ(sharp.normals[sharp.indices[3]], glm::vec3(1, 0, 0));
    // 90 degrees ("at most DEG") and more: the area-weighted mean, shared.
    for (const char* deg : {"90", "100", "180"}) {
        const MeshData smooth = tent(std::string(R"({"crease": )") + deg + "}");
        ASSERT_EQ(smooth.positions.size(), 5u) << deg;
        EXPECT_EQ(smooth.indices[0], smooth.indices[3]) << deg;
        expect_vec_near(smooth.normals[smooth.indices[0]], glm::normalize(glm::vec3(1, 0, 4)));
    }
}

TEST(SceneNormals, FacetedReplicatesPerFace) {
    const MeshData f = tent(R"("faceted")");
    ASSERT_EQ(f.positions.size(), 6u);
    for (std::size_t c = 0; c < 3; ++c) EXPECT_EQ(f.normals[f.indices[c]], glm::vec3(0, 0, 1));
    for (std::size_t c = 3; c < 6; ++c) EXPECT_EQ(f.normals[f.indices[c]], glm::vec3(1, 0, 0));
}

TEST(SceneNormals, PositionsAreDividedByW) {
    // B given with w = 0.5: the same triangle, so the same weights.
    const MeshData m = mesh_of(R"({"inline": {"primitive": "triangles",
        "positions": [[0,0,0], [2,0,0], [0,2,0], [0,0.5,0,0.5], [0,0,0.5,0.5]], "indices": [0,1,2, 0,3,4]}})",
                               R"("normals": "area_weighted")");
    expect_vec_near(m.normals[0], glm::normalize(glm::vec3(1, 0, 4)));
    EXPECT_EQ(m.positions[3], glm::vec4(0, 0.5f, 0, 0.5f));  // the positions themselves unchanged
}

TEST(SceneNormals, ZeroAreaTrianglesContributeNothing) {
    // Position 5 lies on the edge 0-1: triangle (0,5,1) has zero area, and
    // (0,0,6) repeats an index; position 6 is used by no other triangle.
    const MeshData m = mesh_of(R"({"inline": {"primitive": "triangles",
        "positions": [[0,0,0], [2,0,0], [0,2,0], [0,1,0], [0,0,1], [1,0,0], [5,5,5]],
        "indices": [0,1,2, 0,3,4, 0,5,1, 0,0,6]}})");
    expect_vec_near(m.normals[0], glm::normalize(glm::vec3(1, 0, 4)));
    EXPECT_EQ(m.normals[5], glm::vec3(0, 0, 1));  // no contributing triangle
    EXPECT_EQ(m.normals[6], glm::vec3(0, 0, 1));
    // Under crease, a zero-area triangle's corners have nothing within DEG.
    const MeshData c = mesh_of(R"({"inline": {"primitive": "triangles",
        "positions": [[0,0,0], [2,0,0], [0,2,0], [1,0,0]], "indices": [0,1,2, 0,3,1]}})",
                               R"("normals": {"crease": 30})");
    for (std::size_t k = 3; k < 6; ++k) EXPECT_EQ(c.normals[c.indices[k]], glm::vec3(0, 0, 1));
}

TEST(SceneNormals, OppositeNormalsCancelToTheDefault) {
    // Two copies of one triangle with opposite windings: the sums cancel.
    const MeshData m = mesh_of(R"({"inline": {"primitive": "triangles",
        "positions": [[0,0,0], [1,0,0], [0,0,1]], "indices": [0,1,2, 0,2,1]}})",
                               R"("normals": "average")");
    for (const glm::vec3& n : m.normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));
}

// A cube whose 8 corners are shared by its 12 triangles (counterclockwise
// from outside).
const std::string kWeldedCube = R"({"inline": {"primitive": "triangles",
    "positions": [[-1,-1,-1],[1,-1,-1],[1,1,-1],[-1,1,-1],[-1,-1,1],[1,-1,1],[1,1,1],[-1,1,1]],
    "indices": [0,2,1, 0,3,2,  4,5,6, 4,6,7,  0,1,5, 0,5,4,  2,3,7, 2,7,6,  1,2,6, 1,6,5,  0,4,7, 0,7,3]}})";

TEST(SceneNormals, WeldedCubeCrease30KeepsEdgesSharp) {
    const MeshData m = mesh_of(kWeldedCube, R"("normals": {"crease": 30})");
    ASSERT_EQ(m.indices.size(), 36u);
    ASSERT_EQ(m.positions.size(), 24u);  // every corner once per face
    for (std::size_t t = 0; t < 36; t += 3) {
        const glm::vec3 a(m.positions[m.indices[t]]), b(m.positions[m.indices[t + 1]]), c(m.positions[m.indices[t + 2]]);
        const glm::vec3 face = glm::normalize(glm::cross(b - a, c - a));
        for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(m.normals[m.indices[t + k]], face) << t / 3;
    }
    // Faceted gives the same vertices here: coplanar triangles share them.
    const MeshData f = mesh_of(kWeldedCube, R"("normals": "faceted")");
    EXPECT_EQ(f.positions.size(), 24u);
    EXPECT_EQ(f.normals, m.normals);
}

TEST(SceneNormals, WeldedCubeCrease100IsSmooth) {
    const MeshData m = mesh_of(kWeldedCube, R"("normals": {"crease": 100})");
    ASSERT_EQ(m.positions.size(), 8u);
    const MeshData area = mesh_of(kWeldedCube, R"("normals": "area_weighted")");
    // Split modes number the vertices in order of first use.
    for (std::size_t c = 0; c < 36; ++c) {
        EXPECT_EQ(m.positions[m.indices[c]], area.positions[area.indices[c]]);
        EXPECT_EQ(m.normals[m.indices[c]], area.normals[area.indices[c]]);
    }
    for (std::size_t v = 0; v < 8; ++v) {
        const glm::vec3 p(m.positions[v]);
        for (int k = 0; k < 3; ++k) EXPECT_GT(m.normals[v][k] * p[k], 0.2f) << v;  // outward, along the diagonal
        EXPECT_NEAR(glm::length(m.normals[v]), 1.0f, 1e-6);
    }
}

TEST(SceneNormals, ProceduralCubeIsNotSmoothedAcrossFaces) {
    // Its faces have their own vertices: adjacency is by index.
    const MeshData exact = mesh_of(R"({"cube": {}})");
    for (const char* mode : {R"("area_weighted")", R"("average")", R"({"crease": 180})", R"("faceted")"}) {
        const MeshData m = mesh_of(R"({"cube": {}})", std::string(R"("normals": )") + mode);
        EXPECT_EQ(m.positions.size(), 24u) << mode;
        EXPECT_EQ(m.normals, exact.normals) << mode;
    }
}

TEST(SceneNormals, FacetedSphereHasOneNormalPerTriangle) {
    const MeshData m = mesh_of(R"({"sphere": {"slices": 8, "stacks": 4}})", R"("normals": "faceted")");
    std::set<std::tuple<float, float, float, float, float, float>> distinct;
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        const glm::dvec3 a(m.positions[m.indices[t]]), b(m.positions[m.indices[t + 1]]), c(m.positions[m.indices[t + 2]]);
        const glm::vec3 face(glm::normalize(glm::cross(b - a, c - a)));
        for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(m.normals[m.indices[t + k]], face);
    }
    for (std::size_t v = 0; v < m.positions.size(); ++v) {
        const glm::vec4& p = m.positions[v];
        const glm::vec3& n = m.normals[v];
        distinct.insert({p.x, p.y, p.z, n.x, n.y, n.z});
    }
    EXPECT_EQ(distinct.size(), m.positions.size());  // no two vertices alike
    EXPECT_GT(m.positions.size(), 45u);
}

TEST(SceneNormals, StripNormalsFollowTheConsistentWinding) {
    // A strip folded along x = 1: two faces of two triangles each.
    const MeshData m = mesh_of(R"({"inline": {"primitive": "triangle_strip",
        "positions": [[0,0,0],[0,1,0],[1,0,0],[1,1,0],[1,0,1],[1,1,1]]}})",
                               R"("normals": {"crease": 45})");
    ASSERT_EQ(m.indices.size(), 12u);
    // All four triangles face the same side after the odd ones are reversed.
    for (std::size_t t = 0; t < 12; t += 3) {
        const glm::vec3 a(m.positions[m.indices[t]]), b(m.positions[m.indices[t + 1]]), c(m.positions[m.indices[t + 2]]);
        const glm::vec3 g = glm::cross(b - a, c - a);
        EXPECT_GT(glm::dot(g, m.normals[m.indices[t + 2]]), 0) << t / 3;
    }
    EXPECT_EQ(m.positions.size(), 8u);  // positions 2 and 3 on the fold split in two
}

TEST(SceneNormals, KeyErrors) {
    EXPECT_SCENE_ERROR(document(object(kTriangle, R"("normals": {"crease": 181})")),
                       "objects[0].normals.crease: must be a finite number in [0, 180]");
    EXPECT_SCENE_ERROR(document(object(kTriangle, R"("normals": {"crease": -1})")), "objects[0].normals.crease: ");
    EXPECT_SCENE_ERROR(document(object(kTriangle, R"("normals": {})")), "objects[0].normals.crease: missing (required)");
    EXPECT_SCENE_ERROR(document(object(kTriangle, R"("normals": {"crease": 30, "weights": "area"})")),
                       "objects[0].normals.weights: unknown key");
    EXPECT_SCENE_ERROR(document(object(kTriangle, R"("normals": "smooth")")),
                       "objects[0].normals: must be one of \"auto\", \"file\", \"average\", \"area_weighted\" or \"faceted\"");
    EXPECT_SCENE_ERROR(document(object(kTriangle, R"("normals": 30)")), "objects[0].normals: must be \"auto\"");
}

}  // namespace
