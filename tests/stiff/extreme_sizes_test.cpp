// Extreme sizes: no triangles, a 1x1 image, the largest image (16384^2), and
// ten million triangles. Peak memory (getrusage, ru_maxrss) is printed.
#include "stiff_harness.h"

#include <gtest/gtest.h>

#include <sys/resource.h>

#include <fstream>
#include <string>

namespace stiff {
namespace {

double peak_rss_mib() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_maxrss) / 1024.0;  // Linux: KiB
}

double available_mib() {
    std::ifstream in("/proc/meminfo");  // lines "MemAvailable:   123456 kB"
    for (std::string line; std::getline(in, line);)
        if (line.rfind("MemAvailable:", 0) == 0) return std::stod(line.substr(13)) / 1024.0;
    return 0;
}

TEST(ExtremeSizes, NoTriangles) {
    Geometry empty;
    const Result r = render(8, 8, {{empty, unlit({1, 1, 1, 1}, glm::mat4(1.0f))}}, {}, {0, 0, 1, 1});
    EXPECT_EQ(r.stats.triangles_in, 0u);
    EXPECT_EQ(r.stats.pixels_shaded, 0u);
    EXPECT_EQ(r.count_red(0), 64u);
    Geometry two_vertices;
    two_vertices.positions = {{0, 0, 0, 1}, {1, 0, 0, 1}};
    const Result r2 = render(8, 8, {{two_vertices, unlit({1, 1, 1, 1}, glm::mat4(1.0f))}});
    EXPECT_EQ(r2.stats.triangles_in, 0u);
}

TEST(ExtremeSizes, OnePixelImage) {
    Geometry covering, missing;
    covering.positions = {{0.4f, 0.4f, 0, 1}, {0.6f, 0.4f, 0, 1}, {0.5f, 0.6f, 0, 1}};  // contains (0.5, 0.5)
    missing.positions = {{0.0f, 0.0f, 0, 1}, {0.4f, 0.0f, 0, 1}, {0.0f, 0.4f, 0, 1}};   // does not
    const glm::mat4 proj = window_ortho(1, 1);
    const Result hit = render(1, 1, {{covering, unlit({0.2f, 0.4f, 0.6f, 1}, proj)}});
    const Result miss = render(1, 1, {{missing, unlit({0.2f, 0.4f, 0.6f, 1}, proj)}});
    EXPECT_EQ(hit.at(0, 0)[0], 51);
    EXPECT_EQ(hit.at(0, 0)[1], 102);
    EXPECT_EQ(hit.at(0, 0)[2], 153);
    EXPECT_EQ(miss.at(0, 0)[0], 0);
    // A perspective sphere-sized quad around the view axis at 1x1.
    Geometry quad;
    quad.positions = {{-1, -1, -3, 1}, {1, -1, -3, 1}, {1, 1, -3, 1}, {-1, 1, -3, 1}};
    quad.indices = {0, 1, 2, 0, 2, 3};
    const Result persp = render(1, 1, {{quad, counting(glm::perspective(1.0f, 1.0f, 0.1f, 10.0f))}});
    EXPECT_EQ(persp.red(0, 0), 1);
}

// 16384 x 16384: 1 GiB of color and 1 GiB of depth. Skipped without ~2.5 GiB
// available. Only a few pixels are read (no top-down copy of 1 GiB).
TEST(ExtremeSizes, LargestImage) {
    if (available_mib() < 2600) GTEST_SKIP() << "needs ~2.5 GiB of free memory, " << available_mib() << " MiB available";
    constexpr int kSize = 16384;
    const double before = peak_rss_mib();
    Framebuffer fb(kSize, kSize);
    Geometry g;  // lower-left half of the image, and a 2x2-pixel square at the top right
    g.positions = {{0, 0, 0, 1}, {kSize, 0, 0, 1}, {0, kSize, 0, 1},
                   {kSize - 2, kSize - 2, 0, 1}, {kSize, kSize - 2, 0, 1}, {kSize, kSize, 0, 1},
                   {kSize - 2, kSize - 2, 0, 1}, {kSize, kSize, 0, 1}, {kSize - 2, kSize, 0, 1}};
    Device device;
    Frame frame;
    frame.clear_color = {0, 0, 1, 1};
    frame.draws.push_back({g.view(), counting(window_ortho(kSize, kSize))});
    FrameStats stats;
    device.submit(frame, fb, &stats).wait();
    auto red = [&](int x, int y) { return fb.color_row(y)[4 * x]; };
    EXPECT_EQ(red(0, 0), 1);
    EXPECT_EQ(red(kSize / 2 - 1, kSize / 2 - 2), 1);  // just below the diagonal
    EXPECT_EQ(red(kSize / 2 + 1, kSize / 2 + 1), 0);  // just above it
    EXPECT_EQ(red(kSize - 1, kSize - 1), 1);
    EXPECT_EQ(red(kSize - 2, kSize - 2), 1);
    EXPECT_EQ(red(kSize - 3, kSize - 3), 0);
    EXPECT_EQ(fb.color_row(kSize - 3)[4 * (kSize - 3) + 2], 255);  // cleared blue
    EXPECT_EQ(stats.pixels_shaded, std::uint64_t(kSize) * (kSize - 1) / 2 + 4);
    const double peak = peak_rss_mib();
    std::printf("16384^2 image: peak RSS %.0f MiB (%.0f before); framebuffer itself 2048 MiB\n", peak, before);
    EXPECT_LT(peak - before, 2048 + 512) << "more than the framebuffer plus 512 MiB";
}

// A 2237 x 2237 grid of quads: 10,008,338 triangles, most smaller than a
// pixel, covering a 512^2 image; with the counting blend every pixel must be
// exactly 1 (no crack, no double hit). Bound: peak RSS below 4 GiB.
TEST(ExtremeSizes, TenMillionTriangles) {
    constexpr int kQuads = 2237, kSize = 512;
    Geometry g;
    g.positions.reserve(std::size_t(kQuads + 1) * (kQuads + 1));
    for (int j = 0; j <= kQuads; ++j)
        for (int i = 0; i <= kQuads; ++i)
            g.positions.emplace_back(float(kSize) * i / kQuads, float(kSize) * j / kQuads, 0.0f, 1.0f);
    g.indices.reserve(std::size_t(kQuads) * kQuads * 6);
    for (std::uint32_t j = 0; j < kQuads; ++j)
        for (std::uint32_t i = 0; i < kQuads; ++i) {
            const std::uint32_t a = j * (kQuads + 1) + i, b = a + 1, c = a + kQuads + 2, d = a + kQuads + 1;
            for (std::uint32_t k : {a, b, c, a, c, d}) g.indices.push_back(k);
        }
    const auto t0 = std::chrono::steady_clock::now();
    const Result r = render(kSize, kSize, {{g, counting(window_ortho(kSize, kSize))}});
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(r.stats.triangles_in, std::uint64_t(kQuads) * kQuads * 2);
    EXPECT_EQ(r.count_red(1), std::size_t(kSize) * kSize);
    const double peak = peak_rss_mib();
    std::printf("10,008,338 triangles: %.0f ms, peak RSS %.0f MiB (input arrays %.0f MiB)\n", ms, peak,
                (g.positions.size() * sizeof(glm::vec4) + g.indices.size() * 4) / 1048576.0);
    EXPECT_LT(peak, 4096.0);
}

}  // namespace
}  // namespace stiff
