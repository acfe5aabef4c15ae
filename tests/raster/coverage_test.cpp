// Coverage of random triangles equals a brute-force evaluation of the spec's
// rule (pipeline.md 6), at every SIMD level and for every tile size.
#include "raster_harness.h"

#include <gtest/gtest.h>

#include <random>

namespace tessera::test {
namespace {

constexpr int kW = 53, kH = 41;  // not multiples of 8 or of the tile size

struct Tri {
    glm::vec4 v[3];
};

Tri random_triangle(std::mt19937& rng, int kind) {
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    const auto on_grid = [&](float lo, float hi, float step) {
        return lo + std::floor(u(rng) * (hi - lo) / step) * step;
    };
    float x[3], y[3];
    switch (kind) {
        case 0:  // general, partly outside the viewport
            for (int i = 0; i < 3; ++i) x[i] = -8 + u(rng) * (kW + 16), y[i] = -8 + u(rng) * (kH + 16);
            break;
        case 1: {  // tiny
            const float cx = u(rng) * kW, cy = u(rng) * kH;
            for (int i = 0; i < 3; ++i) x[i] = cx + (u(rng) - 0.5f) * 3, y[i] = cy + (u(rng) - 0.5f) * 3;
            break;
        }
        case 2: {  // sliver: the third vertex just off the line of the first two
            x[0] = u(rng) * kW, y[0] = u(rng) * kH, x[1] = u(rng) * kW, y[1] = u(rng) * kH;
            const float t = u(rng), off = (u(rng) - 0.5f) * 0.1f;
            const float dx = x[1] - x[0], dy = y[1] - y[0];
            x[2] = x[0] + t * dx - off * dy / (std::abs(dx) + std::abs(dy) + 1e-3f);
            y[2] = y[0] + t * dy + off * dx / (std::abs(dx) + std::abs(dy) + 1e-3f);
            break;
        }
        case 3:  // on the half-pixel grid: edges through pixel centers, horizontal and vertical edges
            for (int i = 0; i < 3; ++i) x[i] = on_grid(-2, kW + 2, 0.5f), y[i] = on_grid(-2, kH + 2, 0.5f);
            if (u(rng) < 0.5f) y[1] = y[0];
            if (u(rng) < 0.5f) x[2] = x[1];
            break;
        default:  // huge: long edges (the 64-bit coverage path)
            for (int i = 0; i < 3; ++i) x[i] = (u(rng) - 0.5f) * 60000, y[i] = (u(rng) - 0.5f) * 60000;
            break;
    }
    Tri t;
    for (int i = 0; i < 3; ++i) {
        const float w = kind == 3 ? 1.0f : (u(rng) < 0.5f ? 1.0f : 0.25f + 4 * u(rng));
        t.v[i] = {(x[i] / (kW * 0.5f) - 1) * w, (y[i] / (kH * 0.5f) - 1) * w, 0.0f, w};
    }
    return t;
}

std::uint64_t expect_coverage(const Tri& t, int tile, SimdLevel level, int* mismatches) {
    VertexSoup soup;
    for (const glm::vec4& v : t.v) soup.add(v, {1, 0, 0, 1});
    std::vector<TestDraw> draws = single_draw(soup);
    draws[0].setup.depth_test = false;
    draws[0].setup.shade_model = ShadeModel::Flat;
    Framebuffer fb(kW, kH);
    RenderOptions o;
    o.tile_size = tile;
    o.level = level;
    const FrameStats s = render(fb, draws, o);
    const Snapped a = snap_window(t.v[0], kW, kH), b = snap_window(t.v[1], kW, kH), c = snap_window(t.v[2], kW, kH);
    std::uint64_t expected = 0;
    for (int j = 0; j < kH; ++j)
        for (int i = 0; i < kW; ++i) {
            const bool want = reference_covers(a, b, c, i, j);
            expected += want;
            const bool got = pixel(fb, i, j).r == 255;
            if (want != got && ++*mismatches <= 10)
                ADD_FAILURE() << "pixel (" << i << "," << j << ") want " << want << " tile " << tile << " level "
                              << to_string(level) << " tri (" << a.x << "," << a.y << ") (" << b.x << "," << b.y
                              << ") (" << c.x << "," << c.y << ")";
        }
    EXPECT_EQ(s.pixels_shaded, expected);
    return expected;
}

TEST(Coverage, RandomTrianglesMatchBruteForce) {
    std::mt19937 rng(1234);
    int mismatches = 0;
    std::uint64_t covered = 0;
    const std::vector<SimdLevel> levels = supported_levels();
    for (int n = 0; n < 2500 && mismatches == 0; ++n) {
        const Tri t = random_triangle(rng, n % 5);
        const int tile = 16 << (n % 3);
        covered += expect_coverage(t, tile, levels[std::size_t(n) % levels.size()], &mismatches);
    }
    EXPECT_EQ(mismatches, 0);
    EXPECT_GT(covered, 300000u);  // the test really draws
}

TEST(Coverage, BothWindingsCoverTheSamePixels) {
    std::mt19937 rng(77);
    for (int n = 0; n < 200; ++n) {
        Tri t = random_triangle(rng, n % 5);
        Framebuffer fa(kW, kH), fb2(kW, kH);
        for (int pass = 0; pass < 2; ++pass) {
            VertexSoup soup;
            for (const glm::vec4& v : t.v) soup.add(v, {0, 1, 0, 1});
            std::vector<TestDraw> draws = single_draw(soup);
            draws[0].setup.depth_test = false;
            render(pass ? fb2 : fa, draws);
            std::swap(t.v[1], t.v[2]);
        }
        ASSERT_EQ(bytes(fa), bytes(fb2)) << n;
    }
}

TEST(Coverage, ZeroAreaAndSubpixelSliversDrawNothing) {
    VertexSoup soup;
    // Collinear on pixel centers (zero area after snapping).
    soup.add_window(2.5f, 2.5f, 0.5f, 1, kW, kH, {1, 1, 1, 1});
    soup.add_window(20.5f, 11.5f, 0.5f, 1, kW, kH, {1, 1, 1, 1});
    soup.add_window(38.5f, 20.5f, 0.5f, 1, kW, kH, {1, 1, 1, 1});
    // A sliver thinner than the snapping grid (collapses to zero area).
    soup.add_window(1.5f, 30.5f, 0.5f, 1, kW, kH, {1, 1, 1, 1});
    soup.add_window(50.5f, 30.5f, 0.5f, 1, kW, kH, {1, 1, 1, 1});
    soup.add_window(25.5f, 30.501f, 0.5f, 1, kW, kH, {1, 1, 1, 1});
    std::vector<TestDraw> draws = single_draw(soup);
    Framebuffer fb(kW, kH);
    const FrameStats s = render(fb, draws);
    EXPECT_EQ(s.pixels_shaded, 0u);
    EXPECT_EQ(s.triangles_culled, 2u);
    EXPECT_EQ(s.triangles_drawn, 0u);
    for (std::uint8_t v : bytes(fb)) ASSERT_EQ(v, 0);
}

}  // namespace
}  // namespace tessera::test
