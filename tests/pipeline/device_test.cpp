// The public API end to end: device options, submission, fences, errors.
#include "quad_draw.h"

#include <tessera/tessera.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <vector>

namespace {

using tessera::Device;
using tessera::DeviceOptions;
using tessera::Draw;
using tessera::Frame;
using tessera::Framebuffer;

using FullScreenQuad = pipeline_test::Quad;  // by default the whole viewport at depth 0
using pipeline_test::pixel;

// submit() keeps a pointer to the frame, so it takes no temporary one
// (api_misuse.cpp checks the diagnostic, and that a dropped fence warns).
template <class F>
concept Submittable = requires(Device& device, F&& frame, Framebuffer& fb) {
    device.submit(static_cast<F&&>(frame), fb);
};
static_assert(Submittable<Frame&> && Submittable<const Frame&>);
static_assert(!Submittable<Frame> && !Submittable<const Frame>, "a temporary Frame would dangle");

TEST(Device, ClearOnlyFrameFillsTheClearColor) {
    Device device;
    Framebuffer fb(37, 23);
    Frame frame;
    frame.clear_color = {0.3f, 1.5f, -1.0f, 1.0f};  // clamped; 0.3 -> 76 (round half even of 76.5)
    device.submit(frame, fb).wait();
    for (int y = 0; y < fb.height(); ++y)
        for (int x = 0; x < fb.width(); ++x) {
            const auto p = pixel(fb, x, y);
            ASSERT_EQ(p[0], 76);
            ASSERT_EQ(p[1], 255);
            ASSERT_EQ(p[2], 0);
            ASSERT_EQ(p[3], 255);
        }
}

TEST(Device, FullScreenQuadCoversEveryPixelOnce) {
    Device device;
    Framebuffer fb(100, 70);
    FullScreenQuad quad;
    Frame frame;
    frame.draws.push_back(quad.draw({0.0f, 0.5f, 1.0f, 1.0f}));
    tessera::FrameStats stats;
    device.submit(frame, fb, &stats).wait();
    EXPECT_EQ(stats.triangles_in, 2u);
    EXPECT_EQ(stats.triangles_drawn, 2u);
    EXPECT_EQ(stats.pixels_shaded, 100u * 70u);
    for (int y = 0; y < fb.height(); ++y)
        for (int x = 0; x < fb.width(); ++x) ASSERT_EQ(pixel(fb, x, y)[2], 255) << x << "," << y;
}

TEST(Device, FramesInFlightOnTwoFramebuffers) {
    Device device(DeviceOptions{2, 32});
    Framebuffer a(64, 64), b(64, 64);
    FullScreenQuad quad;
    Frame fa, fb_frame;
    fa.draws.push_back(quad.draw({1, 0, 0, 1}));
    fb_frame.draws.push_back(quad.draw({0, 1, 0, 1}));
    tessera::Fence f1 = device.submit(fa, a);
    tessera::Fence f2 = device.submit(fb_frame, b);
    f2.wait();
    EXPECT_TRUE(f1.ready());  // frames complete in submission order
    f1.wait();
    EXPECT_EQ(pixel(a, 10, 10)[0], 255);
    EXPECT_EQ(pixel(b, 10, 10)[1], 255);
    device.finish();
}

TEST(Device, CallerOwnedMemoryWithStride) {
    Device device;
    const int w = 20, h = 10;
    const std::size_t stride = 4 * w + 12;
    std::vector<std::uint8_t> memory(stride * h, 0xAB);
    std::vector<float> depth(static_cast<std::size_t>(w) * h);
    Framebuffer fb(w, h, tessera::PixelFormat::RGBA8, memory.data(), stride, depth.data());
    Frame frame;
    frame.clear_color = {0, 0, 1, 1};
    device.submit(frame, fb).wait();
    for (int y = 0; y < h; ++y) {
        EXPECT_EQ(memory[y * stride + 2], 255);
        EXPECT_EQ(memory[y * stride + 4 * w], 0xAB) << "padding past the row must be untouched";
    }
}

TEST(Device, BadOptionsAreReportedAtConstruction) {
    EXPECT_THROW(Device(DeviceOptions{0, 48}), tessera::Error);
    EXPECT_THROW(Device(DeviceOptions{0, 8}), tessera::Error);
    EXPECT_THROW(Device(DeviceOptions{-1, 64}), tessera::Error);
    EXPECT_THROW(Framebuffer(0, 10), tessera::Error);
    EXPECT_THROW(Framebuffer(16385, 10), tessera::Error);
}

TEST(Device, BadDrawsAreReportedAtSubmit) {
    Device device;
    Framebuffer fb(8, 8);
    FullScreenQuad quad;
    std::array<std::uint32_t, 3> bad{0, 1, 9};
    Frame frame;
    Draw d = quad.draw({1, 1, 1, 1});
    d.mesh.indices = bad.data();
    d.mesh.index_count = bad.size();
    frame.draws.push_back(d);
    try {
        device.submit(frame, fb).wait();
        FAIL() << "expected an error";
    } catch (const tessera::Error& e) {
        EXPECT_NE(std::string(e.what()).find("indices[2]"), std::string::npos) << e.what();
    }
    frame.draws[0] = quad.draw({1, 1, 1, 1});
    frame.draws[0].state.light_count = 9;
    EXPECT_THROW(device.submit(frame, fb).wait(), tessera::Error);
}

// The limits users must respect are public constants, and the ones enforced.
TEST(Device, PublicLimitsAreTheOnesEnforced) {
    using namespace tessera;
    EXPECT_NO_THROW(Framebuffer(Framebuffer::kMaxSize, 1, false));
    EXPECT_THROW(Framebuffer(1, Framebuffer::kMaxSize + 1, false), Error);

    Device device;
    Framebuffer fb(8, 8);
    FullScreenQuad quad;
    Frame frame;
    frame.draws.push_back(quad.draw({1, 1, 1, 1}));
    const DrawState at_limits = [&] {
        DrawState s = frame.draws[0].state;
        s.point_size = kMaxPointSize;
        s.line_width = kMaxLineWidth;
        s.light_count = kMaxLights;
        s.clip_plane_count = kMaxClipPlanes;  // (0, 0, 0, 0) planes keep everything
        return s;
    }();
    frame.draws[0].state = at_limits;
    EXPECT_NO_THROW(device.submit(frame, fb).wait());
    const auto expect_rejected = [&](auto change) {
        frame.draws[0].state = at_limits;
        change(frame.draws[0].state);
        EXPECT_THROW(device.submit(frame, fb).wait(), Error);
    };
    expect_rejected([](DrawState& s) { s.point_size = std::nextafter(kMaxPointSize, INFINITY); });
    expect_rejected([](DrawState& s) { s.point_size = std::nextafter(kMinPointSize, 0.0f); });
    expect_rejected([](DrawState& s) { s.line_width = std::nextafter(kMaxLineWidth, INFINITY); });
    expect_rejected([](DrawState& s) { s.line_width = std::nextafter(kMinLineWidth, 0.0f); });
    expect_rejected([](DrawState& s) { s.light_count = kMaxLights + 1; });
    expect_rejected([](DrawState& s) { s.clip_plane_count = kMaxClipPlanes + 1; });
}

TEST(Device, TexturedDrawWithoutTexcoordsIsAnError) {
    Device device;
    Framebuffer fb(8, 8);
    FullScreenQuad quad;
    const std::uint8_t texel[4] = {1, 2, 3, 4};
    const tessera::Texture texture(1, 1, texel);
    Frame frame;
    frame.draws.push_back(quad.draw({1, 1, 1, 1}));
    frame.draws[0].state.texture_unit.texture = &texture;
    try {
        device.submit(frame, fb).wait();
        FAIL() << "expected an error";
    } catch (const tessera::Error& e) {
        EXPECT_STREQ(e.what(), "draws[0]: state.texture_unit.texture is set but mesh.texcoords is null (a textured "
                               "draw needs texture coordinates)");
    }
    frame.draws[0].state.texture_unit.texture = nullptr;  // untextured: texcoords not needed
    EXPECT_NO_THROW(device.submit(frame, fb).wait());
    frame.draws[0].state.texture_unit.mag_filter = tessera::TextureFilter::LinearMipmapLinear;
    EXPECT_THROW(device.submit(frame, fb).wait(), tessera::Error);
}

TEST(Device, NonFiniteTrianglesAreDroppedAndCounted) {
    Device device;
    Framebuffer fb(16, 16);
    FullScreenQuad quad;
    quad.positions[3].x = std::numeric_limits<float>::quiet_NaN();  // only the second triangle uses vertex 3
    Frame frame;
    frame.draws.push_back(quad.draw({1, 1, 1, 1}));
    tessera::FrameStats stats;
    device.submit(frame, fb, &stats).wait();
    EXPECT_EQ(stats.triangles_in, 2u);
    EXPECT_EQ(stats.triangles_dropped, 1u);
    EXPECT_EQ(stats.triangles_drawn, 1u);
    EXPECT_GT(stats.pixels_shaded, 0u);
    EXPECT_LT(stats.pixels_shaded, 16u * 16u);
}

TEST(Device, EverySimdLevelTheCpuHasCanBeChosen) {
    const tessera::SimdLevel best = tessera::detect_simd_level();
    for (auto level : {tessera::SimdLevel::Scalar, tessera::SimdLevel::SSE4, tessera::SimdLevel::AVX2,
                       tessera::SimdLevel::AVX512}) {
        DeviceOptions o;
        o.simd = level;
        if (static_cast<int>(level) > static_cast<int>(best)) {
            EXPECT_THROW(Device{o}, tessera::Error);
            continue;
        }
        Device device(o);
        EXPECT_EQ(device.simd(), level);
    }
}

}  // namespace

namespace {

// Renders a frame with a quad of a known color into a target of `format`.
std::vector<std::uint8_t> render_quad_into(tessera::PixelFormat format, std::vector<std::uint8_t>& memory,
                                           std::size_t stride, bool clear) {
    Device device;
    const int w = 9, h = 7;
    Framebuffer fb(w, h, format, memory.data(), stride, nullptr);
    FullScreenQuad quad;
    Frame frame;
    frame.clear = clear;
    frame.clear_color = {0.0f, 0.0f, 0.0f, 1.0f};
    Draw d = quad.draw({0.2f, 0.6f, 1.0f, 0.5f});
    d.state.blend = tessera::BlendMode::Add;
    frame.draws.push_back(d);
    device.submit(frame, fb).wait();
    return fb.read_rgba8_top_down();
}

TEST(Device, EveryPixelFormatHoldsTheSameEightBitColors) {
    const int w = 9, h = 7;
    // round(0.2 * 255) = 51, round(0.6 * 255) = 153, 255, round(0.5 * 255) = 128 (half to even: 127.5 -> 128)
    const std::uint8_t expected[4] = {51, 153, 255, 255};  // alpha: 0.5 added to the cleared 1.0, saturated
    for (auto format : {tessera::PixelFormat::RGBA8, tessera::PixelFormat::BGRA8, tessera::PixelFormat::RGBA32F}) {
        const std::size_t stride = tessera::bytes_per_pixel(format) * w + 8;
        std::vector<std::uint8_t> memory(stride * h, 0);
        const auto rgba = render_quad_into(format, memory, stride, true);
        for (int i = 0; i < w * h; ++i)
            for (int c = 0; c < 4; ++c) ASSERT_EQ(rgba[4 * i + c], expected[c]) << "format " << int(format);
        const std::uint8_t* p = memory.data();
        if (format == tessera::PixelFormat::BGRA8) {
            EXPECT_EQ(p[0], 255);
            EXPECT_EQ(p[2], 51);
        } else if (format == tessera::PixelFormat::RGBA32F) {
            float r;
            std::memcpy(&r, p, 4);
            EXPECT_EQ(r, 51.0f / 255.0f);
        }
        EXPECT_EQ(memory[tessera::bytes_per_pixel(format) * w], 0) << "row padding untouched";
    }
}

TEST(Device, BlendingReadsTheTargetInItsOwnFormat) {
    // Without a clear, an additive draw adds to what the caller's buffer holds.
    const int w = 9, h = 7;
    const std::size_t stride = 16 * w;
    std::vector<std::uint8_t> memory(stride * h);
    for (std::size_t i = 0; i < memory.size() / 4; ++i) {
        const float v = 0.25f;  // 63.75 -> 64 as 8 bits
        std::memcpy(memory.data() + 4 * i, &v, 4);
    }
    const auto rgba = render_quad_into(tessera::PixelFormat::RGBA32F, memory, stride, false);
    EXPECT_EQ(rgba[0], 64 + 51);
    EXPECT_EQ(rgba[1], 64 + 153);
    EXPECT_EQ(rgba[2], 255);
}

TEST(Device, WithoutADepthBufferTheDepthTestAlwaysPasses) {
    Device device;
    std::vector<std::uint8_t> memory(4 * 8 * 8);
    Framebuffer fb(8, 8, tessera::PixelFormat::RGBA8, memory.data(), 4 * 8, nullptr);
    FullScreenQuad near_quad, far_quad;
    for (auto& p : far_quad.positions) p.z = 0.5f;  // drawn second, farther: wins without a depth buffer
    Frame frame;
    frame.draws.push_back(near_quad.draw({1, 0, 0, 1}));
    frame.draws.push_back(far_quad.draw({0, 1, 0, 1}));
    device.submit(frame, fb).wait();
    EXPECT_EQ(pixel(fb, 4, 4)[1], 255);
    EXPECT_EQ(pixel(fb, 4, 4)[0], 0);
}

TEST(Device, FramebufferStrideMustHoldARow) {
    std::vector<std::uint8_t> memory(1024);
    EXPECT_THROW(Framebuffer(8, 2, tessera::PixelFormat::RGBA32F, memory.data(), 64, nullptr), tessera::Error);
    EXPECT_NO_THROW(Framebuffer(8, 2, tessera::PixelFormat::RGBA32F, memory.data(), 128, nullptr));
}

}  // namespace

namespace {

TEST(Device, MeshBufferOwnsItsCopy) {
    FullScreenQuad quad;
    Draw d = quad.draw({1, 1, 0, 1});
    const tessera::MeshBuffer copy = tessera::MeshBuffer::copy_of(d.mesh);
    quad.positions.fill(glm::vec4(0.0f));  // the caller's arrays change: the copy must not
    d.mesh = copy.view();
    Device device;
    Framebuffer fb(8, 8);
    Frame frame;
    frame.draws.push_back(d);
    tessera::FrameStats stats;
    device.submit(frame, fb, &stats).wait();
    EXPECT_EQ(stats.pixels_shaded, 64u);
    EXPECT_EQ(copy.indices.size(), 6u);
    EXPECT_TRUE(copy.normals.empty());
}

}  // namespace

namespace {

TEST(Device, DrawsOutsideTheFrustumAreRejectedBeforeShading) {
    Device device;
    Framebuffer fb(16, 16);
    FullScreenQuad inside, behind;
    for (auto& p : behind.positions) p.z = 2.0f;  // beyond the far plane (z > w)
    Frame frame;
    frame.draws.push_back(behind.draw({1, 0, 0, 1}));
    frame.draws.push_back(inside.draw({0, 1, 0, 1}));
    tessera::FrameStats stats;
    device.submit(frame, fb, &stats).wait();
    EXPECT_EQ(stats.draws_rejected, 1u);
    ASSERT_EQ(stats.draw_kernels.size(), 2u);
    EXPECT_NE(stats.draw_kernels[0].find("rejected"), std::string::npos) << stats.draw_kernels[0];
    EXPECT_EQ(stats.draw_kernels[1].find("rejected"), std::string::npos) << stats.draw_kernels[1];
    EXPECT_EQ(stats.triangles_drawn, 2u);
    EXPECT_EQ(pixel(fb, 8, 8)[1], 255);
}

TEST(Device, GenericKernelsDrawTheSameBytes) {
    Framebuffer a(32, 32), b(32, 32);
    FullScreenQuad quad;
    Frame frame;
    Draw d = quad.draw({0.3f, 0.6f, 0.9f, 1.0f});
    d.state.lighting = true;
    d.state.light_count = 1;
    frame.draws.push_back(d);
    tessera::FrameStats specialized, generic;
    Device(DeviceOptions{}).submit(frame, a, &specialized).wait();
    DeviceOptions o;
    o.generic_kernels = true;
    Device(o).submit(frame, b, &generic).wait();
    EXPECT_TRUE(a.read_rgba8_top_down() == b.read_rgba8_top_down());
    ASSERT_EQ(generic.draw_kernels.size(), 1u);
    EXPECT_NE(generic.draw_kernels[0].find("generic"), std::string::npos) << generic.draw_kernels[0];
    EXPECT_NE(specialized.draw_kernels[0], generic.draw_kernels[0]);
}

}  // namespace

namespace {

TEST(Device, RunsInACallerOwnedArena) {
    tbb::task_arena arena(1);
    DeviceOptions o;
    o.arena = &arena;
    o.threads = 7;  // ignored: the caller's arena decides
    Device device(o);
    EXPECT_EQ(device.threads(), 1);
    Framebuffer fb(20, 20);
    FullScreenQuad quad;
    Frame frame;
    frame.draws.push_back(quad.draw({0, 0, 1, 1}));
    device.submit(frame, fb).wait();
    EXPECT_EQ(pixel(fb, 10, 10)[2], 255);
}

}  // namespace
