// End-to-end frames of the example scenes, per thread count and SIMD level.
// Mesh loading is outside the timed loop; each iteration is one frame
// (clear, draws, finish).
#include <tessera/scene/scene.h>
#include <tessera/tessera.h>

#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>

namespace {

const tessera::scene::Scene& scene(const std::string& name) {
    static std::map<std::string, std::unique_ptr<tessera::scene::Scene>> cache;
    auto& slot = cache[name];
    if (!slot)
        slot = std::make_unique<tessera::scene::Scene>(
            tessera::scene::load_scene(std::string(TESSERA_SCENES_DIR) + "/" + name));
    return *slot;
}

void BM_Frame(benchmark::State& state, const std::string& name, tessera::SimdLevel level) {
    const int threads = static_cast<int>(state.range(0));
    if (static_cast<int>(level) > static_cast<int>(tessera::detect_simd_level())) {
        state.SkipWithError("SIMD level not supported by this CPU");
        return;
    }
    const tessera::scene::Scene* s = nullptr;
    try {
        s = &scene(name);
    } catch (const tessera::Error& e) {
        state.SkipWithError(e.what());
        return;
    }
    tessera::DeviceOptions o;
    o.threads = threads;
    o.simd = level;
    tessera::Device device(o);
    tessera::Framebuffer fb(s->width, s->height);
    const tessera::Frame frame = s->make_frame();
    tessera::FrameStats stats;
    device.submit(frame, fb, &stats).wait();  // warm-up: sizes the frame arenas
    for (auto _ : state) device.submit(frame, fb, &stats).wait();
    state.counters["triangles"] = static_cast<double>(stats.triangles_in);
    state.counters["tris/s"] = benchmark::Counter(static_cast<double>(stats.triangles_in),
                                                  benchmark::Counter::kIsIterationInvariantRate);
    state.counters["pixels/s"] = benchmark::Counter(static_cast<double>(stats.pixels_shaded),
                                                    benchmark::Counter::kIsIterationInvariantRate);
}

void register_all() {
    for (const char* name : {"default.json", "spotlights.json", "bunny.json"})
        for (auto level : {tessera::SimdLevel::Scalar, tessera::SimdLevel::SSE4, tessera::SimdLevel::AVX2,
                           tessera::SimdLevel::AVX512})
            benchmark::RegisterBenchmark((std::string("frame/") + name + "/" + tessera::to_string(level)).c_str(),
                                         BM_Frame, std::string(name), level)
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
