// Points and lines in extreme cases through the public API: vertices from
// 1e-30 to 1e30 (finite in object space, some overflowing in clip space),
// w of every sign, NaN; widths up to 64. Each primitive is counted exactly
// once, images agree across SIMD levels, tile sizes and thread counts.
#include "stiff_harness.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace stiff {
namespace {

std::vector<glm::vec4> extreme_vertices(std::mt19937& rng, int n) {
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f), expo(-30.0f, 30.0f);
    std::uniform_int_distribution<int> kind(0, 9);
    std::vector<glm::vec4> v;
    for (int i = 0; i < n; ++i) {
        const auto coord = [&] { return unit(rng) * std::pow(10.0f, expo(rng) * (kind(rng) < 5 ? 0.0f : 1.0f)); };
        glm::vec4 p(coord() * 40.0f, coord() * 40.0f, coord(), 1.0f);
        switch (kind(rng)) {
            case 0: p.w = 0.0f; break;
            case 1: p.w = -unit(rng) * unit(rng); break;
            case 2: p.w = 1e-30f; break;
            case 3: p.x = std::numeric_limits<float>::quiet_NaN(); break;
            default: break;
        }
        v.push_back(p);
    }
    return v;
}

TEST(StiffPointsLines, EveryPrimitiveCountedOnceAndImagesAgree) {
    std::mt19937 rng(2024);
    const int w = 96, h = 64;
    for (Primitive prim : {Primitive::Points, Primitive::Lines, Primitive::LineStrip, Primitive::LineLoop})
        for (float size : {1.0f, 5.0f, 64.0f}) {
            Item it;
            it.geometry.primitive = prim;
            it.geometry.positions = extreme_vertices(rng, 400);
            it.state = unlit({0.25f, 0.5f, 1.0f, 1.0f}, glm::ortho(0.0f, float(w), 0.0f, float(h), -1.0f, 1.0f));
            it.state.point_size = it.state.line_width = size;
            std::vector<std::uint8_t> first;
            for (SimdLevel level : {SimdLevel::Scalar, SimdLevel::Auto})
                for (int threads : {1, 2})
                    for (int tile : {16, 64}) {
                        DeviceOptions o;
                        o.simd = level;
                        o.threads = threads;
                        o.tile_size = tile;
                        const Result r = render(w, h, {it}, o);
                        const FrameStats& s = r.stats;
                        EXPECT_EQ(s.triangles_in, s.triangles_dropped + s.triangles_culled + s.triangles_rejected +
                                                      s.triangles_drawn);
                        EXPECT_GT(s.triangles_dropped, 0u);
                        EXPECT_GT(s.triangles_drawn, 0u);
                        if (first.empty()) first = r.rgba;
                        else EXPECT_EQ(r.rgba, first);
                    }
        }
}

// A line crossing the eye plane in a perspective view draws what the line
// clipped exactly (in double) at the near plane draws, up to its last column.
TEST(StiffPointsLines, PerspectiveLineThroughTheEyeMatchesAnExactPreClip) {
    const int w = 128, h = 128;
    const glm::mat4 proj = glm::perspective(glm::radians(60.0f), 1.0f, 0.5f, 20.0f);
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (int n = 0; n < 40; ++n) {
        const glm::dvec3 a(u(rng) * 2, u(rng) * 2, -3.0 + u(rng)), b(u(rng) * 4, u(rng) * 4, 2.0 + u(rng));
        // Eye-space near plane z = -0.5.
        const double t = (a.z + 0.5) / (a.z - b.z);
        const glm::dvec3 c = a + (b - a) * t;
        for (float width : {1.0f, 6.0f}) {
            Item through, clipped;
            through.geometry.primitive = clipped.geometry.primitive = Primitive::Lines;
            through.geometry.positions = {glm::vec4(glm::vec3(a), 1), glm::vec4(glm::vec3(b), 1)};
            clipped.geometry.positions = {glm::vec4(glm::vec3(a), 1), glm::vec4(glm::vec3(c), 1)};
            through.state = clipped.state = unlit(glm::vec4(1), proj);
            through.state.line_width = clipped.state.line_width = width;
            const Result r1 = render(w, h, {through}), r2 = render(w, h, {clipped});
            EXPECT_LE(differing_pixels(r1, r2), std::size_t(width)) << n;
            EXPECT_EQ(r1.stats.triangles_clipped, 1u);
        }
    }
}

}  // namespace
}  // namespace stiff
