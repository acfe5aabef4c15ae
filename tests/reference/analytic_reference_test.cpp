// The ray caster itself: intersections, normals, sampling and quantization.
#include "analytic_reference.h"
#include "image_compare.h"
#include "scene_render.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tessera::reference {
namespace {

TEST(AnalyticReference, SphereIntersectionIsExact) {
    AnalyticShape s;
    s.radius = 2.0;
    EXPECT_DOUBLE_EQ(intersect(s, {0, 0, 10}, {0, 0, -1}, 0.0, 100.0), 8.0);
    EXPECT_DOUBLE_EQ(intersect(s, {0, 0, 0}, {0, 0, -1}, 0.0, 100.0), 2.0);  // from inside: the far side
    EXPECT_LT(intersect(s, {0, 2.001, 10}, {0, 0, -1}, 0.0, 100.0), 0.0);
    EXPECT_LT(intersect(s, {0, 0, 10}, {0, 0, -1}, 0.0, 7.9), 0.0);          // segment ends before it
    const glm::dvec3 n = surface_normal(s, {0, 2, 0});
    EXPECT_NEAR(glm::length(n - glm::dvec3(0, 1, 0)), 0.0, 1e-15);
}

TEST(AnalyticReference, TorusIntersectionIsExact) {
    AnalyticShape t;
    t.kind = ShapeKind::Torus;
    t.major = 1.0;
    t.minor = 0.25;
    // Down the z axis: through the hole.
    EXPECT_LT(intersect(t, {0, 0, 5}, {0, 0, -1}, 0.0, 100.0), 0.0);
    // Down onto the tube's top at (1, 0, 0.25).
    EXPECT_NEAR(intersect(t, {1, 0, 5}, {0, 0, -1}, 0.0, 100.0), 4.75, 1e-9);
    // Along x from outside: the outer equator at x = 1.25.
    EXPECT_NEAR(intersect(t, {5, 0, 0}, {-2, 0, 0}, 0.0, 100.0), 3.75 / 2.0, 1e-9);
    const glm::dvec3 n = surface_normal(t, {0, 1.25, 0});
    EXPECT_NEAR(glm::length(n - glm::dvec3(0, 1, 0)), 0.0, 1e-12);
    // Grazing the tube's top tangentially still hits (sphere tracing converges slowly there).
    EXPECT_GT(intersect(t, {-3, 1, 0.25 - 1e-7}, {1, 0, 0}, 0.0, 100.0), 0.0);
}

TEST(AnalyticReference, SilhouetteMatchesProjectedArea) {
    // A sphere of radius 1 at distance 3.2..: the supersampled coverage sums
    // to the projected disk's area, which the single-sample count matches
    // within its boundary's length.
    ProceduralScene p;
    p.width = p.height = 128;
    const ReferenceImage one = render_reference(p, 1), many = render_reference(p, 4);
    double covered_one = 0, covered_many = 0;
    for (std::size_t i = 0; i < one.coverage.size(); ++i) {
        covered_one += one.coverage[i] / 255.0;
        covered_many += many.coverage[i] / 255.0;
    }
    EXPECT_GT(covered_one, 1000.0);
    EXPECT_NEAR(covered_one, covered_many, 2.0 * std::sqrt(covered_one));  // ~ perimeter / pi
    // Interior pixels agree between the two samplings within the shading's slope.
    const auto interior = mask_erode(mask_full_coverage(many), p.width, p.height, 2);
    const auto diff = conformance::compare_rgba8_masked(one.rgba, many.rgba, p.width, p.height, interior);
    EXPECT_LT(diff.rmse, 1.0) << diff.summary();
}

TEST(AnalyticReference, LitColorsAreFiniteAndNotBlack) {
    ProceduralScene p;
    p.kind = ShapeKind::Torus;
    p.width = p.height = 96;
    const ReferenceImage img = render_reference(p);
    int lit = 0;
    for (std::size_t i = 0; i < img.coverage.size(); ++i)
        if (img.coverage[i] && img.rgba[i * 4] > 20) ++lit;
    EXPECT_GT(lit, 500);
}

}  // namespace
}  // namespace tessera::reference
