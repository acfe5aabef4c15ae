// The oracle checks itself, so that a broken oracle (wrong driver, wrong row
// order, state that does not reach GL) cannot make the conformance suite
// pass: renders of scenes whose pixels are known exactly.
#include "osmesa_oracle.h"
#include "scene_builders.h"

#include <gtest/gtest.h>

namespace tessera::conformance {
namespace {

TEST(OsmesaOracle, RunsOnLlvmpipe) {
    scene::Scene s = pixel_scene(8, 8);
    OsmesaInfo info;
    render_with_osmesa(s, {}, &info);
    std::printf("GL_RENDERER: %s\nGL_VERSION: %s\n", info.renderer.c_str(), info.version.c_str());
    EXPECT_NE(info.renderer.find("llvmpipe"), std::string::npos) << info.renderer;
    OsmesaOptions soft;
    soft.driver = "softpipe";  // the screen was made with llvmpipe: must be refused
    EXPECT_THROW(render_with_osmesa(s, soft), OracleError);
}

TEST(OsmesaOracle, ClearAndFullScreenQuadHaveKnownColors) {
    scene::Scene s = pixel_scene(32, 16, {0.2f, 0.4f, 0.6f, 1.0f});
    std::vector<std::uint8_t> img = render_with_osmesa(s);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 32; ++x) ASSERT_EQ(pixel_at(img, 32, 16, x, y), glm::ivec4(51, 102, 153, 255));

    std::vector<glm::vec4> pos, col;
    add_rect(pos, col, 0, 0, 32, 16, {0.6f, 0.2f, 1.0f, 1.0f});
    s.objects.push_back(unlit_triangles(s, pos, col));
    img = render_with_osmesa(s);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 32; ++x) ASSERT_EQ(pixel_at(img, 32, 16, x, y), glm::ivec4(153, 51, 255, 255));
}

TEST(OsmesaOracle, ImageIsTopRowFirst) {
    // A rectangle over the upper half of the window (y_w in [8, 16]) must be
    // in the first 8 rows of the returned image.
    scene::Scene s = pixel_scene(16, 16);
    std::vector<glm::vec4> pos, col;
    add_rect(pos, col, 0, 8, 16, 16, {1, 1, 1, 1});
    s.objects.push_back(unlit_triangles(s, pos, col));
    const std::vector<std::uint8_t> img = render_with_osmesa(s);
    EXPECT_EQ(img[0], 255);                    // first row
    EXPECT_EQ(img[(15 * 16) * 4], 0);          // last row
    EXPECT_EQ(pixel_at(img, 16, 16, 3, 12).r, 255);
    EXPECT_EQ(pixel_at(img, 16, 16, 3, 3).r, 0);
}

TEST(OsmesaOracle, StateReachesGl) {
    // Depth test: a far red quad drawn after a near green one stays hidden;
    // with cull_face front the CCW quad is not drawn at all.
    scene::Scene s = pixel_scene(8, 8);
    std::vector<glm::vec4> pos, col;
    add_rect(pos, col, 0, 0, 8, 8, {0, 1, 0, 1});
    for (auto& p : pos) p.z = 0.5f;  // window z = 0.25 (ortho maps z to -z)
    scene::Object near = unlit_triangles(s, pos, col);
    near.state.depth_test = true;
    s.objects.push_back(near);
    scene::Object far = near;
    for (auto& p : far.mesh.positions) p.z = -0.5f;
    for (auto& c : far.mesh.colors) c = {1, 0, 0, 1};
    s.objects.push_back(far);
    std::vector<std::uint8_t> img = render_with_osmesa(s);
    EXPECT_EQ(pixel_at(img, 8, 8, 4, 4), glm::ivec4(0, 255, 0, 255));

    s.objects[0].state.cull_face = CullFace::Front;
    img = render_with_osmesa(s);
    EXPECT_EQ(pixel_at(img, 8, 8, 4, 4), glm::ivec4(255, 0, 0, 255));
}

TEST(OsmesaOracle, DiffuseLightingHasKnownColor) {
    // A +z grid lit head-on by a white directional light, no ambient:
    // color = material diffuse exactly.
    scene::Scene s = lit_window_scene(8, 8, Light{});  // (0,0,1,0), diffuse and specular white
    s.objects[0].state.front_material.ambient = {0, 0, 0, 1};
    s.objects[0].state.front_material.diffuse = {0.6f, 0.2f, 1.0f, 1.0f};
    const std::vector<std::uint8_t> img = render_with_osmesa(s);
    EXPECT_EQ(pixel_at(img, 8, 8, 4, 4), glm::ivec4(153, 51, 255, 255));
}


TEST(OsmesaOracle, LightsHomogeneousPositionsAtPOverW) {
    // Mesa lights with the undivided eye position; the oracle divides flat
    // lit objects' positions by w itself, so a quad given with w = 2 must
    // look exactly like the same quad with w = 1 under a point light, and a
    // smooth one (which it cannot replay) must be refused.
    Light point;
    point.position = {2, 3, 5, 1};
    scene::Scene s = lit_window_scene(8, 8, point);
    const glm::ivec4 w1 = pixel_at(render_with_osmesa(s), 8, 8, 4, 4);
    for (auto& p : s.objects[0].mesh.positions) p *= 2.0f;
    const glm::ivec4 w2 = pixel_at(render_with_osmesa(s), 8, 8, 4, 4);
    EXPECT_EQ(w1, w2);
    EXPECT_GT(w1.r, 0);
    s.objects[0].state.shade_model = ShadeModel::Smooth;
    EXPECT_THROW(render_with_osmesa(s), OracleError);
}

}  // namespace
}  // namespace tessera::conformance
