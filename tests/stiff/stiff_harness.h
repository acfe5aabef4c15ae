// Helpers of the stiff-case tests: geometry owned next to its draw state,
// one-call rendering through the public API, "counting" draws (lighting off,
// blend add of 1/255: a pixel's red byte is how many triangles covered it),
// and exact polygon clipping in double for the "pre-clipped" comparisons.
#pragma once

#include <tessera/tessera.h>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace stiff {

using namespace tessera;

// Owned arrays (drawn through view()).
struct Geometry : MeshBuffer {
    // A convex polygon as a fan from its first vertex.
    static Geometry fan(const std::vector<glm::dvec3>& polygon) {
        Geometry g;
        g.primitive = Primitive::TriangleFan;
        for (const auto& p : polygon) g.positions.emplace_back(glm::vec3(p), 1.0f);
        return g;
    }
};

struct Item {
    Geometry geometry;
    DrawState state;
};

// Maps window pixels to object coordinates one to one (x_w = x, y_w = y).
inline glm::mat4 window_ortho(int width, int height) {
    return glm::ortho(0.0f, float(width), 0.0f, float(height), -1.0f, 1.0f);
}

inline DrawState unlit(glm::vec4 color, const glm::mat4& projection, const glm::mat4& view = glm::mat4(1.0f)) {
    DrawState s;
    s.projection = projection;
    s.view = view;
    s.lighting = false;
    s.color = color;
    return s;
}

// Each covering triangle adds 1 to the red byte (no depth test).
inline DrawState counting(const glm::mat4& projection, const glm::mat4& view = glm::mat4(1.0f)) {
    DrawState s = unlit({1.0f / 255.0f, 0.0f, 0.0f, 1.0f / 255.0f}, projection, view);
    s.blend = BlendMode::Add;
    s.depth_test = false;
    return s;
}

struct Result {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;  // top row first
    FrameStats stats;

    // Window coordinates (y up), as pipeline.md numbers pixels.
    const std::uint8_t* at(int x, int y) const {
        return &rgba[(std::size_t(height - 1 - y) * std::size_t(width) + std::size_t(x)) * 4];
    }
    int red(int x, int y) const { return at(x, y)[0]; }
    std::size_t count_red(int value) const {
        std::size_t n = 0;
        for (std::size_t p = 0; p < rgba.size(); p += 4) n += rgba[p] == value;
        return n;
    }
};

inline Result render(int width, int height, const std::vector<Item>& items, const DeviceOptions& options = {},
                     glm::vec4 clear = glm::vec4(0.0f)) {
    Device device(options);
    Framebuffer fb(width, height);
    Frame frame;
    frame.clear_color = clear;
    for (const Item& it : items) frame.draws.push_back({it.geometry.view(), it.state});
    Result r;
    device.submit(frame, fb, &r.stats).wait();
    r.width = width;
    r.height = height;
    r.rgba = fb.read_rgba8_top_down();
    return r;
}

// Sutherland-Hodgman against one half-space a.p + d >= 0, in double.
inline std::vector<glm::dvec3> clip_polygon(const std::vector<glm::dvec3>& poly, const glm::dvec3& a, double d) {
    std::vector<glm::dvec3> out;
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const glm::dvec3 &p = poly[i], &q = poly[(i + 1) % poly.size()];
        const double dp = glm::dot(a, p) + d, dq = glm::dot(a, q) + d;
        if (dp >= 0) out.push_back(p);
        if ((dp >= 0) != (dq >= 0)) out.push_back(p + (q - p) * (dp / (dp - dq)));
    }
    return out;
}

// Pixels whose RGBA differ between two results of the same size.
inline std::size_t differing_pixels(const Result& a, const Result& b) {
    std::size_t n = 0;
    for (std::size_t p = 0; p < a.rgba.size(); p += 4)
        n += a.rgba[p] != b.rgba[p] || a.rgba[p + 1] != b.rgba[p + 1] || a.rgba[p + 2] != b.rgba[p + 2] ||
             a.rgba[p + 3] != b.rgba[p + 3];
    return n;
}

}  // namespace stiff
