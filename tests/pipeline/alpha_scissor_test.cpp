// Alpha test and scissor (state.h) end to end through the public API.
#include "quad_draw.h"
#include "support/simd_levels.h"

#include <tessera/tessera.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace {

using namespace tessera;
using Rgba = std::array<std::uint8_t, 4>;

using pipeline_test::pixel;
using pipeline_test::Quad;

bool passes(CompareFunc f, int a, int ref) {
    switch (f) {
        case CompareFunc::Never: return false;
        case CompareFunc::Less: return a < ref;
        case CompareFunc::Equal: return a == ref;
        case CompareFunc::LEqual: return a <= ref;
        case CompareFunc::Greater: return a > ref;
        case CompareFunc::NotEqual: return a != ref;
        case CompareFunc::GEqual: return a >= ref;
        case CompareFunc::Always: return true;
    }
    return false;
}

// What float_to_unorm8 stores (pipeline.md 6), written out independently.
int stored8(float v) { return int(std::nearbyint(std::min(std::max(v, 0.0f), 1.0f) * 255.0f)); }

const CompareFunc kFuncs[] = {CompareFunc::Never,   CompareFunc::Less,     CompareFunc::Equal,
                              CompareFunc::LEqual,  CompareFunc::Greater,  CompareFunc::NotEqual,
                              CompareFunc::GEqual,  CompareFunc::Always};

TEST(AlphaTest, EveryFuncAtThe8BitBoundaries) {
    // ref exactly representable (128/255), and not: 0.5 (127.5 -> 128, ties
    // to even), 0.3 (76.5 -> 76), 0.7 (178.5 -> 178).
    Device device;
    for (float ref : {128.0f / 255.0f, 0.5f, 0.3f, 0.7f, 0.0f, 1.0f}) {
        const int r8 = stored8(ref);
        // Alphas whose stored value is r8 - 1, r8, r8 + 1, some of them not
        // exactly k / 255 (they round to it).
        std::vector<float> alphas;
        for (int k : {r8 - 1, r8, r8 + 1})
            if (k >= 0 && k <= 255)
                for (float off : {0.0f, -0.4f, 0.4f}) alphas.push_back(std::clamp((k + off) / 255.0f, 0.0f, 1.0f));
        for (CompareFunc f : kFuncs)
            for (float a : alphas) {
                const Quad back(0.5f), front(-0.5f);
                Frame frame;
                frame.clear_color = {0, 0, 0, 0};
                Draw first = front.draw({1, 0, 0, a});
                first.state.alpha_test = AlphaTest{true, f, ref};
                frame.draws.push_back(first);
                // Behind: visible only where the first wrote no depth.
                frame.draws.push_back(back.draw({0, 0, 1, 1}));
                Framebuffer fb(16, 8);
                FrameStats st;
                device.submit(frame, fb, &st).wait();
                const bool pass = passes(f, stored8(a), r8);
                const Rgba want = pass ? Rgba{255, 0, 0, std::uint8_t(stored8(a))} : Rgba{0, 0, 255, 255};
                ASSERT_EQ(pixel(fb, 3, 5), want) << "ref " << ref << " alpha " << a << " func " << int(f);
                ASSERT_EQ(fb.depth()[5 * 16 + 3], pass ? 0.25f : 0.75f);
                ASSERT_EQ(st.pixels_shaded, std::uint64_t(16 * 8));  // one of the two quads, whole
            }
    }
}

TEST(AlphaTest, BeforeBlendingAndKernelName) {
    // Alpha-blended quads over white; the test discards the faint one.
    Device device;
    const Quad q;
    Frame frame;
    frame.clear_color = {1, 1, 1, 1};
    Draw faint = q.draw({0, 0, 0, 0.2f});
    faint.state.blend = BlendMode::Alpha;
    faint.state.depth_test = false;
    faint.state.alpha_test = AlphaTest{true, CompareFunc::Greater, 0.25f};
    Draw strong = faint;
    strong.state.color = {0, 0, 0, 0.5f};
    frame.draws = {faint, strong};
    Framebuffer fb(8, 8);
    FrameStats st;
    device.submit(frame, fb, &st).wait();
    // Only the strong one: 255 * (1 - 128/255) = mul8(255, 127) = 127.
    EXPECT_EQ(pixel(fb, 2, 2)[0], 127);
    ASSERT_EQ(st.draw_kernels.size(), 2u);
    EXPECT_NE(st.draw_kernels[0].find("/alpha_test"), std::string::npos) << st.draw_kernels[0];
}

TEST(AlphaTest, RefOutsideUnitIntervalIsAnError) {
    Device device;
    const Quad q;
    Frame frame;
    Draw d = q.draw({1, 1, 1, 1});
    d.state.alpha_test = AlphaTest{true, CompareFunc::Less, 1.5f};
    frame.draws.push_back(d);
    Framebuffer fb(8, 8);
    try {
        device.submit(frame, fb).wait();
        ADD_FAILURE() << "accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("state.alpha_test.ref"), std::string::npos) << e.what();
    }
}

// A full-screen quad in a scissor: exactly the pixels of the rectangle
// (intersected with the framebuffer) are drawn, at every tile size.
void expect_scissored(int w, int h, Scissor s) {
    const Quad q;
    for (int tile : {16, 64}) {
        DeviceOptions o;
        o.tile_size = tile;
        Device device(o);
        Frame frame;
        frame.clear_color = {0, 0, 0, 1};
        Draw d = q.draw({1, 1, 1, 1});
        d.state.scissor = s;
        frame.draws.push_back(d);
        Framebuffer fb(w, h);
        FrameStats st;
        device.submit(frame, fb, &st).wait();
        std::uint64_t inside = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const bool in = x >= s.x && x < s.x + s.width && y >= s.y && y < s.y + s.height;
                inside += in;
                ASSERT_EQ(pixel(fb, x, y)[0], in ? 255 : 0) << x << "," << y << " tile " << tile;
            }
        EXPECT_EQ(st.pixels_shaded, inside);
        if (inside == 0) {
            EXPECT_EQ(st.draws_rejected, 1u);
        }
    }
}

TEST(Scissor, EdgesAreExact) { expect_scissored(70, 50, Scissor{true, 7, 9, 33, 17}); }
TEST(Scissor, BlockAndTileAlignedEdges) { expect_scissored(70, 50, Scissor{true, 16, 8, 48, 32}); }
TEST(Scissor, PartlyOutsideTheFramebuffer) {
    expect_scissored(70, 50, Scissor{true, -5, 30, 20, 1000});
    expect_scissored(70, 50, Scissor{true, 60, -100, 1 << 30, 120});
}
TEST(Scissor, ZeroSizeAndOutsideDrawNothing) {
    expect_scissored(70, 50, Scissor{true, 10, 10, 0, 5});
    expect_scissored(70, 50, Scissor{true, 10, 10, 5, 0});
    expect_scissored(70, 50, Scissor{true, 70, 0, 10, 10});
    expect_scissored(70, 50, Scissor{true, -10, 0, 10, 10});
}

TEST(Scissor, DrawOutsideTheScissorIsRejectedWhole) {
    Device device;
    const Quad small(0.0f, {-0.9f, -0.9f}, {-0.5f, -0.5f});  // bottom left corner
    Frame frame;
    Draw d = small.draw({1, 1, 1, 1});
    d.state.scissor = Scissor{true, 40, 30, 20, 10};
    frame.draws.push_back(d);
    Draw inside = d;
    inside.state.scissor = Scissor{true, 0, 0, 20, 20};
    frame.draws.push_back(inside);
    Framebuffer fb(64, 48);
    FrameStats st;
    device.submit(frame, fb, &st).wait();
    EXPECT_EQ(st.draws_rejected, 1u);
    ASSERT_EQ(st.draw_kernels.size(), 2u);
    EXPECT_EQ(st.draw_kernels[0], "rejected: bounding box outside the scissor");
    EXPECT_GT(st.pixels_shaded, 0u);
}

TEST(Scissor, NegativeSizeIsAnErrorNamingIt) {
    Device device;
    const Quad q;
    Framebuffer fb(8, 8);
    for (const auto& [s, name] : {std::pair{Scissor{true, 0, 0, -1, 4}, "state.scissor.width"},
                                  std::pair{Scissor{true, 0, 0, 4, -2}, "state.scissor.height"}}) {
        Frame frame;
        Draw d = q.draw({1, 1, 1, 1});
        d.state.scissor = s;
        frame.draws.push_back(d);
        try {
            device.submit(frame, fb).wait();
            ADD_FAILURE() << "accepted";
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
        }
    }
}

// Fog, alpha test and scissor together: the same bytes for every thread
// count, tile size and SIMD level.
TEST(FragmentOps, DeterministicAcrossThreadsTilesAndLevels) {
    std::vector<Quad> quads;
    for (int i = 0; i < 6; ++i) {
        const float a = 0.3f * float(i) - 0.9f;
        quads.emplace_back(0.1f * float(i) - 0.3f, glm::vec2(a, -0.8f + 0.1f * float(i)), glm::vec2(a + 0.9f, 0.9f));
    }
    Frame frame;
    frame.clear_color = {0.1f, 0.2f, 0.3f, 1};
    for (int i = 0; i < 6; ++i) {
        Draw d = quads[std::size_t(i)].draw({0.2f * float(i), 1.0f - 0.15f * float(i), 0.5f, 0.15f * float(i + 1)});
        d.state.projection = glm::mat4(1.0f);
        if (i % 2 == 0) d.state.fog = Fog{true, FogMode(i / 2), {0.9f, 0.9f, 1.0f, 1.0f}, 0.7f, -0.5f, 1.0f};
        if (i % 3 != 2) d.state.alpha_test = AlphaTest{true, CompareFunc::GEqual, 0.3f};
        if (i >= 2) d.state.blend = BlendMode::Alpha;
        if (i % 2 == 1) d.state.scissor = Scissor{true, 13 * i, 7 + 3 * i, 80, 61};
        frame.draws.push_back(d);
    }
    std::vector<std::uint8_t> first;
    for (int threads : {1, 2, 3})
        for (int tile : {16, 32, 256})
            for (SimdLevel level : test::supported_levels()) {
                DeviceOptions o;
                o.threads = threads;
                o.tile_size = tile;
                o.simd = level;
                Device device(o);
                Framebuffer fb(131, 97);
                device.submit(frame, fb).wait();
                std::vector<std::uint8_t> img = fb.read_rgba8_top_down();
                if (first.empty()) first = img;
                else ASSERT_EQ(img, first) << threads << " threads, tile " << tile << ", level " << int(level);
            }
}

}  // namespace
