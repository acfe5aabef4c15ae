// GL ES 1.1's framebuffer stages against Mesa's llvmpipe (osmesa_oracle.h,
// whose replay sets glViewport, glDepthRange, glBlendFunc, glColorMask,
// glLogicOp, glStencil* and glPolygonOffset from DrawState): scenes built
// in code, drawn by both, at every SIMD level, under the conformance bar
// (at most 0.1% of pixels off by more than 1/255 in some RGB channel).
#include "image_compare.h"
#include "osmesa_oracle.h"
#include "scene_builders.h"

#include <tessera/scene/scene.h>
#include <tessera/tessera.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace tessera::conformance {
namespace {

constexpr double kMaxFractionOver1 = 0.001;

// A smooth unlit triangle soup in pixel coordinates: n triangles of varied
// size, colors and depths (deterministic).
scene::Object soup(const scene::Scene& s, int n, unsigned seed, float alpha_lo = 1.0f) {
    std::vector<glm::vec4> pos, col;
    unsigned state = seed;
    auto next = [&] {
        state = state * 1664525u + 1013904223u;
        return float(state >> 8) / float(1u << 24);
    };
    for (int i = 0; i < 3 * n; ++i) {
        pos.push_back({next() * float(s.width) * 1.2f - 0.1f * float(s.width),
                       next() * float(s.height) * 1.2f - 0.1f * float(s.height), next() * 1.8f - 0.9f, 1.0f});
        col.push_back({next(), next(), next(), alpha_lo + (1.0f - alpha_lo) * next()});
    }
    scene::Object o = unlit_triangles(s, pos, col, true);
    o.state.depth_test = true;
    return o;
}

// A background that fills the window with a smooth gradient (varied
// destination colors and alphas for blending).
scene::Object background(const scene::Scene& s) {
    std::vector<glm::vec4> pos, col;
    const float w = float(s.width), h = float(s.height);
    const glm::vec4 a{0.1f, 0.9f, 0.3f, 0.2f}, b{0.8f, 0.2f, 0.6f, 0.9f}, c{0.4f, 0.5f, 1.0f, 0.6f}, d{1, 1, 0, 0.4f};
    for (const auto& [p, q] : std::vector<std::pair<glm::vec4, glm::vec4>>{
             {{0, 0, 0.9f, 1}, a}, {{w, 0, 0.9f, 1}, b}, {{w, h, 0.9f, 1}, c},
             {{0, 0, 0.9f, 1}, a}, {{w, h, 0.9f, 1}, c}, {{0, h, 0.9f, 1}, d}}) {
        pos.push_back(p);
        col.push_back(q);
    }
    return unlit_triangles(s, pos, col, true);
}

// The first pixels that differ by more than 1/255 (window coordinates).
void print_differing_pixels(const std::vector<std::uint8_t>& ours, const std::vector<std::uint8_t>& ref, int w, int h) {
    int shown = 0;
    for (int y = 0; y < h && shown < 12; ++y)
        for (int x = 0; x < w && shown < 12; ++x) {
            const glm::ivec4 a = pixel_at(ours, w, h, x, y), b = pixel_at(ref, w, h, x, y);
            const glm::ivec4 diff = glm::abs(a - b);
            if (std::max({diff.r, diff.g, diff.b}) <= 1) continue;
            std::printf("  pixel %d,%d: tessera %d %d %d %d, llvmpipe %d %d %d %d\n", x, y, a.r, a.g, a.b, a.a, b.r, b.g,
                        b.b, b.a);
            ++shown;
        }
}

void expect_matches_llvmpipe(const scene::Scene& scene, const std::string& name) {
    const std::vector<std::uint8_t> ref = render_with_osmesa(scene);
    bool has_stencil = false;
    for (const scene::Object& o : scene.objects) has_stencil = has_stencil || o.state.stencil.enabled;
    for (SimdLevel level : {SimdLevel::Scalar, SimdLevel::SSE4, SimdLevel::AVX2}) {
        if (int(level) > int(detect_simd_level())) continue;
        Device device(DeviceOptions{.simd = level});
        const Frame frame = scene.make_frame();
        Framebuffer fb(scene.width, scene.height, true, PixelFormat::RGBA8, has_stencil);
        device.submit(frame, fb).wait();
        const std::vector<std::uint8_t> ours = fb.read_rgba8_top_down();
        const ImageDiff d = compare_rgba8(ours, ref, scene.width, scene.height);
        std::printf("%s (%s): %s\n", name.c_str(), to_string(level), d.summary().c_str());
        EXPECT_LE(d.fraction_over_1(), kMaxFractionOver1) << name << " " << to_string(level) << ": " << d.summary();
        if (d.over_1 > 0 && level == SimdLevel::Scalar) print_differing_pixels(ours, ref, scene.width, scene.height);
    }
    // The scene must draw something beyond the clear color.
    std::size_t lit = 0;
    for (std::size_t i = 0; i < ref.size(); i += 4) lit += (ref[i] | ref[i + 1] | ref[i + 2]) != 0;
    EXPECT_GT(double(lit) / double(ref.size() / 4), 0.05) << name << ": the reference is mostly clear";
}

TEST(FramebufferOpsConformance, ViewportsAndDepthRanges) {
    scene::Scene s = pixel_scene(96, 72);
    // The pixel projection maps the window to each object's viewport.
    const Viewport viewports[] = {{0, 0, 48, 36, 0.0f, 1.0f},     {40, 30, 70, 50, 0.2f, 0.7f},
                                  {-30, -20, 80, 60, 1.0f, 0.0f}, {10, 50, 30, 10, 0.5f, 0.5f},
                                  {60, -5, 40, 40, 0.0f, 0.3f}};
    unsigned seed = 1;
    for (const Viewport& v : viewports) {
        scene::Object o = soup(s, 12, seed++);
        o.state.viewport = v;
        s.objects.push_back(o);
    }
    // Points and lines through a viewport too.
    scene::Object pts = soup(s, 20, 99);
    pts.mesh.primitive = scene::PrimitiveKind::Points;
    pts.state.point_size = 3.0f;
    pts.state.viewport = {20, 10, 60, 50, 0.0f, 1.0f};
    s.objects.push_back(pts);
    scene::Object lines = soup(s, 10, 77);
    lines.mesh.primitive = scene::PrimitiveKind::Lines;
    lines.state.viewport = {-10, 5, 90, 60, 0.1f, 0.9f};
    s.objects.push_back(lines);
    expect_matches_llvmpipe(s, "viewports_depth_ranges");
}

constexpr BlendFactor kFactors[] = {BlendFactor::Zero,        BlendFactor::One,
                                    BlendFactor::SrcColor,    BlendFactor::OneMinusSrcColor,
                                    BlendFactor::DstColor,    BlendFactor::OneMinusDstColor,
                                    BlendFactor::SrcAlpha,    BlendFactor::OneMinusSrcAlpha,
                                    BlendFactor::DstAlpha,    BlendFactor::OneMinusDstAlpha,
                                    BlendFactor::SrcAlphaSaturate};

TEST(FramebufferOpsConformance, EveryPairOfBlendFactors) {
    // An 11 x 11 grid of 10 x 10 cells, cell (i, j) blending with factors
    // (kFactors[i], kFactors[j]). Flat colors only, so the blend arithmetic
    // alone is compared (an interpolated color one step off would count
    // twice where a factor is the color itself): per cell, two source colors
    // (left and right half) over two destinations (lower and upper half).
    scene::Scene s = pixel_scene(110, 110);
    const glm::vec4 dst[2] = {{0.2f, 0.7f, 1.0f, 0.3f}, {0.95f, 0.4f, 0.05f, 0.85f}};
    const glm::vec4 src[2] = {{0.9f, 0.35f, 0.1f, 0.6f}, {0.15f, 0.8f, 0.55f, 0.2f}};
    for (int j = 0; j < 11; ++j)
        for (int half = 0; half < 2; ++half) {
            std::vector<glm::vec4> pos, col;
            add_rect(pos, col, 0, float(10 * j + 5 * half), 110, float(10 * j + 5 * half + 5), dst[half]);
            s.objects.push_back(unlit_triangles(s, pos, col));
        }
    for (int i = 0; i < 11; ++i)
        for (int j = 0; j < 11; ++j) {
            std::vector<glm::vec4> pos, col;
            const float x0 = float(10 * i), y0 = float(10 * j);
            add_rect(pos, col, x0, y0, x0 + 5, y0 + 10, src[0]);
            add_rect(pos, col, x0 + 5, y0, x0 + 10, y0 + 10, src[1]);
            scene::Object o = unlit_triangles(s, pos, col);
            o.state.blend = BlendMode::Factors;
            o.state.blend_src = kFactors[i];
            o.state.blend_dst = kFactors[j];
            s.objects.push_back(o);
        }
    expect_matches_llvmpipe(s, "blend_factors");
}

TEST(FramebufferOpsConformance, ColorMasksAndLogicOps) {
    // 16 columns, one logic op each, over the gradient; every other row
    // band masks a different channel set.
    scene::Scene s = pixel_scene(128, 64);
    s.objects.push_back(background(s));
    for (int op = 0; op < 16; ++op)
        for (int band = 0; band < 4; ++band) {
            std::vector<glm::vec4> pos, col;
            add_rect(pos, col, float(8 * op), float(16 * band), float(8 * op + 8), float(16 * band + 16),
                     {0.7f, 0.35f, 0.9f, 0.6f});
            col[1] = col[4] = {0.2f, 1.0f, 0.1f, 0.3f};
            scene::Object o = unlit_triangles(s, pos, col, true);
            o.state.logic_op_enabled = band != 3;
            o.state.logic_op = LogicOp(op);
            o.state.blend = BlendMode::Alpha;  // ignored under the logic op (bands 0..2)
            const int m = (op + 5 * band) % 16;
            o.state.color_mask = {(m & 1) != 0, (m & 2) != 0, (m & 4) != 0, band == 0 || (m & 8) != 0};
            s.objects.push_back(o);
        }
    expect_matches_llvmpipe(s, "color_masks_logic_ops");
}

TEST(FramebufferOpsConformance, StencilFuncsAndOps) {
    // Layers of overlapping soups that count (Incr / Decr / Invert ...) into
    // the stencil, then full-window quads that show each func against it.
    scene::Scene s = pixel_scene(80, 64);
    const StencilOp ops[] = {StencilOp::Incr, StencilOp::Incr, StencilOp::Invert, StencilOp::Decr,
                             StencilOp::Replace, StencilOp::Incr};
    unsigned seed = 11;
    for (StencilOp op : ops) {
        scene::Object o = soup(s, 10, seed++);
        o.state.stencil = Stencil{true, CompareFunc::Always, 3, 0xFF, std::uint8_t(op == StencilOp::Invert ? 0x0F : 0xFF),
                                  StencilOp::Keep, StencilOp::Decr, op};
        o.state.color_mask = {seed % 2 == 0, true, false, true};
        s.objects.push_back(o);
    }
    const CompareFunc funcs[] = {CompareFunc::Less, CompareFunc::Equal, CompareFunc::Greater, CompareFunc::NotEqual};
    for (int k = 0; k < 4; ++k) {
        std::vector<glm::vec4> pos, col;
        add_rect(pos, col, float(20 * k), 0, float(20 * k + 20), 64, {0.25f * float(k + 1), 0.5f, 1.0f - 0.2f * float(k), 1});
        scene::Object o = unlit_triangles(s, pos, col);
        o.state.depth_test = false;
        o.state.stencil = Stencil{true, funcs[k], 1 + k, std::uint8_t(k == 3 ? 0x0E : 0xFF), 0xFF, StencilOp::Zero,
                                  StencilOp::Keep, StencilOp::Incr};
        s.objects.push_back(o);
    }
    // A last pass that shows the stencil values left by the tests above.
    for (int v = 0; v < 4; ++v) {
        std::vector<glm::vec4> pos, col;
        add_rect(pos, col, 0, 0, 80, 64, {0.0f, 0.0f, 0.0f, 1});
        col.assign(col.size(), glm::vec4(float(v) / 3.0f, 1.0f - float(v) / 3.0f, 0.5f, 1));
        scene::Object o = unlit_triangles(s, pos, col);
        o.state.depth_test = false;
        o.state.blend = BlendMode::Add;
        o.state.stencil = Stencil{true, CompareFunc::Equal, v, 0xFF, 0x00, StencilOp::Keep, StencilOp::Keep, StencilOp::Keep};
        s.objects.push_back(o);
    }
    expect_matches_llvmpipe(s, "stencil");
}

TEST(FramebufferOpsConformance, PolygonOffsetDecals) {
    // Sloped, perspective-free triangles redrawn with an offset toward the
    // viewer and depth func Less: without the offset they would z-fight.
    scene::Scene s = pixel_scene(96, 64);
    for (int i = 0; i < 3; ++i) {
        scene::Object base = soup(s, 8, 200 + unsigned(i));
        // Window depths in [0.55, 0.95]: one unit (r = 2^-24) is a float step there.
        for (glm::vec4& p : base.mesh.positions) p.z = -0.1f - 0.8f * (p.z + 0.9f) / 1.8f;
        s.objects.push_back(base);
        scene::Object decal = base;
        for (glm::vec4& c : decal.mesh.colors) c = glm::vec4(1.0f) - c;
        decal.state.polygon_offset = PolygonOffset{true, i == 0 ? -1.0f : 0.0f, i == 2 ? 0.0f : -4.0f};
        if (i == 2) decal.state.polygon_offset.factor = -2.0f;
        s.objects.push_back(decal);
    }
    expect_matches_llvmpipe(s, "polygon_offset");
}

}  // namespace
}  // namespace tessera::conformance
