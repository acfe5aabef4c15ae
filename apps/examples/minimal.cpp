// The smallest embedding of tessera: a lit sphere into the program's own
// memory, written out as a binary PPM. Usage: tessera-example-minimal OUT.ppm
#include <tessera/tessera.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstdio>
#include <vector>

int main(int argc, char** argv) {
    const int w = 320, h = 240, stacks = 32, slices = 64;
    std::vector<glm::vec4> pos;
    std::vector<glm::vec3> nrm;
    std::vector<std::uint32_t> idx;
    for (int i = 0; i <= stacks; ++i)  // a UV sphere: positions equal normals
        for (int j = 0; j <= slices; ++j) {
            const float t = 3.14159265f * i / stacks, p = 6.2831853f * j / slices;
            nrm.emplace_back(std::sin(t) * std::sin(p), std::cos(t), std::sin(t) * std::cos(p));
            pos.emplace_back(nrm.back(), 1.0f);
        }
    for (int i = 0; i < stacks; ++i)
        for (int j = 0; j < slices; ++j) {
            const std::uint32_t a = i * (slices + 1) + j, b = a + slices + 1;
            idx.insert(idx.end(), {a, b, b + 1, a, b + 1, a + 1});
        }
    std::vector<std::uint8_t> pixels(std::size_t(w) * h * 4);  // caller-owned, bottom row first
    std::vector<float> depth(std::size_t(w) * h);
    tessera::Framebuffer fb(w, h, tessera::PixelFormat::RGBA8, pixels.data(), w * 4, depth.data());
    tessera::Draw draw;
    draw.mesh = {tessera::Primitive::Triangles, pos.data(), nrm.data(), nullptr, pos.size(), idx.data(), idx.size()};
    draw.state.projection = glm::perspective(glm::radians(45.0f), float(w) / h, 0.5f, 10.0f);
    draw.state.view = glm::lookAt(glm::vec3(0, 0, 3.5f), glm::vec3(0), glm::vec3(0, 1, 0));
    draw.state.lights[0].position = draw.state.view * glm::vec4(1, 1, 1, 0);  // eye space
    draw.state.light_count = 1;
    draw.state.front_material.specular = glm::vec4(0.8f, 0.8f, 0.8f, 1);
    draw.state.front_material.shininess = 40;
    draw.state.cull_face = tessera::CullFace::Back;
    tessera::Frame frame;
    frame.clear_color = {0.1f, 0.1f, 0.15f, 1};
    frame.draws.push_back(draw);
    tessera::Device device;  // all cores, best SIMD level
    tessera::FrameStats stats;
    device.submit(frame, fb, &stats).wait();
    if (stats.pixels_shaded == 0) return std::fprintf(stderr, "nothing drawn\n"), 1;
    FILE* out = std::fopen(argc > 1 ? argv[1] : "minimal.ppm", "wb");
    if (!out) return std::perror("open"), 1;
    std::fprintf(out, "P6\n%d %d\n255\n", w, h);
    for (int y = h - 1; y >= 0; --y)  // PPM is top row first
        for (int x = 0; x < w; ++x) std::fwrite(&pixels[(std::size_t(y) * w + x) * 4], 1, 3, out);
    return std::fclose(out) == 0 ? 0 : 1;
}
