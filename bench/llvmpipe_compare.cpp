// tessera side by side with Mesa's llvmpipe (through OSMesa) on the standard
// scenes, with the same thread count, in the same run.
//
//   tessera_bench_vs_llvmpipe [--threads=N | --thread-list=1,2] [--pairs=5]
//                             [--dump-images=DIR] [benchmark flags]
//
// Mesa reads LP_NUM_THREADS once per process, so one process measures one
// thread count: with --threads=N this process does; otherwise (default
// --thread-list=1,2) it re-executes itself once per count, passing every
// other flag on (a --benchmark_out=FILE becomes FILE.threadsN per child).
//
// Benchmarks: vs_llvmpipe/<scene>/threads:N. Each of its --pairs iterations
// draws one tessera frame (submit + wait) and then one llvmpipe frame (clear,
// draws from vertex buffer objects uploaded before the timed loop, glFinish),
// each timed alone; alternating them makes a change of load on the machine
// hit both alike. Scene loading, upload and one warm-up frame of each are
// outside the timed loop. Counters: tessera_ms and llvmpipe_ms (medians),
// ratio = llvmpipe_ms / tessera_ms, diff_over_8 = fraction of pixels whose
// RGB differs between the two by more than 8/255 (a check that both drew the
// same scene). --dump-images writes both last frames as
// DIR/<scene>.threadsN.<renderer>.ppm. A table of all three ends the output.
#include "bench_common.h"
#include "gl_player.h"

#include <benchmark/benchmark.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace tessera;

int g_threads = 1;
std::string g_dump_dir;  // --dump-images=DIR: both renderers' last frame as PPM

// Both renderers of one scene, made on first use and kept for the process.
struct Renderers {
    const scene::Scene* scene = nullptr;
    Frame frame;
    std::unique_ptr<Device> device;
    std::unique_ptr<Framebuffer> fb;
    std::unique_ptr<bench::GlPlayer> gl;
};

// Destroyed explicitly at the end of main, while Mesa is still whole.
std::map<std::string, Renderers>& all_renderers() {
    static std::map<std::string, Renderers> all;
    return all;
}

Renderers& renderers(const std::string& name) {
    Renderers& r = all_renderers()[name];
    if (!r.scene) {
        const scene::Scene& s = bench::cached_scene(name);
        r.frame = s.make_frame();
        DeviceOptions o;
        o.threads = g_threads;
        r.device = std::make_unique<Device>(o);
        r.fb = std::make_unique<Framebuffer>(s.width, s.height);
        r.gl = std::make_unique<bench::GlPlayer>(s, g_threads);
        r.scene = &s;
    }
    return r;
}

double fraction_over_8(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
    std::size_t over = 0;
    for (std::size_t i = 0; i + 3 < a.size() && i + 3 < b.size(); i += 4)
        for (int c = 0; c < 3; ++c)
            if (std::abs(int(a[i + std::size_t(c)]) - int(b[i + std::size_t(c)])) > 8) {
                ++over;
                break;
            }
    return a.empty() ? 0.0 : double(over) / double(a.size() / 4);
}

void write_ppm(const std::string& path, const std::vector<std::uint8_t>& rgba, int w, int h) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return;
    std::fprintf(f, "P6\n%d %d\n255\n", w, h);
    for (std::size_t i = 0; i + 3 < rgba.size(); i += 4) std::fwrite(&rgba[i], 1, 3, f);
    std::fclose(f);
}

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double ms_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// One iteration = one tessera frame, then one llvmpipe frame: load changes
// on the machine hit both alike. The counters are the medians.
void BM_Pair(benchmark::State& state, const std::string& name) {
    Renderers* r = nullptr;
    FrameStats stats;
    try {
        r = &renderers(name);
        r->device->submit(r->frame, *r->fb, &stats).wait();  // warm-up: frame arenas
        r->gl->draw_frame();                                  // warm-up: llvmpipe compiles its shaders
    } catch (const std::exception& e) {
        state.SkipWithError(e.what());
        return;
    }
    std::vector<double> te, lp;
    for (auto _ : state) {
        auto t0 = std::chrono::steady_clock::now();
        r->device->submit(r->frame, *r->fb).wait();
        te.push_back(ms_since(t0));
        t0 = std::chrono::steady_clock::now();
        r->gl->draw_frame();
        lp.push_back(ms_since(t0));
    }
    const auto ours = r->fb->read_rgba8_top_down(), theirs = r->gl->read_rgba8_top_down();
    if (!g_dump_dir.empty()) {
        const std::string stem = g_dump_dir + "/" + name + ".threads" + std::to_string(g_threads);
        write_ppm(stem + ".tessera.ppm", ours, r->scene->width, r->scene->height);
        write_ppm(stem + ".llvmpipe.ppm", theirs, r->scene->width, r->scene->height);
    }
    state.counters["tessera_ms"] = median(te);
    state.counters["llvmpipe_ms"] = median(lp);
    state.counters["ratio"] = median(lp) / median(te);
    state.counters["diff_over_8"] = fraction_over_8(ours, theirs);
    state.counters["triangles"] = double(stats.triangles_in);
    state.SetLabel(r->gl->renderer());
}

// Console output as usual, plus the counters kept for the final table.
class Collector : public benchmark::ConsoleReporter {
public:
    Collector() : ConsoleReporter(isatty(STDOUT_FILENO) ? OO_Color : OO_None) {}
    std::map<std::string, std::map<std::string, double>> counters;  // function name -> counters
    void ReportRuns(const std::vector<Run>& runs) override {
        for (const Run& run : runs)
            if (!run.error_occurred && run.run_type == Run::RT_Iteration)
                for (const auto& [k, c] : run.counters) counters[run.run_name.function_name][k] = c.value;
        ConsoleReporter::ReportRuns(runs);
    }
};

std::string bench_name(const std::string& scene) {
    return "vs_llvmpipe/" + scene + "/threads:" + std::to_string(g_threads);
}

int run_children(const std::vector<std::string>& args, const std::string& thread_list) {
    int status_all = 0;
    std::size_t pos = 0;
    while (pos <= thread_list.size()) {
        const std::size_t comma = std::min(thread_list.find(',', pos), thread_list.size());
        const std::string t = thread_list.substr(pos, comma - pos);
        pos = comma + 1;
        if (t.empty()) continue;
        std::vector<std::string> child = {args[0], "--threads=" + t};
        for (std::size_t i = 1; i < args.size(); ++i)
            child.push_back(args[i].rfind("--benchmark_out=", 0) == 0 ? args[i] + ".threads" + t : args[i]);
        std::fflush(stdout);
        const pid_t pid = fork();
        if (pid == 0) {
            std::vector<char*> argv;
            for (std::string& a : child) argv.push_back(a.data());
            argv.push_back(nullptr);
            execv("/proc/self/exe", argv.data());
            std::perror("execv /proc/self/exe");
            _exit(127);
        }
        int status = 0;
        if (pid < 0 || waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) status_all = 1;
    }
    return status_all;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> args;  // what goes on to children, or to Google Benchmark
    std::string thread_list = "1,2", dump_dir;
    int pairs = 5;
    bool child = false;
    for (int i = 0; i < argc; ++i) {
        const std::string a = argv[i];
        if (a.rfind("--threads=", 0) == 0) {
            g_threads = std::atoi(a.c_str() + 10);
            child = true;
        } else if (a.rfind("--thread-list=", 0) == 0) {
            thread_list = a.substr(14);
        } else if (a.rfind("--pairs=", 0) == 0) {
            pairs = std::max(1, std::atoi(a.c_str() + 8));
        } else if (a.rfind("--dump-images=", 0) == 0) {
            dump_dir = a.substr(14);
        } else {
            args.push_back(a);
        }
    }
    if (!child) {
        if (!dump_dir.empty()) args.push_back("--dump-images=" + dump_dir);
        args.push_back("--pairs=" + std::to_string(pairs));
        return run_children(args, thread_list);
    }
    g_dump_dir = dump_dir;
    if (g_threads < 1) {
        std::fprintf(stderr, "--threads must be >= 1\n");
        return 2;
    }
    // Before any context exists (GlPlayer sets it too).
    setenv("LP_NUM_THREADS", std::to_string(g_threads).c_str(), 1);

    std::vector<char*> bargv;
    for (std::string& a : args) bargv.push_back(a.data());
    int bargc = int(bargv.size());
    bargv.push_back(nullptr);

    for (const std::string& s : bench::standard_scenes())
        benchmark::RegisterBenchmark(bench_name(s).c_str(), BM_Pair, s)
            ->Iterations(pairs)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
    benchmark::Initialize(&bargc, bargv.data());
    if (benchmark::ReportUnrecognizedArguments(bargc, bargv.data())) return 2;
    Collector collector;
    benchmark::RunSpecifiedBenchmarks(&collector);
    all_renderers().clear();

    std::printf("\ntessera vs llvmpipe, %d thread%s, ms per frame (ratio = llvmpipe / tessera)\n", g_threads,
                g_threads == 1 ? "" : "s");
    std::printf("%-28s %12s %12s %8s\n", "scene", "tessera", "llvmpipe", "ratio");
    for (const std::string& s : bench::standard_scenes()) {
        const auto it = collector.counters.find(bench_name(s));
        if (it == collector.counters.end()) continue;
        auto& c = it->second;
        std::printf("%-28s %12.2f %12.2f %7.2fx\n", s.c_str(), c["tessera_ms"], c["llvmpipe_ms"], c["ratio"]);
    }
    benchmark::Shutdown();
    return 0;
}
