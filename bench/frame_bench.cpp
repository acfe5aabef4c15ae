// End-to-end frames through the public API. Mesh loading is outside the
// timed loop; each iteration is one frame (clear, draws, finish).
//
//   frame/<scene>/<isa>/threads:N   the example and standard scenes of
//                                   apps/scenes per instruction set ("auto":
//                                   the best the CPU has)
//   specialization/<scene>/<specialized|generic>/threads:N
//                                   the vertex-bound scene lit by one
//                                   directional diffuse-only light, with the
//                                   kernels specialized for that state and with
//                                   DeviceOptions::generic_kernels (same run)
// The label of a specialization benchmark is FrameStats::draw_kernels of the
// first draw: the variants that actually ran.
#include "bench_common.h"

#include <benchmark/benchmark.h>

#include <string>

namespace {

using namespace tessera;

void run_frames(benchmark::State& state, const scene::Scene& s, const Frame& frame, const DeviceOptions& o) {
    Device device(o);
    Framebuffer fb(s.width, s.height);
    FrameStats stats;
    device.submit(frame, fb, &stats).wait();  // warm-up: sizes the frame arenas
    if (!stats.draw_kernels.empty()) state.SetLabel(stats.draw_kernels.front());
    for (auto _ : state) {
        stats = FrameStats{};
        device.submit(frame, fb, &stats).wait();
    }
    state.counters["triangles"] = static_cast<double>(stats.triangles_in);
    state.counters["tris/s"] = benchmark::Counter(static_cast<double>(stats.triangles_in),
                                                  benchmark::Counter::kIsIterationInvariantRate);
    state.counters["pixels/s"] = benchmark::Counter(static_cast<double>(stats.pixels_shaded),
                                                    benchmark::Counter::kIsIterationInvariantRate);
}

const scene::Scene* load_or_skip(benchmark::State& state, const std::string& name) {
    try {
        return &bench::cached_scene(name);
    } catch (const Error& e) {
        state.SkipWithError(e.what());
        return nullptr;
    }
}

void BM_Frame(benchmark::State& state, const std::string& name, SimdLevel level) {
    if (!bench::simd_supported(level)) {
        state.SkipWithError("SIMD level not supported by this CPU");
        return;
    }
    const scene::Scene* s = load_or_skip(state, name);
    if (!s) return;
    DeviceOptions o;
    o.threads = static_cast<int>(state.range(0));
    o.simd = level;
    run_frames(state, *s, s->make_frame(), o);
}

// The scene's draws with one directional light, diffuse only (no specular
// product): the case the directional_diffuse vertex variant is made for.
Frame directional_diffuse_frame(const scene::Scene& s) {
    Frame frame = s.make_frame();
    for (Draw& d : frame.draws) {
        Light l;
        l.position = glm::vec4(glm::normalize(glm::vec3(0.5f, 1.0f, 0.8f)), 0.0f);
        l.diffuse = {0.9f, 0.9f, 0.85f, 1.0f};
        l.specular = {0.0f, 0.0f, 0.0f, 1.0f};
        d.state.lights[0] = l;
        d.state.light_count = 1;
        d.state.lighting = true;
        d.state.front_material.specular = {0.0f, 0.0f, 0.0f, 1.0f};
        d.state.back_material.specular = {0.0f, 0.0f, 0.0f, 1.0f};
    }
    return frame;
}

void BM_Specialization(benchmark::State& state, const std::string& name, bool generic) {
    const scene::Scene* s = load_or_skip(state, name);
    if (!s) return;
    DeviceOptions o;
    o.threads = static_cast<int>(state.range(0));
    o.generic_kernels = generic;
    run_frames(state, *s, directional_diffuse_frame(*s), o);
}

void register_all() {
    std::vector<std::string> scenes = {"default.json", "spotlights.json", "bunny.json"};
    for (const std::string& s : bench::standard_scenes()) scenes.push_back(s);
    for (const std::string& name : scenes) {
        std::vector<SimdLevel> levels = {SimdLevel::Auto};
        for (SimdLevel l : bench::explicit_levels()) levels.push_back(l);
        for (SimdLevel level : levels)
            benchmark::RegisterBenchmark(("frame/" + name + "/" + to_string(level)).c_str(), BM_Frame, name, level)
                ->Arg(1)
                ->Arg(2)
                ->ArgName("threads")
                ->Unit(benchmark::kMillisecond)
                ->UseRealTime();
    }
    const std::string scene = "bench_vertex_bound.json";
    for (bool generic : {false, true})
        benchmark::RegisterBenchmark(
            ("specialization/" + scene + (generic ? "/generic" : "/specialized")).c_str(), BM_Specialization,
            scene, generic)
            ->Arg(1)
            ->Arg(2)
            ->ArgName("threads")
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
}

}  // namespace

int main(int argc, char** argv) {
    register_all();
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
