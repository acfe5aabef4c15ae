// Triangle setup + binning throughput (triangles/s), through the internal
// FrameBins API on one thread: begin_batch, setup_chunk over chunks of 2048
// triangles (the frame processor's granularity) and finish_binning, after
// window_vertices (the per-vertex outcodes and window positions); no
// rasterization. Shaded vertices are made directly in clip space.
//
//   setup/grid_4px     1920x1080 covered by 4x4-pixel cells (2 triangles each,
//                      indexed, shared vertices): trivially accepted, one tile each
//   setup/grid_16px    16x16-pixel cells: some triangles touch several tiles
//   setup/clip_near    every triangle crosses the near plane (small ones)
//   setup/clip_guard   every triangle leaves the guard band (about 2^21 pixels):
//                      homogeneous clipping against an x or a y plane
// Counters: triangles, drawn and clipped (FrameStats) of one frame.
#include "bench_common.h"
#include "support/grid_indices.h"
#include "support/vertex_soup.h"

#include <benchmark/benchmark.h>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace {

using namespace tessera;

constexpr int kWidth = 1920, kHeight = 1080;
constexpr std::size_t kChunk = 2048;

// Shaded vertices (front colors only, no clip distances) and their indices.
struct Soup {
    test::VertexSoup verts;
    std::vector<std::uint32_t> indices;
    void add(glm::vec4 clip, glm::vec4 color) { verts.add(clip, color); }
};

glm::vec4 window_to_clip(float xw, float yw, float w) {
    return {(xw / (kWidth * 0.5f) - 1.0f) * w, (yw / (kHeight * 0.5f) - 1.0f) * w, 0.2f * w, w};
}

glm::vec4 color_of(std::size_t i) { return {float(i % 7) / 6.0f, float(i % 5) / 4.0f, 0.5f, 1.0f}; }

Soup grid(int cell) {
    Soup s;
    const int nx = kWidth / cell, ny = kHeight / cell;
    for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i)
            s.add(window_to_clip(float(i * cell) + 0.3f, float(j * cell) + 0.2f, 1.0f + 0.001f * float(i)),
                  color_of(std::size_t(i + j)));
    s.indices = test::grid_indices(nx, ny);
    return s;
}

constexpr std::size_t kClipTriangles = 65536;

// Small triangles (about 20-40 pixels visible) straddling the near plane
// (eye z from -0.9 to -1.1, near = 1), spread over the screen: the cost of
// the homogeneous clip itself, not of binning large clipped polygons.
Soup clip_near() {
    const glm::mat4 proj = glm::perspective(glm::radians(60.0f), float(kWidth) / kHeight, 1.0f, 100.0f);
    Soup s;
    for (std::size_t t = 0; t < kClipTriangles; ++t) {
        const float x = -0.9f + 1.8f * float(t % 997) / 997.0f, y = -0.5f + float(t % 101) / 101.0f;
        s.add(proj * glm::vec4(x, y, -0.9f, 1.0f), color_of(t));
        s.add(proj * glm::vec4(x + 0.04f, y, -1.1f, 1.0f), color_of(t + 1));
        s.add(proj * glm::vec4(x, y + 0.04f, -1.1f, 1.0f), color_of(t + 2));
    }
    return s;
}

// Needles from a vertex near the right (or bottom) edge of the screen to two
// vertices 3e4 NDC units away (about 3e7 pixels, beyond the guard band):
// clipped against the x (or y) guard-band plane, a few pixels on screen.
Soup clip_guard() {
    Soup s;
    for (std::size_t t = 0; t < kClipTriangles; ++t) {
        const float w = 2.0f + float(t % 5), d = float(t % 37);
        if (t % 2 == 0) {
            const float yw = float(t % 1069), y = (yw / (kHeight * 0.5f) - 1.0f) * w;
            s.add(window_to_clip(float(kWidth) - 40.0f + d, yw, w), color_of(t));
            s.add(glm::vec4(3.0e4f * w, y, 0.1f * w, w), color_of(t + 1));
            s.add(glm::vec4(3.0e4f * w, y + 20.0f * w, 0.1f * w, w), color_of(t + 2));
        } else {
            const float xw = float(t % 1913), x = (xw / (kWidth * 0.5f) - 1.0f) * w;
            s.add(window_to_clip(xw, 40.0f - d, w), color_of(t));
            s.add(glm::vec4(x + 20.0f * w, -3.0e4f * w, 0.1f * w, w), color_of(t + 1));
            s.add(glm::vec4(x, -3.0e4f * w, 0.1f * w, w), color_of(t + 2));
        }
    }
    return s;
}

void BM_Setup(benchmark::State& state, Soup (*make)()) {
    Soup soup = make();
    detail::ShadedVertices verts = soup.verts.view();
    // The per-vertex half of setup (outcodes, window positions), as the
    // frame runs it after vertex shading: part of the timed work.
    test::WindowVertexArrays window;
    window.attach(verts);
    const detail::WindowVerticesFn window_vertices = detail::window_vertices_for(detect_simd_level());
    const detail::WindowParams window_params = detail::make_window_params(0, kWidth, kHeight);
    detail::DrawSetup draw;
    draw.primitives = test::primitive_stream(Primitive::Triangles, soup.indices, verts.count);
    const std::size_t triangles = detail::primitive_count(draw.primitives);

    detail::FrameBins bins;
    FrameStats stats;
    auto frame = [&] {
        stats = FrameStats{};
        window_vertices(window_params, 0, verts.count, verts);
        bins.begin_batch(detail::TargetInfo{kWidth, kHeight, 64});
        test::setup_in_chunks(bins, draw, verts, kChunk, stats);
        bins.finish_binning();
        benchmark::DoNotOptimize(bins.tile_load(0));
    };
    frame();  // warm-up: the bins grow to the frame's size once
    for (auto _ : state) frame();
    state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(triangles));
    state.counters["triangles"] = double(triangles);
    state.counters["drawn"] = double(stats.triangles_drawn);
    state.counters["clipped"] = double(stats.triangles_clipped);
}

}  // namespace

int main(int argc, char** argv) {
    struct Case {
        const char* name;
        Soup (*make)();
    };
    const Case cases[] = {{"grid_4px", [] { return grid(4); }},
                          {"grid_16px", [] { return grid(16); }},
                          {"clip_near", clip_near},
                          {"clip_guard", clip_guard}};
    for (const Case& c : cases)
        benchmark::RegisterBenchmark((std::string("setup/") + c.name).c_str(), BM_Setup, c.make)
            ->Unit(benchmark::kMillisecond);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
