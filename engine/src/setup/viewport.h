// The viewport of a draw (DrawState::viewport) resolved against its target:
// -1 (the whole framebuffer) replaced by the framebuffer's size, and the
// pixel rectangle the draw may touch (the viewport inside the framebuffer).
#pragma once

#include <tessera/state.h>

#include <algorithm>
#include <cstdint>

namespace tessera::detail {

inline Viewport resolve_viewport(const Viewport& v, int fb_width, int fb_height) {
    if (v.width >= 0 && v.height >= 0) return v;
    Viewport r = v;
    r.x = r.y = 0;
    r.width = fb_width;
    r.height = fb_height;
    return r;
}

struct PixelRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // [x0, x1) x [y0, y1)
    bool empty() const { return x0 >= x1 || y0 >= y1; }
};

// The resolved viewport's pixels inside a fb_width x fb_height framebuffer
// (in 64 bits: x + width may exceed INT_MAX).
inline PixelRect viewport_pixels(const Viewport& resolved, int fb_width, int fb_height) {
    PixelRect r;
    r.x0 = int(std::clamp<std::int64_t>(resolved.x, 0, fb_width));
    r.y0 = int(std::clamp<std::int64_t>(resolved.y, 0, fb_height));
    r.x1 = int(std::clamp<std::int64_t>(std::int64_t(resolved.x) + resolved.width, r.x0, fb_width));
    r.y1 = int(std::clamp<std::int64_t>(std::int64_t(resolved.y) + resolved.height, r.y0, fb_height));
    return r;
}

}  // namespace tessera::detail
