// Per-pixel operations (pipeline.md 6): depth functions and mask, blending,
// flat vs smooth shading, perspective-correct interpolation, unorm8 rounding.
#include "raster_harness.h"

#include <gtest/gtest.h>

namespace tessera::test {
namespace {

constexpr int kS = 24;

// A quad covering the viewport at window depth zw with one color.
void quad(VertexSoup& s, float zw, glm::vec4 c) {
    const float z = 2 * zw - 1;
    for (glm::vec2 p : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, -1), glm::vec2(1, 1),
                        glm::vec2(-1, 1)})
        s.add({p.x, p.y, z, 1}, c);
}

TEST(Pixel, DepthFunctionsAndWriteMask) {
    const struct {
        CompareFunc f;
        bool less, equal, greater;
    } funcs[] = {{CompareFunc::Never, false, false, false},  {CompareFunc::Less, true, false, false},
                 {CompareFunc::Equal, false, true, false},   {CompareFunc::LEqual, true, true, false},
                 {CompareFunc::Greater, false, false, true}, {CompareFunc::NotEqual, true, false, true},
                 {CompareFunc::GEqual, false, true, true},   {CompareFunc::Always, true, true, true}};
    for (SimdLevel level : supported_levels())
        for (const auto& f : funcs)
            for (float z : {0.25f, 0.5f, 0.75f})
                for (bool write : {true, false}) {
                    VertexSoup first, second;
                    quad(first, 0.5f, {1, 0, 0, 1});
                    quad(second, z, {0, 1, 0, 1});
                    std::vector<TestDraw> d(2);
                    d[0].verts = &first;
                    d[1].verts = &second;
                    d[1].setup.depth_func = f.f;
                    d[1].setup.depth_write = write;
                    Framebuffer fb(kS, kS);
                    RenderOptions o;
                    o.level = level;
                    const FrameStats st = render(fb, d, o);
                    const bool pass = z < 0.5f ? f.less : (z == 0.5f ? f.equal : f.greater);
                    EXPECT_EQ(pixel(fb, 3, 7), pass ? (Rgba{0, 255, 0, 255}) : (Rgba{255, 0, 0, 255}));
                    EXPECT_EQ(fb.depth()[7 * kS + 3], pass && write ? z : 0.5f);
                    EXPECT_EQ(st.pixels_shaded, std::uint64_t(kS * kS * (pass ? 2 : 1)));
                }
}

TEST(Pixel, DepthTestOffNeitherReadsNorWrites) {
    VertexSoup first, second;
    quad(first, 0.25f, {1, 0, 0, 1});
    quad(second, 0.75f, {0, 0, 1, 1});
    std::vector<TestDraw> d(2);
    d[0].verts = &first;
    d[1].verts = &second;
    d[1].setup.depth_test = false;
    Framebuffer fb(kS, kS);
    render(fb, d);
    EXPECT_EQ(pixel(fb, 5, 5), (Rgba{0, 0, 255, 255}));
    EXPECT_EQ(fb.depth()[5 * kS + 5], 0.25f);
}

std::uint8_t unorm8(float v) { return std::uint8_t(std::nearbyint(std::min(std::max(v, 0.0f), 1.0f) * 255.0f)); }

// llvmpipe's alpha blend on 8-bit values, written out independently: x*y/255
// rounded as (t + t/256 + 128) / 256 (integer division) per product.
int llvmpipe_mul8(int x, int y) {
    const int t = x * y;
    return (t + t / 256 + 128) / 256;
}
std::uint8_t llvmpipe_alpha_blend(std::uint8_t s, std::uint8_t a, std::uint8_t d) {
    return std::uint8_t(std::min(255, llvmpipe_mul8(s, a) + llvmpipe_mul8(d, 255 - a)));
}

TEST(Pixel, BlendModes) {
    const glm::vec4 src{0.3f, 0.61f, 0.9f, 0.35f};
    const std::uint8_t dst[4] = {200, 100, 17, 255};
    for (SimdLevel level : supported_levels())
        for (BlendMode mode : {BlendMode::None, BlendMode::Alpha, BlendMode::Add}) {
            VertexSoup s;
            quad(s, 0.5f, src);
            std::vector<TestDraw> d = single_draw(s);
            d[0].setup.blend = mode;
            d[0].setup.shade_model = ShadeModel::Flat;
            Framebuffer fb(kS, kS);
            RenderOptions o;
            o.level = level;
            o.clear.color[0] = dst[0], o.clear.color[1] = dst[1], o.clear.color[2] = dst[2], o.clear.color[3] = dst[3];
            render(fb, d, o);
            const Rgba p = pixel(fb, 11, 4);
            const std::uint8_t got[4] = {p.r, p.g, p.b, p.a};
            for (int k = 0; k < 4; ++k) {
                const float s_k = src[k];
                std::uint8_t want = unorm8(s_k);
                if (mode == BlendMode::Alpha) want = llvmpipe_alpha_blend(unorm8(s_k), unorm8(src[3]), dst[k]);
                if (mode == BlendMode::Add) want = std::uint8_t(std::min(255, unorm8(s_k) + dst[k]));
                EXPECT_EQ(got[k], want) << "mode " << int(mode) << " channel " << k;
            }
        }
    EXPECT_EQ(llvmpipe_alpha_blend(255, 255, 0), 255);
    EXPECT_EQ(llvmpipe_alpha_blend(0, 0, 255), 255);
    EXPECT_EQ(llvmpipe_alpha_blend(128, 128, 128), 128);
    EXPECT_EQ(unorm8(0.3f), 76);  // pipeline.md 6's example, through the engine below
    VertexSoup s;
    quad(s, 0.5f, {0.3f, 0.3f, 0.3f, 1});
    std::vector<TestDraw> d = single_draw(s);
    Framebuffer fb(kS, kS);
    render(fb, d);
    EXPECT_EQ(pixel(fb, 0, 0).r, 76);
}

TEST(Pixel, AlphaBlendIsLlvmpipesEightBitFormula) {
    const int values[] = {0, 1, 2, 37, 63, 64, 100, 127, 128, 129, 191, 200, 254, 255};
    for (SimdLevel level : supported_levels())
        for (int s8 : values)
            for (int a8 : values)
                for (int d8 : values) {
                    const int src[4] = {s8, 255 - s8, s8 / 2, a8};
                    const int dst[4] = {d8, 255 - d8, d8 / 3, 255 - d8 / 2};
                    VertexSoup s;
                    quad(s, 0.5f, {src[0] / 255.0f, src[1] / 255.0f, src[2] / 255.0f, src[3] / 255.0f});
                    std::vector<TestDraw> d = single_draw(s);
                    d[0].setup.blend = BlendMode::Alpha;
                    d[0].setup.shade_model = ShadeModel::Flat;
                    Framebuffer fb(9, 3);  // a partial 8-pixel group at the right edge too
                    RenderOptions o;
                    o.level = level;
                    for (int k = 0; k < 4; ++k) o.clear.color[k] = std::uint8_t(dst[k]);
                    render(fb, d, o);
                    for (int x : {0, 8}) {
                        const Rgba p = pixel(fb, x, 1);
                        const std::uint8_t got[4] = {p.r, p.g, p.b, p.a};
                        for (int k = 0; k < 4; ++k)
                            ASSERT_EQ(got[k], llvmpipe_alpha_blend(std::uint8_t(src[k]), std::uint8_t(a8),
                                                                   std::uint8_t(dst[k])))
                                << "s " << src[k] << " a " << a8 << " d " << dst[k] << " level " << int(level);
                    }
                }
}

TEST(Pixel, FlatShadingUsesTheProvokingVertex) {
    for (Primitive prim : {Primitive::Triangles, Primitive::TriangleStrip}) {
        VertexSoup s;
        // A strip of two triangles: (0,1,2) and, odd, (2,1,3): provoking 2 and 3.
        s.add({-1, -1, 0, 1}, {1, 0, 0, 1});
        s.add({1, -1, 0, 1}, {0, 1, 0, 1});
        s.add({-1, 1, 0, 1}, {0, 0, 1, 1});
        s.add({1, 1, 0, 1}, {1, 1, 0, 1});
        std::vector<TestDraw> d = single_draw(s, prim);
        d[0].setup.shade_model = ShadeModel::Flat;
        Framebuffer fb(kS, kS);
        render(fb, d);
        EXPECT_EQ(pixel(fb, 2, 2), (Rgba{0, 0, 255, 255}));
        if (prim == Primitive::TriangleStrip) {
            EXPECT_EQ(pixel(fb, kS - 3, kS - 3), (Rgba{255, 255, 0, 255}));
        }
    }
    // A clipped triangle keeps the ORIGINAL provoking vertex's color.
    VertexSoup c;
    c.add({-1, -1, 0, 1}, {1, 0, 0, 1});
    c.add({1, -1, 0, 1}, {0, 1, 0, 1});
    c.add({0, 1, -3, 1}, {0, 0, 1, 1});  // beyond the near plane: cut away
    std::vector<TestDraw> d = single_draw(c);
    d[0].setup.shade_model = ShadeModel::Flat;
    Framebuffer fb(kS, kS);
    const FrameStats st = render(fb, d);
    EXPECT_EQ(st.triangles_clipped, 1u);
    EXPECT_EQ(pixel(fb, kS / 2, 1), (Rgba{0, 0, 255, 255}));
}

TEST(Pixel, SmoothColorsArePerspectiveCorrect) {
    // Full-window quad, w = 1 on the left and 4 on the right, red 0 -> 1.
    constexpr int kW = 64;
    for (SimdLevel level : supported_levels()) {
        VertexSoup s;
        const glm::vec4 k0{0, 0, 0, 1}, k1{1, 0, 0, 1};
        s.add({-1, -1, 0, 1}, k0), s.add({4, -4, 0, 4}, k1), s.add({4, 4, 0, 4}, k1);
        s.add({-1, -1, 0, 1}, k0), s.add({4, 4, 0, 4}, k1), s.add({-1, 1, 0, 1}, k0);
        std::vector<TestDraw> d = single_draw(s);
        Framebuffer fb(kW, 4);
        RenderOptions o;
        o.level = level;
        render(fb, d, o);
        for (int x = 0; x < kW; ++x) {
            const double t = (x + 0.5) / kW;
            const double want = (t / 4) / ((1 - t) + t / 4) * 255.0;
            EXPECT_NEAR(pixel(fb, x, 1).r, want, 0.5 + 1e-3) << x;  // rounding only
        }
    }
}

TEST(Pixel, DepthIsLinearInWindowSpace) {
    VertexSoup s;
    // z_w from 0.2 (left) to 0.8 (right) with w varying: still linear in x_w.
    s.add({-1, -1, -0.6f, 1}, {1, 1, 1, 1}), s.add({2, -2, 1.2f, 2}, {1, 1, 1, 1}), s.add({2, 2, 1.2f, 2}, {1, 1, 1, 1});
    std::vector<TestDraw> d = single_draw(s);
    d[0].setup.depth_func = CompareFunc::Always;
    Framebuffer fb(kS, kS);
    render(fb, d);
    for (int x = 2; x < kS; ++x) {  // row 1 is covered from x = 2 on (the triangle is below y = x)
        const float want = 0.2f + 0.6f * (x + 0.5f) / kS;
        EXPECT_NEAR(fb.depth()[1 * kS + x], want, 1e-5f) << x;
    }
}

}  // namespace
}  // namespace tessera::test
