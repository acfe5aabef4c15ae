// The conformance bar through the file a user gets: translucent scenes
// rendered by tessera-dump to PNG, the file read back as it stores the
// pixels, against Mesa's llvmpipe. conformance_test.cpp compares the
// framebuffer in memory; this checks that the file holds those pixels too
// where alpha < 1 (every blended pixel, since blending blends alpha).
#include "image_compare.h"
#include "osmesa_oracle.h"
#include "support/stored_image.h"

#include <tessera/scene/scene.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>

namespace tessera::conformance {
namespace {

namespace fs = std::filesystem;

const fs::path kSceneDir = fs::path(TESSERA_TEST_DATA_DIR) / "conformance";

class DumpFileConformance : public ::testing::TestWithParam<std::string> {};

TEST_P(DumpFileConformance, PngFileMatchesLlvmpipe) {
    const fs::path scene_file = kSceneDir / (GetParam() + ".json");
    const scene::Scene scene = scene::load_scene(scene_file);
    const fs::path png =
        fs::temp_directory_path() / ("tessera-dump-file-" + std::to_string(::getpid()) + "-" + GetParam() + ".png");
    const std::string command =
        "'" + std::string(TESSERA_DUMP_EXE) + "' '" + scene_file.string() + "' -o '" + png.string() + "'";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    const test::StoredImage file = test::read_stored_image(png);
    fs::remove(png);
    ASSERT_EQ(file.width, scene.width);
    ASSERT_EQ(file.height, scene.height);
    ASSERT_EQ(file.channels, 4);

    std::size_t translucent = 0;
    for (std::size_t i = 3; i < file.bytes.size(); i += 4) translucent += file.bytes[i] < 255;
    const double translucent_fraction = double(translucent) / double(file.bytes.size() / 4);
    ASSERT_GE(translucent_fraction, 0.05) << "the scene must leave pixels with alpha < 1";

    const std::vector<std::uint8_t> llvmpipe = render_with_osmesa(scene);
    const ImageDiff d = compare_rgba8(file.bytes, llvmpipe, scene.width, scene.height);
    std::printf("%s (PNG from tessera-dump, %.1f%% of pixels translucent): %s\n", GetParam().c_str(),
                100.0 * translucent_fraction, d.summary().c_str());
    // The bar of conformance_test.cpp for these scenes.
    EXPECT_LE(d.fraction_over_1(), 0.001) << d.summary();
    EXPECT_GE(d.psnr, 50.0) << d.summary();
}

INSTANTIATE_TEST_SUITE_P(TranslucentScenes, DumpFileConformance,
                         ::testing::Values("blend_alpha_add_translucent_over_opaque",
                                           "alpha_test_funcs_with_blending"));

}  // namespace
}  // namespace tessera::conformance
