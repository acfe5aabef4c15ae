// The GL ES 1.1 framebuffer stages of state.h end to end through the public
// API: blend factors, color mask, logic op, stencil. Expected bytes are
// computed here from the formulas state.h documents.
#include "quad_draw.h"
#include "support/simd_levels.h"

#include <tessera/tessera.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace {

using namespace tessera;
using Rgba = std::array<std::uint8_t, 4>;

using pipeline_test::pixel;
using pipeline_test::Quad;

int stored8(float v) { return int(std::nearbyint(std::min(std::max(v, 0.0f), 1.0f) * 255.0f)); }

// llvmpipe's rounded x * y / 255 (state.h, BlendMode).
int mul8(int x, int y) {
    const int t = x * y;
    return (t + (t >> 8) + 128) >> 8;
}

int factor(BlendFactor f, int k, const Rgba& s, const Rgba& d) {
    switch (f) {
        case BlendFactor::Zero: return 0;
        case BlendFactor::One: return 255;
        case BlendFactor::SrcColor: return s[k];
        case BlendFactor::OneMinusSrcColor: return 255 - s[k];
        case BlendFactor::DstColor: return d[k];
        case BlendFactor::OneMinusDstColor: return 255 - d[k];
        case BlendFactor::SrcAlpha: return s[3];
        case BlendFactor::OneMinusSrcAlpha: return 255 - s[3];
        case BlendFactor::DstAlpha: return d[3];
        case BlendFactor::OneMinusDstAlpha: return 255 - d[3];
        case BlendFactor::SrcAlphaSaturate: return k == 3 ? 255 : std::min<int>(s[3], 255 - d[3]);
    }
    return -1;
}

constexpr BlendFactor kFactors[] = {BlendFactor::Zero,        BlendFactor::One,
                                    BlendFactor::SrcColor,    BlendFactor::OneMinusSrcColor,
                                    BlendFactor::DstColor,    BlendFactor::OneMinusDstColor,
                                    BlendFactor::SrcAlpha,    BlendFactor::OneMinusSrcAlpha,
                                    BlendFactor::DstAlpha,    BlendFactor::OneMinusDstAlpha,
                                    BlendFactor::SrcAlphaSaturate};

const glm::vec4 kSource{0.9f, 0.35f, 0.1f, 0.6f};
const glm::vec4 kDest{0.2f, 0.7f, 1.0f, 0.3f};

Rgba rgba8(glm::vec4 c) {
    return {std::uint8_t(stored8(c.r)), std::uint8_t(stored8(c.g)), std::uint8_t(stored8(c.b)), std::uint8_t(stored8(c.a))};
}

// The quad in kSource over a framebuffer cleared to kDest, with `state_edit` applied.
template <class Edit>
Framebuffer draw_over_dest(Device& device, Edit state_edit, int w = 16, int h = 8, FrameStats* stats = nullptr) {
    const Quad q;
    Frame frame;
    frame.clear_color = kDest;
    Draw d = q.draw(kSource);
    state_edit(d.state);
    frame.draws.push_back(d);
    Framebuffer fb(w, h);
    device.submit(frame, fb, stats).wait();
    return fb;
}

TEST(BlendFactors, EveryPairOfFactorsAtEveryLevel) {
    const Rgba s = rgba8(kSource), d = rgba8(kDest);
    for (SimdLevel level : test::supported_levels()) {
        Device device(DeviceOptions{.simd = level});
        for (BlendFactor src : kFactors)
            for (BlendFactor dst : kFactors) {
                const Framebuffer fb = draw_over_dest(device, [&](DrawState& st) {
                    st.blend = BlendMode::Factors;
                    st.blend_src = src;
                    st.blend_dst = dst;
                });
                Rgba want;
                for (int k = 0; k < 4; ++k)
                    want[k] = std::uint8_t(std::min(255, mul8(s[k], factor(src, k, s, d)) + mul8(d[k], factor(dst, k, s, d))));
                ASSERT_EQ(pixel(fb, 5, 3), want) << to_string(level) << " src " << int(src) << " dst " << int(dst);
                ASSERT_EQ(pixel(fb, 15, 7), want);  // the block that sticks out of the right edge
            }
    }
}

TEST(BlendFactors, AlphaAndAddAreTheirFactorForms) {
    // On a smooth, translucent gradient over a gradient: byte for byte.
    Device device;
    const Quad q;
    const std::array<glm::vec4, 4> colors{glm::vec4{1, 0, 0, 0.1f}, glm::vec4{0, 1, 0, 0.5f}, glm::vec4{0, 0, 1, 0.9f},
                                          glm::vec4{1, 1, 1, 0.3f}};
    auto render = [&](BlendMode mode, BlendFactor src, BlendFactor dst) {
        Frame frame;
        frame.clear_color = {0.1f, 0.5f, 0.8f, 0.4f};
        Draw under = q.draw({0, 0, 0, 1});
        under.mesh.colors = colors.data();
        frame.draws.push_back(under);
        frame.draws.back().state.depth_test = false;
        Draw over = q.draw({0, 0, 0, 1});
        std::array<glm::vec4, 4> reversed{colors[2], colors[3], colors[0], colors[1]};
        over.mesh.colors = reversed.data();
        over.state.depth_test = false;
        over.state.blend = mode;
        over.state.blend_src = src;
        over.state.blend_dst = dst;
        frame.draws.push_back(over);
        Framebuffer fb(37, 29);
        device.submit(frame, fb).wait();
        return fb.read_rgba8_top_down();
    };
    EXPECT_EQ(render(BlendMode::Alpha, BlendFactor::One, BlendFactor::Zero),
              render(BlendMode::Factors, BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha));
    EXPECT_EQ(render(BlendMode::Add, BlendFactor::One, BlendFactor::Zero),
              render(BlendMode::Factors, BlendFactor::One, BlendFactor::One));
    EXPECT_EQ(render(BlendMode::None, BlendFactor::SrcColor, BlendFactor::SrcColor),
              render(BlendMode::Factors, BlendFactor::One, BlendFactor::Zero));
}

TEST(BlendFactors, RunOnTheGenericKernelAndLeaveOtherDrawsOnTheirs) {
    Device device;
    FrameStats st;
    const Quad q;
    Frame frame;
    frame.draws.push_back(q.draw(kSource));
    frame.draws.back().state.blend = BlendMode::Factors;
    frame.draws.back().state.blend_dst = BlendFactor::SrcColor;
    frame.draws.push_back(q.draw(kSource));
    frame.draws.back().state.blend = BlendMode::Alpha;
    frame.draws.push_back(q.draw(kSource));
    frame.draws.back().state.color_mask.g = false;
    frame.draws.back().state.logic_op_enabled = true;
    frame.draws.back().state.stencil.enabled = true;
    Framebuffer fb(8, 8, true, PixelFormat::RGBA8, true);
    device.submit(frame, fb, &st).wait();
    ASSERT_EQ(st.draw_kernels.size(), 3u);
    EXPECT_NE(st.draw_kernels[0].find("raster=generic/blend_factors"), std::string::npos) << st.draw_kernels[0];
    EXPECT_EQ(st.draw_kernels[1].find("generic"), std::string::npos) << st.draw_kernels[1];
    EXPECT_NE(st.draw_kernels[1].find("/blend_alpha"), std::string::npos) << st.draw_kernels[1];
    EXPECT_NE(st.draw_kernels[2].find("raster=generic/color_mask/logic_op/stencil"), std::string::npos)
        << st.draw_kernels[2];
}

TEST(ColorMask, KeepsTheMaskedChannels) {
    const Rgba s = rgba8(kSource), d = rgba8(kDest);
    for (SimdLevel level : test::supported_levels()) {
        Device device(DeviceOptions{.simd = level});
        for (int m = 0; m < 16; ++m)
            for (BlendMode blend : {BlendMode::None, BlendMode::Alpha}) {
                const ColorMask mask{(m & 1) != 0, (m & 2) != 0, (m & 4) != 0, (m & 8) != 0};
                const Framebuffer fb = draw_over_dest(device, [&](DrawState& st) {
                    st.color_mask = mask;
                    st.blend = blend;
                });
                Rgba want;
                for (int k = 0; k < 4; ++k) {
                    const int blended = blend == BlendMode::Alpha
                                            ? std::min(255, mul8(s[k], s[3]) + mul8(d[k], 255 - s[3]))
                                            : s[k];
                    want[k] = (m >> k) & 1 ? std::uint8_t(blended) : d[k];
                }
                ASSERT_EQ(pixel(fb, 2, 6), want) << to_string(level) << " mask " << m << " blend " << int(blend);
            }
    }
}

int logic(LogicOp op, int s, int d) {
    switch (op) {
        case LogicOp::Clear: return 0;
        case LogicOp::And: return s & d;
        case LogicOp::AndReverse: return s & ~d;
        case LogicOp::Copy: return s;
        case LogicOp::AndInverted: return ~s & d;
        case LogicOp::Noop: return d;
        case LogicOp::Xor: return s ^ d;
        case LogicOp::Or: return s | d;
        case LogicOp::Nor: return ~(s | d);
        case LogicOp::Equiv: return ~(s ^ d);
        case LogicOp::Invert: return ~d;
        case LogicOp::OrReverse: return s | ~d;
        case LogicOp::CopyInverted: return ~s;
        case LogicOp::OrInverted: return ~s | d;
        case LogicOp::Nand: return ~(s & d);
        case LogicOp::Set: return 255;
    }
    return -1;
}

TEST(LogicOp, EveryOpOnTheStoredBytesReplacingBlending) {
    const Rgba s = rgba8(kSource), d = rgba8(kDest);
    for (SimdLevel level : test::supported_levels()) {
        Device device(DeviceOptions{.simd = level});
        for (int op = 0; op <= int(LogicOp::Set); ++op) {
            const Framebuffer fb = draw_over_dest(device, [&](DrawState& st) {
                st.logic_op_enabled = true;
                st.logic_op = LogicOp(op);
                st.blend = BlendMode::Alpha;  // ignored under the logic op
                st.color_mask.b = false;      // still applies
            });
            Rgba want;
            for (int k = 0; k < 4; ++k) want[k] = k == 2 ? d[k] : std::uint8_t(logic(LogicOp(op), s[k], d[k]) & 255);
            ASSERT_EQ(pixel(fb, 9, 1), want) << to_string(level) << " op " << op;
        }
    }
}

// --- stencil ---------------------------------------------------------------

bool passes(CompareFunc f, int a, int b) {
    switch (f) {
        case CompareFunc::Never: return false;
        case CompareFunc::Less: return a < b;
        case CompareFunc::Equal: return a == b;
        case CompareFunc::LEqual: return a <= b;
        case CompareFunc::Greater: return a > b;
        case CompareFunc::NotEqual: return a != b;
        case CompareFunc::GEqual: return a >= b;
        case CompareFunc::Always: return true;
    }
    return false;
}

int apply(StencilOp op, int s, int ref) {
    switch (op) {
        case StencilOp::Keep: return s;
        case StencilOp::Zero: return 0;
        case StencilOp::Replace: return ref;
        case StencilOp::Incr: return std::min(s + 1, 255);
        case StencilOp::Decr: return std::max(s - 1, 0);
        case StencilOp::Invert: return ~s & 255;
    }
    return -1;
}

constexpr CompareFunc kFuncs[] = {CompareFunc::Never,   CompareFunc::Less,    CompareFunc::Equal,
                                  CompareFunc::LEqual,  CompareFunc::Greater, CompareFunc::NotEqual,
                                  CompareFunc::GEqual,  CompareFunc::Always};
constexpr StencilOp kOps[] = {StencilOp::Keep, StencilOp::Zero,   StencilOp::Replace,
                              StencilOp::Incr, StencilOp::Decr, StencilOp::Invert};

struct StencilCase {
    int stored;  // the clear value
    Stencil stencil;
    bool depth_passes;
};

// The quad over a framebuffer whose stencil is cleared to c.stored and
// depth to 0.5; the quad is at depth 0.25 (passes Less) or 0.75 (fails).
Framebuffer stencil_frame(Device& device, const StencilCase& c, PixelFormat format = PixelFormat::RGBA8) {
    const Quad q(c.depth_passes ? -0.5f : 0.5f);
    Frame frame;
    frame.clear_color = {0, 0, 0, 0};
    frame.clear_depth = 0.5f;
    frame.clear_stencil = std::uint8_t(c.stored);
    Draw d = q.draw({1, 0, 0, 1});
    d.state.stencil = c.stencil;
    frame.draws.push_back(d);
    Framebuffer fb(19, 9, true, format, true);
    device.submit(frame, fb).wait();
    return fb;
}

void expect_stencil_case(Device& device, const StencilCase& c, const std::string& where,
                         PixelFormat format = PixelFormat::RGBA8) {
    const Framebuffer fb = stencil_frame(device, c, format);
    const Stencil& st = c.stencil;
    const int ref = std::clamp(st.ref, 0, 255);
    const bool stencil_pass = passes(st.func, ref & st.value_mask, c.stored & st.value_mask);
    const StencilOp op = !stencil_pass ? st.fail : !c.depth_passes ? st.depth_fail : st.pass;
    const int next = (c.stored & ~st.write_mask) | (apply(op, c.stored, ref) & st.write_mask);
    const bool drawn = stencil_pass && c.depth_passes;
    const std::vector<std::uint8_t> image = fb.read_rgba8_top_down();  // any format
    for (int x : {3, 18}) {  // inside a full block, and in the block cut by the right edge
        ASSERT_EQ(int(fb.stencil()[4 * 19 + x]), next) << where << " x " << x;
        const std::uint8_t red = image[std::size_t((9 - 1 - 4) * 19 + x) * 4];
        ASSERT_EQ(red, drawn ? 255 : 0) << where << " x " << x;
        ASSERT_EQ(fb.depth()[4 * 19 + x], drawn ? 0.25f : 0.5f) << where;
    }
}

TEST(Stencil, EveryFuncWithRefAndValueMask) {
    for (SimdLevel level : test::supported_levels()) {
        Device device(DeviceOptions{.simd = level});
        for (CompareFunc f : kFuncs)
            for (int stored : {0x25, 0x35, 0x45})
                for (std::uint8_t value_mask : {std::uint8_t(0xFF), std::uint8_t(0xF0)}) {
                    Stencil st;
                    st.enabled = true;
                    st.func = f;
                    st.ref = 0x35;
                    st.value_mask = value_mask;
                    st.pass = StencilOp::Incr;
                    st.fail = StencilOp::Invert;
                    expect_stencil_case(device, {stored, st, true},
                                        std::string(to_string(level)) + " func " + std::to_string(int(f)) + " stored " +
                                            std::to_string(stored) + " mask " + std::to_string(value_mask));
                }
    }
}

TEST(Stencil, EveryOpOnFailDepthFailAndPassWithTheWriteMask) {
    for (SimdLevel level : test::supported_levels()) {
        Device device(DeviceOptions{.simd = level});
        for (StencilOp op : kOps)
            for (int stored : {0, 1, 0x5A, 254, 255})
                for (std::uint8_t write_mask : {std::uint8_t(0xFF), std::uint8_t(0x0F)})
                    for (int path = 0; path < 3; ++path) {  // 0: stencil fails, 1: depth fails, 2: both pass
                        Stencil st;
                        st.enabled = true;
                        st.func = path == 0 ? CompareFunc::Never : CompareFunc::Always;
                        st.ref = 0xC3;
                        st.write_mask = write_mask;
                        st.fail = path == 0 ? op : StencilOp::Zero;
                        st.depth_fail = path == 1 ? op : StencilOp::Zero;
                        st.pass = path == 2 ? op : StencilOp::Zero;
                        expect_stencil_case(device, {stored, st, path != 1},
                                            std::string(to_string(level)) + " op " + std::to_string(int(op)) +
                                                " stored " + std::to_string(stored) + " write mask " +
                                                std::to_string(write_mask) + " path " + std::to_string(path));
                    }
    }
}

TEST(Stencil, RefIsClampedTo8Bits) {
    Device device;
    Stencil st;
    st.enabled = true;
    st.func = CompareFunc::Equal;
    st.pass = StencilOp::Replace;
    st.ref = 300;  // 255
    expect_stencil_case(device, {255, st, true}, "ref 300");
    st.ref = -4;  // 0
    st.func = CompareFunc::Always;
    expect_stencil_case(device, {17, st, true}, "ref -4");
}

TEST(Stencil, WithoutADepthTestFragmentsTakeThePassOp) {
    Device device;
    Stencil st;
    st.enabled = true;
    st.depth_fail = StencilOp::Zero;
    st.pass = StencilOp::Incr;
    const Quad q(0.5f);  // behind the cleared depth: would fail Less
    Frame frame;
    frame.clear_depth = 0.1f;
    frame.clear_stencil = 7;
    Draw d = q.draw({1, 0, 0, 1});
    d.state.depth_test = false;
    d.state.stencil = st;
    frame.draws.push_back(d);
    Framebuffer fb(8, 8, true, PixelFormat::RGBA8, true);
    device.submit(frame, fb).wait();
    EXPECT_EQ(fb.stencil()[10], 8);
    // No depth buffer: the same.
    Framebuffer no_depth(8, 8, false, PixelFormat::RGBA8, true);
    d.state.depth_test = true;
    frame.draws[0] = d;
    device.submit(frame, no_depth).wait();
    EXPECT_EQ(no_depth.stencil()[10], 8);
}

TEST(Stencil, WithoutAStencilBufferTheTestPasses) {
    Device device;
    const Quad q;
    Frame frame;
    frame.clear_color = {0, 0, 0, 0};
    Draw d = q.draw({1, 0, 0, 1});
    d.state.stencil.enabled = true;
    d.state.stencil.func = CompareFunc::Never;
    frame.draws.push_back(d);
    Framebuffer fb(8, 8);
    ASSERT_EQ(fb.stencil(), nullptr);
    FrameStats stats;
    device.submit(frame, fb, &stats).wait();
    EXPECT_EQ(pixel(fb, 1, 1), (Rgba{255, 0, 0, 255}));
}

TEST(Stencil, MasksASecondDrawToTheFirstOnesPixels) {
    // The classic use: write 1 where a small quad is (color masked off),
    // then draw a full quad only where the stencil is 1.
    for (SimdLevel level : test::supported_levels()) {
        Device device(DeviceOptions{.simd = level});
        const Quad small(0.0f, {-0.5f, -0.5f}, {0.0f, 0.5f}), full;
        Frame frame;
        frame.clear_color = {0, 0, 0, 0};
        Draw mask = small.draw({1, 1, 1, 1});
        mask.state.color_mask = ColorMask{false, false, false, false};
        mask.state.depth_write = false;
        mask.state.stencil = Stencil{true, CompareFunc::Always, 1, 0xFF, 0xFF, StencilOp::Keep, StencilOp::Keep,
                                     StencilOp::Replace};
        frame.draws.push_back(mask);
        Draw inside = full.draw({0, 1, 0, 1});
        inside.state.stencil = Stencil{true, CompareFunc::Equal, 1, 0xFF, 0xFF, StencilOp::Keep, StencilOp::Keep,
                                       StencilOp::Keep};
        frame.draws.push_back(inside);
        Framebuffer fb(32, 16, true, PixelFormat::RGBA8, true);
        device.submit(frame, fb).wait();
        // The small quad covers x_w in [8, 16), y_w in [4, 12).
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 32; ++x) {
                const bool in = x >= 8 && x < 16 && y >= 4 && y < 12;
                ASSERT_EQ(pixel(fb, x, y), (in ? Rgba{0, 255, 0, 255} : Rgba{0, 0, 0, 0}))
                    << to_string(level) << " pixel " << x << "," << y;
                ASSERT_EQ(fb.stencil()[y * 32 + x], in ? 1 : 0);
            }
    }
}

TEST(Stencil, WorksOnBorrowedStencilAndThroughTheFormatShadow) {
    Device device;
    Stencil st;
    st.enabled = true;
    st.func = CompareFunc::Greater;
    st.ref = 9;
    st.pass = StencilOp::Decr;
    expect_stencil_case(device, {4, st, true}, "RGBA32F", PixelFormat::RGBA32F);
    expect_stencil_case(device, {4, st, true}, "BGRA8", PixelFormat::BGRA8);

    std::vector<std::uint32_t> color(6 * 5, 0);
    std::vector<std::uint8_t> stencil(6 * 5, 42);
    Framebuffer fb(6, 5, PixelFormat::RGBA8, color.data(), 6 * 4, nullptr, stencil.data());
    ASSERT_EQ(fb.stencil(), stencil.data());
    const Quad q;
    Frame frame;
    frame.clear = false;  // the caller's stencil values stay
    Draw d = q.draw({1, 0, 0, 1});
    d.state.stencil = st;
    frame.draws.push_back(d);
    device.submit(frame, fb).wait();
    EXPECT_EQ(stencil[7], 42);  // 9 > 42 fails: Keep
    frame.draws[0].state.stencil.ref = 200;
    device.submit(frame, fb).wait();
    EXPECT_EQ(stencil[7], 41);
    EXPECT_EQ(color[7], 0xFF0000FFu);
}

TEST(Stencil, FragmentsBehindStillUpdateItDespiteEarlyDepthRejection) {
    // Many draws behind a near quad: hierarchical depth would skip their
    // blocks, but their depth-fail op must still count every fragment.
    Device device;
    const Quad near_quad(-0.9f), far_quad(0.9f);
    Frame frame;
    frame.draws.push_back(near_quad.draw({1, 0, 0, 1}));
    for (int i = 0; i < 5; ++i) {
        Draw d = far_quad.draw({0, 1, 0, 1});
        d.state.stencil.enabled = true;
        d.state.stencil.depth_fail = StencilOp::Incr;
        frame.draws.push_back(d);
    }
    Framebuffer fb(64, 64, true, PixelFormat::RGBA8, true);
    device.submit(frame, fb).wait();
    for (int i : {0, 63, 64 * 64 - 1}) ASSERT_EQ(fb.stencil()[i], 5) << i;
    EXPECT_EQ(pixel(fb, 30, 30), (Rgba{255, 0, 0, 255}));
}

TEST(Stencil, InvalidEnumsAreRejected) {
    Device device;
    const Quad q;
    Framebuffer fb(8, 8, true, PixelFormat::RGBA8, true);
    Frame frame;
    frame.draws.push_back(q.draw({1, 0, 0, 1}));
    frame.draws.back().state.stencil.pass = StencilOp(17);
    EXPECT_THROW(device.submit(frame, fb).wait(), Error);
    frame.draws.back().state.stencil.pass = StencilOp::Keep;
    frame.draws.back().state.blend_src = BlendFactor(40);
    EXPECT_THROW(device.submit(frame, fb).wait(), Error);
    frame.draws.back().state.blend_src = BlendFactor::One;
    frame.draws.back().state.logic_op = LogicOp(16);
    EXPECT_THROW(device.submit(frame, fb).wait(), Error);
}

}  // namespace
