// The precise reference (DeviceOptions::precise_reference: vertex stage in
// double, scalar, one thread) and what the fast-math knobs cost against it.
//
// "Exact math is within 1/255 of the double reference": float lighting at
// every SIMD level against the double pipeline, on lit scenes. The vertex
// positions of the two pipelines differ by float rounding, which can move a
// snapped vertex by 1/256 pixel and flip a pixel at a silhouette between
// object and background; so the colors are compared where both images are
// covered by the same object and the neighbours agree on coverage too (the
// mask keeps pixels whose 3x3 neighbourhood is drawn in both: alpha 0 marks
// the background).
#include "image_compare.h"
#include "scene_render.h"

#include <tessera/scene/scene.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

namespace tessera::reference {
namespace {

// Lit scenes: the repository's example scenes (directional, point and spot
// lights, local viewer, two-sided lighting, attenuation, specular) with a
// transparent background, and the procedural sphere and torus.
struct LitScene {
    std::string name;
    scene::Scene scene;
};

std::vector<LitScene> lit_scenes() {
    std::vector<LitScene> out;
    for (const char* f : {"default", "spotlights", "two_sided", "clip_plane"}) {
        scene::Scene s = scene::load_scene(std::string(TESSERA_SCENES_DIR) + "/" + f + ".json");
        s.clear_color = glm::vec4(0.0f);
        s.width /= 2;
        s.height /= 2;
        out.push_back({f, std::move(s)});
    }
    for (ShapeKind k : {ShapeKind::Sphere, ShapeKind::Torus}) {
        ProceduralScene p;
        p.kind = k;
        p.segments = 48;
        out.push_back({k == ShapeKind::Sphere ? "sphere" : "torus", scene::parse_scene(p.json(), ".")});
    }
    return out;
}

// Pixels drawn (alpha != 0: every scene draws opaque objects) in both
// images, together with their 8 neighbours.
std::vector<std::uint8_t> interior_mask(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b,
                                        int w, int h) {
    return mask_erode(mask_and(mask_from_alpha(a), mask_from_alpha(b)), w, h, 1);
}

conformance::ImageDiff diff_interior(const TimedRender& a, const TimedRender& b, const scene::Scene& s) {
    return conformance::compare_rgba8_masked(a.rgba, b.rgba, s.width, s.height,
                                             interior_mask(a.rgba, b.rgba, s.width, s.height));
}

TEST(PreciseReference, NamesItsKernelAndRunsOneThread) {
    DeviceOptions o;
    o.precise_reference = true;
    o.simd = detect_simd_level();
    o.threads = 2;
    o.fast_rsqrt = FastRsqrt::Raw;
    const Device d(o);
    EXPECT_EQ(d.simd(), SimdLevel::Scalar);
    EXPECT_EQ(d.threads(), 1);
    const FrameStats stats = render_scene(lit_scenes()[0].scene, o).stats;
    ASSERT_FALSE(stats.draw_kernels.empty());
    EXPECT_NE(stats.draw_kernels[0].find("vertex=reference_double"), std::string::npos) << stats.draw_kernels[0];
}

TEST(PreciseReference, ExactFloatMathIsWithinOneStepOfTheDoubleReference) {
    for (const LitScene& ls : lit_scenes()) {
        DeviceOptions precise;
        precise.precise_reference = true;
        const TimedRender ref = render_scene(ls.scene, precise);
        for (SimdLevel level : supported_levels()) {
            DeviceOptions o;
            o.simd = level;
            const TimedRender r = render_scene(ls.scene, o);
            const auto d = diff_interior(r, ref, ls.scene);
            SCOPED_TRACE(ls.name + " at " + to_string(level) + ": " + d.summary());
            EXPECT_GT(d.pixels, 2000u);
            EXPECT_LE(d.max_abs, 1);
            std::printf("%-10s %-7s vs double reference: %s\n", ls.name.c_str(), to_string(level),
                        d.summary().c_str());
        }
    }
}

// The fast-math knobs change no position (lighting only), so the images are
// compared everywhere. Bounds (measured on these scenes, every level;
// printed): rsqrt with a Newton step and the short pow keep every pixel
// within 1/255 of exact math. So does the raw rsqrt instruction (12 bits),
// except where a vertex sits at a hard threshold: its error moves vertices
// across the spot cones' cutoff in `spotlights` (55 pixels of 76800, up to
// 63/255; 9 pixels with AVX-512's 14-bit rsqrt14), so there it is bounded
// by a fraction of pixels, 0.1%.
TEST(FastMath, ErrorAgainstExactMathIsBounded) {
    struct Knob {
        const char* name;
        FastRsqrt rsqrt;
        bool pow;
        double fraction_over_1;  // allowed fraction of pixels off by more than 1/255
    };
    const Knob knobs[] = {{"rsqrt_newton", FastRsqrt::NewtonStep, false, 0.0},
                          {"rsqrt_raw", FastRsqrt::Raw, false, 0.001},
                          {"pow_fast", FastRsqrt::Off, true, 0.0},
                          {"rsqrt_newton+pow_fast", FastRsqrt::NewtonStep, true, 0.0}};
    for (const LitScene& ls : lit_scenes()) {
        for (SimdLevel level : supported_levels()) {
            DeviceOptions exact;
            exact.simd = level;
            const TimedRender ref = render_scene(ls.scene, exact);
            for (const Knob& k : knobs) {
                DeviceOptions o = exact;
                o.fast_rsqrt = k.rsqrt;
                o.fast_pow = k.pow;
                const TimedRender r = render_scene(ls.scene, o);
                const auto d = conformance::compare_rgba8(r.rgba, ref.rgba, ls.scene.width, ls.scene.height);
                SCOPED_TRACE(ls.name + " at " + to_string(level) + ", " + k.name + ": " + d.summary());
                EXPECT_LE(d.fraction_over_1(), k.fraction_over_1);
                if (k.fraction_over_1 == 0.0) {
                    EXPECT_LE(d.max_abs, 1);
                }
                std::printf("%-10s %-7s %-22s vs exact: max %d/255, %zu pixels > 1/255\n", ls.name.c_str(),
                            to_string(level), k.name, d.max_abs, d.over_1);
            }
        }
    }
}

// The knobs are really in effect: the kernels named, and some pixel changed.
TEST(FastMath, KnobsSelectTheirKernels) {
    const LitScene s = lit_scenes()[1];  // spotlights: spot exponents and specular
    DeviceOptions o;
    o.fast_rsqrt = FastRsqrt::Raw;
    o.fast_pow = true;
    const TimedRender fast = render_scene(s.scene, o);
    ASSERT_FALSE(fast.stats.draw_kernels.empty());
    EXPECT_NE(fast.stats.draw_kernels[0].find("/rsqrt_fast/pow_fast"), std::string::npos)
        << fast.stats.draw_kernels[0];
    const TimedRender exact = render_scene(s.scene, DeviceOptions{});
    EXPECT_NE(fast.rgba, exact.rgba);
}

}  // namespace
}  // namespace tessera::reference
