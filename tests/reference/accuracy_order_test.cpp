// Orderings of error against the analytic reference (the measurements behind
// tessera-report): error is compared over the pixels that both images cover,
// so a coarse silhouette does not count, only the shading inside it.
#include "analytic_reference.h"
#include "image_compare.h"
#include "scene_render.h"

#include <gtest/gtest.h>

#include <cstdio>

namespace tessera::reference {
namespace {

conformance::ImageDiff error_against_reference(const ProceduralScene& p, const ReferenceImage& ref,
                                               int erode_pixels = 0) {
    const scene::Scene s = scene::parse_scene(p.json(), ".");
    return error_inside_both(render_scene(s, DeviceOptions{}).rgba, ref, p.width, p.height, erode_pixels);
}

class AccuracyOrder : public ::testing::TestWithParam<ShapeKind> {};

TEST_P(AccuracyOrder, DenserTessellationLowersGouraudError) {
    ProceduralScene p;
    p.kind = GetParam();
    const ReferenceImage ref = render_reference(p);
    double previous = 1e9;
    for (int segments : {8, 16, 32, 64, 128}) {
        p.segments = segments;
        const auto d = error_against_reference(p, ref);
        SCOPED_TRACE("segments " + std::to_string(segments) + ": " + d.summary());
        EXPECT_GT(d.pixels, 10000u);
        EXPECT_LT(d.rmse, previous);
        previous = d.rmse;
        std::printf("%s, %d segments: %s\n", p.kind == ShapeKind::Sphere ? "sphere" : "torus", segments,
                    d.summary().c_str());
    }
}

TEST_P(AccuracyOrder, SmoothBeatsFlatAtEqualTessellation) {
    ProceduralScene p;
    p.kind = GetParam();
    const ReferenceImage ref = render_reference(p);
    // From 16 segments on: at 8 the torus tube has 4 sides, and both shadings
    // are equally wrong (RMSE ~70/255).
    for (int segments : {16, 32, 64, 128}) {
        p.segments = segments;
        p.flat = false;
        const auto smooth = error_against_reference(p, ref);
        p.flat = true;
        const auto flat = error_against_reference(p, ref);
        EXPECT_LT(smooth.rmse, flat.rmse) << "segments " << segments << "\n smooth: " << smooth.summary()
                                          << "\n flat:   " << flat.summary();
    }
}

// Tolerance: RMSE < 1.5/255 and no pixel off by more than 8/255 over the
// interior (2 pixels in from the silhouette) of a 256-segment mesh, where the
// remaining error is Gouraud interpolation across ~3-pixel triangles.
TEST_P(AccuracyOrder, DenseMeshAgreesWithAnalyticReference) {
    ProceduralScene p;
    p.kind = GetParam();
    p.segments = 256;
    const ReferenceImage ref = render_reference(p);
    const auto d = error_against_reference(p, ref, 2);
    EXPECT_GT(d.pixels, 10000u);
    EXPECT_LT(d.rmse, 1.5) << d.summary();
    EXPECT_LE(d.max_abs, 8) << d.summary();
}

INSTANTIATE_TEST_SUITE_P(Shapes, AccuracyOrder, ::testing::Values(ShapeKind::Sphere, ShapeKind::Torus),
                         [](const auto& p) { return p.param == ShapeKind::Sphere ? "Sphere" : "Torus"; });

}  // namespace
}  // namespace tessera::reference
