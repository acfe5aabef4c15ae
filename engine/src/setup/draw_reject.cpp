#include "setup/draw_reject.h"

#include "setup/viewport.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace tessera::detail {

namespace {

// Relative margin: a corner counts as outside only if the plane value is
// below -kMargin * (the corner's magnitude), far beyond float rounding of
// the vertex stage (2^-24 per operation).
constexpr double kMargin = 1e-4;

// Bounding box of the positions; false if one is not finite.
bool position_bounds(const Mesh& m, glm::dvec4& lo, glm::dvec4& hi) {
    lo = hi = glm::dvec4(m.positions[0]);
    for (std::size_t i = 0; i < m.vertex_count; ++i) {
        const glm::dvec4 p(m.positions[i]);
        for (int k = 0; k < 4; ++k)
            if (!std::isfinite(p[k])) return false;
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    return true;
}

}  // namespace

bool draw_outside_viewport(const Draw& draw, int width, int height) {
    return viewport_pixels(resolve_viewport(draw.state.viewport, width, height), width, height).empty();
}

bool draw_outside_scissor(const Draw& draw, int width, int height) {
    const Scissor& s = draw.state.scissor;
    if (!s.enabled) return false;
    // Pixel centers i + 0.5 with x <= i < x + width, inside the framebuffer.
    const double x0 = std::max(double(s.x), 0.0), x1 = std::min(double(s.x) + s.width, double(width));
    const double y0 = std::max(double(s.y), 0.0), y1 = std::min(double(s.y) + s.height, double(height));
    if (x0 >= x1 || y0 >= y1) return true;
    const Mesh& m = draw.mesh;
    glm::dvec4 lo, hi;
    if (m.vertex_count == 0 || !m.positions || !position_bounds(m, lo, hi)) return false;
    const glm::dmat4 mvp = glm::dmat4(draw.state.projection) * glm::dmat4(draw.state.view) * glm::dmat4(draw.state.model);
    const Viewport vp = resolve_viewport(draw.state.viewport, width, height);
    double wx_lo = INFINITY, wx_hi = -INFINITY, wy_lo = INFINITY, wy_hi = -INFINITY;
    for (int c = 0; c < 16; ++c) {
        const glm::dvec4 p((c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z,
                           (c & 8) ? hi.w : lo.w);
        const glm::dvec4 clip = mvp * p;
        const double scale = std::abs(clip.x) + std::abs(clip.y) + std::abs(clip.z) + std::abs(clip.w);
        if (!(clip.w > kMargin * scale)) return false;  // the box reaches w <= 0: no window-space bound
        // x / w of every point of the mesh is a weighted average of the corners' x / w.
        const double wx = (clip.x / clip.w + 1.0) * 0.5 * vp.width + vp.x;
        const double wy = (clip.y / clip.w + 1.0) * 0.5 * vp.height + vp.y;
        wx_lo = std::min(wx_lo, wx);
        wx_hi = std::max(wx_hi, wx);
        wy_lo = std::min(wy_lo, wy);
        wy_hi = std::max(wy_hi, wy);
    }
    // A pixel of margin covers float rounding and snapping by far.
    return wx_hi < x0 + 0.5 - 1.0 || wx_lo > x1 - 0.5 + 1.0 || wy_hi < y0 + 0.5 - 1.0 || wy_lo > y1 - 0.5 + 1.0;
}

bool draw_outside_view(const Draw& draw) {
    const Mesh& m = draw.mesh;
    if (m.vertex_count == 0 || !m.positions) return false;
    glm::dvec4 lo(m.positions[0]), hi(m.positions[0]);
    for (std::size_t i = 0; i < m.vertex_count; ++i) {
        const glm::dvec4 p(m.positions[i]);
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    for (int k = 0; k < 4; ++k)
        if (!std::isfinite(lo[k]) || !std::isfinite(hi[k])) return false;  // NaN also fails min/max silently
    for (std::size_t i = 0; i < m.vertex_count; ++i)
        for (int k = 0; k < 4; ++k)
            if (!std::isfinite(m.positions[i][k])) return false;

    const glm::dmat4 mvp = glm::dmat4(draw.state.projection) * glm::dmat4(draw.state.view) * glm::dmat4(draw.state.model);
    // Frustum planes as functions of clip coordinates, then the eye plane w > 0.
    const glm::dvec4 frustum[7] = {{1, 0, 0, 1}, {-1, 0, 0, 1}, {0, 1, 0, 1}, {0, -1, 0, 1},
                                   {0, 0, 1, 1}, {0, 0, -1, 1}, {0, 0, 0, 1}};
    bool outside[7 + kMaxClipPlanes];
    for (bool& o : outside) o = true;
    const int user = draw.state.clip_plane_count;
    const int corners = lo.w == hi.w ? 8 : 16;
    for (int c = 0; c < corners; ++c) {
        const glm::dvec4 p((c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z,
                           (c & 8) ? hi.w : lo.w);
        const glm::dvec4 clip = mvp * p;
        const double scale = std::abs(clip.x) + std::abs(clip.y) + std::abs(clip.z) + std::abs(clip.w);
        for (int k = 0; k < 7; ++k)
            if (!(glm::dot(frustum[k], clip) < -kMargin * scale)) outside[k] = false;
        for (int k = 0; k < user; ++k) {
            const glm::dvec4 plane(draw.state.clip_planes[std::size_t(k)]);
            const double d = glm::dot(plane, p);
            const double s = std::abs(plane.x * p.x) + std::abs(plane.y * p.y) + std::abs(plane.z * p.z) +
                             std::abs(plane.w * p.w);
            if (!(d < -kMargin * s)) outside[7 + k] = false;
        }
    }
    for (int k = 0; k < 7 + user; ++k)
        if (outside[k]) return true;
    return false;
}

}  // namespace tessera::detail
