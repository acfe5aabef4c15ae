// Scenes built in code for the oracle's own tests (no loader needed): flat
// colored triangles in pixel coordinates, or in clip space.
#pragma once

#include <tessera/scene/scene.h>

#include <glm/glm.hpp>

#include <optional>
#include <vector>

namespace tessera::conformance {

// An empty scene of the given size, cleared to `clear`, whose projection
// maps window pixels to clip space (glOrtho(0, w, 0, h, -1, 1)): positions
// given in pixels land there exactly (up to float rounding).
inline scene::Scene pixel_scene(int width, int height, glm::vec4 clear = {0, 0, 0, 1}) {
    scene::Scene s;
    s.width = width;
    s.height = height;
    s.clear_color = clear;
    glm::mat4 p(1.0f);
    p[0][0] = 2.0f / float(width);
    p[1][1] = 2.0f / float(height);
    p[2][2] = -1.0f;
    p[3][0] = -1.0f;
    p[3][1] = -1.0f;
    s.projection = p;
    return s;
}

// An unlit object drawing `positions` (x, y in pixels, or clip space when
// the scene's projection is identity) as a triangle list, one color per
// vertex, flat shaded unless `smooth`.
inline scene::Object unlit_triangles(const scene::Scene& s, const std::vector<glm::vec4>& positions,
                                     const std::vector<glm::vec4>& colors, bool smooth = false) {
    scene::Object o;
    o.mesh.primitive = scene::PrimitiveKind::Triangles;
    o.mesh.positions = positions;
    o.mesh.colors = colors;
    o.state.projection = s.projection;
    o.state.view = s.view;
    o.state.lighting = false;
    o.state.depth_test = false;
    o.state.shade_model = smooth ? ShadeModel::Smooth : ShadeModel::Flat;
    return o;
}

// Appends the two triangles (a,b,c), (a,c,d) of an axis-aligned rectangle
// [x0,x1] x [y0,y1], all in one color.
inline void add_rect(std::vector<glm::vec4>& pos, std::vector<glm::vec4>& col, float x0, float y0, float x1,
                     float y1, glm::vec4 color) {
    const glm::vec4 a{x0, y0, 0, 1}, b{x1, y0, 0, 1}, c{x1, y1, 0, 1}, d{x0, y1, 0, 1};
    for (const glm::vec4& v : {a, b, c, a, c, d}) {
        pos.push_back(v);
        col.push_back(color);
    }
}

// A pixel_scene lit by `light` alone (no ambient) with one lit, flat-shaded
// object covering the window, its normals facing the viewer (+z): without
// vertex colors, or all `color` (for color_material). The tests set the
// object's material and the rest of its state.
inline scene::Scene lit_window_scene(int width, int height, const Light& light,
                                     std::optional<glm::vec4> color = std::nullopt) {
    scene::Scene s = pixel_scene(width, height);
    s.light_model.ambient = {0, 0, 0, 1};
    s.world_lights.push_back(light);
    std::vector<glm::vec4> pos, col;
    add_rect(pos, col, 0, 0, float(width), float(height), color.value_or(glm::vec4(1)));
    scene::Object o = unlit_triangles(s, pos, color ? col : std::vector<glm::vec4>{});
    o.mesh.normals.assign(pos.size(), glm::vec3(0, 0, 1));
    o.state.lighting = true;
    o.state.light_count = 1;
    o.state.light_model = s.light_model;
    s.objects.push_back(o);
    return s;
}

// RGBA of pixel (x, y) of a top-row-first image, y counted from the BOTTOM
// (window coordinates).
inline glm::ivec4 pixel_at(const std::vector<std::uint8_t>& img, int width, int height, int x, int y) {
    const std::size_t i = (static_cast<std::size_t>(height - 1 - y) * static_cast<std::size_t>(width) +
                           static_cast<std::size_t>(x)) * 4;
    return {img[i], img[i + 1], img[i + 2], img[i + 3]};
}

}  // namespace tessera::conformance
