// Coordinates 1e3, 1e6 and 1e9 pixels off screen, and triangles straddling
// the guard-band edge (2^21 - 2^16 pixels beyond the viewport, setup's
// raster_limits.h): the same visible pixels as the triangle clipped exactly
// to the viewport.
//
// The triangles' visible edge y = x/2 passes through exactly representable
// points and no pixel center (those are at distance >= 0.22 pixel), so the
// float rounding of clipped vertices cannot change a pixel: any difference
// is a clipping or fixed-point error.
#include "stiff_harness.h"

#include <gtest/gtest.h>

namespace stiff {
namespace {

constexpr int kSize = 64;
constexpr double kGuardBand = double((1 << 21) - (1 << 16));

// The triangle (0,0), (S, S/2), (0, S/2) in window pixels, with S far off
// screen; pre-clipped to the viewport it is the quad (0,0) (64,32) (64,64) (0,64).
void expect_same_as_preclipped(double s) {
    const glm::mat4 proj = window_ortho(kSize, kSize);
    const std::vector<glm::dvec3> tri{{0, 0, 0}, {s, s / 2, 0}, {0, s / 2, 0}};
    std::vector<glm::dvec3> quad = tri;
    quad = clip_polygon(quad, {-1, 0, 0}, kSize);  // x <= 64
    quad = clip_polygon(quad, {0, -1, 0}, kSize);  // y <= 64
    Item whole{Geometry::fan(tri), unlit({0.4f, 0.6f, 0.8f, 1.0f}, proj)};
    Item clipped{Geometry::fan(quad), whole.state};
    const Result a = render(kSize, kSize, {whole}), b = render(kSize, kSize, {clipped});
    // Above y = x/2 in a 64x64 square: 64*64 - 64*32/2 pixels, exactly.
    EXPECT_EQ(b.count_red(102), std::size_t(kSize * kSize - kSize * kSize / 4)) << "S = " << s;
    EXPECT_EQ(differing_pixels(a, b), 0u) << "S = " << s;
}

TEST(GuardBand, ThousandPixelsOffScreen) { expect_same_as_preclipped(1024.0); }
TEST(GuardBand, MillionPixelsOffScreen) { expect_same_as_preclipped(1048576.0); }
TEST(GuardBand, BillionPixelsOffScreen) { expect_same_as_preclipped(1073741824.0); }

TEST(GuardBand, StraddlingTheGuardBandEdge) {
    // Vertices just inside, on and just beyond the band (even values keep S/2 exact).
    for (double d : {-4096.0, -2.0, 0.0, 2.0, 4096.0}) expect_same_as_preclipped(kGuardBand + kSize + d);
}

// A vertex far off screen in y and x at once, the other two on screen: the
// visible part of the edges is what the exact clip gives, and a closed fan
// around an on-screen center with rim vertices 1e9 away covers every pixel once.
TEST(GuardBand, FanWithRimFarOffScreenCoversOnce) {
    for (double r : {1e3, 1e6, 1e9}) {
        Geometry g;
        g.primitive = Primitive::TriangleFan;
        g.positions.emplace_back(20.25f, 30.75f, 0.0f, 1.0f);
        const int rim = 7;
        for (int i = 0; i <= rim; ++i) {
            const double a = 2.0 * M_PI * i / rim + 0.1;
            g.positions.emplace_back(float(20.25 + r * std::cos(a)), float(30.75 + r * std::sin(a)), 0.0f, 1.0f);
        }
        const Result res = render(kSize, kSize, {{g, counting(window_ortho(kSize, kSize))}});
        EXPECT_EQ(res.count_red(1), std::size_t(kSize * kSize)) << "rim radius " << r;
    }
}

}  // namespace
}  // namespace stiff
