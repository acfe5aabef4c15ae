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

// One iteration = one frame with the specialized kernels, then one with
// DeviceOptions::generic_kernels, each timed alone (alternating, so a change
// of load on the machine hits both alike). Counters: the medians and their ratio.
void BM_Specialization(benchmark::State& state, const std::string& name) {
    const scene::Scene* s = load_or_skip(state, name);
    if (!s) return;
    const Frame frame = directional_diffuse_frame(*s);
    DeviceOptions o;
    o.threads = static_cast<int>(state.range(0));
    Device specialized(o);
    o.generic_kernels = true;
    Device generic(o);
    Framebuffer fb_s(s->width, s->height), fb_g(s->width, s->height);
    FrameStats stats_s, stats_g;
    specialized.submit(frame, fb_s, &stats_s).wait();  // warm-up: sizes the frame arenas
    generic.submit(frame, fb_g, &stats_g).wait();
    std::vector<double> ms_s, ms_g;
    auto timed = [](Device& d, const Frame& f, Framebuffer& fb) {
        const auto t0 = std::chrono::steady_clock::now();
        d.submit(f, fb).wait();
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    };
    for (auto _ : state) {
        ms_s.push_back(timed(specialized, frame, fb_s));
        ms_g.push_back(timed(generic, frame, fb_g));
    }
    state.counters["specialized_ms"] = median(ms_s);
    state.counters["generic_ms"] = median(ms_g);
    state.counters["speedup"] = median(ms_g) / median(ms_s);
    state.counters["triangles"] = static_cast<double>(stats_s.triangles_in);
    if (!stats_s.draw_kernels.empty() && !stats_g.draw_kernels.empty())
        state.SetLabel(stats_s.draw_kernels.front() + " | " + stats_g.draw_kernels.front());
}

// One iteration = one frame with the default options, then one with the
// knob set, alternating like BM_Specialization.
void BM_Knob(benchmark::State& state, const std::string& name, void (*set_knob)(DeviceOptions&)) {
    const scene::Scene* s = load_or_skip(state, name);
    if (!s) return;
    const Frame frame = s->make_frame();
    DeviceOptions o;
    o.threads = static_cast<int>(state.range(0));
    Device plain(o);
    set_knob(o);
    Device knob(o);
    Framebuffer fb_p(s->width, s->height), fb_k(s->width, s->height);
    FrameStats stats_p, stats_k;
    plain.submit(frame, fb_p, &stats_p).wait();  // warm-up
    knob.submit(frame, fb_k, &stats_k).wait();
    std::vector<double> ms_p, ms_k;
    auto timed = [](Device& d, const Frame& f, Framebuffer& fb) {
        const auto t0 = std::chrono::steady_clock::now();
        d.submit(f, fb).wait();
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    };
    for (auto _ : state) {
        ms_p.push_back(timed(plain, frame, fb_p));
        ms_k.push_back(timed(knob, frame, fb_k));
    }
    state.counters["default_ms"] = median(ms_p);
    state.counters["knob_ms"] = median(ms_k);
    state.counters["speedup"] = median(ms_p) / median(ms_k);
    if (!stats_p.draw_kernels.empty() && !stats_k.draw_kernels.empty())
        state.SetLabel(stats_p.draw_kernels.front() + " | " + stats_k.draw_kernels.front());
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
