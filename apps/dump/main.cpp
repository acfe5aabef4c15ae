// tessera-dump: renders a tessera-scene/1 file to an image.
//
//   tessera-dump SCENE.json -o OUT.png [--threads N] [--tile-size N]
//                [--frames N] [--simd auto|scalar|sse4|avx2|avx512] [--generic-kernels]
//                [--stats]
//
// --stats prints one JSON object: frame times (the frame alone: clear, draws,
// finish), counters, and per draw the kernel variants it ran.
//
// The image file holds the framebuffer's bytes as rendered, RGB not
// multiplied by alpha (apps/common/image_io.h).
//
// Exit codes: 0 success, 2 bad input (message on stderr), 1 other failure.
#include "image_io.h"

#include <tessera/scene/scene.h>
#include <tessera/tessera.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <exception>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace {

constexpr const char* kUsage =
    "usage: tessera-dump SCENE.json -o OUT.{png,tif,tga,bmp,exr,ppm,...} [--threads N] [--tile-size N]\n"
    "                    [--frames N] [--simd auto|scalar|sse4|avx2|avx512] [--generic-kernels] [--stats]\n";

struct BadInput {
    std::string message;
};

struct Options {
    std::string scene;
    std::string output;
    int threads = 0;
    int tile_size = 64;
    int frames = 1;
    tessera::SimdLevel simd = tessera::SimdLevel::Auto;
    bool stats = false;
    bool generic_kernels = false;
};

int parse_int(std::string_view flag, std::string_view text, int lo, int hi) {
    int value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || value < lo || value > hi)
        throw BadInput{std::string(flag) + ": expected an integer in " + std::to_string(lo) + ".." +
                       std::to_string(hi) + ", got '" + std::string(text) + "'"};
    return value;
}

tessera::SimdLevel parse_simd(std::string_view text) {
    for (auto level : {tessera::SimdLevel::Auto, tessera::SimdLevel::Scalar, tessera::SimdLevel::SSE4,
                       tessera::SimdLevel::AVX2, tessera::SimdLevel::AVX512})
        if (text == tessera::to_string(level)) return level;
    throw BadInput{"--simd: expected auto, scalar, sse4, avx2 or avx512, got '" + std::string(text) + "'"};
}

Options parse_args(int argc, char** argv) {
    Options o;
    std::vector<std::string_view> args(argv + 1, argv + argc);
    auto value = [&](std::size_t& i) -> std::string_view {
        if (i + 1 >= args.size()) throw BadInput{std::string(args[i]) + ": missing value"};
        return args[++i];
    };
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string_view a = args[i];
        if (a == "-o" || a == "--output") o.output = value(i);
        else if (a == "--threads") o.threads = parse_int(a, value(i), 1, 1024);
        else if (a == "--tile-size") o.tile_size = parse_int(a, value(i), 16, 256);
        else if (a == "--frames") o.frames = parse_int(a, value(i), 1, 100000);
        else if (a == "--simd") o.simd = parse_simd(value(i));
        else if (a == "--stats") o.stats = true;
        else if (a == "--generic-kernels") o.generic_kernels = true;
        else if (a == "-h" || a == "--help") { std::fputs(kUsage, stdout); std::exit(0); }
        else if (!a.empty() && a[0] == '-') throw BadInput{"unknown option '" + std::string(a) + "'"};
        else if (o.scene.empty()) o.scene = a;
        else throw BadInput{"more than one scene file given ('" + o.scene + "', '" + std::string(a) + "')"};
    }
    if (o.scene.empty()) throw BadInput{"no scene file given"};
    if (o.output.empty() && !o.stats) throw BadInput{"no output image given (-o OUT.png)"};
    return o;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void print_stats(const Options& o, const tessera::Device& device, const tessera::FrameStats& s,
                 const std::vector<double>& ms) {
    std::printf(
        "{\"frame_ms_median\": %.4f, \"frame_ms_min\": %.4f, \"frames\": %zu, \"threads\": %d, "
        "\"tile_size\": %d, \"simd\": \"%s\", \"triangles_in\": %llu, \"triangles_culled\": %llu, "
        "\"triangles_clipped\": %llu, \"triangles_dropped\": %llu, \"triangles_drawn\": %llu, "
        "\"pixels_shaded\": %llu, \"draws_rejected\": %llu, \"batches\": %llu, \"batch_bin_bytes_max\": %llu, "
        "\"draw_kernels\": [",
        median(ms), *std::min_element(ms.begin(), ms.end()), ms.size(), device.threads(), device.tile_size(),
        tessera::to_string(device.simd()), (unsigned long long)s.triangles_in,
        (unsigned long long)s.triangles_culled, (unsigned long long)s.triangles_clipped,
        (unsigned long long)s.triangles_dropped, (unsigned long long)s.triangles_drawn,
        (unsigned long long)s.pixels_shaded, (unsigned long long)s.draws_rejected, (unsigned long long)s.batches,
        (unsigned long long)s.batch_bin_bytes_max);
    for (std::size_t i = 0; i < s.draw_kernels.size(); ++i)
        std::printf("%s\"%s\"", i ? ", " : "", s.draw_kernels[i].c_str());  // names hold no quotes
    std::printf("]}\n");
    (void)o;
}

int run(const Options& o) {
    if (!o.output.empty() && !tessera::apps::can_write_format(o.output))
        throw BadInput{"-o " + o.output + ": no image format is known for this file extension"};
    const tessera::scene::Scene scene = tessera::scene::load_scene(o.scene);
    tessera::DeviceOptions dopt;
    dopt.threads = o.threads;
    dopt.tile_size = o.tile_size;
    dopt.simd = o.simd;
    dopt.generic_kernels = o.generic_kernels;
    tessera::Device device(dopt);
    tessera::Framebuffer fb(scene.width, scene.height);
    const tessera::Frame frame = scene.make_frame();

    // Times cover the frame alone (clear, draws, finish), after one warm-up
    // frame that also sizes the frame arenas.
    tessera::FrameStats stats;
    device.submit(frame, fb, &stats).wait();
    std::vector<double> ms;
    for (int i = 0; i < o.frames; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        device.submit(frame, fb, &stats).wait();
        const auto t1 = std::chrono::steady_clock::now();
        ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    }
    if (!o.output.empty()) tessera::apps::write_rgba8(o.output, fb.width(), fb.height(), fb.read_rgba8_top_down());
    if (o.stats) print_stats(o, device, stats, ms);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        return run(parse_args(argc, argv));
    } catch (const BadInput& e) {
        std::fprintf(stderr, "tessera-dump: %s\n%s", e.message.c_str(), kUsage);
        return 2;
    } catch (const tessera::Error& e) {  // includes scene errors
        std::fprintf(stderr, "tessera-dump: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "tessera-dump: %s\n", e.what());
        return 1;
    }
}
