// End-to-end frames through the public API. Mesh loading is outside the
// timed loop; each iteration is one frame (clear, draws, finish).
//
//   frame/<scene>/<isa>/threads:N   the example and standard scenes of
//                                   apps/scenes per instruction set ("auto":
//                                   the best the CPU has)
//   specialization/<scene>/threads:N
//                                   the vertex-bound, fill-bound and
//                                   real-mesh scenes, each lit by one
//                                   directional diffuse-only light, frames
//                                   with the kernels specialized for that
//                                   state and with DeviceOptions::generic_kernels,
//                                   alternating (counters specialized_ms,
//                                   generic_ms: medians; speedup)
//   knobs/<scene>/<knob>/threads:N  frames with the default DeviceOptions and
//                                   with one speed knob set (interpolation,
//                                   fast_rsqrt, fast_pow, subpixel_bits),
//                                   alternating (counters default_ms, knob_ms:
//                                   medians; speedup)
// The label of a specialization (knob) benchmark is FrameStats::draw_kernels
// of the first draw, specialized | generic (default | knob): the variants
// that actually ran.
#include "bench_common.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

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

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Frames of `frame` on a Device with options `a` and one with `b`: one
// iteration = one frame on each, timed alone (alternating, so a change of
// load on the machine hits both alike), after a warm-up frame that sizes the
// frame arenas. Medians of the frame times; the stats of the warm-up frames.
struct AlternatingFrames {
    double a_ms = 0, b_ms = 0;
    FrameStats a_stats, b_stats;
};
AlternatingFrames time_alternating(benchmark::State& state, const scene::Scene& s, const Frame& frame,
                                   const DeviceOptions& a, const DeviceOptions& b) {
    Device da(a), db(b);
    Framebuffer fa(s.width, s.height), fb(s.width, s.height);
    AlternatingFrames r;
    da.submit(frame, fa, &r.a_stats).wait();
    db.submit(frame, fb, &r.b_stats).wait();
    std::vector<double> ms_a, ms_b;
    auto timed = [&](Device& d, Framebuffer& target) {
        const auto t0 = std::chrono::steady_clock::now();
        d.submit(frame, target).wait();
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    };
    for (auto _ : state) {
        ms_a.push_back(timed(da, fa));
        ms_b.push_back(timed(db, fb));
    }
    r.a_ms = median(ms_a);
    r.b_ms = median(ms_b);
    return r;
}

// "kernels of x | kernels of y": the variants that actually ran.
void label_pair(benchmark::State& state, const FrameStats& x, const FrameStats& y) {
    if (!x.draw_kernels.empty() && !y.draw_kernels.empty())
        state.SetLabel(x.draw_kernels.front() + " | " + y.draw_kernels.front());
}

// The specialized kernels against DeviceOptions::generic_kernels.
void BM_Specialization(benchmark::State& state, const std::string& name) {
    const scene::Scene* s = load_or_skip(state, name);
    if (!s) return;
    DeviceOptions o;
    o.threads = static_cast<int>(state.range(0));
    DeviceOptions generic = o;
    generic.generic_kernels = true;
    const AlternatingFrames r = time_alternating(state, *s, directional_diffuse_frame(*s), o, generic);
    state.counters["specialized_ms"] = r.a_ms;
    state.counters["generic_ms"] = r.b_ms;
    state.counters["speedup"] = r.b_ms / r.a_ms;
    state.counters["triangles"] = static_cast<double>(r.a_stats.triangles_in);
    label_pair(state, r.a_stats, r.b_stats);
}

// The default options against one speed knob set.
void BM_Knob(benchmark::State& state, const std::string& name, void (*set_knob)(DeviceOptions&)) {
    const scene::Scene* s = load_or_skip(state, name);
    if (!s) return;
    DeviceOptions o;
    o.threads = static_cast<int>(state.range(0));
    DeviceOptions knob = o;
    set_knob(knob);
    const AlternatingFrames r = time_alternating(state, *s, s->make_frame(), o, knob);
    state.counters["default_ms"] = r.a_ms;
    state.counters["knob_ms"] = r.b_ms;
    state.counters["speedup"] = r.a_ms / r.b_ms;
    label_pair(state, r.a_stats, r.b_stats);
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
    for (const std::string scene : {"bench_vertex_bound.json", "bench_fill_bound.json", "bench_real_mesh.json"})
        benchmark::RegisterBenchmark(("specialization/" + scene).c_str(), BM_Specialization, scene)
            ->Arg(1)
            ->Arg(2)
            ->ArgName("threads")
            ->Iterations(5)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
    struct KnobCase {
        const char* scene;
        const char* knob;
        void (*set)(DeviceOptions&);
    };
    const KnobCase knobs[] = {
        {"bench_fill_bound.json", "affine", [](DeviceOptions& o) { o.interpolation = Interpolation::Affine; }},
        {"spotlights.json", "rsqrt_newton", [](DeviceOptions& o) { o.fast_rsqrt = FastRsqrt::NewtonStep; }},
        {"spotlights.json", "rsqrt_raw", [](DeviceOptions& o) { o.fast_rsqrt = FastRsqrt::Raw; }},
        {"spotlights.json", "pow_fast", [](DeviceOptions& o) { o.fast_pow = true; }},
        {"bench_vertex_bound.json", "rsqrt_raw+pow_fast",
         [](DeviceOptions& o) {
             o.fast_rsqrt = FastRsqrt::Raw;
             o.fast_pow = true;
         }},
        {"bench_real_mesh.json", "subpixel_4", [](DeviceOptions& o) { o.subpixel_bits = 4; }},
    };
    for (const KnobCase& k : knobs)
        benchmark::RegisterBenchmark((std::string("knobs/") + k.scene + "/" + k.knob).c_str(), BM_Knob,
                                     std::string(k.scene), k.set)
            ->Arg(1)
            ->ArgName("threads")
            ->Iterations(9)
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
