// Per-pixel Phong shading (shade_model "phong", tessera's extension) against
// the analytic sphere and torus, against Gouraud where the two must agree,
// across threads, tiles and SIMD levels, and on stiff inputs.
#include "analytic_reference.h"
#include "image_compare.h"
#include "scene_render.h"

#include <tessera/scene/scene.h>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace tessera::reference {
namespace {

std::string replaced(std::string s, const std::string& key, const std::string& value) {
    const std::size_t at = s.find(key);
    EXPECT_NE(at, std::string::npos) << key;
    return at == std::string::npos ? s : s.replace(at, key.size(), value);
}

// Both shadings with GL_NORMALIZE (Phong then renormalizes per pixel;
// Gouraud's unit normals are unchanged by it).
scene::Scene normalized_scene(const ProceduralScene& p) {
    scene::Scene s = scene::parse_scene(p.json(), ".");
    for (auto& o : s.objects) o.state.normalize = NormalizeMode::Normalize;
    return s;
}

conformance::ImageDiff error_against_reference(const ProceduralScene& p, const ReferenceImage& ref,
                                               std::string* kernels = nullptr) {
    const TimedRender r = render_scene(normalized_scene(p), DeviceOptions{});
    if (kernels && !r.stats.draw_kernels.empty()) *kernels = r.stats.draw_kernels[0];
    return error_inside_both(r.rgba, ref, p.width, p.height);
}

class PhongOrder : public ::testing::TestWithParam<ShapeKind> {};

TEST_P(PhongOrder, PhongBeatsGouraudAtEqualTessellation) {
    ProceduralScene p;
    p.kind = GetParam();
    const ReferenceImage ref = render_reference(p);
    for (int segments : {16, 32, 64}) {
        p.segments = segments;
        p.phong = false;
        std::string gouraud_kernels;
        const auto gouraud = error_against_reference(p, ref, &gouraud_kernels);
        p.phong = true;
        std::string kernels;
        const auto phong = error_against_reference(p, ref, &kernels);
        EXPECT_GT(phong.pixels, 10000u);
        EXPECT_LT(phong.rmse, gouraud.rmse) << "segments " << segments << "\n gouraud: " << gouraud.summary()
                                            << "\n phong:   " << phong.summary();
        // --stats names what ran: the vertex stage only passes normals and P on.
        EXPECT_NE(kernels.find("vertex=phong_varyings raster=phong/depth_runtime/blend_none"), std::string::npos)
            << kernels;
        EXPECT_EQ(gouraud_kernels.find("phong"), std::string::npos) << gouraud_kernels;
        std::printf("%s, %d segments: gouraud RMSE %.3f, phong RMSE %.3f (1/255)\n",
                    p.kind == ShapeKind::Sphere ? "sphere" : "torus", segments, gouraud.rmse, phong.rmse);
    }
}

INSTANTIATE_TEST_SUITE_P(Shapes, PhongOrder, ::testing::Values(ShapeKind::Sphere, ShapeKind::Torus),
                         [](const auto& p) { return p.param == ShapeKind::Sphere ? "Sphere" : "Torus"; });

// The lit sphere (directional and attenuated point light, specular) with
// Phong: the same bytes for every thread count, tile size and for the
// generic kernel; within 1/255 across SIMD levels.
TEST(Phong, DeterministicAcrossThreadsTilesAndKernels) {
    ProceduralScene p;
    p.phong = true;
    p.segments = 24;
    const scene::Scene s = normalized_scene(p);
    const TimedRender base = render_scene(s, DeviceOptions{});
    ASSERT_NE(base.rgba, std::vector<std::uint8_t>(base.rgba.size(), 0));
    for (int threads : {1, 2, 3})
        for (int tile : {16, 64, 256}) {
            DeviceOptions o;
            o.threads = threads;
            o.tile_size = tile;
            EXPECT_EQ(render_scene(s, o).rgba, base.rgba) << threads << " threads, tile " << tile;
        }
    DeviceOptions generic;
    generic.generic_kernels = true;
    const TimedRender g = render_scene(s, generic);
    EXPECT_EQ(g.rgba, base.rgba);
    ASSERT_FALSE(g.stats.draw_kernels.empty());
    EXPECT_NE(g.stats.draw_kernels[0].find("raster=generic"), std::string::npos) << g.stats.draw_kernels[0];

    DeviceOptions scalar;
    scalar.simd = SimdLevel::Scalar;
    const TimedRender first = render_scene(s, scalar);
    for (SimdLevel level : supported_levels()) {
        DeviceOptions o;
        o.simd = level;
        const auto d = conformance::compare_rgba8(render_scene(s, o).rgba, first.rgba, p.width, p.height);
        EXPECT_LE(d.max_abs, 1) << to_string(level) << ": " << d.summary();
    }
}

// A plane with one normal, lit by directional lights without specular,
// its vertex colors driving the material (color_material): the lit color is
// linear in the vertex color, so lighting per pixel and interpolating the
// lit vertex colors give the same image (up to float rounding). Seen from
// behind with two-sided lighting, both take the back material (-n); with
// fog on, both fog the same. `extra`: more keys of the object; `near`: the
// camera's near plane (2.5 cuts the plane: the clip path of setup).
std::string plane_scene(const std::string& shade_model, bool back, bool fog, const std::string& extra = "",
                        const std::string& near = "0.5") {
    return R"({"format": "tessera-scene/1", "width": 96, "height": 96,
  "camera": {"perspective": {"fovy": 50, "near": )" + near + R"(, "far": 20},
             "look_at": {"eye": [0, -2.2, )" + std::string(back ? "-2" : "2") + R"(], "center": [0, 0, 0], "up": [0, 1, 0]}},
  "light_model": {"ambient": [0.1, 0.1, 0.1, 1], "two_sided": true},
  "lights": [{"position": [0.3, -0.2, 1, 0], "diffuse": [0.9, 0.8, 0.7, 1]},
             {"position": [0.2, 0.5, -1, 0], "diffuse": [0.5, 0.6, 0.9, 1]}],
  "objects": [{"mesh": {"inline": {"primitive": "triangles", "positions": [[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]],
                                   "normals": [[0, 0, 1], [0, 0, 1], [0, 0, 1], [0, 0, 1]],
                                   "colors": [[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1], [1, 1, 0, 1]],
                                   "indices": [0, 1, 2, 0, 2, 3]}},
               "color_material": true, "shade_model": ")" + shade_model + R"(", )" + extra +
           (fog ? R"( "fog": {"mode": "linear", "start": 1, "end": 6, "color": [0.2, 0.3, 0.9, 1]},)" : "") + R"(
               "back_material": {"ambient": [0.1, 0.9, 0.1, 1], "diffuse": [0.2, 0.8, 0.3, 1]}}]
})";
}

TEST(Phong, EqualsGouraudWhereLightingIsLinear) {
    struct Cut {
        const char* name;
        std::string extra, near;
    };
    const Cut cuts[] = {{"whole", "", "0.5"},
                        {"user clip plane", R"("clip_planes": [[1, 0.3, 0, 0.2]],)", "0.5"},
                        {"near plane", "", "2.5"}};
    for (const Cut& cut : cuts)
        for (bool fog : {false, true})
            for (bool back : {false, true})
                for (SimdLevel level : supported_levels()) {
                    SCOPED_TRACE(std::string(to_string(level)) + (back ? " back" : " front") + (fog ? " fog " : " ") +
                                 cut.name);
                    DeviceOptions o;
                    o.simd = level;
                    const scene::Scene g = scene::parse_scene(plane_scene("smooth", back, fog, cut.extra, cut.near), ".");
                    const scene::Scene ph = scene::parse_scene(plane_scene("phong", back, fog, cut.extra, cut.near), ".");
                    const TimedRender a = render_scene(g, o), b = render_scene(ph, o);
                    const auto d = conformance::compare_rgba8(a.rgba, b.rgba, g.width, g.height);
                    EXPECT_LE(d.max_abs, 1) << d.summary();
                    EXPECT_GT(d.pixels, 0u);
                    EXPECT_NE(a.rgba, std::vector<std::uint8_t>(a.rgba.size(), 0));
                    ASSERT_EQ(b.stats.draw_kernels.size(), 1u);
                    EXPECT_NE(b.stats.draw_kernels[0].find(fog ? "raster=phong/depth_runtime/blend_none/fog_linear"
                                                               : "raster=phong/depth_runtime/blend_none"),
                              std::string::npos)
                        << b.stats.draw_kernels[0];
                    if (&cut != &cuts[0]) {
                        EXPECT_GT(b.stats.triangles_clipped, 0u);
                    }
                }
    // Without color_material the back face shows the back material (green),
    // as with Gouraud's two-sided lighting.
    auto material_plane = [](const std::string& shade_model, bool back) {
        return scene::parse_scene(replaced(plane_scene(shade_model, back, false), R"("color_material": true)",
                                           R"("color_material": false)"),
                                  ".");
    };
    const TimedRender front = render_scene(material_plane("phong", false), {});
    const TimedRender back = render_scene(material_plane("phong", true), {});
    const TimedRender gouraud_back = render_scene(material_plane("smooth", true), {});
    const std::size_t center = 4 * (48 * 96 + 48);
    EXPECT_GT(int(back.rgba[center + 1]), int(back.rgba[center + 0]) + 40);
    EXPECT_NE(front.rgba, back.rgba);
    EXPECT_LE(conformance::compare_rgba8(back.rgba, gouraud_back.rgba, 96, 96).max_abs, 1);
}

// Points and lines are lit like triangles (front material): per pixel along
// a line, constant on a point; the same as Gouraud where lighting is linear.
TEST(Phong, PointsAndLinesEqualGouraudWhereLinear) {
    const std::string triangles = R"("primitive": "triangles")";
    for (const std::string& prim :
         {std::string(R"("primitive": "line_loop")"), std::string(R"("primitive": "points")")})
        for (bool back : {false, true}) {
            const std::string size = prim.find("points") != std::string::npos ? R"("point_size": 5,)" : R"("line_width": 3,)";
            auto make = [&](const char* shade) {
                return scene::parse_scene(replaced(plane_scene(shade, back, false, size), triangles, prim), ".");
            };
            const TimedRender g = render_scene(make("smooth"), {}), p = render_scene(make("phong"), {});
            const auto d = conformance::compare_rgba8(g.rgba, p.rgba, 96, 96);
            EXPECT_LE(d.max_abs, 1) << prim << ": " << d.summary();
            EXPECT_GT(p.stats.pixels_shaded, 20u) << prim;
            ASSERT_EQ(p.stats.draw_kernels.size(), 1u);
            EXPECT_NE(p.stats.draw_kernels[0].find("raster=phong"), std::string::npos) << p.stats.draw_kernels[0];
        }
}

// A Phong draw changes nothing for the other draws of its frame: a smooth
// draw keeps its kernel, and its pixels are those it has alone.
TEST(Phong, OtherDrawsKeepTheirKernelsAndBytes) {
    ProceduralScene p;
    p.segments = 24;
    scene::Scene alone = scene::parse_scene(p.json(), ".");
    const TimedRender a = render_scene(alone, {});
    scene::Scene both = alone;
    both.objects.insert(both.objects.begin(), both.objects[0]);  // drawn first, then overdrawn with less
    both.objects[0].state.shade_model = ShadeModel::Phong;
    both.objects[0].state.model = glm::translate(glm::mat4(1.0f), glm::vec3(1.6f, 0, -2));  // behind, partly hidden
    const TimedRender b = render_scene(both, {});
    ASSERT_EQ(a.stats.draw_kernels.size(), 1u);
    ASSERT_EQ(b.stats.draw_kernels.size(), 2u);
    EXPECT_EQ(b.stats.draw_kernels[1], a.stats.draw_kernels[0]);
    EXPECT_NE(a.stats.draw_kernels[0].find("raster=smooth/depth_less_write/blend_none"), std::string::npos)
        << a.stats.draw_kernels[0];
    EXPECT_NE(b.stats.draw_kernels[0].find("raster=phong"), std::string::npos) << b.stats.draw_kernels[0];
    // Wherever the smooth sphere drew alone (alpha 255), it is on top in both.
    std::size_t same = 0, covered = 0;
    for (std::size_t i = 0; i < a.rgba.size(); i += 4)
        if (a.rgba[i + 3] != 0) {
            ++covered;
            same += a.rgba[i] == b.rgba[i] && a.rgba[i + 1] == b.rgba[i + 1] && a.rgba[i + 2] == b.rgba[i + 2];
        }
    EXPECT_GT(covered, 5000u);
    EXPECT_EQ(same, covered);
    EXPECT_NE(a.rgba, b.rgba);  // the Phong sphere shows around it
}

// Without lighting there is nothing to light per pixel: a Phong draw is a
// smooth one, with the smooth kernel and its bytes.
TEST(Phong, WithoutLightingIsSmooth) {
    std::string unlit = replaced(plane_scene("phong", false, false), R"("color_material": true)", R"("lighting": false)");
    const TimedRender p = render_scene(scene::parse_scene(unlit, "."), {});
    const TimedRender s = render_scene(scene::parse_scene(replaced(unlit, R"("phong")", R"("smooth")"), "."), {});
    EXPECT_EQ(p.rgba, s.rgba);
    ASSERT_EQ(p.stats.draw_kernels.size(), 1u);
    EXPECT_EQ(p.stats.draw_kernels, s.stats.draw_kernels);
    EXPECT_NE(p.stats.draw_kernels[0].find("vertex=unlit raster=smooth/depth_less_write/blend_none"),
              std::string::npos)
        << p.stats.draw_kernels[0];
}

// The interpolated normal is renormalized per pixel only under "normalize"
// (as the vertex stage renormalizes only then): two unit normals tilted
// +-acos(0.8) from z meet halfway as (0, 0, 0.8). Under "none" the center of
// the quad gets 0.8 of the diffuse light, under "normalize" all of it.
TEST(Phong, RenormalizesPerPixelOnlyUnderNormalize) {
    const std::string quad = R"({"format": "tessera-scene/1", "width": 64, "height": 64,
  "camera": {"ortho": {"left": -1, "right": 1, "bottom": -1, "top": 1, "near": 0.5, "far": 5},
             "look_at": {"eye": [0, 0, 2], "center": [0, 0, 0], "up": [0, 1, 0]}},
  "light_model": {"ambient": [0, 0, 0, 1]},
  "lights": [{"position": [0, 0, 1, 0], "diffuse": [1, 1, 1, 1], "specular": [0, 0, 0, 1]}],
  "objects": [{"mesh": {"inline": {"primitive": "triangles", "positions": [[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]],
                                   "normals": [[-0.6, 0, 0.8], [0.6, 0, 0.8], [0.6, 0, 0.8], [-0.6, 0, 0.8]],
                                   "indices": [0, 1, 2, 0, 2, 3]}},
               "normalize": "MODE", "shade_model": "phong",
               "material": {"ambient": [0, 0, 0, 1], "diffuse": [1, 1, 1, 1], "specular": [0, 0, 0, 1]}}]
})";
    const TimedRender none = render_scene(scene::parse_scene(replaced(quad, "MODE", "none"), "."), {});
    const TimedRender unit = render_scene(scene::parse_scene(replaced(quad, "MODE", "normalize"), "."), {});
    // Pixel column 31 has its center at x = -1/64: n = (-0.6/64, 0, 0.8).
    const std::size_t center = 4 * (32 * 64 + 31);
    EXPECT_NEAR(none.rgba[center], 0.8 * 255, 1);
    EXPECT_NEAR(unit.rgba[center], 255, 1);
    // At the edges the interpolated normal is the vertex's own, unit: 0.8 both.
    const std::size_t edge = 4 * (32 * 64 + 0);
    EXPECT_NEAR(none.rgba[edge], 0.8 * 255, 2);
    EXPECT_NEAR(unit.rgba[edge], 0.8 * 255, 2);
}

// Stiff inputs stay finite: zero normals (normalizing gives the zero
// vector: only emission and ambient remain, as with Gouraud) and a
// shininess of 1e4 (a pinpoint highlight, no NaN).
TEST(Phong, StiffNormalsAndShininessStayFinite) {
    const std::string zero_normals = R"({"format": "tessera-scene/1", "width": 64, "height": 64,
  "camera": {"perspective": {"fovy": 50, "near": 0.5, "far": 20}, "look_at": {"eye": [0, 0, 3], "center": [0, 0, 0], "up": [0, 1, 0]}},
  "lights": [{"position": [0, 0, 2, 1], "specular": [1, 1, 1, 1], "attenuation": [0, 0, 1]}],
  "objects": [{"mesh": {"inline": {"primitive": "triangles", "positions": [[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]],
                                   "normals": [[0, 0, 0], [0, 0, 0], [0, 0, 0], [0, 0, 0]],
                                   "indices": [0, 1, 2, 0, 2, 3]}},
               "normalize": "normalize", "shade_model": "SHADE",
               "material": {"emission": [0.1, 0.2, 0.3, 1], "ambient": [1, 1, 1, 1], "specular": [1, 1, 1, 1], "shininess": 128}}]
})";
    const TimedRender g = render_scene(scene::parse_scene(replaced(zero_normals, "SHADE", "smooth"), "."), {});
    const TimedRender p = render_scene(scene::parse_scene(replaced(zero_normals, "SHADE", "phong"), "."), {});
    EXPECT_EQ(g.rgba, p.rgba);
    // emission + ambient of the material times the global ambient (0.2): 0.3, 0.4, 0.5.
    const std::size_t center = 4 * (32 * 64 + 32);
    EXPECT_NEAR(p.rgba[center + 0], 0.3 * 255, 1);
    EXPECT_NEAR(p.rgba[center + 1], 0.4 * 255, 1);
    EXPECT_NEAR(p.rgba[center + 2], 0.5 * 255, 1);

    const std::string shiny = replaced(replaced(zero_normals, "SHADE", "phong"), R"("shininess": 128)",
                                       R"("shininess": 10000)");
    const std::string unit = replaced(shiny, R"([[0, 0, 0], [0, 0, 0], [0, 0, 0], [0, 0, 0]])",
                                      R"([[0, 0, 1], [0, 0, 1], [0, 0, 1], [0, 0, 1]])");
    // The light is 2 in front of the plane's center: n.h = 1 there only, and
    // pow(n.h, 1e4) falls to 0 within a few pixels: a pinpoint highlight
    // over emission + ambient + diffuse, the same within 1/255 at every level.
    std::vector<std::uint8_t> first;
    for (SimdLevel level : supported_levels()) {
        DeviceOptions o;
        o.simd = level;
        const TimedRender s = render_scene(scene::parse_scene(unit, "."), o);
        const std::size_t corner = 4 * (12 * 64 + 12), near_center = 4 * (32 * 64 + 40);
        EXPECT_GT(int(s.rgba[center]), int(s.rgba[near_center]) + 20) << to_string(level);
        EXPECT_GT(int(s.rgba[near_center]), int(s.rgba[corner])) << to_string(level);
        if (first.empty()) first = s.rgba;
        EXPECT_LE(conformance::compare_rgba8(s.rgba, first, 64, 64).max_abs, 1) << to_string(level);
    }
}

}  // namespace
}  // namespace tessera::reference
