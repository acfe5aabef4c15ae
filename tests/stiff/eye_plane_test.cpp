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
const glm::mat4 kPerspective = glm::perspective(glm::radians(60.0f), 1.0f, 0.1f, 100.0f);

// A floor triangle (y = -1) whose two near corners are behind the eye (w < 0),
// drawn as it is and clipped in double at z = -0.5 (which projects far below
// the image, so every visible edge is an original one).
TEST(EyePlane, TriangleBehindTheEyeMatchesPreClipped) {
    const std::vector<glm::dvec3> tri{{-50, -1, 5}, {50, -1, 5}, {0, -1, -80}};
    Item whole{Geometry::fan(tri), unlit({0.2f, 0.9f, 0.4f, 1.0f}, kPerspective)};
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

// A huge triangle crossing the eye plane diagonally (one vertex far in front,
// two far behind and to the sides): same pixels as clipped in front of the eye.
TEST_P(HugeQuad, TiltedTriangleThroughTheEyePlaneMatchesPreClipped) {
    const double e = GetParam();
    const std::vector<glm::dvec3> tri{{-e, -0.3 * e, e}, {e, -0.2 * e, e}, {0.1, 0.5, -e}};
    Item whole{Geometry::fan(tri), unlit({0.9f, 0.3f, 0.1f, 1.0f}, kPerspective)};
    Item clipped{Geometry::fan(clip_polygon(clip_polygon(tri, {0, 0, -1}, -0.5), {0, 0, 1}, 99.0)), whole.state};
    const Result a = render(kSize, kSize, {whole}), b = render(kSize, kSize, {clipped});
    EXPECT_LT(b.count_red(0), std::size_t(kSize * kSize) - 1000u);
    // The clip at z = -0.5 is off screen only if it projects outside; allow
    // none differing but report where.
    EXPECT_EQ(differing_pixels(a, b), 0u) << "extent " << e;
}

INSTANTIATE_TEST_SUITE_P(Extent, HugeQuad, ::testing::Values(1e3, 1e6, 1e9));

}  // namespace
}  // namespace stiff
