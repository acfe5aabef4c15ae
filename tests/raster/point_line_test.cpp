// Points and lines (scene-format.md "Points, lines, ..."; pipeline.md 3-6):
// exact pixel sets against references written from the rules themselves
// (not from the engine's column walk), clipping, guard band, stats.
#include "raster_harness.h"
#include "setup/raster_limits.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <utility>

namespace tessera::test {
namespace {

constexpr int kW = 64;  // a power of two: window <-> clip round trips are exact
using PixelSet = std::set<std::pair<int, int>>;

PixelSet covered(const Framebuffer& fb) {
    PixelSet s;
    for (int y = 0; y < fb.height(); ++y)
        for (int x = 0; x < fb.width(); ++x)
            if (pixel(fb, x, y).a != 0) s.insert({x, y});
    return s;
}

struct Drawn {
    PixelSet pixels;
    FrameStats stats;
};

// Draws vertices given in window pixels (x_w, y_w, z_w) as one draw.
Drawn draw_window(Primitive prim, const std::vector<glm::vec3>& pts, int size, const RenderOptions& o = {},
                  std::vector<glm::vec4> colors = {}) {
    VertexSoup v;
    for (std::size_t i = 0; i < pts.size(); ++i)
        v.add_window(pts[i].x, pts[i].y, pts[i].z, 1.0f, kW, kW, colors.empty() ? glm::vec4(1) : colors[i]);
    std::vector<TestDraw> d = single_draw(v, prim);
    d[0].setup.point_size = d[0].setup.line_width = size;
    Framebuffer fb(kW, kW);
    Drawn r;
    r.stats = render(fb, d, o);
    r.pixels = covered(fb);
    return r;
}

// ---- points ---------------------------------------------------------------

// The square of side s centered on the point; a center exactly on its
// left/bottom edge is out, on its right/top edge in (OpenGL's floor formula).
PixelSet reference_point(double xw, double yw, int s) {
    PixelSet p;
    for (int y = 0; y < kW; ++y)
        for (int x = 0; x < kW; ++x) {
            const double cx = x + 0.5, cy = y + 0.5;
            if (cx > xw - s / 2.0 && cx <= xw + s / 2.0 && cy > yw - s / 2.0 && cy <= yw + s / 2.0) p.insert({x, y});
        }
    return p;
}

TEST(Points, SizesOneToFiveAtSubpixelPositions) {
    const float fracs[] = {0.0f, 0.25f, 0.5f, 0.5f + 1.0f / 256, 0.75f, 0.99609375f};
    for (int s = 1; s <= 5; ++s)
        for (float fx : fracs)
            for (float fy : fracs) {
                const float xw = 20.0f + fx, yw = 30.0f + fy;
                const Drawn d = draw_window(Primitive::Points, {{xw, yw, 0.5f}}, s);
                EXPECT_EQ(d.pixels, reference_point(xw, yw, s)) << "size " << s << " at " << xw << "," << yw;
                EXPECT_EQ(d.pixels.size(), std::size_t(s * s));
            }
}

TEST(Points, HandPickedSquares) {
    // Size 1 at a pixel corner takes the pixel up and to the right.
    EXPECT_EQ(draw_window(Primitive::Points, {{10.0f, 10.0f, 0.5f}}, 1).pixels, (PixelSet{{10, 10}}));
    // Size 2 centred on a pixel center: OpenGL's nearest corner rounds up.
    EXPECT_EQ(draw_window(Primitive::Points, {{10.5f, 10.5f, 0.5f}}, 2).pixels,
              (PixelSet{{10, 10}, {11, 10}, {10, 11}, {11, 11}}));
    EXPECT_EQ(draw_window(Primitive::Points, {{10.4f, 10.6f, 0.5f}}, 2).pixels,
              (PixelSet{{9, 10}, {10, 10}, {9, 11}, {10, 11}}));
    const Drawn three = draw_window(Primitive::Points, {{10.9f, 10.1f, 0.5f}}, 3);
    EXPECT_EQ(three.pixels.size(), 9u);
    EXPECT_TRUE(three.pixels.count({9, 9}) && three.pixels.count({11, 11}));
}

// A wide point is kept or dropped by its center (OpenGL): it vanishes whole
// as its center leaves the viewport, although part of it would be visible.
TEST(Points, WidePointVanishesWhenItsCenterLeaves) {
    const Drawn in = draw_window(Primitive::Points, {{0.25f, 20.5f, 0.5f}}, 9);
    EXPECT_EQ(in.pixels.size(), std::size_t(5 * 9));  // columns 0..4 of -4..4
    const Drawn out = draw_window(Primitive::Points, {{-0.25f, 20.5f, 0.5f}}, 9);
    EXPECT_TRUE(out.pixels.empty());
    EXPECT_EQ(out.stats.triangles_rejected, 1u);
    EXPECT_EQ(out.stats.triangles_clipped, 1u);
    // Beyond the far plane (z_w > 1) too.
    EXPECT_TRUE(draw_window(Primitive::Points, {{20.5f, 20.5f, 1.001f}}, 9).pixels.empty());
}

TEST(Points, DepthIsConstantAndColorIsTheVertexColor) {
    VertexSoup v;
    v.add_window(30.3f, 30.7f, 0.375f, 1.0f, kW, kW, {0.2f, 0.4f, 0.6f, 1.0f});
    std::vector<TestDraw> d = single_draw(v, Primitive::Points);
    d[0].setup.point_size = 6;
    Framebuffer fb(kW, kW);
    render(fb, d);
    const PixelSet drawn = covered(fb);
    for (auto [x, y] : drawn) {
        EXPECT_EQ(fb.depth()[y * kW + x], 0.375f);
        EXPECT_EQ(pixel(fb, x, y), (Rgba{51, 102, 153, 255}));
    }
    EXPECT_EQ(drawn.size(), 36u);
}

// ---- width-1 lines: the diamond-exit rule, by brute force --------------------

// Snapped window coordinates: pixel (i, j) has its center at (256 i, 256 j).
struct P {
    std::int64_t x, y;
};
P snapped(glm::vec2 w) {
    return P{std::int64_t(std::nearbyint((w.x - 0.5f) * 256)), std::int64_t(std::nearbyint((w.y - 0.5f) * 256))};
}

// |p - c|_1 against 128 (the open diamond), or "tie" when exactly on it.
enum class Side { Inside, Boundary, Outside };
Side side_of(std::int64_t num, std::int64_t den) {  // |num / den| vs 128, den > 0
    const std::int64_t a = std::abs(num);
    return a < 128 * den ? Side::Inside : a == 128 * den ? Side::Boundary : Side::Outside;
}

// GL ES 1.1 3.4.1 written directly: pixel f is produced iff the segment meets
// its open diamond and b is not inside it. The minimum of |x - cx| + |y - cy|
// over the segment is at an end or where x = cx or y = cy; all in exact
// integers. `tie` is set when a decision touches the diamond's boundary
// (OpenGL leaves those to a perturbation of the implementation's choice).
bool reference_diamond(P a, P b, int i, int j, bool& tie) {
    const std::int64_t cx = 256 * std::int64_t(i), cy = 256 * std::int64_t(j);
    const std::int64_t dx = b.x - a.x, dy = b.y - a.y;
    const auto at_end = [&](P p) { return side_of(std::abs(p.x - cx) + std::abs(p.y - cy), 1); };
    const Side sb = at_end(b);
    if (sb == Side::Boundary) tie = true;
    bool meets = false;
    const auto consider = [&](Side s) {
        if (s == Side::Inside) meets = true;
        if (s == Side::Boundary) tie = true;
    };
    consider(at_end(a));
    consider(sb);
    // x(t) = cx at t = (cx - ax) / dx in [0, 1]: there |y - cy| = |(ay - cy) dx + dy (cx - ax)| / |dx|.
    if (dx != 0) {
        const std::int64_t tn = (cx - a.x) * (dx > 0 ? 1 : -1), td = std::abs(dx);
        if (tn >= 0 && tn <= td) consider(side_of((a.y - cy) * dx + dy * (cx - a.x), td));
    }
    if (dy != 0) {
        const std::int64_t tn = (cy - a.y) * (dy > 0 ? 1 : -1), td = std::abs(dy);
        if (tn >= 0 && tn <= td) consider(side_of((a.x - cx) * dy + dx * (cy - a.y), td));
    }
    return meets && sb != Side::Inside;
}

// The pixels of a width-1 line by the reference; false if some decision is a tie.
bool reference_line(glm::vec2 wa, glm::vec2 wb, PixelSet& out) {
    const P a = snapped(wa), b = snapped(wb);
    bool tie = false;
    out.clear();
    for (int y = 0; y < kW; ++y)
        for (int x = 0; x < kW; ++x)
            if (reference_diamond(a, b, x, y, tie)) out.insert({x, y});
    return !tie;
}

TEST(Lines, DiamondExitRuleMatchesBruteForceInAllOctants) {
    std::mt19937 rng(1234);
    std::uniform_int_distribution<int> coord(4 * 256, 60 * 256);
    std::uniform_int_distribution<int> shortlen(-3 * 256, 3 * 256);
    int checked = 0;
    for (int n = 0; n < 3000; ++n) {
        const glm::vec2 a(coord(rng) / 256.0f, coord(rng) / 256.0f);
        glm::vec2 b(coord(rng) / 256.0f, coord(rng) / 256.0f);
        if (n % 3 == 0) b = a + glm::vec2(shortlen(rng) / 256.0f, shortlen(rng) / 256.0f);  // short lines
        PixelSet want;
        if (!reference_line(a, b, want)) continue;
        ++checked;
        const Drawn d = draw_window(Primitive::Lines, {{a, 0.5f}, {b, 0.5f}}, 1);
        ASSERT_EQ(d.pixels, want) << "line (" << a.x << "," << a.y << ") -> (" << b.x << "," << b.y << ")";
    }
    EXPECT_GT(checked, 2000);
}

TEST(Lines, HandPickedWidthOne) {
    // Horizontal, centers to centers: the start pixel in, the end pixel out.
    EXPECT_EQ(draw_window(Primitive::Lines, {{2.5f, 3.5f, 0}, {6.5f, 3.5f, 0}}, 1).pixels,
              (PixelSet{{2, 3}, {3, 3}, {4, 3}, {5, 3}}));
    // The same line reversed draws the other end.
    EXPECT_EQ(draw_window(Primitive::Lines, {{6.5f, 3.5f, 0}, {2.5f, 3.5f, 0}}, 1).pixels,
              (PixelSet{{6, 3}, {5, 3}, {4, 3}, {3, 3}}));
    // Vertical (y-major).
    EXPECT_EQ(draw_window(Primitive::Lines, {{7.5f, 1.5f, 0}, {7.5f, 4.5f, 0}}, 1).pixels,
              (PixelSet{{7, 1}, {7, 2}, {7, 3}}));
    // Diagonal, centers to centers.
    EXPECT_EQ(draw_window(Primitive::Lines, {{1.5f, 1.5f, 0}, {4.5f, 4.5f, 0}}, 1).pixels,
              (PixelSet{{1, 1}, {2, 2}, {3, 3}}));
    // Starting on a diamond's left corner (x = 2.0), ending on pixel 6's right
    // corner (x = 7.0): the segment crosses the centers of 2..6, and the end
    // is on, not inside, pixel 6's diamond.
    EXPECT_EQ(draw_window(Primitive::Lines, {{2.0f, 3.5f, 0}, {7.0f, 3.5f, 0}}, 1).pixels,
              (PixelSet{{2, 3}, {3, 3}, {4, 3}, {5, 3}, {6, 3}}));
    // Starting inside the right half of pixel 2's diamond: pixel 2 is drawn.
    EXPECT_EQ(draw_window(Primitive::Lines, {{2.75f, 3.5f, 0}, {5.25f, 3.5f, 0}}, 1).pixels,
              (PixelSet{{2, 3}, {3, 3}, {4, 3}}));
    // Starting outside every diamond (a corner region) after pixel 2's center: not drawn.
    EXPECT_EQ(draw_window(Primitive::Lines, {{2.9f, 3.1f, 0}, {5.5f, 3.1f, 0}}, 1).pixels,
              (PixelSet{{3, 3}, {4, 3}}));
}

TEST(Lines, ZeroLengthLinesDrawNothing) {
    const Drawn d = draw_window(Primitive::Lines, {{10.3f, 10.3f, 0}, {10.3f, 10.3f, 0}, {5.5f, 5.5f, 0},
                                                   {5.5f + 1.0f / 1024, 5.5f, 0}}, 3);
    EXPECT_TRUE(d.pixels.empty());
    EXPECT_EQ(d.stats.triangles_culled, 2u);  // both snap to zero length
    EXPECT_EQ(d.stats.triangles_drawn, 0u);
}

// ---- wide lines ------------------------------------------------------------------

// Width w: the columns of the width-1 rule, and in each the w centers within
// w/2 of the (infinite) line along the minor axis.
bool reference_wide(glm::vec2 wa, glm::vec2 wb, int w, PixelSet& out) {
    PixelSet thin;
    if (!reference_line(wa, wb, thin)) return false;
    const P a = snapped(wa), b = snapped(wb);
    const bool x_major = std::abs(b.x - a.x) >= std::abs(b.y - a.y);
    const std::int64_t du = x_major ? b.x - a.x : b.y - a.y, dv = x_major ? b.y - a.y : b.x - a.x;
    const std::int64_t au = x_major ? a.x : a.y, av = x_major ? a.y : a.x;
    out.clear();
    std::set<int> columns;
    for (auto [x, y] : thin) columns.insert(x_major ? x : y);
    for (int c : columns)
        for (int r = -40; r < kW + 40; ++r) {
            // |r*256 - v(c)| against w*128, times |du|: v(c) = av + (256 c - au) dv / du.
            const std::int64_t num = (std::int64_t(r) * 256 - av) * du - (std::int64_t(c) * 256 - au) * dv;
            const std::int64_t lim = std::int64_t(w) * 128 * std::abs(du);
            if (std::abs(num) == lim) return false;  // a tie
            if (std::abs(num) < lim) {
                const int x = x_major ? c : r, y = x_major ? r : c;
                if (x >= 0 && x < kW && y >= 0 && y < kW) out.insert({x, y});
            }
        }
    return true;
}

TEST(Lines, WideLinesAreColumnsOfTheDiamondRule) {
    std::mt19937 rng(99);
    std::uniform_int_distribution<int> coord(0, 64 * 256);
    int checked = 0;
    for (int n = 0; n < 1500; ++n) {
        const int w = 2 + n % 7;
        const glm::vec2 a(coord(rng) / 256.0f, coord(rng) / 256.0f), b(coord(rng) / 256.0f, coord(rng) / 256.0f);
        PixelSet want;
        if (!reference_wide(a, b, w, want)) continue;
        ++checked;
        const Drawn d = draw_window(Primitive::Lines, {{a, 0.5f}, {b, 0.5f}}, w);
        ASSERT_EQ(d.pixels, want) << "width " << w << " (" << a.x << "," << a.y << ") -> (" << b.x << "," << b.y << ")";
    }
    EXPECT_GT(checked, 1000);
}

TEST(Lines, WideHorizontalLine) {
    // Width 3 from (2.5, 10.5) to (6.5, 10.5): columns 2..5, rows 9..11.
    PixelSet want;
    for (int x = 2; x <= 5; ++x)
        for (int y = 9; y <= 11; ++y) want.insert({x, y});
    EXPECT_EQ(draw_window(Primitive::Lines, {{2.5f, 10.5f, 0}, {6.5f, 10.5f, 0}}, 3).pixels, want);
    // Width 2 along a row boundary (y = 10): rows 9 and 10, the band [9, 11).
    want.clear();
    for (int x = 2; x <= 5; ++x)
        for (int y = 9; y <= 10; ++y) want.insert({x, y});
    EXPECT_EQ(draw_window(Primitive::Lines, {{2.5f, 10.0f, 0}, {6.5f, 10.0f, 0}}, 2).pixels, want);
}

// ---- strips and loops ------------------------------------------------------------

// Draws with additive blending of 1/4: a pixel hit twice shows 128.
std::vector<Rgba> additive(Primitive prim, const std::vector<glm::vec3>& pts, int width) {
    VertexSoup v;
    for (const glm::vec3& p : pts) v.add_window(p.x, p.y, p.z, 1.0f, kW, kW, glm::vec4(0.25f));
    std::vector<TestDraw> d = single_draw(v, prim);
    d[0].setup.line_width = width;
    d[0].setup.blend = BlendMode::Add;
    d[0].setup.depth_test = false;
    Framebuffer fb(kW, kW);
    render(fb, d);
    std::vector<Rgba> px;
    for (int y = 0; y < kW; ++y)
        for (int x = 0; x < kW; ++x) px.push_back(pixel(fb, x, y));
    return px;
}

std::string describe(const std::vector<glm::vec3>& pts) {
    std::ostringstream s;
    for (const glm::vec3& p : pts) s << "(" << p.x << "," << p.y << ") ";
    return s.str();
}

// Joints inside a diamond: the line that ends there leaves the pixel to the
// line that starts there (OpenGL's point of the diamond-exit rule).
TEST(Lines, StripsAndLoopsJoinedInsideDiamondsHitEachPixelOnce) {
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> step(3, 8), row(2, 61), off(-60, 60);
    const auto jitter = [&](float c) { return c + off(rng) / 256.0f; };
    for (int n = 0; n < 40; ++n) {
        // An x-major, x-monotone strip (no crossings, no acute joints):
        // every pixel at most once.
        std::vector<glm::vec3> strip;
        float yv = float(row(rng)) + 0.5f;
        for (float x = 2.5f; x < 62.0f;) {
            strip.push_back({jitter(x), jitter(yv), 0});
            const int dx = step(rng);
            x += float(dx);
            yv = std::clamp(yv + float(std::uniform_int_distribution<int>(-dx + 1, dx - 1)(rng)), 2.5f, 61.5f);
        }
        int hits = 0;
        for (const Rgba& p : additive(Primitive::LineStrip, strip, 1)) {
            ASSERT_TRUE(p.r == 0 || p.r == 64) << "a pixel hit " << p.r / 64 << " times, strip " << n << " "
                                               << describe(strip);
            hits += p.r / 64;
        }
        EXPECT_GT(hits, 50);
        // A convex loop: its joints are hit once, as is every other pixel.
        const std::vector<glm::vec3> loop = {{jitter(10.5f), jitter(10.5f), 0}, {jitter(50.5f), jitter(12.5f), 0},
                                             {jitter(48.5f), jitter(50.5f), 0}, {jitter(12.5f), jitter(47.5f), 0}};
        const std::vector<Rgba> px = additive(Primitive::LineLoop, loop, 1);
        for (const Rgba& p : px) ASSERT_TRUE(p.r == 0 || p.r == 64);
        for (const glm::vec3& j : loop) {
            const int x = int(std::lround(j.x - 0.5f)), y = int(std::lround(j.y - 0.5f));  // the joint's pixel
            EXPECT_EQ(px[std::size_t(y * kW + x)].r, 64);
        }
    }
}

TEST(Lines, IncompletePrimitivesAreIgnored) {
    // 3 vertices of Lines: one line; a strip or loop of one vertex: nothing.
    EXPECT_EQ(draw_window(Primitive::Lines, {{2.5f, 3.5f, 0}, {6.5f, 3.5f, 0}, {9.5f, 9.5f, 0}}, 1).stats.triangles_in,
              1u);
    EXPECT_EQ(draw_window(Primitive::LineStrip, {{2.5f, 3.5f, 0}}, 1).stats.triangles_in, 0u);
    EXPECT_EQ(draw_window(Primitive::LineLoop, {{2.5f, 3.5f, 0}}, 1).stats.triangles_in, 0u);
    EXPECT_EQ(draw_window(Primitive::LineLoop, {{2.5f, 3.5f, 0}, {6.5f, 3.5f, 0}}, 1).stats.triangles_in, 2u);
}

// ---- attributes --------------------------------------------------------------------

TEST(Lines, FlatShadingTakesTheLastVertexAndTheLoopsFirst) {
    VertexSoup v;
    const glm::vec4 red(1, 0, 0, 1), green(0, 1, 0, 1), blue(0, 0, 1, 1);
    v.add_window(4.5f, 10.5f, 0.5f, 1, kW, kW, red);
    v.add_window(20.5f, 10.5f, 0.5f, 1, kW, kW, green);
    v.add_window(20.5f, 30.5f, 0.5f, 1, kW, kW, blue);
    std::vector<TestDraw> d = single_draw(v, Primitive::LineLoop);
    d[0].setup.shade_model = ShadeModel::Flat;
    Framebuffer fb(kW, kW);
    render(fb, d);
    EXPECT_EQ(pixel(fb, 10, 10), (Rgba{0, 255, 0, 255}));  // 0 -> 1: vertex 1
    EXPECT_EQ(pixel(fb, 20, 20), (Rgba{0, 0, 255, 255}));  // 1 -> 2: vertex 2
    EXPECT_EQ(pixel(fb, 12, 20), (Rgba{255, 0, 0, 255}));  // 2 -> 0 closes the loop: vertex 0
}

TEST(Lines, DepthIsLinearAndColorsInterpolateAlongTheLine) {
    VertexSoup v;
    v.add_window(0.5f, 20.25f, 0.0f, 1, kW, kW, {0, 0, 0, 1});
    v.add_window(64.5f, 30.75f, 1.0f, 1, kW, kW, {1, 1, 1, 1});
    std::vector<TestDraw> d = single_draw(v, Primitive::Lines);
    d[0].setup.line_width = 5;
    d[0].setup.depth_func = CompareFunc::Always;
    Framebuffer fb(kW, kW);
    render(fb, d);
    const PixelSet drawn = covered(fb);
    for (auto [x, y] : drawn) {
        const float t = float(x) / 64.0f;  // along x only, across the width constant
        EXPECT_NEAR(fb.depth()[y * kW + x], t, 1e-6f);
        EXPECT_NEAR(pixel(fb, x, y).r, t * 255.0f, 0.51f);
    }
    EXPECT_EQ(drawn.size(), std::size_t(64 * 5));
}

// ---- clipping, guard band, bad input -------------------------------------------------

// The visible part of a line crossing the eye plane (w <= 0 at one end) is
// what the line clipped at the near plane by hand draws.
TEST(Lines, CrossingTheEyePlaneClipsToTheVisiblePart) {
    for (float w_behind : {-1.0f, 0.0f, -1e-7f}) {
        const glm::vec4 a(-0.5f, -0.3f, 0.2f, 1.0f), b(0.9f, 0.7f, -2.0f, w_behind);
        // Near plane z = -w: d = z + w.
        const double da = double(a.z) + a.w, db = double(b.z) + b.w;
        const double t = da / (da - db);
        ASSERT_GT(t, 0.0);
        glm::vec4 c;
        for (int k = 0; k < 4; ++k) c[k] = float(double(a[k]) + t * (double(b[k]) - double(a[k])));
        const auto draw_clip = [](glm::vec4 p, glm::vec4 q) {
            VertexSoup v;
            v.add(p, glm::vec4(1));
            v.add(q, glm::vec4(1));
            std::vector<TestDraw> d = single_draw(v, Primitive::Lines);
            d[0].setup.line_width = 3;
            Framebuffer fb(kW, kW);
            const FrameStats s = render(fb, d);
            return std::make_pair(covered(fb), s);
        };
        const auto [crossing, stats] = draw_clip(a, b);
        const auto [by_hand, unused] = draw_clip(a, c);
        EXPECT_FALSE(crossing.empty());
        EXPECT_EQ(crossing, by_hand);
        EXPECT_EQ(stats.triangles_clipped, 1u);
        EXPECT_EQ(stats.triangles_drawn, 1u);
    }
}

TEST(Lines, EndPointsFarOffScreen) {
    // 1e6 pixels beyond both sides: inside the guard band, drawn unclipped;
    // and 1e8 pixels: clipped to the guard band first. Slope 1/4e6 per pixel:
    // inside the viewport the rows are those of the reference line.
    for (float far : {1e6f, 1e8f})
        for (int w : {1, 4, 64}) {
            const glm::vec2 a(-far, 20.3f), b(far, 40.3f);
            const Drawn d = draw_window(Primitive::Lines, {{a, 0.5f}, {b, 0.5f}}, w);
            PixelSet want;
            for (int x = 0; x < kW; ++x) {
                const double y = 30.3 + (x + 0.5) * 20.0 / (2.0 * far);  // the line at the column's center
                for (int r = 0; r < kW; ++r)
                    if (std::abs(r + 0.5 - y) < w / 2.0) want.insert({x, r});
            }
            EXPECT_EQ(d.pixels, want) << "far " << far << " width " << w;
        }
}

TEST(Lines, WideLinesAndPointsAtTheGuardBandEdgeDoNotOverflow) {
    // Lines along the guard band's edge, far outside the viewport, and across
    // it, at the largest width: nothing overflows (UBSan), the visible ones draw.
    const float g = float(detail::kGuardBandPixels);
    for (float y : {-g + 1.0f, g - 1.0f, -2.0f * g, 2.0f * g}) {
        const Drawn d = draw_window(Primitive::Lines, {{-2.0f * g, y, 0.5f}, {2.0f * g, y + 0.5f, 0.5f}}, 64);
        EXPECT_TRUE(d.pixels.empty());
    }
    const Drawn across = draw_window(Primitive::Lines, {{-g + 0.5f, 32.0f, 0.5f}, {g - 0.5f, 32.0f, 0.5f}}, 64);
    EXPECT_EQ(across.pixels.size(), std::size_t(kW * kW));
    const Drawn diagonal = draw_window(Primitive::LineStrip, {{-g, -g, 0.5f}, {g, g, 0.5f}, {-g, g, 0.5f}}, 64);
    EXPECT_FALSE(diagonal.pixels.empty());
}

TEST(PointsLines, NonFiniteVerticesAreDroppedAndCounted) {
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    for (Primitive prim : {Primitive::Points, Primitive::Lines}) {
        VertexSoup v;
        v.add({0.1f, 0.1f, 0, 1}, glm::vec4(1));
        v.add({nan, 0.1f, 0, 1}, glm::vec4(1));
        v.add({0.3f, inf, 0, 1}, glm::vec4(1));
        v.add({-0.3f, 0.2f, 0, 1}, glm::vec4(1));
        std::vector<TestDraw> d = single_draw(v, prim);
        Framebuffer fb(kW, kW);
        const FrameStats s = render(fb, d);
        if (prim == Primitive::Points) {
            EXPECT_EQ(s.triangles_in, 4u);
            EXPECT_EQ(s.triangles_dropped, 2u);
            EXPECT_EQ(s.triangles_drawn, 2u);
            EXPECT_EQ(covered(fb).size(), 2u);
        } else {
            EXPECT_EQ(s.triangles_in, 2u);
            EXPECT_EQ(s.triangles_dropped, 2u);
            EXPECT_TRUE(covered(fb).empty());
        }
    }
}

TEST(PointsLines, SameBytesAtEveryTileSizeAndSimdLevel) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> pos(-8.0f, 72.0f), col(0.0f, 1.0f);
    std::vector<glm::vec3> pts;
    std::vector<glm::vec4> colors;
    for (int i = 0; i < 60; ++i) {
        pts.push_back({pos(rng), pos(rng), col(rng)});
        colors.push_back({col(rng), col(rng), col(rng), 1.0f});
    }
    for (Primitive prim : {Primitive::Points, Primitive::LineStrip})
        for (SimdLevel level : supported_levels()) {
            std::vector<std::uint8_t> first;
            for (int tile : {16, 64, 256}) {
                VertexSoup v;
                for (std::size_t i = 0; i < pts.size(); ++i)
                    v.add_window(pts[i].x, pts[i].y, pts[i].z, 1.0f, kW, kW, colors[i]);
                std::vector<TestDraw> d = single_draw(v, prim);
                d[0].setup.point_size = d[0].setup.line_width = 7;
                RenderOptions o;
                o.level = level;
                o.tile_size = tile;
                Framebuffer fb(kW, kW);
                render(fb, d, o);
                if (first.empty()) first = bytes(fb);
                else EXPECT_EQ(bytes(fb), first) << "tile " << tile;
            }
    }
}

}  // namespace
}  // namespace tessera::test
