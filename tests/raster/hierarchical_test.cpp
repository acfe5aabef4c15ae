// The tile kernels' shortcuts change no byte: fully covered blocks and
// trivially accepted boxes (no per-pixel edge test), early depth rejection
// per 8x8 block, and the state-specialized kernels against the generic one.
#include "raster_harness.h"

#include <gtest/gtest.h>

#include <random>

namespace tessera::test {
namespace {

constexpr int kW = 150, kH = 93;  // several tiles, edges not on block boundaries

// A random scene of big and small triangles at random depths, with depth
// functions and masks that both lower and raise the stored depth.
struct Scene {
    std::vector<VertexSoup> soups;
    std::vector<TestDraw> draws;
};

Scene random_scene(unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    const CompareFunc funcs[] = {CompareFunc::Less, CompareFunc::Less, CompareFunc::LEqual, CompareFunc::Greater,
                                 CompareFunc::Always, CompareFunc::Equal, CompareFunc::NotEqual, CompareFunc::GEqual};
    Scene sc;
    sc.soups.resize(24);
    for (std::size_t d = 0; d < sc.soups.size(); ++d) {
        VertexSoup& s = sc.soups[d];
        const bool big = d % 3 != 2;
        for (int t = 0; t < (big ? 4 : 40); ++t) {
            const float cx = u(rng) * kW, cy = u(rng) * kH, r = big ? 40 + 200 * u(rng) : 1 + 6 * u(rng);
            // Depth planes: mostly flat layers, some steep.
            const float z0 = u(rng), slope = d % 4 == 0 ? 0.02f : 0.0005f;
            for (int i = 0; i < 3; ++i) {
                const float x = cx + (u(rng) - 0.5f) * 2 * r, y = cy + (u(rng) - 0.5f) * 2 * r;
                const float z = std::min(1.0f, std::max(0.0f, z0 + slope * (x - cx)));
                s.add_window(x, y, z, 1 + 2 * u(rng), kW, kH, {u(rng), u(rng), u(rng), u(rng)});
            }
        }
        TestDraw td;
        td.verts = &s;
        td.setup.depth_func = d < 8 ? CompareFunc::Less : funcs[rng() % 8];
        td.setup.depth_write = rng() % 5 != 0;
        td.setup.blend = d % 5 == 4 ? BlendMode::Alpha : (d % 7 == 6 ? BlendMode::Add : BlendMode::None);
        td.setup.shade_model = d % 6 == 1 ? ShadeModel::Flat : ShadeModel::Smooth;
        sc.draws.push_back(td);
    }
    return sc;
}

struct Image {
    std::vector<std::uint8_t> color;
    std::vector<float> depth;
    std::uint64_t pixels = 0;
    std::uint64_t blocks_rejected = 0;  // FrameStats::blocks_depth_rejected
    bool operator==(const Image&) const = default;
    bool same_pixels(const Image& o) const { return color == o.color && depth == o.depth && pixels == o.pixels; }
};

Image draw(Scene& sc, const RenderOptions& o, bool prefill) {
    Framebuffer fb(kW, kH);
    if (prefill) {  // what a clear would have written, without telling the kernels
        for (int y = 0; y < kH; ++y) {
            std::uint8_t* row = fb.color_row(y);
            for (int x = 0; x < kW; ++x) std::memcpy(row + 4 * x, o.clear.color, 4);
        }
        std::fill(fb.depth(), fb.depth() + kW * kH, o.clear.depth);
    }
    RenderOptions ro = o;
    ro.clear.clear = !prefill;
    const FrameStats st = render(fb, sc.draws, ro);
    Image im;
    im.color = bytes(fb);
    im.depth.assign(fb.depth(), fb.depth() + kW * kH);
    im.pixels = st.pixels_shaded;
    im.blocks_rejected = st.blocks_depth_rejected;
    return im;
}

// Early rejection on (the bounds starting from the clear, or unknown when
// the same values were written without telling the kernels) gives the image
// of rejection off: it skipped only hidden blocks. The counter shows that it
// did skip some.
TEST(Hierarchical, EarlyDepthRejectionChangesNoPixel) {
    for (unsigned seed = 1; seed <= 6; ++seed)
        for (int tile : {16, 64}) {
            Scene sc = random_scene(seed);
            RenderOptions o;
            o.tile_size = tile;
            o.clear.depth = seed % 2 ? 1.0f : 0.6f;
            const Image with_clear = draw(sc, o, false), prefilled = draw(sc, o, true);
            RenderOptions off = o;
            off.early_depth_rejection = false;
            const Image without = draw(sc, off, false);
            EXPECT_TRUE(with_clear.same_pixels(without)) << "seed " << seed << " tile " << tile;
            EXPECT_TRUE(prefilled.same_pixels(without)) << "seed " << seed << " tile " << tile;
            EXPECT_GT(with_clear.blocks_rejected, 0u) << "seed " << seed << " tile " << tile;
            EXPECT_EQ(without.blocks_rejected, 0u) << "seed " << seed << " tile " << tile;
        }
}

// 8x8 blocks of the kW x kH framebuffer whose 64 pixel centers all lie
// inside it and clearly (0.01 pixel, beyond snapping) on one side of the
// diagonal from (0, 0) to (kW, kH) that splits a full-screen quad in two.
int blocks_inside_one_half() {
    int n = 0;
    for (int by = 0; by + 8 <= kH; by += 8)
        for (int bx = 0; bx + 8 <= kW; bx += 8) {
            int above = 0, below = 0;
            for (int y = by; y < by + 8; ++y)
                for (int x = bx; x < bx + 8; ++x) {
                    const double d = (y + 0.5) - (x + 0.5) * double(kH) / double(kW);
                    above += d > 0.01;
                    below += d < -0.01;
                }
            n += above == 64 || below == 64;
        }
    return n;
}

// Layers drawn back to front, then a near layer and more hidden ones: the
// hidden layers must not touch a pixel, and early depth rejection skips
// them in every block the near layer filled whole (one of its two
// triangles covers all 64 pixels), and nowhere else.
TEST(Hierarchical, OccludedLayersLeaveThePixels) {
    VertexSoup layers[4];
    const float z[4] = {0.8f, 0.2f, 0.5f, 0.3f};
    std::vector<TestDraw> d(4);
    for (int k = 0; k < 4; ++k) {
        for (glm::vec2 p : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, -1),
                            glm::vec2(1, 1), glm::vec2(-1, 1)})
            layers[k].add({p.x, p.y, 2 * z[k] - 1, 1}, {0.25f * float(k), 1, 0, 1});
        d[std::size_t(k)].verts = &layers[k];
    }
    for (int tile : {16, 32, 256}) {
        Framebuffer fb(kW, kH);
        RenderOptions o;
        o.tile_size = tile;
        const FrameStats st = render(fb, d, o);
        EXPECT_EQ(st.pixels_shaded, std::uint64_t(2 * kW * kH));  // what any depth test gives
        EXPECT_EQ(pixel(fb, 77, 45), (Rgba{64, 255, 0, 255}));
        EXPECT_FLOAT_EQ(fb.depth()[45 * kW + 77], 0.2f);
        constexpr int kWholeBlocks = (kW / 8) * (kH / 8);  // inside the framebuffer
        EXPECT_GE(st.blocks_depth_rejected, std::uint64_t(2 * blocks_inside_one_half())) << "tile " << tile;
        EXPECT_LE(st.blocks_depth_rejected, std::uint64_t(2 * kWholeBlocks)) << "tile " << tile;
    }
}

// Every specialized kernel gives the generic kernel's bytes.
TEST(Hierarchical, SpecializedKernelsEqualTheGenericKernel) {
    for (SimdLevel level : supported_levels())
        for (unsigned seed = 10; seed <= 12; ++seed) {
            Scene sc = random_scene(seed);
            RenderOptions o;
            o.level = level;
            const Image fast = draw(sc, o, false);
            o.generic_kernels = true;
            const Image generic = draw(sc, o, false);
            EXPECT_TRUE(fast == generic) << "seed " << seed << " level " << int(level);  // blocks_rejected too
        }
}

// Triangles far bigger than a tile (trivially accepted boxes, fully covered
// blocks) cover exactly the pixels of the spec's rule, at every tile size.
TEST(Hierarchical, BigTrianglesCoverExactly) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (int n = 0; n < 40; ++n) {
        glm::vec4 v[3];
        for (glm::vec4& p : v) p = {(u(rng) * 3 - 1.5f), (u(rng) * 3 - 1.5f), 0, 1};
        VertexSoup s;
        for (const glm::vec4& p : v) s.add(p, {1, 1, 1, 1});
        std::vector<TestDraw> d = single_draw(s);
        const Snapped a = snap_window(v[0], kW, kH), b = snap_window(v[1], kW, kH), c = snap_window(v[2], kW, kH);
        for (int tile : {16, 128}) {
            Framebuffer fb(kW, kH);
            RenderOptions o;
            o.tile_size = tile;
            render(fb, d, o);
            int wrong = 0;
            for (int y = 0; y < kH; ++y)
                for (int x = 0; x < kW; ++x)
                    wrong += (pixel(fb, x, y).r == 255) != reference_covers(a, b, c, x, y);
            EXPECT_EQ(wrong, 0) << "triangle " << n << " tile " << tile;
        }
    }
}

}  // namespace
}  // namespace tessera::test
