// tessera-osmesa-render: renders a tessera-scene/1 file with Mesa's llvmpipe
// (or softpipe) through the conformance oracle and writes the image.
//
//   tessera-osmesa-render SCENE.json OUT.png [--driver llvmpipe|softpipe]
//                         [--threads N] [--compare OTHER.png [--diff DIFF.png]]
//
// --compare prints the conformance metrics between the render and OTHER
// (e.g. a tessera render from the frame dumper, or a softpipe render) and
// exits with 1 when they fail the conformance bar.
#include "image_compare.h"
#include "image_io.h"
#include "osmesa_oracle.h"

#include <tessera/scene/scene.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <string>

namespace {

using namespace tessera::conformance;

int usage() {
    std::fprintf(stderr,
                 "usage: tessera-osmesa-render SCENE.json OUT.png [--driver llvmpipe|softpipe] [--threads N]\n"
                 "                             [--compare OTHER.png [--diff DIFF.png]]\n");
    return 2;
}

// The other image's pixels as its file stores them (not premultiplied).
std::vector<std::uint8_t> read_rgba8(const std::string& file, int width, int height) {
    tessera::apps::Rgba8Image image = tessera::apps::read_rgba8(file);
    if (image.width != width || image.height != height)
        throw std::runtime_error(file + " is " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                                 ", the scene " + std::to_string(width) + "x" + std::to_string(height));
    return std::move(image.rgba);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) return usage();
    const std::string scene_file = argv[1], out_file = argv[2];
    OsmesaOptions options;
    std::string compare_file, diff_file;
    for (int i = 3; i < argc; ++i) {
        const std::string a = argv[i];
        if (i + 1 >= argc) return usage();
        if (a == "--driver") options.driver = argv[++i];
        else if (a == "--threads") options.threads = std::atoi(argv[++i]);
        else if (a == "--compare") compare_file = argv[++i];
        else if (a == "--diff") diff_file = argv[++i];
        else return usage();
    }
    try {
        const tessera::scene::Scene scene = tessera::scene::load_scene(scene_file);
        OsmesaInfo info;
        const std::vector<std::uint8_t> img = render_with_osmesa(scene, options, &info);
        tessera::apps::write_rgba8(out_file, scene.width, scene.height, img);
        std::printf("%s: %dx%d, %s, %s\n", out_file.c_str(), scene.width, scene.height, info.renderer.c_str(),
                    info.version.c_str());
        if (compare_file.empty()) return 0;
        const std::vector<std::uint8_t> other = read_rgba8(compare_file, scene.width, scene.height);
        const ImageDiff d = compare_rgba8(img, other, scene.width, scene.height);
        std::printf("vs %s: %s\n", compare_file.c_str(), d.summary().c_str());
        if (!diff_file.empty()) write_diff_image(diff_file, img, other, scene.width, scene.height);
        return d.fraction_over_1() <= 0.001 && d.psnr >= 50.0 ? 0 : 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "tessera-osmesa-render: %s\n", e.what());
        return 1;
    }
}
