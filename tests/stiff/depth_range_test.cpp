// Extreme near/far ratios: near = 1e-4, far = 1e6 (a ratio of 1e10). Depth
// is a 32-bit float of z_w = (z_ndc + 1)/2, so separated surfaces keep their
// order while their z_w differ by at least an ulp near 1 (2^-24), i.e.
// 2n/|z| * (1 - z1/z2) >~ 1.2e-7; beyond that they z-fight (shown below).
#include "stiff_harness.h"

#include <gtest/gtest.h>

namespace stiff {
namespace {

constexpr int kSize = 64;
const glm::mat4 kProjection = glm::perspective(glm::radians(60.0f), 1.0f, 1e-4f, 1e6f);
const glm::vec4 kRed{1, 0, 0, 1}, kGreen{0, 1, 0, 1};

// A square of half-size 10*|z| at eye depth z: it covers the whole view.
Item quad_at(float z, glm::vec4 color) {
    Item it;
    const float e = 10.0f * -z;
    it.geometry.positions = {{-e, -e, z, 1}, {e, -e, z, 1}, {e, e, z, 1}, {-e, e, z, 1}};
    it.geometry.indices = {0, 1, 2, 0, 2, 3};
    it.state = unlit(color, kProjection);
    return it;
}

// Pixels showing `red` (the nearer quad) in the image.
std::size_t nearer_wins(const Result& r) { return r.count_red(255); }

TEST(DepthRange, SeparatedSurfacesKeepTheirOrder) {
    for (float z : {-1.0f, -2.0f, -10.0f, -100.0f}) {
        const Item nearer = quad_at(z, kRed), farther = quad_at(2.0f * z, kGreen);
        EXPECT_EQ(nearer_wins(render(kSize, kSize, {farther, nearer})), std::size_t(kSize * kSize)) << "z = " << z;
        EXPECT_EQ(nearer_wins(render(kSize, kSize, {nearer, farther})), std::size_t(kSize * kSize)) << "z = " << z;
    }
}

TEST(DepthRange, ZFightingBeyondFloatDepthResolution) {
    // At z = -1000 vs -1001, z_w = 1 - n/|z| differ by 2e-10, far below an ulp
    // of float near 1: both quads get the same depth, so with depth_func less
    // the first one drawn wins everywhere, whichever is nearer. This is the
    // documented z-fighting of float depth at a 1e10 ratio, not a bug.
    const Item nearer = quad_at(-1000.0f, kRed), farther = quad_at(-1001.0f, kGreen);
    const Result far_first = render(kSize, kSize, {farther, nearer});
    const Result near_first = render(kSize, kSize, {nearer, farther});
    EXPECT_EQ(nearer_wins(near_first), std::size_t(kSize * kSize));
    EXPECT_LT(nearer_wins(far_first), std::size_t(kSize * kSize)) << "no z-fighting: depth resolves 1e-3 relative at 1e-4 near";
    std::printf("z-fighting at z = -1000 / -1001, near 1e-4: the nearer quad wins %zu of %d pixels when drawn second\n",
                nearer_wins(far_first), kSize * kSize);
}

TEST(DepthRange, FarPlaneAtOneMillionIsClippedWithNearOne) {
    // near 1, far 1e6: just inside (5e5) drawn, beyond (2e6) clipped.
    const glm::mat4 proj = glm::perspective(glm::radians(60.0f), 1.0f, 1.0f, 1e6f);
    Item inside = quad_at(-0.5e6f, kRed), beyond = quad_at(-2e6f, kRed);
    inside.state.projection = beyond.state.projection = proj;
    EXPECT_EQ(render(kSize, kSize, {inside}).count_red(255), std::size_t(kSize * kSize));
    EXPECT_EQ(render(kSize, kSize, {beyond}).count_red(255), 0u);
}

TEST(DepthRange, FarPlaneDegeneratesInFloatAtNearOneTenThousandth) {
    // near 1e-4, far 1e6: the float projection matrix has m22 = -(f+n)/(f-n)
    // rounded to exactly -1 and m32 = -2e-4, so z_c = -z_e - 2e-4 rounds to
    // w_c = -z_e for every |z_e| > ~4096: such points sit exactly on the far
    // plane (z_ndc = 1, z_w = 1), before it and beyond it alike. They fail
    // depth_func less against a clear depth of 1 and pass lequal. A property
    // of float matrices at a 1e10 ratio, the same in OpenGL; not a bug.
    Item inside = quad_at(-0.99e6f, kRed), beyond = quad_at(-1.01e6f, kRed);
    EXPECT_EQ(render(kSize, kSize, {inside}).count_red(255), 0u);  // z_w == 1 == clear depth: less fails
    inside.state.depth_func = beyond.state.depth_func = CompareFunc::LEqual;
    EXPECT_EQ(render(kSize, kSize, {inside}).count_red(255), std::size_t(kSize * kSize));
    EXPECT_EQ(render(kSize, kSize, {beyond}).count_red(255), std::size_t(kSize * kSize)) << "beyond far, on it in float";
}

}  // namespace
}  // namespace stiff
