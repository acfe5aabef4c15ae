// Viewport, depth range and polygon offset (state.h) end to end through the
// public API, against values computed here from the formulas of state.h.
#include "quad_draw.h"
#include "support/simd_levels.h"

#include <tessera/tessera.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <vector>

namespace {

using namespace tessera;
using Rgba = std::array<std::uint8_t, 4>;

using pipeline_test::pixel;
using pipeline_test::Quad;

constexpr Rgba kClear{0, 0, 0, 0};
constexpr Rgba kRed{255, 0, 0, 255};

Framebuffer draw_one(Device& device, const Draw& d, int w, int h, FrameStats* stats = nullptr) {
    Frame frame;
    frame.clear_color = {0, 0, 0, 0};
    frame.draws.push_back(d);
    Framebuffer fb(w, h);
    device.submit(frame, fb, stats).wait();
    return fb;
}

// The pixels of fb that are not kClear.
std::vector<std::array<int, 2>> drawn_pixels(const Framebuffer& fb) {
    std::vector<std::array<int, 2>> v;
    for (int y = 0; y < fb.height(); ++y)
        for (int x = 0; x < fb.width(); ++x)
            if (pixel(fb, x, y) != kClear) v.push_back({x, y});
    return v;
}

// Every pixel of [x0, x1) x [y0, y1) is `inside`, every other one kClear.
void expect_rect(const Framebuffer& fb, int x0, int y0, int x1, int y1, Rgba inside) {
    for (int y = 0; y < fb.height(); ++y)
        for (int x = 0; x < fb.width(); ++x) {
            const bool in = x >= x0 && x < x1 && y >= y0 && y < y1;
            ASSERT_EQ(pixel(fb, x, y), in ? inside : kClear) << "pixel " << x << "," << y;
        }
}

TEST(Viewport, TheDefaultAndTheExplicitWholeFramebufferGiveTheSameBytes) {
    // A smooth, perspective, depth-tested mesh: any change of the window
    // transform's arithmetic would move some bytes.
    std::vector<glm::vec4> pos, col;
    std::vector<std::uint32_t> idx;
    for (int i = 0; i < 40; ++i) {
        const float a = float(i) * 0.37f;
        pos.push_back({std::sin(a) * 1.3f, std::cos(a * 1.7f) * 1.2f, std::sin(a * 0.3f) * 0.9f, 1.0f + 0.3f * std::cos(a)});
        col.push_back({std::fmod(a, 1.0f), std::fmod(a * 0.7f, 1.0f), 0.5f, 1.0f});
    }
    for (std::uint32_t i = 0; i + 2 < 40; ++i) idx.insert(idx.end(), {i, i + 1, i + 2});
    Draw d;
    d.mesh.positions = pos.data();
    d.mesh.colors = col.data();
    d.mesh.vertex_count = pos.size();
    d.mesh.indices = idx.data();
    d.mesh.index_count = idx.size();
    d.state.lighting = false;
    for (SimdLevel level : test::supported_levels()) {
        Device device(DeviceOptions{.threads = 1, .simd = level});
        const Framebuffer a = draw_one(device, d, 61, 47);
        Draw explicit_vp = d;
        explicit_vp.state.viewport = Viewport{0, 0, 61, 47, 0.0f, 1.0f};
        const Framebuffer b = draw_one(device, explicit_vp, 61, 47);
        ASSERT_EQ(a.read_rgba8_top_down(), b.read_rgba8_top_down()) << to_string(level);
        ASSERT_EQ(std::memcmp(a.depth(), b.depth(), 61 * 47 * sizeof(float)), 0) << to_string(level);
        ASSERT_GT(drawn_pixels(a).size(), 100u);
    }
}

TEST(Viewport, MapsNormalizedDeviceCoordinatesToItsRectangle) {
    Device device;
    const Quad q;  // the whole NDC square
    Draw d = q.draw({1, 0, 0, 1});
    d.state.viewport = Viewport{3, 2, 10, 6};
    expect_rect(draw_one(device, d, 16, 12), 3, 2, 13, 8, kRed);
    // The quad [0, 0.5] x [-1, 0] of NDC: x_w = (x + 1) * 5 + 3 in [8, 10.5]
    // (the center 10.5 lies on its right edge: not covered), y_w in [2, 5].
    const Quad part(0.0f, {0.0f, -1.0f}, {0.5f, 0.0f});
    Draw p = part.draw({1, 0, 0, 1});
    p.state.viewport = Viewport{3, 2, 10, 6};
    expect_rect(draw_one(device, p, 16, 12), 8, 2, 10, 5, kRed);
}

TEST(Viewport, MayExceedTheFramebufferOnEverySide) {
    Device device;
    // x_w = (x + 1) * 16 - 8, y_w = (y + 1) * 12 - 6: the NDC square covers
    // [-8, 24) x [-6, 18), the framebuffer only [0, 16) x [0, 12) of it.
    const Quad q;
    Draw d = q.draw({1, 0, 0, 1});
    d.state.viewport = Viewport{-8, -6, 32, 24};
    expect_rect(draw_one(device, d, 16, 12), 0, 0, 16, 12, kRed);
    // NDC [0.25, 0.75] x [-0.75, -0.25] -> [12, 20) x [-3, 3): cut by the framebuffer.
    const Quad part(0.0f, {0.25f, -0.75f}, {0.75f, -0.25f});
    Draw p = part.draw({1, 0, 0, 1});
    p.state.viewport = d.state.viewport;
    expect_rect(draw_one(device, p, 16, 12), 12, 0, 16, 3, kRed);
}

TEST(Viewport, WidePointsAndLinesAreCutToTheViewport) {
    // A 9-pixel point at the viewport's corner: its square reaches 4 pixels
    // beyond the viewport, which llvmpipe (and tessera) does not draw.
    Device device;
    const glm::vec4 center{0.99f, 0.99f, 0.0f, 1.0f};
    Draw d;
    d.mesh.positions = &center;
    d.mesh.vertex_count = 1;
    d.mesh.primitive = Primitive::Points;
    d.state.lighting = false;
    d.state.point_size = 9.0f;
    d.state.viewport = Viewport{4, 4, 20, 20};
    // x_w = 1.99 * 10 + 4 = 23.9: the square covers pixels 19..27 by the
    // point rule, the viewport keeps 19..23.
    const Framebuffer fb = draw_one(device, d, 32, 32);
    expect_rect(fb, 19, 19, 24, 24, Rgba{255, 255, 255, 255});
}

TEST(Viewport, OffTheFramebufferOrEmptyDrawsNothing) {
    Device device;
    const Quad q;
    for (const Viewport& v : {Viewport{16, 0, 10, 10}, Viewport{-10, 0, 10, 10}, Viewport{0, 12, 4, 4},
                              Viewport{2, 2, 0, 5}, Viewport{2, 2, 5, 0}, Viewport{-2000000000, 0, 16384, 16384}}) {
        Draw d = q.draw({1, 0, 0, 1});
        d.state.viewport = v;
        FrameStats st;
        const Framebuffer fb = draw_one(device, d, 16, 12, &st);
        EXPECT_TRUE(drawn_pixels(fb).empty()) << v.x << "," << v.y << " " << v.width << "x" << v.height;
        EXPECT_EQ(st.draws_rejected, 1u);
    }
}

TEST(Viewport, LargeOffsetsKeepTheSnappedCoordinatesInRange) {
    // The largest viewport at the most negative offset that still touches
    // the framebuffer, and a triangle far into the guard band.
    Device device;
    const std::array<glm::vec4, 3> tri{glm::vec4{-1, -1, 0, 1}, glm::vec4{200, -1, 0, 1}, glm::vec4{-1, 200, 0, 1}};
    const std::array<std::uint32_t, 3> idx{0, 1, 2};
    Draw d;
    d.mesh.positions = tri.data();
    d.mesh.vertex_count = 3;
    d.mesh.indices = idx.data();
    d.mesh.index_count = 3;
    d.state.lighting = false;
    d.state.viewport = Viewport{-16383, -16383, 16384, 16384};
    // NDC (-1, -1) is window (-16383, -16383) and (1, 1) is (1, 1): of the
    // framebuffer, only pixel (0, 0) is in the viewport, and the triangle
    // covers it.
    const Framebuffer fb = draw_one(device, d, 16, 12);
    expect_rect(fb, 0, 0, 1, 1, Rgba{255, 255, 255, 255});
}

TEST(Viewport, InvalidValuesAreRejectedByName) {
    Device device;
    const Quad q;
    Framebuffer fb(8, 8);
    for (const Viewport& v : {Viewport{0, 0, -1, 5}, Viewport{0, 0, 5, -2}, Viewport{0, 0, 16385, 5},
                              Viewport{0, 0, 5, 5, -0.1f, 1.0f}, Viewport{0, 0, 5, 5, 0.0f, NAN}}) {
        Frame frame;
        frame.draws.push_back(q.draw({1, 0, 0, 1}));
        frame.draws.back().state.viewport = v;
        try {
            device.submit(frame, fb).wait();
            ADD_FAILURE() << "viewport " << v.width << "x" << v.height << " was accepted";
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find("state.viewport"), std::string::npos) << e.what();
        }
    }
}

// z_w as state.h defines it, in float.
float window_z(float z_ndc, float n, float f) { return ((z_ndc + 1.0f) * 0.5f) * (f - n) + n; }

TEST(DepthRange, MapsWindowDepthAndReversesWithNearAboveFar) {
    for (SimdLevel level : test::supported_levels()) {
        Device device(DeviceOptions{.simd = level});
        for (const std::array<float, 2>& range : {std::array<float, 2>{0.2f, 0.6f}, {1.0f, 0.0f}, {0.5f, 0.5f}}) {
            for (float z_ndc : {-0.5f, 0.0f, 0.75f}) {
                const Quad q(z_ndc);
                Draw d = q.draw({1, 0, 0, 1});
                d.state.depth_func = CompareFunc::Always;
                d.state.viewport.depth_near = range[0];
                d.state.viewport.depth_far = range[1];
                const Framebuffer fb = draw_one(device, d, 16, 8);
                ASSERT_EQ(fb.depth()[3 * 16 + 5], window_z(z_ndc, range[0], range[1]))
                    << to_string(level) << " range " << range[0] << ".." << range[1] << " z " << z_ndc;
            }
        }
    }
}

TEST(DepthRange, TheDepthTestComparesTheMappedValues) {
    // Two quads at the same NDC depth, the second with a nearer range: it wins
    // under Less; with the default range it would not.
    Device device;
    const Quad q(0.0f);
    Frame frame;
    frame.clear_color = {0, 0, 0, 0};
    frame.draws.push_back(q.draw({1, 0, 0, 1}));
    Draw nearer = q.draw({0, 0, 1, 1});
    nearer.state.viewport.depth_near = 0.0f;
    nearer.state.viewport.depth_far = 0.5f;
    frame.draws.push_back(nearer);
    Draw same = q.draw({0, 1, 0, 1});  // default range: equal depth, fails Less
    frame.draws.push_back(same);
    Framebuffer fb(16, 8);
    device.submit(frame, fb).wait();
    EXPECT_EQ(pixel(fb, 4, 4), (Rgba{0, 0, 255, 255}));
    EXPECT_EQ(fb.depth()[4 * 16 + 4], 0.25f);
}

// A quad whose NDC z goes from -1 at x = -1 to +1 at x = +1: window z from 0
// to 1 across the framebuffer's width, slope 1 / width per pixel.
Quad sloped_quad() {
    return Quad(std::array<glm::vec4, 4>{glm::vec4{-1, -1, -1, 1}, glm::vec4{1, -1, 1, 1}, glm::vec4{1, 1, 1, 1},
                                         glm::vec4{-1, 1, -1, 1}});
}

TEST(PolygonOffset, AddsFactorTimesTheSlopePlusUnitsTimesTheFloatDepthResolution) {
    // Both triangles of the quad reach z_w = 1: r = 2^(0 - 23).
    constexpr int kW = 64, kH = 8;
    for (SimdLevel level : test::supported_levels()) {
        Device device(DeviceOptions{.simd = level});
        const Quad q = sloped_quad();
        Draw plain = q.draw({1, 0, 0, 1});
        plain.state.depth_func = CompareFunc::Always;
        const Framebuffer a = draw_one(device, plain, kW, kH);
        for (const std::array<float, 2>& fu : {std::array<float, 2>{1.0f, 0.0f}, {0.0f, 1000.0f}, {-2.0f, -3000.0f}}) {
            Draw offset = plain;
            offset.state.polygon_offset = PolygonOffset{true, fu[0], fu[1]};
            const Framebuffer b = draw_one(device, offset, kW, kH);
            const double want = fu[0] * (1.0 / kW) + fu[1] * std::ldexp(1.0, -23);
            for (int x : {20, 31, 40}) {
                const float za = a.depth()[4 * kW + x], zb = b.depth()[4 * kW + x];
                ASSERT_NEAR(double(zb) - double(za), want, 1e-7)
                    << to_string(level) << " factor " << fu[0] << " units " << fu[1] << " x " << x;
            }
        }
    }
}

TEST(PolygonOffset, LetsACoplanarDecalPassTheDepthTest) {
    // z_w = 0.6: r = 2^-24, one float step there, so one unit is enough.
    Device device;
    const Quad q(0.2f);
    for (bool offset : {false, true}) {
        Frame frame;
        frame.clear_color = {0, 0, 0, 0};
        frame.draws.push_back(q.draw({1, 0, 0, 1}));
        Draw decal = q.draw({0, 1, 0, 1});
        decal.state.polygon_offset = PolygonOffset{offset, 0.0f, -1.0f};
        frame.draws.push_back(decal);
        Framebuffer fb(16, 8);
        device.submit(frame, fb).wait();
        EXPECT_EQ(pixel(fb, 7, 3), (offset ? Rgba{0, 255, 0, 255} : kRed)) << "offset " << offset;
    }
}

TEST(PolygonOffset, DoesNotMovePointsOrLines) {
    Device device;
    const std::array<glm::vec4, 2> line{glm::vec4{-1, 0.1f, 0.2f, 1}, glm::vec4{1, 0.1f, 0.2f, 1}};
    Draw d;
    d.mesh.positions = line.data();
    d.mesh.vertex_count = 2;
    d.mesh.primitive = Primitive::Lines;
    d.state.lighting = false;
    d.state.depth_func = CompareFunc::Always;
    const Framebuffer a = draw_one(device, d, 16, 8);
    d.state.polygon_offset = PolygonOffset{true, 4.0f, 1e6f};
    const Framebuffer b = draw_one(device, d, 16, 8);
    ASSERT_FALSE(drawn_pixels(a).empty());
    EXPECT_EQ(std::memcmp(a.depth(), b.depth(), 16 * 8 * sizeof(float)), 0);
}

TEST(PolygonOffset, NonFiniteValuesAreRejected) {
    Device device;
    const Quad q;
    Framebuffer fb(8, 8);
    Frame frame;
    frame.draws.push_back(q.draw({1, 0, 0, 1}));
    frame.draws.back().state.polygon_offset = PolygonOffset{true, INFINITY, 0.0f};
    EXPECT_THROW(device.submit(frame, fb).wait(), Error);
}

}  // namespace
