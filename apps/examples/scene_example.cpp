// A tessera-scene/1 file (../shared/spec/scene-format.md) rendered through
// tessera::scene, written out as a binary PPM.
// Usage: tessera-example-scene SCENE.json OUT.ppm
#include <tessera/scene/scene.h>

#include <cstdio>
#include <vector>

int main(int argc, char** argv) {
    if (argc != 3) return std::fprintf(stderr, "usage: tessera-example-scene SCENE.json OUT.ppm\n"), 2;
    try {
        const tessera::scene::Scene scene = tessera::scene::load_scene(argv[1]);
        tessera::Device device;
        tessera::Framebuffer fb(scene.width, scene.height);
        const tessera::Frame frame = scene.make_frame();  // references scene's meshes
        tessera::FrameStats stats;
        device.submit(frame, fb, &stats).wait();
        if (stats.pixels_shaded == 0) return std::fprintf(stderr, "nothing drawn\n"), 1;
        const std::vector<std::uint8_t> rgba = fb.read_rgba8_top_down();
        FILE* out = std::fopen(argv[2], "wb");
        if (!out) return std::perror(argv[2]), 1;
        std::fprintf(out, "P6\n%d %d\n255\n", fb.width(), fb.height());
        for (std::size_t i = 0; i < rgba.size(); i += 4) std::fwrite(&rgba[i], 1, 3, out);
        return std::fclose(out) == 0 ? 0 : 1;
    } catch (const tessera::Error& e) {  // scene errors name the file and the JSON path
        std::fprintf(stderr, "tessera-example-scene: %s\n", e.what());
        return 2;
    }
}
