// Triangles that cross the eye plane (w = 0 at a vertex, w < 0 at others)
// and huge triangles spanning the whole frustum: the same pixels as the
// geometry clipped analytically in front of the eye, and no crack or double
// hit where triangles share edges.
#include "stiff_harness.h"

#include <gtest/gtest.h>

#include <cmath>

namespace stiff {
namespace {

constexpr int kSize = 128;
// Colors are multiples of 1/255 (0.2 -> 51, 0.4 -> 102, 0.8 -> 204): a value
// such as 0.9 (229.5) would round either way under perspective-correct
// interpolation and make identical coverage look different.
const glm::mat4 kPerspective = glm::perspective(glm::radians(60.0f), 1.0f, 0.1f, 100.0f);

// A floor triangle (y = -1) whose two near corners are behind the eye (w < 0),
// drawn as it is and clipped in double at z = -0.5 (which projects far below
// the image, so every visible edge is an original one).
TEST(EyePlane, TriangleBehindTheEyeMatchesPreClipped) {
    const std::vector<glm::dvec3> tri{{-50, -1, 5}, {50, -1, 5}, {0, -1, -80}};
    Item whole{Geometry::fan(tri), unlit({0.2f, 0.8f, 0.4f, 1.0f}, kPerspective)};
    Item clipped{Geometry::fan(clip_polygon(tri, {0, 0, -1}, -0.5)), whole.state};
    ASSERT_EQ(clipped.geometry.positions.size(), 3u);  // one vertex in front: a smaller triangle
    const Result a = render(kSize, kSize, {whole}), b = render(kSize, kSize, {clipped});
    EXPECT_EQ(a.stats.triangles_clipped, 1u);
    EXPECT_GT(b.count_red(51), 2000u);  // 0.2 * 255
    EXPECT_EQ(differing_pixels(a, b), 0u);
}

// A closed fan on the floor around a center at eye depth z (0: w = 0 exactly
// at the center; 2: behind the eye; -2: in front), half of its rim behind the
// eye. Every pixel below the horizon is covered exactly once.
class EyePlaneFan : public ::testing::TestWithParam<double> {};

TEST_P(EyePlaneFan, CoversEveryPixelBelowTheHorizonOnce) {
    const double center_z = GetParam();
    const int rim = 64;
    Geometry g;
    g.primitive = Primitive::TriangleFan;
    g.positions.emplace_back(0.0f, -1.0f, float(center_z), 1.0f);
    for (int i = 0; i <= rim; ++i) {  // counterclockwise seen from above, closed
        const double a = 2.0 * M_PI * i / rim;
        g.positions.emplace_back(float(60.0 * std::sin(a)), -1.0f, float(center_z + 60.0 * std::cos(a)), 1.0f);
    }
    const Result r = render(kSize, kSize, {{g, counting(kPerspective)}});
    EXPECT_EQ(r.count_red(2) + r.count_red(3), 0u) << "double hits";
    // The rim (>= 59.9 away) lies within 0.03 of the horizon in NDC; below
    // y_ndc = -0.06 every pixel is on the floor.
    int holes = 0;
    for (int y = 0; y < kSize; ++y) {
        const double y_ndc = (y + 0.5) / (kSize / 2.0) - 1.0;
        if (y_ndc >= -0.06) continue;
        for (int x = 0; x < kSize; ++x) holes += r.red(x, y) != 1;
    }
    EXPECT_EQ(holes, 0);
    EXPECT_GT(r.stats.triangles_clipped, 0u);
}

INSTANTIATE_TEST_SUITE_P(CenterDepth, EyePlaneFan, ::testing::Values(0.0, 2.0, -2.0));

// Two triangles of a square of half-size `extent` at z = -5, which covers
// the whole frustum: every pixel exactly once, also along the diagonal.
class HugeQuad : public ::testing::TestWithParam<double> {};

TEST_P(HugeQuad, CoversTheImageExactlyOnce) {
    const float e = float(GetParam());
    Geometry g;
    g.positions = {{-e, -e, -5, 1}, {e, -e, -5, 1}, {e, e, -5, 1}, {-e, e, -5, 1}};
    g.indices = {0, 1, 2, 0, 2, 3};
    const Result r = render(kSize, kSize, {{g, counting(kPerspective)}});
    EXPECT_EQ(r.count_red(1), std::size_t(kSize) * kSize) << "extent " << e;
}

// A huge triangle in the plane y = z + 5 (through the view axis at z = -5),
// two vertices far in front (beyond the far plane) and one far behind the
// eye: it covers the whole image, and gives the same pixels as the polygon
// clipped in double to -99 <= z <= -0.5 (those clip edges project off screen).
// Extents up to 1e7, where float still holds "+ 5" exactly: at 1e9 (float
// spacing 64) the plane rounds to y = z through the eye, an edge-on triangle
// whose pre-clip in double is ill-conditioned (its float vertices land just
// off the plane), so it says nothing about the engine.
class HugeTiltedTriangle : public ::testing::TestWithParam<double> {};

TEST_P(HugeTiltedTriangle, ThroughTheEyePlaneMatchesPreClipped) {
    const double e = GetParam();
    // Beyond about 5e6 the float clip coordinates themselves no longer hold
    // the near plane: z_c = A z_e + B with |A z_e| ~ 1e7 has a float spacing
    // of 1, so B (0.2 here) is lost and the cut through the near plane lands
    // at w = 0. No float pipeline (llvmpipe's included) can draw it; tessera
    // rejects it and counts it (see the Accounted test below).
    if (e > 4e6) GTEST_SKIP() << "beyond float clip-space precision: see HugeTiltedTriangleFarBeyond";
    std::vector<glm::dvec3> tri{{-e, -e + 5, -e}, {e, -e + 5, -e}, {0, e + 5, e}};
    for (auto& v : tri) v = glm::dvec3(glm::vec3(v));  // the pre-clip starts from the engine's float input
    Item whole{Geometry::fan(tri), unlit({0.8f, 0.2f, 0.4f, 1.0f}, kPerspective)};
    Item clipped{Geometry::fan(clip_polygon(clip_polygon(tri, {0, 0, -1}, -0.5), {0, 0, 1}, 99.0)), whole.state};
    const Result a = render(kSize, kSize, {whole}), b = render(kSize, kSize, {clipped});
    EXPECT_EQ(a.count_red(204), std::size_t(kSize * kSize)) << "extent " << e;
    EXPECT_EQ(differing_pixels(a, b), 0u) << "extent " << e << ": drawn " << a.stats.triangles_drawn << " / "
                                          << b.stats.triangles_drawn << ", red 204 in " << a.count_red(204) << " / "
                                          << b.count_red(204) << ", pixel 0: " << int(a.rgba[0]) << "," << int(a.rgba[1])
                                          << " / " << int(b.rgba[0]) << "," << int(b.rgba[1]);
}

// Where clip-space precision runs out (above), the triangle is not lost
// silently: it is counted (rejected), and the image holds no partial garbage.
TEST(HugeTiltedTriangleFarBeyond, IsCountedAndDrawsNoGarbage) {
    const double e = 1e7;
    const std::vector<glm::dvec3> tri{{-e, -e + 5, -e}, {e, -e + 5, -e}, {0, e + 5, e}};
    const Result a = render(kSize, kSize, {{Geometry::fan(tri), unlit({0.8f, 0.2f, 0.4f, 1.0f}, kPerspective)}});
    const auto& s = a.stats;
    EXPECT_EQ(s.triangles_in, s.triangles_drawn + s.triangles_culled + s.triangles_rejected + s.triangles_dropped);
    const std::size_t red = a.count_red(204);
    EXPECT_TRUE(red == 0 || red == std::size_t(kSize * kSize)) << red << " pixels drawn";
}

INSTANTIATE_TEST_SUITE_P(Extent, HugeQuad, ::testing::Values(1e3, 1e6, 1e9));
INSTANTIATE_TEST_SUITE_P(Extent, HugeTiltedTriangle, ::testing::Values(1e3, 1e6, 4e6, 1e7));

}  // namespace
}  // namespace stiff
