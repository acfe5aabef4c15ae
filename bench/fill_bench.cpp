// Fill rate (pixels/s) through the public API, 1920x1080, unlit smooth
// vertex colors, identity matrices (positions given in clip space, w = 1).
//
//   fill/large_opaque   12 full-screen layers (2 triangles each) drawn back to
//                       front with depth test "less": every layer shades every pixel
//   fill/large_blend    the same layers alpha-blended (no depth writes)
//   fill/small_2px      one screen-filling grid of 2x2-pixel cells: triangles of 2 pixels
//   fill/small_8px      4x4-pixel cells: triangles of 8 pixels
//   fill/large_bilinear the large_opaque layers textured (256x256 RGBA,
//                       modulate), magnified: bilinear
//   fill/large_trilinear the same minified (s, t up to 16: lambda about 1.9),
//                       linear_mipmap_linear: two levels, 8 texels per pixel
//
// Counters: pixels/s (fragments that passed coverage and depth), tris/s.
// Argument: worker threads.
#include "bench_common.h"

#include <benchmark/benchmark.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace tessera;

constexpr int kWidth = 1920, kHeight = 1080;

struct Geometry {
    std::vector<glm::vec4> positions, colors;
    std::vector<std::uint32_t> indices;
    std::vector<glm::vec2> texcoords;
    std::shared_ptr<const Texture> texture;  // a stable address for the draws
    std::vector<Draw> draws;
};

DrawState unlit() {
    DrawState s;
    s.lighting = false;
    return s;
}

Mesh mesh_of(const Geometry& g, std::size_t first_index, std::size_t count) {
    Mesh m;
    m.positions = g.positions.data();
    m.colors = g.colors.data();
    m.vertex_count = g.positions.size();
    m.indices = g.indices.data() + first_index;
    m.index_count = count;
    m.texcoords = g.texcoords.empty() ? nullptr : g.texcoords.data();
    return m;
}

Geometry layers(bool blend) {
    Geometry g;
    const int n = 12;
    for (int l = 0; l < n; ++l) {
        const float z = 0.9f - 1.6f * float(l) / float(n - 1);  // back to front
        const float a = blend ? 0.35f : 1.0f;
        const std::uint32_t b = std::uint32_t(g.positions.size());
        for (glm::vec2 p : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
            g.positions.emplace_back(p, z, 1.0f);
            g.colors.emplace_back(0.5f + 0.5f * p.x, 0.5f + 0.5f * p.y, float(l) / float(n), a);
        }
        for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) g.indices.push_back(b + i);
    }
    for (int l = 0; l < n; ++l) {
        DrawState s = unlit();
        if (blend) {
            s.blend = BlendMode::Alpha;
            s.depth_write = false;
        }
        g.draws.push_back({mesh_of(g, std::size_t(6 * l), 6), s});
    }
    return g;
}

// 256x256 RGBA of smooth gradients and a fine checker: every level differs.
std::shared_ptr<const Texture> bench_texture() {
    const int n = 256;
    std::vector<std::uint8_t> px(std::size_t(n) * n * 4);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            std::uint8_t* p = px.data() + (std::size_t(y) * n + x) * 4;
            const bool check = ((x >> 2) + (y >> 2)) & 1;
            p[0] = std::uint8_t(x);
            p[1] = std::uint8_t(y);
            p[2] = check ? 230 : 40;
            p[3] = 255;
        }
    return std::make_shared<const Texture>(n, n, px.data());
}

// The large_opaque layers, textured with texture coordinates 0..repeats.
Geometry textured_layers(TextureFilter min_filter, float repeats) {
    Geometry g = layers(false);
    g.texture = bench_texture();
    for (const glm::vec4& p : g.positions) g.texcoords.emplace_back((p.x + 1.0f) * 0.5f * repeats, (p.y + 1.0f) * 0.5f * repeats);
    for (std::size_t l = 0; l < g.draws.size(); ++l) {
        g.draws[l].mesh = mesh_of(g, 6 * l, 6);
        TextureUnit& u = g.draws[l].state.texture_unit;
        u.texture = g.texture.get();
        u.min_filter = min_filter;
        u.mag_filter = TextureFilter::Linear;
    }
    return g;
}

Geometry tiny(int cell) {
    Geometry g;
    const int nx = kWidth / cell, ny = kHeight / cell;
    for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i) {
            const float x = 2.0f * float(i * cell) / kWidth - 1.0f, y = 2.0f * float(j * cell) / kHeight - 1.0f;
            g.positions.emplace_back(x, y, 0.0f, 1.0f);
            g.colors.emplace_back(float(i % 8) / 7.0f, float(j % 8) / 7.0f, 0.5f, 1.0f);
        }
    auto at = [&](int i, int j) { return std::uint32_t(j * (nx + 1) + i); };
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
            for (std::uint32_t v : {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)})
                g.indices.push_back(v);
    g.draws.push_back({mesh_of(g, 0, g.indices.size()), unlit()});
    return g;
}

void BM_Fill(benchmark::State& state, Geometry (*make)()) {
    const Geometry g = make();
    Frame frame;
    frame.draws = g.draws;
    DeviceOptions o;
    o.threads = int(state.range(0));
    Device device(o);
    Framebuffer fb(kWidth, kHeight);
    FrameStats stats;
    device.submit(frame, fb, &stats).wait();  // warm-up: sizes the frame arenas
    for (auto _ : state) {
        stats = FrameStats{};
        device.submit(frame, fb, &stats).wait();
    }
    state.counters["pixels/s"] =
        benchmark::Counter(double(stats.pixels_shaded), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["tris/s"] =
        benchmark::Counter(double(stats.triangles_in), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["pixels"] = double(stats.pixels_shaded);
    state.counters["triangles"] = double(stats.triangles_in);
}

}  // namespace

int main(int argc, char** argv) {
    struct Case {
        const char* name;
        Geometry (*make)();
    };
    const Case cases[] = {{"large_opaque", [] { return layers(false); }},
                          {"large_blend", [] { return layers(true); }},
                          {"small_2px", [] { return tiny(2); }},
                          {"small_8px", [] { return tiny(4); }},
                          {"large_bilinear", [] { return textured_layers(TextureFilter::Linear, 4.0f); }},
                          {"large_trilinear", [] { return textured_layers(TextureFilter::LinearMipmapLinear, 16.0f); }}};
    for (const Case& c : cases)
        benchmark::RegisterBenchmark((std::string("fill/") + c.name).c_str(), BM_Fill, c.make)
            ->Arg(1)
            ->Arg(2)
            ->ArgName("threads")
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
