#include "framebuffer/pixel_formats.h"

#include <tessera/error.h>
#include <tessera/framebuffer.h>

#include <cstring>
#include <string>

namespace tessera {

namespace {
constexpr int kMaxDimension = 16384;

void check_size(int width, int height) {
    if (width < 1 || width > kMaxDimension || height < 1 || height > kMaxDimension)
        throw Error("framebuffer size " + std::to_string(width) + "x" + std::to_string(height) +
                    ": width and height must be in 1.." + std::to_string(kMaxDimension));
}
}  // namespace

std::size_t bytes_per_pixel(PixelFormat format) {
    switch (format) {
        case PixelFormat::RGBA8:
        case PixelFormat::BGRA8: return 4;
        case PixelFormat::RGBA32F: return 16;
    }
    throw Error("framebuffer: unknown pixel format");
}

Framebuffer::Framebuffer(int width, int height, bool with_depth, PixelFormat format, bool with_stencil)
    : width_(width), height_(height), format_(format) {
    check_size(width, height);
    stride_ = static_cast<std::size_t>(width) * bytes_per_pixel(format);
    const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    owned_color_.reset(new std::uint8_t[pixels * bytes_per_pixel(format)]());
    color_ = owned_color_.get();
    if (with_depth) {
        owned_depth_.reset(new float[pixels]);
        for (std::size_t i = 0; i < pixels; ++i) owned_depth_[i] = 1.0f;
        depth_ = owned_depth_.get();
    }
    if (with_stencil) {
        owned_stencil_.reset(new std::uint8_t[pixels]());
        stencil_ = owned_stencil_.get();
    }
}

Framebuffer::Framebuffer(int width, int height, PixelFormat format, void* color, std::size_t stride_bytes,
                         float* depth)
    : width_(width), height_(height), format_(format), stride_(stride_bytes),
      color_(static_cast<std::uint8_t*>(color)), depth_(depth) {
    check_size(width, height);
    if (!color) throw Error("framebuffer: color memory is null");
    const std::size_t row_bytes = static_cast<std::size_t>(width) * bytes_per_pixel(format);
    if (stride_bytes < row_bytes)
        throw Error("framebuffer: stride_bytes " + std::to_string(stride_bytes) +
                    " is less than width * bytes per pixel (" + std::to_string(row_bytes) + ")");
}

Framebuffer::Framebuffer(int width, int height, PixelFormat format, void* color, std::size_t stride_bytes,
                         float* depth, std::uint8_t* stencil)
    : Framebuffer(width, height, format, color, stride_bytes, depth) {
    stencil_ = stencil;
}

std::vector<std::uint8_t> Framebuffer::read_rgba8_top_down() const {
    const std::size_t row_bytes = static_cast<std::size_t>(width_) * 4;
    std::vector<std::uint8_t> out(row_bytes * static_cast<std::size_t>(height_));
    for (int y = 0; y < height_; ++y)
        detail::read_row_as_rgba8(*this, y, out.data() + static_cast<std::size_t>(height_ - 1 - y) * row_bytes);
    return out;
}

}  // namespace tessera
