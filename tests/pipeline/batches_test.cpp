// Frames binned in batches (DeviceOptions::bin_budget_bytes): a tiny budget
// (one chunk of 2048 triangles per batch, rasterized while the next is set
// up) draws the same bytes as the default budget (one batch for these
// scenes) for every thread count and tile size; draw order, clears, early
// depth rejection, points, lines, fog and stats survive the batch
// boundaries; the bins of one batch stay near the budget.
#include "support/expect_stats.h"
#include "support/grid_indices.h"

#include <tessera/tessera.h>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <oneapi/tbb/task_arena.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace tessera;

constexpr int kWidth = 200, kHeight = 150;
constexpr std::size_t kTinyBudget = 1;  // every batch is one chunk

using Geometry = MeshBuffer;

Mesh view_as(const Geometry& g, Primitive p) {
    Mesh m = g.view();
    m.primitive = p;
    return m;
}

// An n x n grid of quads over [lo, hi]^2 in NDC, depth and colors varying.
Geometry grid(int n, float lo, float hi, std::mt19937& rng) {
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    Geometry g;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const float x = lo + (hi - lo) * float(i) / float(n), y = lo + (hi - lo) * float(j) / float(n);
            g.positions.emplace_back(x, y, 0.6f * u(rng) - 0.3f, 1.0f);
            g.colors.emplace_back(u(rng), u(rng), u(rng), 0.3f + 0.6f * u(rng));
        }
    g.indices = test::grid_indices(n, n);
    return g;
}

// `count` random triangles (sizes from a pixel to most of the screen).
Geometry random_triangles(int count, std::mt19937& rng) {
    std::uniform_real_distribution<float> u(-1.2f, 1.2f), c(0.0f, 1.0f), size(0.01f, 0.8f);
    Geometry g;
    for (int t = 0; t < count; ++t) {
        const float cx = u(rng), cy = u(rng), s = size(rng) * size(rng);
        for (int k = 0; k < 3; ++k) {
            g.positions.emplace_back(cx + s * u(rng), cy + s * u(rng), 0.9f * u(rng) / 1.2f, 1.0f);
            g.normals.emplace_back(glm::normalize(glm::vec3(u(rng), u(rng), 1.5f)));
            g.colors.emplace_back(c(rng), c(rng), c(rng), 0.2f + 0.7f * c(rng));
            g.texcoords.emplace_back(2.0f * u(rng), 2.0f * u(rng));
        }
    }
    return g;
}

std::vector<std::uint8_t> random_texels(int size) {
    std::mt19937 rng(11);
    std::vector<std::uint8_t> t(std::size_t(size) * std::size_t(size) * 4);
    for (std::uint8_t& v : t) v = std::uint8_t(rng() & 255u);
    return t;
}

Draw unlit(const Mesh& m, BlendMode blend) {
    Draw d;
    d.mesh = m;
    d.state.lighting = false;
    d.state.blend = blend;
    return d;
}

// Draws whose order shows in every pixel (blending), with depth tests,
// points and lines, fog (varyings), lighting, a texture, small draws, a
// rejected draw and empty ones.
struct Scene {
    std::vector<std::uint8_t> texels;
    Texture texture;
    std::vector<Geometry> geometry;
    Frame frame;
    std::size_t chunks = 0;  // 2048-triangle chunks the frame has

    Scene() : texels(random_texels(16)), texture(16, 16, texels.data()) {
        std::mt19937 rng(7);
        geometry.reserve(64);
        geometry.push_back(grid(70, -0.9f, 0.9f, rng));        // 9800 triangles: 5 chunks
        geometry.push_back(random_triangles(2500, rng));       // 2 chunks
        geometry.push_back(random_triangles(3000, rng));       // 2 chunks
        geometry.push_back(random_triangles(600, rng));        // points, lines
        for (int i = 0; i < 30; ++i) geometry.push_back(random_triangles(12, rng));
        const Geometry& g = geometry[0];

        Draw base = unlit(g.view(), BlendMode::Alpha);
        base.state.depth_test = false;
        frame.draws.push_back(base);

        Draw depth = unlit(geometry[1].view(), BlendMode::Add);
        depth.state.depth_func = CompareFunc::LEqual;
        frame.draws.push_back(depth);

        Draw lit;
        lit.mesh = geometry[2].view();
        lit.state.projection = glm::perspective(1.0f, float(kWidth) / kHeight, 0.5f, 10.0f);
        lit.state.model = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -2.5f));
        lit.state.lights[0].position = glm::vec4(0.3f, 0.5f, 1.0f, 0.0f);
        lit.state.light_count = 1;
        lit.state.color_material = true;
        lit.state.blend = BlendMode::Alpha;
        lit.state.fog = Fog{true, FogMode::Linear, glm::vec4(0.2f, 0.3f, 0.9f, 1.0f), 1.0f, 1.5f, 3.5f};
        lit.state.texture_unit.texture = &texture;
        lit.state.texture_unit.min_filter = TextureFilter::LinearMipmapLinear;
        frame.draws.push_back(lit);

        Draw points = unlit(view_as(geometry[3], Primitive::Points), BlendMode::Alpha);
        points.state.point_size = 3.0f;
        frame.draws.push_back(points);
        Draw lines = unlit(view_as(geometry[3], Primitive::LineStrip), BlendMode::Add);
        lines.state.line_width = 2.0f;
        frame.draws.push_back(lines);

        Draw outside = unlit(geometry[4].view(), BlendMode::None);
        outside.state.model = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 5.0f));  // behind the far plane
        frame.draws.push_back(outside);
        Draw empty = unlit(geometry[4].view(), BlendMode::None);
        empty.mesh.index_count = 0;  // indices given, none drawn
        empty.mesh.indices = nullptr;
        empty.mesh.vertex_count = 2;
        frame.draws.push_back(empty);
        for (std::size_t i = 5; i < geometry.size(); ++i)
            frame.draws.push_back(unlit(geometry[i].view(), i % 2 ? BlendMode::Alpha : BlendMode::Add));
        frame.clear_color = {0.1f, 0.2f, 0.3f, 1.0f};

        // Chunks: 9800, 2500, 3000 triangles, 600 points, 599 lines, then
        // the small draws (one chunk each); the rejected and empty draws have none.
        chunks = 5 + 2 + 2 + 1 + 1 + (geometry.size() - 5);
    }
};

struct Result {
    std::vector<std::uint8_t> pixels;
    std::vector<float> depth;
    FrameStats stats;
};

Result render(const Frame& frame, DeviceOptions options, const Result* start = nullptr) {
    Result r;
    r.pixels.assign(std::size_t(kWidth) * kHeight * 4, 0);
    r.depth.assign(std::size_t(kWidth) * kHeight, 1.0f);
    if (start) {
        r.pixels = start->pixels;
        r.depth = start->depth;
    }
    Framebuffer fb(kWidth, kHeight, PixelFormat::RGBA8, r.pixels.data(), kWidth * 4, r.depth.data());
    Device device(options);
    device.submit(frame, fb, &r.stats).wait();  // with stats: kernel names too
    return r;
}

DeviceOptions options(int threads, int tile, std::size_t budget) {
    DeviceOptions o;
    o.threads = threads;
    o.tile_size = tile;
    o.bin_budget_bytes = budget;
    return o;
}

void expect_same_stats(const FrameStats& a, const FrameStats& b) {
    EXPECT_EQ(a.triangles_in, b.triangles_in);
    test::expect_same_triangle_counts(a, b);
    EXPECT_EQ(a.pixels_shaded, b.pixels_shaded);
    EXPECT_EQ(a.draws_rejected, b.draws_rejected);
    EXPECT_EQ(a.draw_kernels, b.draw_kernels);
}

TEST(Batches, TinyBudgetDrawsTheSameBytesForEveryThreadCountAndTileSize) {
    const Scene scene;
    const Result reference = render(scene.frame, options(1, 64, DeviceOptions{}.bin_budget_bytes));
    ASSERT_EQ(reference.stats.batches, 1u);
    ASSERT_EQ(reference.stats.draws_rejected, 1u);
    ASSERT_NE(reference.stats.draw_kernels.at(2).find("/texture"), std::string::npos);  // stats: kernel names asked for
    ASSERT_GT(reference.stats.pixels_shaded, std::uint64_t(kWidth) * kHeight * 2);
    for (int threads = 1; threads <= 4; ++threads)
        for (int tile : {16, 32, 64, 128, 256})
            for (std::size_t budget : {kTinyBudget, DeviceOptions{}.bin_budget_bytes}) {
                SCOPED_TRACE("threads " + std::to_string(threads) + ", tile " + std::to_string(tile) +
                             ", budget " + std::to_string(budget));
                const Result r = render(scene.frame, options(threads, tile, budget));
                EXPECT_EQ(r.stats.batches, budget == kTinyBudget ? scene.chunks : 1u);
                ASSERT_TRUE(r.pixels == reference.pixels);
                ASSERT_TRUE(r.depth == reference.depth);
                expect_same_stats(r.stats, reference.stats);
            }
}

TEST(Batches, FrameWithoutClearKeepsTheCallersPixelsAndDepth) {
    Scene scene;
    scene.frame.clear = false;
    // Start from an earlier frame's image and depth (not a clear's).
    const Result start = render(Scene().frame, options(2, 32, DeviceOptions{}.bin_budget_bytes));
    const Result reference = render(scene.frame, options(1, 64, DeviceOptions{}.bin_budget_bytes), &start);
    EXPECT_FALSE(reference.pixels == start.pixels);
    for (int threads : {1, 3})
        for (int tile : {16, 128}) {
            SCOPED_TRACE("threads " + std::to_string(threads) + ", tile " + std::to_string(tile));
            const Result r = render(scene.frame, options(threads, tile, kTinyBudget), &start);
            EXPECT_EQ(r.stats.batches, scene.chunks);
            ASSERT_TRUE(r.pixels == reference.pixels);
            ASSERT_TRUE(r.depth == reference.depth);
        }
}

// Early depth rejection across a batch boundary: the first batch writes a
// depth farther than the clear depth (depth func Always), the second draws
// in front of it but behind the clear depth. A bound restarted from the
// clear depth would reject it.
TEST(Batches, EarlyDepthBoundsCarryAcrossBatches) {
    std::vector<glm::vec4> quad{{-1, -1, 0, 1}, {1, -1, 0, 1}, {1, 1, 0, 1}, {-1, 1, 0, 1}};
    const std::vector<std::uint32_t> idx{0, 1, 2, 0, 2, 3};
    auto at_depth = [&](std::vector<glm::vec4>& p, float window_z) {
        for (glm::vec4& v : p) v.z = 2.0f * window_z - 1.0f;
        return p;
    };
    std::vector<glm::vec4> far = at_depth(quad, 0.8f), middle = at_depth(quad, 0.7f);
    Frame frame;
    frame.clear_depth = 0.5f;
    Draw a = unlit(Mesh{Primitive::Triangles, far.data(), nullptr, nullptr, 4, idx.data(), 6}, BlendMode::None);
    a.state.color = {1, 0, 0, 1};
    a.state.depth_func = CompareFunc::Always;
    Draw b = unlit(Mesh{Primitive::Triangles, middle.data(), nullptr, nullptr, 4, idx.data(), 6}, BlendMode::None);
    b.state.color = {0, 1, 0, 1};
    frame.draws = {a, b};
    for (int tile : {16, 64, 256})
        for (std::size_t budget : {kTinyBudget, DeviceOptions{}.bin_budget_bytes}) {
            SCOPED_TRACE("tile " + std::to_string(tile) + ", budget " + std::to_string(budget));
            const Result r = render(frame, options(2, tile, budget));
            EXPECT_EQ(r.stats.batches, budget == kTinyBudget ? 2u : 1u);
            for (std::size_t i = 0; i < r.depth.size(); ++i) {
                ASSERT_NEAR(r.depth[i], 0.7f, 1e-6f) << "pixel " << i;
                ASSERT_EQ(r.pixels[4 * i + 0], 0) << "pixel " << i;
                ASSERT_EQ(r.pixels[4 * i + 1], 255) << "pixel " << i;
            }
        }
}

TEST(Batches, RunInACallerOwnedArena) {
    const Scene scene;
    const Result reference = render(scene.frame, options(1, 64, DeviceOptions{}.bin_budget_bytes));
    tbb::task_arena arena(2);
    DeviceOptions o = options(0, 32, kTinyBudget);
    o.arena = &arena;
    const Result r = render(scene.frame, o);
    EXPECT_EQ(r.stats.batches, scene.chunks);
    EXPECT_TRUE(r.pixels == reference.pixels);
}

// The bins of a batch stay within the budget plus about one chunk (on a
// uniform mesh, where the bytes per triangle of one step predict the next).
TEST(Batches, BinsOfABatchStayNearTheBudget) {
    std::mt19937 rng(3);
    const Geometry g = grid(200, -1.0f, 1.0f, rng);  // 80,000 triangles of ~1x0.75 pixels: 40 chunks
    Frame frame;
    frame.draws.push_back(unlit(g.view(), BlendMode::None));
    const Result whole = render(frame, options(2, 64, DeviceOptions{}.bin_budget_bytes));
    ASSERT_EQ(whole.stats.batches, 1u);
    const std::uint64_t total = whole.stats.batch_bin_bytes_max, per_chunk = total / 40;
    ASSERT_GT(per_chunk, 0u);
    const std::size_t budget = total / 8;
    const Result batched = render(frame, options(2, 64, budget));
    // Every batch but the last reaches the budget; none exceeds it by more
    // than two chunks.
    EXPECT_LE(batched.stats.batches, total / budget + 1);
    EXPECT_GE(batched.stats.batches, total / (budget + 2 * per_chunk));
    EXPECT_GE(batched.stats.batch_bin_bytes_max, budget);
    EXPECT_LE(batched.stats.batch_bin_bytes_max, budget + 2 * per_chunk);
    EXPECT_TRUE(batched.pixels == whole.pixels);
}

TEST(Batches, ZeroBudgetIsAnError) {
    DeviceOptions o;
    o.bin_budget_bytes = 0;
    try {
        Device device(o);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("bin_budget_bytes"), std::string::npos) << e.what();
    }
}

}  // namespace
