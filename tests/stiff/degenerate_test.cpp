// Slivers thinner than 1/256 pixel (the subpixel grid), collinear and
// zero-area triangles, duplicate vertices: no pixel drawn, nothing non-finite
// reaches the image, every one counted in FrameStats::triangles_culled.
#include "stiff_harness.h"

#include <gtest/gtest.h>

namespace stiff {
namespace {

constexpr int kSize = 64;

Geometry degenerate_triangles() {
    Geometry g;
    auto tri = [&](glm::vec2 a, glm::vec2 b, glm::vec2 c) {
        for (glm::vec2 p : {a, b, c}) g.positions.emplace_back(p, 0.0f, 1.0f);
    };
    // Thinner than 1/256 pixel: the middle vertex is 0.001 pixel off the line
    // through the others and snaps onto it (snapping: round((y - 0.5) * 256)).
    tri({10, 20.5f}, {40, 20.501f}, {70, 20.5f});
    tri({3.5f, 3.5f}, {60.5f, 3.5f + 1.0f / 1024}, {30.25f, 3.5f});
    tri({0, 0}, {10, 10}, {20, 20});              // collinear, diagonal
    tri({5.5f, 40.5f}, {5.5f, 50.5f}, {5.5f, 45.5f});  // collinear, vertical, through pixel centers
    tri({30, 30}, {30, 30}, {40, 35});            // duplicate vertex
    tri({31.5f, 31.5f}, {31.5f, 31.5f}, {31.5f, 31.5f});  // all three at a pixel center
    tri({1e-30f, 1e-30f}, {2e-30f, 2e-30f}, {0, 3e-30f});  // tiny (denormal-scale) area
    return g;
}

class Degenerate : public ::testing::TestWithParam<bool> {};  // lighting on / off

TEST_P(Degenerate, NoPixelsAndCountedAsCulled) {
    Geometry g = degenerate_triangles();
    DrawState s = unlit({1, 1, 1, 1}, window_ortho(kSize, kSize));
    if (GetParam()) {
        s.lighting = true;
        s.normalize = NormalizeMode::Normalize;
        s.light_count = 1;
        s.front_material.specular = {1, 1, 1, 1};
        s.front_material.shininess = 20;
        g.normals.assign(g.positions.size(), glm::vec3(0.0f));  // zero normals as well
    }
    const std::size_t triangles = g.positions.size() / 3;
    const Result r = render(kSize, kSize, {{g, s}}, {}, glm::vec4(0.25f, 0.5f, 0.75f, 1.0f));
    EXPECT_EQ(r.stats.triangles_in, triangles);
    EXPECT_EQ(r.stats.triangles_culled, triangles);
    EXPECT_EQ(r.stats.triangles_drawn, 0u);
    EXPECT_EQ(r.stats.pixels_shaded, 0u);
    EXPECT_EQ(r.stats.triangles_dropped, 0u);
    for (std::size_t p = 0; p < r.rgba.size(); p += 4)  // 0.25 -> 64, 0.5 -> 128 (ties to even), 0.75 -> 191
        ASSERT_TRUE(r.rgba[p] == 64 && r.rgba[p + 1] == 128 && r.rgba[p + 2] == 191 && r.rgba[p + 3] == 255)
            << "pixel " << p / 4;
}

INSTANTIATE_TEST_SUITE_P(Lighting, Degenerate, ::testing::Values(false, true));

TEST(Degenerate, StripWithRepeatedVerticesDrawsOnlyRealTriangles) {
    // A strip 0 1 2 2 3 3 4 5 (the classic stitching of two strips): the four
    // triangles with a repeated index are zero-area and culled; the two
    // squares it joins are drawn once each (counting blend).
    Geometry g;
    g.primitive = Primitive::TriangleStrip;
    g.positions = {{4, 4, 0, 1}, {20, 4, 0, 1}, {4, 20, 0, 1}, {20, 20, 0, 1},
                   {30, 30, 0, 1}, {50, 30, 0, 1}, {30, 50, 0, 1}, {50, 50, 0, 1}};
    g.indices = {0, 1, 2, 3, 3, 4, 4, 5, 6, 7};
    const Result r = render(kSize, kSize, {{g, counting(window_ortho(kSize, kSize))}});
    EXPECT_EQ(r.stats.triangles_in, 8u);
    EXPECT_EQ(r.stats.triangles_culled, 4u);
    EXPECT_EQ(r.count_red(1), std::size_t(16 * 16 + 20 * 20));
    EXPECT_EQ(r.count_red(2), 0u);
}

}  // namespace
}  // namespace stiff
