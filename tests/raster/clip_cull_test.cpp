// Clipping and culling (pipeline.md 3-5): frustum and user planes, the eye
// plane, cull modes and windings, two-sided colors, non-finite vertices.
#include "raster_harness.h"

#include <gtest/gtest.h>

#include <limits>

namespace tessera::test {
namespace {

constexpr int kS = 32;

struct Result {
    FrameStats stats;
    int pixels = 0;
};

Result draw(VertexSoup& soup, detail::DrawSetup setup = {}, Framebuffer* out = nullptr) {
    std::vector<TestDraw> d = single_draw(soup);
    d[0].setup = setup;
    Framebuffer fb(kS, kS);
    Result r;
    r.stats = render(fb, d);
    for (int y = 0; y < kS; ++y)
        for (int x = 0; x < kS; ++x) r.pixels += pixel(fb, x, y).a != 0;
    if (out) *out = std::move(fb);
    return r;
}

// A triangle covering the whole viewport with the given clip z and w.
void big_triangle(VertexSoup& s, float z, float w, glm::vec4 c = {1, 1, 1, 1}) {
    s.add({-3 * w, -3 * w, z, w}, c);
    s.add({3 * w, -3 * w, z, w}, c);
    s.add({0, 3 * w, z, w}, c);
}

TEST(Clip, TrianglesOutsideOnePlaneAreRejected) {
    const glm::vec4 offsets[6] = {{-5, 0, 0, 0}, {5, 0, 0, 0}, {0, -5, 0, 0}, {0, 5, 0, 0}, {0, 0, -5, 0}, {0, 0, 5, 0}};
    for (const glm::vec4& o : offsets) {
        VertexSoup s;
        s.add(glm::vec4(-0.5f, -0.5f, 0, 1) + o, {1, 1, 1, 1});
        s.add(glm::vec4(0.5f, -0.5f, 0, 1) + o, {1, 1, 1, 1});
        s.add(glm::vec4(0, 0.5f, 0, 1) + o, {1, 1, 1, 1});
        const Result r = draw(s);
        EXPECT_EQ(r.stats.triangles_rejected, 1u);
        EXPECT_EQ(r.stats.triangles_clipped, 1u);
        EXPECT_EQ(r.stats.triangles_drawn, 0u);
        EXPECT_EQ(r.pixels, 0);
    }
    VertexSoup behind;  // every w < 0
    big_triangle(behind, 0.5f, -1.0f);
    EXPECT_EQ(draw(behind).stats.triangles_rejected, 1u);
}

TEST(Clip, InsideTrianglesAreAcceptedUnclipped) {
    VertexSoup s;
    s.add({-0.5f, -0.5f, 0, 1}, {1, 1, 1, 1});
    s.add({0.5f, -0.5f, 0, 1}, {1, 1, 1, 1});
    s.add({0, 0.5f, 0, 1}, {1, 1, 1, 1});
    const Result r = draw(s);
    EXPECT_EQ(r.stats.triangles_clipped, 0u);
    EXPECT_EQ(r.stats.triangles_drawn, 1u);
    EXPECT_GT(r.pixels, 100);
}

// Orthographic (w = 1), z varying along x: z = zl at x_ndc = -1 to zr at +1.
int columns_drawn(float zl, float zr, Framebuffer& fb, int* clipped) {
    VertexSoup s;
    const glm::vec4 c{1, 1, 1, 1};
    const auto z = [&](float x) { return zl + (zr - zl) * (x + 1) / 2; };
    s.add({-1, -1, z(-1), 1}, c), s.add({1, -1, z(1), 1}, c), s.add({1, 1, z(1), 1}, c);
    s.add({-1, -1, z(-1), 1}, c), s.add({1, 1, z(1), 1}, c), s.add({-1, 1, z(-1), 1}, c);
    detail::DrawSetup setup;
    setup.depth_test = false;
    const Result r = draw(s, setup, &fb);
    *clipped = int(r.stats.triangles_clipped);
    int first = -1, last = -1;
    for (int x = 0; x < kS; ++x)
        if (pixel(fb, x, kS / 2).a) {
            if (first < 0) first = x;
            last = x;
        }
    return first < 0 ? 0 : (first == 0 ? last + 1 : -(kS - first));  // > 0: from the left, < 0: from the right
}

TEST(Clip, NearAndFarPlanesAreClipped) {
    Framebuffer fb(kS, kS);
    int clipped = 0;
    // z from -3 to 1: near plane z = -1 at x_ndc = 0: the right half remains.
    EXPECT_EQ(columns_drawn(-3, 1, fb, &clipped), -kS / 2);
    EXPECT_EQ(clipped, 2);
    // z from -1 to 3: far plane z = 1 at x_ndc = 0: the left half remains.
    EXPECT_EQ(columns_drawn(-1, 3, fb, &clipped), kS / 2);
    EXPECT_EQ(clipped, 2);
    for (int y = 0; y < kS; ++y) EXPECT_EQ(pixel(fb, kS / 2 - 1, y).a, 255);
}

TEST(Clip, TrianglesCrossingTheEyePlaneKeepOnlyTheirVisiblePart) {
    // One vertex behind the eye (w < 0). In eye terms: the plane z_c = 0.5 w.
    VertexSoup s;
    s.add({-1, -1, 0.0f, 1}, {1, 0, 0, 1});
    s.add({1, -1, 0.0f, 1}, {1, 0, 0, 1});
    s.add({0, 4, -0.5f, -1}, {1, 0, 0, 1});  // w < 0: near and eye plane cut the edges to it
    Framebuffer fb(kS, kS);
    const Result r = draw(s, {}, &fb);
    EXPECT_EQ(r.stats.triangles_clipped, 1u);
    EXPECT_EQ(r.stats.triangles_drawn, 1u);
    // The bottom row is fully inside; the near-plane cut is the line through the
    // points where z + w = 0 on the edges to the w < 0 vertex: t = 1/2.5, y = -1 + 5 t
    // at w = 1 - 2t: y_ndc = 1/0.2 = 5 > 1, so the whole viewport bottom half is covered.
    for (int x = 1; x < kS - 1; ++x) EXPECT_EQ(pixel(fb, x, 0).a, 255) << x;
    EXPECT_GT(r.pixels, kS * kS / 3);
}

TEST(Clip, UserPlanesClipAndReject) {
    VertexSoup s;
    s.planes = 2;
    const glm::vec4 c{1, 1, 1, 1};
    // d0 = x + 0.5 w (keeps x_ndc >= -0.5), d1 = 0.25 w - y (keeps y_ndc <= 0.25).
    for (glm::vec4 p : {glm::vec4(-3, -3, 0, 1), glm::vec4(3, -3, 0, 1), glm::vec4(0, 3, 0, 1)})
        s.add(p, c, {}, {p.x + 0.5f * p.w, 0.25f * p.w - p.y});
    Framebuffer fb(kS, kS);
    const Result r = draw(s, {}, &fb);
    EXPECT_EQ(r.stats.triangles_clipped, 1u);
    for (int y = 0; y < kS; ++y)
        for (int x = 0; x < kS; ++x) {
            const float xn = (x + 0.5f) / (kS / 2) - 1, yn = (y + 0.5f) / (kS / 2) - 1;
            if (std::abs(xn + 0.5f) < 0.07f || std::abs(yn - 0.25f) < 0.07f) continue;  // the cut edges
            EXPECT_EQ(pixel(fb, x, y).a != 0, xn > -0.5f && yn < 0.25f) << x << "," << y;
        }
    VertexSoup out;
    out.planes = 1;
    for (glm::vec4 p : {glm::vec4(-0.5f, -0.5f, 0, 1), glm::vec4(0.5f, -0.5f, 0, 1), glm::vec4(0, 0.5f, 0, 1)})
        out.add(p, c, {}, {-1.0f});
    const Result rejected = draw(out);
    EXPECT_EQ(rejected.stats.triangles_rejected, 1u);
    EXPECT_EQ(rejected.pixels, 0);
}

TEST(Clip, NonFiniteVerticesAreDroppedAndCounted) {
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    VertexSoup s;
    const glm::vec4 c{1, 1, 1, 1};
    s.add({-0.5f, -0.5f, 0, 1}, c), s.add({0.5f, -0.5f, 0, 1}, c), s.add({0, nan, 0, 1}, c);
    s.add({-0.5f, -0.5f, 0, 1}, c), s.add({0.5f, -0.5f, 0, inf}, c), s.add({0, 0.5f, 0, 1}, c);
    s.add({-0.5f, -0.5f, 0, 1}, c), s.add({0.5f, -0.5f, 0, 1}, c), s.add({0, 0.5f, 0, 1}, c);  // fine
    const Result r = draw(s);
    EXPECT_EQ(r.stats.triangles_in, 3u);
    EXPECT_EQ(r.stats.triangles_dropped, 2u);
    EXPECT_EQ(r.stats.triangles_drawn, 1u);
    EXPECT_GT(r.pixels, 50);
}

TEST(Cull, EveryModeAndWinding) {
    for (CullFace cull : {CullFace::None, CullFace::Back, CullFace::Front, CullFace::FrontAndBack})
        for (FrontFace ff : {FrontFace::CCW, FrontFace::CW})
            for (bool ccw : {true, false}) {
                VertexSoup s;
                s.add({-0.5f, -0.5f, 0, 1}, {1, 1, 1, 1});
                s.add(ccw ? glm::vec4(0.5f, -0.5f, 0, 1) : glm::vec4(0, 0.5f, 0, 1), {1, 1, 1, 1});
                s.add(ccw ? glm::vec4(0, 0.5f, 0, 1) : glm::vec4(0.5f, -0.5f, 0, 1), {1, 1, 1, 1});
                detail::DrawSetup setup;
                setup.cull_face = cull;
                setup.front_face = ff;
                const bool front = ccw == (ff == FrontFace::CCW);
                const bool kept = cull == CullFace::None || (cull == CullFace::Back && front) ||
                                  (cull == CullFace::Front && !front);
                const Result r = draw(s, setup);
                EXPECT_EQ(r.pixels > 0, kept) << int(cull) << " " << int(ff) << " " << ccw;
                EXPECT_EQ(r.stats.triangles_culled, kept ? 0u : 1u);
            }
}

TEST(Cull, TwoSidedBackFacesTakeTheBackColors) {
    for (bool ccw : {true, false}) {
        VertexSoup s;
        s.two_sided = true;
        const glm::vec4 front{1, 0, 0, 1}, back{0, 0, 1, 1};
        s.add({-0.5f, -0.5f, 0, 1}, front, back);
        s.add(ccw ? glm::vec4(0.5f, -0.5f, 0, 1) : glm::vec4(0, 0.5f, 0, 1), front, back);
        s.add(ccw ? glm::vec4(0, 0.5f, 0, 1) : glm::vec4(0.5f, -0.5f, 0, 1), front, back);
        detail::DrawSetup setup;
        setup.two_sided = true;
        Framebuffer fb(kS, kS);
        draw(s, setup, &fb);
        const Rgba p = pixel(fb, kS / 2, kS / 2);
        EXPECT_EQ(p, ccw ? (Rgba{255, 0, 0, 255}) : (Rgba{0, 0, 255, 255}));
    }
}

}  // namespace
}  // namespace tessera::test
