// The quad that the pipeline tests draw (two triangles 0 1 2, 0 2 3, clip
// coordinates) and a pixel reader.
#pragma once

#include <tessera/tessera.h>

#include <array>
#include <cstdint>

namespace pipeline_test {

struct Quad {
    std::array<glm::vec4, 4> positions;
    std::array<std::uint32_t, 6> indices{0, 1, 2, 0, 2, 3};

    // The rectangle lo..hi (NDC) at depth z_ndc, w = 1: by default the whole
    // viewport at depth 0.
    explicit Quad(float z_ndc = 0.0f, glm::vec2 lo = {-1, -1}, glm::vec2 hi = {1, 1})
        : positions{glm::vec4(lo.x, lo.y, z_ndc, 1), glm::vec4(hi.x, lo.y, z_ndc, 1), glm::vec4(hi.x, hi.y, z_ndc, 1),
                    glm::vec4(lo.x, hi.y, z_ndc, 1)} {}
    explicit Quad(const std::array<glm::vec4, 4>& corners) : positions(corners) {}

    // An unlit draw of the quad in `color`; it borrows the Quad's arrays.
    tessera::Draw draw(glm::vec4 color) const {
        tessera::Draw d;
        d.mesh.positions = positions.data();
        d.mesh.vertex_count = positions.size();
        d.mesh.indices = indices.data();
        d.mesh.index_count = indices.size();
        d.state.lighting = false;
        d.state.color = color;
        return d;
    }
};

// RGBA of pixel (x, y), row 0 at the bottom.
inline std::array<std::uint8_t, 4> pixel(const tessera::Framebuffer& fb, int x, int y) {
    const std::uint8_t* p = fb.color_row(y) + 4 * x;
    return {p[0], p[1], p[2], p[3]};
}

}  // namespace pipeline_test
