// Clipping never changes a pixel inside the viewport (pipeline.md 5): the
// four-quarters property, and a triangle reaching 1e6 pixels off screen.
#include "raster_harness.h"

#include <gtest/gtest.h>

#include <random>

namespace tessera::test {
namespace {

// Dyadic window coordinates, w in {1, 2, 4} and power-of-two viewports make
// every step of the viewport transform exact, both for the whole image and
// for its quarters, so any difference would come from clipping or setup.
struct DyadicScene {
    struct V {
        float xw, yw, zw, w;
        glm::vec4 color;
    };
    std::vector<V> verts;
};

DyadicScene make_scene(int size, int triangles) {
    std::mt19937 rng(99);
    std::uniform_int_distribution<int> coord(-4 * 300, 4 * (size + 300));  // quarter pixels
    std::uniform_int_distribution<int> far_coord(-4 * 5000, 4 * 5000);
    std::uniform_int_distribution<int> depth(0, 64), wexp(0, 2), col(0, 8);
    DyadicScene s;
    for (int t = 0; t < triangles; ++t)
        for (int k = 0; k < 3; ++k) {
            const bool far = t % 7 == 0;
            const float xw = float(far ? far_coord(rng) : coord(rng)) / 4, yw = float(far ? far_coord(rng) : coord(rng)) / 4;
            const glm::vec4 c{col(rng) / 8.0f, col(rng) / 8.0f, col(rng) / 8.0f, 0.5f + col(rng) / 16.0f};
            s.verts.push_back({xw, yw, float(depth(rng)) / 64, float(1 << wexp(rng)), c});
        }
    return s;
}

// Renders the part of the whole image's window [ox, ox + w) x [oy, oy + h)
// with a projection that maps it to the full viewport (x' = 2x + s w).
void render_part(const DyadicScene& s, int whole, int part, int ox, int oy, Framebuffer& fb, BlendMode blend) {
    VertexSoup soup;
    const float scale = float(whole / part);
    for (const DyadicScene::V& v : s.verts) {
        const float x = (v.xw / (whole * 0.5f) - 1) * v.w, y = (v.yw / (whole * 0.5f) - 1) * v.w;
        const float sx = scale - 1 - 2.0f * float(ox) / float(part), sy = scale - 1 - 2.0f * float(oy) / float(part);
        soup.add({scale * x + sx * v.w, scale * y + sy * v.w, (2 * v.zw - 1) * v.w, v.w}, v.color);
    }
    std::vector<TestDraw> draws = single_draw(soup);
    draws[0].setup.blend = blend;
    draws[0].setup.depth_func = CompareFunc::LEqual;
    RenderOptions o;
    o.tile_size = 16;
    render(fb, draws, o);
}

TEST(GuardBand, FourQuartersGiveTheWholeImage) {
    constexpr int kSize = 128, kHalf = 64;
    const DyadicScene scene = make_scene(kSize, 300);
    for (BlendMode blend : {BlendMode::None, BlendMode::Alpha}) {
        Framebuffer whole(kSize, kSize);
        render_part(scene, kSize, kSize, 0, 0, whole, blend);
        int drawn = 0;
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) drawn += pixel(whole, x, y).a != 0;
        EXPECT_GT(drawn, kSize * kSize * 9 / 10);
        for (int q = 0; q < 4; ++q) {
            const int ox = (q & 1) * kHalf, oy = (q >> 1) * kHalf;
            Framebuffer part(kHalf, kHalf);
            render_part(scene, kSize, kHalf, ox, oy, part, blend);
            int diff = 0;
            for (int y = 0; y < kHalf; ++y)
                for (int x = 0; x < kHalf; ++x) {
                    diff += !(pixel(part, x, y) == pixel(whole, ox + x, oy + y));
                    diff += part.depth()[y * kHalf + x] != whole.depth()[(oy + y) * kSize + ox + x];
                }
            EXPECT_EQ(diff, 0) << "quarter " << q;
        }
    }
}

// Snapped coordinates (1/256 pixel, centers at multiples of 256) to window.
float window(std::int64_t snapped) { return float(snapped) / 256.0f + 0.5f; }

void draw_polygon(VertexSoup& soup, const std::vector<std::array<std::int64_t, 2>>& poly, int size) {
    for (std::size_t i = 1; i + 1 < poly.size(); ++i)
        for (std::size_t k : {std::size_t(0), i, i + 1})
            soup.add_window(window(poly[k][0]), window(poly[k][1]), 0.5f, 1, size, size, {1, 1, 0, 1});
}

TEST(GuardBand, TriangleAMillionPixelsOffScreenNeedsNoClip) {
    constexpr int kSize = 256;
    // V0 is 1e6 pixels left of the screen; edge V0-V1 has slope 1/4 and V1-V2
    // is vertical, so the pre-clipped polygon (clipped to x_w >= 0 and
    // y_w >= 0, lines through no pixel center) has its new vertices exactly
    // on the original edges.
    const std::array<std::int64_t, 2> v0{-256000000, -63980800}, v1{25600, 25600}, v2{25600, -63980800};
    const std::array<std::int64_t, 2> p1{-128, 19168}, p3{25600, -128}, p4{-128, -128};
    ASSERT_EQ((v1[1] - v0[1]) * 4, v1[0] - v0[0]);
    ASSERT_EQ((p1[1] - v0[1]) * 4, p1[0] - v0[0]);
    for (SimdLevel level : supported_levels()) {
        Framebuffer a(kSize, kSize), b(kSize, kSize);
        VertexSoup sa, sb;
        draw_polygon(sa, {v0, v2, v1}, kSize);
        draw_polygon(sb, {p4, p3, v1, p1}, kSize);
        std::vector<TestDraw> da(1), db(1);
        da[0].verts = &sa;
        db[0].verts = &sb;
        da[0].setup.shade_model = db[0].setup.shade_model = ShadeModel::Flat;
        RenderOptions o;
        o.level = level;
        const FrameStats st = render(a, da, o);
        render(b, db, o);
        EXPECT_EQ(st.triangles_clipped, 0u) << "within the guard band: no x/y clip";
        EXPECT_EQ(st.triangles_drawn, 1u);
        EXPECT_GT(st.pixels_shaded, 1000u);
        EXPECT_EQ(bytes(a), bytes(b));
    }
}

TEST(GuardBand, BeyondTheGuardBandIsClippedAndStillDrawn) {
    constexpr int kSize = 64;
    // A vertex 1e9 pixels away (beyond the guard band): clipped in clip
    // space, the on-screen part must still match the exact reference.
    VertexSoup soup;
    soup.add({-2e7f, -0.5f, 0, 1}, {1, 1, 1, 1});
    soup.add({0.9f, -0.9f, 0, 1}, {1, 1, 1, 1});
    soup.add({0.9f, 0.9f, 0, 1}, {1, 1, 1, 1});
    std::vector<TestDraw> d = single_draw(soup);
    Framebuffer fb(kSize, kSize);
    const FrameStats st = render(fb, d);
    EXPECT_EQ(st.triangles_clipped, 1u);
    EXPECT_EQ(st.triangles_rejected, 0u);
    const Snapped a = snap_window({-2e7f, -0.5f, 0, 1}, kSize, kSize);
    const Snapped b = snap_window({0.9f, -0.9f, 0, 1}, kSize, kSize), c = snap_window({0.9f, 0.9f, 0, 1}, kSize, kSize);
    int diff = 0, covered = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const bool want = reference_covers(a, b, c, x, y);
            covered += want;
            diff += want != (pixel(fb, x, y).r == 255);
        }
    EXPECT_GT(covered, 1000);
    EXPECT_LE(diff, 4) << "only rounding of the clipped vertex may move an edge pixel";
}

}  // namespace
}  // namespace tessera::test
