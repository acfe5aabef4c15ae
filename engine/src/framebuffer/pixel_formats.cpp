#include "framebuffer/pixel_formats.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace tessera::detail {

std::uint8_t float_to_unorm8(float c) {
    return static_cast<std::uint8_t>(std::nearbyint(std::clamp(c, 0.0f, 1.0f) * 255.0f));
}

namespace {

// RGBA <-> BGRA: the same swap both ways.
void swap_red_blue(const std::uint8_t* in, std::uint8_t* out, std::size_t pixels) {
    for (std::size_t x = 0; x < pixels; ++x) {
        out[4 * x + 0] = in[4 * x + 2];
        out[4 * x + 1] = in[4 * x + 1];
        out[4 * x + 2] = in[4 * x + 0];
        out[4 * x + 3] = in[4 * x + 3];
    }
}
}  // namespace

void read_row_as_rgba8(const Framebuffer& fb, int y, std::uint8_t* out) {
    const std::uint8_t* row = fb.color_row(y);
    const std::size_t w = static_cast<std::size_t>(fb.width());
    switch (fb.format()) {
        case PixelFormat::RGBA8: std::memcpy(out, row, 4 * w); break;
        case PixelFormat::BGRA8: swap_red_blue(row, out, w); break;
        case PixelFormat::RGBA32F:
            for (std::size_t i = 0; i < 4 * w; ++i) {
                float v;
                std::memcpy(&v, row + 4 * i, 4);
                out[i] = float_to_unorm8(v);
            }
            break;
    }
}

void write_row_from_rgba8(Framebuffer& fb, int y, const std::uint8_t* in) {
    std::uint8_t* row = fb.color_row(y);
    const std::size_t w = static_cast<std::size_t>(fb.width());
    switch (fb.format()) {
        case PixelFormat::RGBA8: std::memcpy(row, in, 4 * w); break;
        case PixelFormat::BGRA8: swap_red_blue(in, row, w); break;
        case PixelFormat::RGBA32F:
            for (std::size_t i = 0; i < 4 * w; ++i) {
                const float v = static_cast<float>(in[i]) / 255.0f;
                std::memcpy(row + 4 * i, &v, 4);
            }
            break;
    }
}

}  // namespace tessera::detail
