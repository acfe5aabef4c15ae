// Watertightness (pipeline.md 6): triangles that tile a region cover every
// pixel center of it exactly once, also when they are clipped.
#include "raster_harness.h"

#include <gtest/gtest.h>

#include <random>

namespace tessera::test {
namespace {

constexpr int kW = 61, kH = 45;
constexpr float kHit = 16.0f / 255.0f;  // each hit adds 16 (blend add)

TestDraw additive(VertexSoup& soup) {
    TestDraw d;
    d.verts = &soup;
    d.setup.depth_test = false;
    d.setup.blend = BlendMode::Add;
    return d;
}

void expect_every_pixel_once(const Framebuffer& fb) {
    int bad = 0;
    for (int y = 0; y < fb.height(); ++y)
        for (int x = 0; x < fb.width(); ++x)
            if (pixel(fb, x, y).r != 16 && ++bad <= 10)
                ADD_FAILURE() << "pixel (" << x << "," << y << ") hit " << pixel(fb, x, y).r / 16.0 << " times";
    EXPECT_EQ(bad, 0);
}

void fan(float cx, float cy, int n, float radius, SimdLevel level, int tile) {
    VertexSoup soup;
    const glm::vec4 c{kHit, 0, 0, 1};
    soup.add_window(cx, cy, 0.5f, 1, kW, kH, c);
    for (int i = 0; i <= n; ++i) {
        const float a = 6.2831853f * float(i % n) / float(n);
        soup.add_window(cx + radius * std::cos(a), cy + radius * std::sin(a), 0.5f, 1, kW, kH, c);
    }
    std::vector<TestDraw> draws{additive(soup)};
    draws[0].setup.primitives.primitive = Primitive::TriangleFan;
    Framebuffer fb(kW, kH);
    RenderOptions o;
    o.level = level;
    o.tile_size = tile;
    render(fb, draws, o);
    expect_every_pixel_once(fb);
}

TEST(Watertight, FanAroundAPointHitsEveryPixelOnce) {
    for (SimdLevel level : supported_levels()) {
        fan(30.3f, 21.7f, 97, 400.0f, level, 16);
        fan(30.5f, 22.5f, 64, 90.0f, level, 32);  // center exactly on a pixel center
        fan(12.0f, 40.0f, 360, 25000.0f, level, 64);  // long edges: the 64-bit coverage path
    }
}

void grid(bool jitter, SimdLevel level) {
    std::mt19937 rng(5);
    // Jitter below a quarter cell keeps every quad convex, so both diagonals tile it.
    std::uniform_real_distribution<float> u(-0.2f, 0.2f);
    {
        constexpr int nx = 37, ny = 33;
        // Unjittered: vertices on pixel centers (every edge runs through centers).
        const float x0 = jitter ? -6.0f : -5.5f, y0 = jitter ? -5.0f : -6.5f;
        const float dx = jitter ? (kW + 12.0f) / (nx - 1) : 2.0f, dy = jitter ? (kH + 10.0f) / (ny - 1) : 1.75f;
        VertexSoup soup;
        std::vector<std::uint32_t> idx;
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                const bool inner = jitter && i > 0 && j > 0 && i < nx - 1 && j < ny - 1;
                const float x = x0 + i * dx + (inner ? u(rng) * dx : 0), y = y0 + j * dy + (inner ? u(rng) * dy : 0);
                const float w = 0.5f + 1.5f * (u(rng) + 0.5f);  // perspective does not move the vertices
                soup.add_window(x, y, 0.5f, w, kW, kH, {kHit, 0, 0, 1});
            }
        for (int j = 0; j + 1 < ny; ++j)
            for (int i = 0; i + 1 < nx; ++i) {
                const std::uint32_t a = std::uint32_t(j * nx + i), b = a + 1, c = a + nx, d = c + 1;
                if (u(rng) < 0) idx.insert(idx.end(), {a, b, d, a, d, c});
                else idx.insert(idx.end(), {a, b, c, b, d, c});
            }
        std::vector<TestDraw> draws{additive(soup)};
        draws[0].indices = idx;
        Framebuffer fb(kW, kH);
        RenderOptions o;
        o.level = level;
        o.tile_size = 16;
        render(fb, draws, o);
        expect_every_pixel_once(fb);
    }
}

TEST(Watertight, GridsHitEveryPixelOnce) {
    for (SimdLevel level : supported_levels()) {
        grid(true, level);
        grid(false, level);
    }
}

TEST(Watertight, GridCrossingTheNearAndEyePlanesHasNoCracks) {
    // A plane in clip space: x = s, y = t, w = 1 + s/2, z = -w + (s - s0)/5.
    // It crosses the near plane at s = s0 and the eye plane (w = 0) at s = -2,
    // so the visible part is x_ndc > s0 / (1 + s0/2): a vertical boundary.
    constexpr float s0 = -0.5f;
    const float boundary = (s0 / (1 + 0.5f * s0) + 1) * kW * 0.5f;
    for (SimdLevel level : supported_levels()) {
        VertexSoup soup;
        std::vector<std::uint32_t> idx;
        constexpr int ns = 40, nt = 30;
        for (int j = 0; j < nt; ++j)
            for (int i = 0; i < ns; ++i) {
                const float s = -3.0f + 6.0f * i / (ns - 1), t = -3.5f + 7.0f * j / (nt - 1);
                const float w = 1 + 0.5f * s;
                soup.add({s, t, -w + (s - s0) * 0.2f, w}, {kHit, 0, 0, 1});
            }
        for (int j = 0; j + 1 < nt; ++j)
            for (int i = 0; i + 1 < ns; ++i) {
                const std::uint32_t a = std::uint32_t(j * ns + i), b = a + 1, c = a + ns, d = c + 1;
                idx.insert(idx.end(), {a, b, d, a, d, c});
            }
        std::vector<TestDraw> draws{additive(soup)};
        draws[0].indices = idx;
        Framebuffer fb(kW, kH);
        RenderOptions o;
        o.level = level;
        const FrameStats st = render(fb, draws, o);
        EXPECT_GT(st.triangles_clipped, 0u);
        int bad = 0;
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x) {
                const int hits = pixel(fb, x, y).r / 16;
                const float cx = x + 0.5f;
                const bool ok = hits <= 1 && (cx < boundary + 1.0f || hits == 1) && (cx > boundary - 1.0f || hits == 0);
                if (!ok && ++bad <= 10) ADD_FAILURE() << "pixel (" << x << "," << y << ") hits " << hits;
            }
        EXPECT_EQ(bad, 0);
    }
}

}  // namespace
}  // namespace tessera::test
