// Measured behaviour of Mesa's llvmpipe (through the oracle), the facts
// pipeline.md relies on: float -> unorm8 rounding, the fill rule on shared
// edges, 8-bit subpixel snapping, perspective-correct color interpolation.
// Each test prints what it measured; each asserts what pipeline.md says.
#include "osmesa_oracle.h"
#include "scene_builders.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace tessera::conformance {
namespace {

// Candidate float -> unorm8 conversions.
int round_even(float v) { return int(std::nearbyint(v * 255.0f)); }  // default FP rounding: ties to even
int round_half_up(float v) { return int(std::floor(v * 255.0f + 0.5f)); }
int truncate(float v) { return int(v * 255.0f); }
int magic_bias(float v) {  // Mesa's util float_to_ubyte: v*(255/256) + 2^15, low mantissa bits
    float t = v * (255.0f / 256.0f) + 32768.0f;
    std::uint32_t bits;
    std::memcpy(&bits, &t, sizeof bits);
    return int(bits & 0xffu);
}

TEST(LlvmpipeFacts, FloatToUnorm8RoundsToNearestEven) {
    // 64x64 one-pixel flat quads, each of one value: ties (i+0.5)/255, their
    // float neighbours, 0.3 and a uniform ramp.
    std::vector<float> values{0.3f};
    for (int i = 0; i < 255; ++i) {
        const float t = (float(i) + 0.5f) / 255.0f;
        values.insert(values.end(), {t, std::nextafter(t, 0.0f), std::nextafter(t, 1.0f)});
    }
    while (values.size() < 4096) values.push_back(float(values.size() - 766) / float(4096 - 766));
    scene::Scene s = pixel_scene(64, 64);
    std::vector<glm::vec4> pos, col;
    for (int k = 0; k < 4096; ++k) {
        const float x = float(k % 64), y = float(k / 64), v = values[std::size_t(k)];
        add_rect(pos, col, x, y, x + 1, y + 1, {v, v, v, 1});
    }
    s.objects.push_back(unlit_triangles(s, pos, col));
    const std::vector<std::uint8_t> img = render_with_osmesa(s);

    int miss_even = 0, miss_up = 0, miss_trunc = 0, miss_magic = 0;
    for (int k = 0; k < 4096; ++k) {
        const int got = pixel_at(img, 64, 64, k % 64, k / 64).r;
        const float v = values[std::size_t(k)];
        miss_even += got != round_even(v);
        miss_up += got != round_half_up(v);
        miss_trunc += got != truncate(v);
        miss_magic += got != magic_bias(v);
    }
    std::printf("float->unorm8 mismatches of 4096: nearest-even(v*255) %d, floor(v*255+0.5) %d, "
                "trunc %d, v*255/256+2^15 %d; 0.3 -> %d\n",
                miss_even, miss_up, miss_trunc, miss_magic, pixel_at(img, 64, 64, 0, 0).r);
    EXPECT_EQ(pixel_at(img, 64, 64, 0, 0).r, 76);
    EXPECT_EQ(miss_even, 0);
}

TEST(LlvmpipeFacts, FillRuleCoversLeftAndBottomEdges) {
    // The square [2.5, 12.5]^2, split along its diagonal, drawn additively
    // at 64/255 per hit: every edge passes through pixel centers.
    scene::Scene s = pixel_scene(16, 16);
    std::vector<glm::vec4> pos, col;
    add_rect(pos, col, 2.5f, 2.5f, 12.5f, 12.5f, {0.25f, 0.25f, 0.25f, 1});
    scene::Object o = unlit_triangles(s, pos, col);
    o.state.blend = BlendMode::Add;
    s.objects.push_back(o);
    const std::vector<std::uint8_t> img = render_with_osmesa(s);
    int twice = 0, wrong = 0;
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            const int hits = (pixel_at(img, 16, 16, x, y).r + 32) / 64;
            const bool inside = x >= 2 && x <= 11 && y >= 2 && y <= 11;  // left/bottom in, right/top out
            twice += hits > 1;
            wrong += hits != (inside ? 1 : 0);
        }
    std::printf("fill rule: column 2 (left edge) %s, column 12 (right edge) %s, row 2 (bottom edge) %s, "
                "row 12 (top edge) %s; %d pixels hit twice\n",
                pixel_at(img, 16, 16, 2, 6).r ? "in" : "out", pixel_at(img, 16, 16, 12, 6).r ? "in" : "out",
                pixel_at(img, 16, 16, 6, 2).r ? "in" : "out", pixel_at(img, 16, 16, 6, 12).r ? "in" : "out",
                twice);
    EXPECT_EQ(wrong, 0);
}

TEST(LlvmpipeFacts, VerticesSnapToNearestEighthBitSubpixel) {
    // Row k holds a rectangle whose right edge is at x = 10.5 + k/4096. Pixel
    // (10, k) is covered iff the snapped edge lies right of its center.
    scene::Scene s = pixel_scene(16, 48);
    std::vector<glm::vec4> pos, col;
    for (int k = 0; k < 48; ++k)
        add_rect(pos, col, 4.0f, float(k), 10.5f + float(k) / 4096.0f, float(k + 1), {1, 1, 1, 1});
    s.objects.push_back(unlit_triangles(s, pos, col));
    const std::vector<std::uint8_t> img = render_with_osmesa(s);
    int first = -1;
    for (int k = 0; k < 48 && first < 0; ++k)
        if (pixel_at(img, 16, 48, 10, k).r) first = k;
    for (int k = first; k >= 0 && k < 48; ++k) EXPECT_TRUE(pixel_at(img, 16, 48, 10, k).r) << k;
    std::printf("snapping: an edge 10.5 + k/4096 first covers the center 10.5 at k = %d "
                "(8 bits, round to nearest even: 9; 8 bits truncating: 16; 4 bits: > 128)\n",
                first);
    EXPECT_EQ(first, 9);
}

TEST(LlvmpipeFacts, ColorsArePerspectiveCorrect) {
    // A full-window quad in clip space with w = 1 on the left, w = 4 on the
    // right; red from 0 (left) to 1 (right).
    scene::Scene s;
    s.width = 64;
    s.height = 4;
    const glm::vec4 a{-1, -1, 0, 1}, b{4, -4, 0, 4}, c{4, 4, 0, 4}, d{-1, 1, 0, 1};
    const glm::vec4 k0{0, 0, 0, 1}, k1{1, 0, 0, 1};
    s.objects.push_back(unlit_triangles(s, {a, b, c, a, c, d}, {k0, k1, k1, k0, k1, k0}, true));
    const std::vector<std::uint8_t> img = render_with_osmesa(s);
    double max_persp = 0, max_affine = 0;
    for (int x = 0; x < 64; ++x) {
        const double t = (x + 0.5) / 64.0;
        const double persp = (t / 4) / ((1 - t) + t / 4) * 255.0, affine = t * 255.0;
        const int got = pixel_at(img, 64, 4, x, 1).r;
        max_persp = std::max(max_persp, std::abs(got - persp));
        max_affine = std::max(max_affine, std::abs(got - affine));
    }
    std::printf("interpolation: max |error| vs perspective-correct %.2f/255, vs screen-linear %.2f/255\n",
                max_persp, max_affine);
    EXPECT_LE(max_persp, 1.0);
    EXPECT_GT(max_affine, 50.0);
}


TEST(LlvmpipeFacts, UnlitVertexColorsAreClampedBeforeInterpolation) {
    // A smooth rectangle from red = 3 (left) to red = -1 (right): clamping
    // per vertex gives the ramp 1 -> 0 (0.5 in the middle); interpolating
    // first would give 1 over the left half.
    scene::Scene s = pixel_scene(64, 4);
    std::vector<glm::vec4> pos, col;
    add_rect(pos, col, 0, 0, 64, 4, {0, 0, 0, 1});
    for (std::size_t i = 0; i < pos.size(); ++i)
        col[i] = pos[i].x == 0 ? glm::vec4(3, 0, 0, 1) : glm::vec4(-1, 0, 0, 1);
    s.objects.push_back(unlit_triangles(s, pos, col, true));
    const std::vector<std::uint8_t> img = render_with_osmesa(s);
    const int mid = pixel_at(img, 64, 4, 31, 2).r;
    std::printf("clamping: red at x = 31.5 of a 3 -> -1 ramp is %d (clamp then interpolate: %d)\n", mid,
                round_even(1.0f - 31.5f / 64.0f));
    EXPECT_NEAR(mid, round_even(1.0f - 31.5f / 64.0f), 1);
}

TEST(LlvmpipeFacts, ColorMaterialTakesTheUnclampedColor) {
    // GL 1.x does not clamp the current color: with color_material, a color
    // of 2 lit by a diffuse light of 0.3 gives 0.6, not 0.3 (the clamp is
    // applied to the lit result). pipeline.md only says colors are clamped
    // before interpolation; tessera agrees with Mesa here, and the scene
    // lit_color_material_vertex_colors uses a color of (1.4, 0.5, -0.2).
    Light l;
    l.diffuse = {0.3f, 0.3f, 0.3f, 1};
    scene::Scene s = lit_window_scene(8, 8, l, glm::vec4(2, 2, 2, 1));
    s.objects[0].state.color_material = true;
    const int got = pixel_at(render_with_osmesa(s), 8, 8, 4, 4).r;
    std::printf("color material: color 2 x diffuse light 0.3 -> %d (unclamped 153, clamped 76)\n", got);
    EXPECT_EQ(got, 153);
}

}  // namespace
}  // namespace tessera::conformance
