// pipeline.md 7: the image does not depend on the thread count, the tile
// size or the run; SIMD levels differ by at most 1/255 per channel.
#include <tessera/scene/scene.h>
#include <tessera/tessera.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

std::vector<std::uint8_t> render(const tessera::scene::Scene& scene, tessera::DeviceOptions options) {
    tessera::Device device(options);
    tessera::Framebuffer fb(scene.width, scene.height);
    const tessera::Frame frame = scene.make_frame();
    device.submit(frame, fb).wait();
    return fb.read_rgba8_top_down();
}

class Determinism : public ::testing::TestWithParam<std::string> {
protected:
    tessera::scene::Scene load() { return tessera::scene::load_scene(fs::path(TESSERA_SCENES_DIR) / GetParam()); }
};

TEST_P(Determinism, SameBytesForEveryThreadCountAndTileSize) {
    const tessera::scene::Scene scene = load();
    const std::vector<std::uint8_t> reference = render(scene, {1, 64});
    for (int threads : {1, 2, 3})
        for (int tile : {16, 32, 64, 128}) {
            SCOPED_TRACE("threads " + std::to_string(threads) + ", tile size " + std::to_string(tile));
            ASSERT_TRUE(render(scene, {threads, tile}) == reference);
        }
}

TEST_P(Determinism, SimdLevelsWithinOneStep) {
    const tessera::scene::Scene scene = load();
    const tessera::SimdLevel best = tessera::detect_simd_level();
    tessera::DeviceOptions o;
    o.simd = tessera::SimdLevel::Scalar;
    const std::vector<std::uint8_t> scalar = render(scene, o);
    for (auto level : {tessera::SimdLevel::SSE4, tessera::SimdLevel::AVX2, tessera::SimdLevel::AVX512}) {
        if (static_cast<int>(level) > static_cast<int>(best)) continue;
        o.simd = level;
        const std::vector<std::uint8_t> img = render(scene, o);
        ASSERT_EQ(img.size(), scalar.size());
        int worst = 0;
        std::size_t differing = 0;
        for (std::size_t i = 0; i < img.size(); ++i) {
            const int d = std::abs(int(img[i]) - int(scalar[i]));
            worst = std::max(worst, d);
            differing += d != 0;
        }
        EXPECT_LE(worst, 1) << tessera::to_string(level) << " vs scalar: " << differing << " channels differ";
    }
}

INSTANTIATE_TEST_SUITE_P(ExampleScenes, Determinism,
                         ::testing::Values("default.json", "spotlights.json", "two_sided.json",
                                           "clip_plane.json", "bunny.json", "points_lines.json", "phong.json"),
                         [](const auto& param_info) {
                             std::string n = param_info.param;
                             return n.substr(0, n.find('.'));
                         });

}  // namespace
