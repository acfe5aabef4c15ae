// Determinism (pipeline.md 7): the same bytes for every tile size, tile
// order, chunking, thread count and SIMD level.
#include "raster_harness.h"

#include <gtest/gtest.h>

#include <random>
#include <thread>

namespace tessera::test {
namespace {

constexpr int kW = 203, kH = 157;

struct Scene {
    std::vector<VertexSoup> soups;
    std::vector<TestDraw> draws;
};

Scene make_scene() {
    std::mt19937 rng(2024);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    Scene s;
    s.soups.resize(6);
    const BlendMode blends[3] = {BlendMode::None, BlendMode::Alpha, BlendMode::Add};
    for (std::size_t d = 0; d < s.soups.size(); ++d) {
        VertexSoup& soup = s.soups[d];
        soup.two_sided = d % 2 == 1;
        for (int t = 0; t < 600; ++t) {
            const float cx = -0.3f + 1.6f * u(rng), cy = -0.3f + 1.6f * u(rng), r = t % 10 == 0 ? 1.5f : 0.08f;
            for (int k = 0; k < 3; ++k) {
                const float w = 0.3f + 2.0f * u(rng);
                const float x = (2 * cx - 1 + r * (u(rng) - 0.5f)) * w, y = (2 * cy - 1 + r * (u(rng) - 0.5f)) * w;
                const float z = (t % 13 == 0 ? -1.5f + 3 * u(rng) : 2 * u(rng) - 1) * w;  // some cross near/far
                soup.add({x, y, z, w}, {u(rng), u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng), 1});
            }
        }
        TestDraw td;
        td.verts = &soup;
        td.setup.blend = blends[d % 3];
        td.setup.depth_func = d % 2 ? CompareFunc::LEqual : CompareFunc::Less;
        td.setup.shade_model = d == 4 ? ShadeModel::Flat : ShadeModel::Smooth;
        td.setup.cull_face = d == 2 ? CullFace::Back : CullFace::None;
        td.setup.depth_write = d != 3;
        s.draws.push_back(td);
    }
    return s;
}

struct Image {
    std::vector<std::uint8_t> color;
    std::vector<float> depth;
    FrameStats stats;
};

Image render_scene(Scene& s, const RenderOptions& o) {
    Framebuffer fb(kW, kH);
    Image img;
    img.stats = render(fb, s.draws, o);
    img.color = bytes(fb);
    img.depth.assign(fb.depth(), fb.depth() + kW * kH);
    return img;
}

TEST(Determinism, TileSizesOrdersChunksAndLevelsGiveIdenticalBytes) {
    Scene scene = make_scene();
    RenderOptions base;
    base.level = SimdLevel::Scalar;
    const Image ref = render_scene(scene, base);
    EXPECT_GT(ref.stats.pixels_shaded, std::uint64_t(kW * kH));
    EXPECT_GT(ref.stats.triangles_clipped, 0u);
    for (SimdLevel level : supported_levels())
        for (int tile : {16, 32, 64, 128, 256}) {
            RenderOptions o;
            o.level = level;
            o.tile_size = tile;
            o.reverse_tiles = tile == 32;
            o.chunk_triangles = tile == 64 ? 997 : 3;
            const Image img = render_scene(scene, o);
            EXPECT_EQ(img.color, ref.color) << to_string(level) << " tile " << tile;
            EXPECT_EQ(img.depth, ref.depth) << to_string(level) << " tile " << tile;
            EXPECT_EQ(img.stats.pixels_shaded, ref.stats.pixels_shaded);
            EXPECT_EQ(img.stats.triangles_drawn, ref.stats.triangles_drawn);
        }
}

TEST(Determinism, ParallelSetupAndTilesGiveIdenticalBytes) {
    Scene scene = make_scene();
    const Image ref = render_scene(scene, {});
    Framebuffer fb(kW, kH);
    detail::FrameBins bins;
    bins.begin_batch(detail::TargetInfo{kW, kH, 32});
    std::vector<detail::ShadedVertices> views;
    std::vector<std::size_t> firsts;
    constexpr std::size_t kChunk = 64;
    for (std::size_t d = 0; d < scene.draws.size(); ++d) {
        TestDraw& td = scene.draws[d];
        views.push_back(td.verts->view());
        td.setup.two_sided = td.verts->two_sided;
        td.setup.primitives.element_count = td.verts->count;
        firsts.push_back(bins.add_chunks((detail::primitive_count(td.setup.primitives) + kChunk - 1) / kChunk));
    }
    std::vector<FrameStats> stats(2);
    const auto worker = [&](int id) {
        for (std::size_t d = 0; d < scene.draws.size(); ++d) {
            const std::size_t tris = detail::primitive_count(scene.draws[d].setup.primitives);
            for (std::size_t c = std::size_t(id); c * kChunk < tris; c += 2)
                bins.setup_chunk(firsts[d] + c, scene.draws[d].setup, views[d], c * kChunk,
                                 std::min(tris, (c + 1) * kChunk), stats[std::size_t(id)]);
        }
    };
    std::thread a(worker, 0), b(worker, 1);
    a.join(), b.join();
    const int tiles = bins.tiles_x() * bins.tiles_y();
    const detail::ClearState clear{true, {0, 0, 0, 0}, 1.0f};
    const auto raster = [&](int id) {
        for (int t = id; t < tiles; t += 2) detail::rasterize_tile(bins, t, clear, fb, SimdLevel::Auto, stats[std::size_t(id)]);
    };
    std::thread c(raster, 0), d(raster, 1);
    c.join(), d.join();
    EXPECT_EQ(bytes(fb), ref.color);
    EXPECT_EQ(stats[0].pixels_shaded + stats[1].pixels_shaded, ref.stats.pixels_shaded);
}

}  // namespace
}  // namespace tessera::test
