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

Framebuffer::Framebuffer(int width, int height, bool with_depth)
    : width_(width), height_(height), format_(PixelFormat::RGBA8) {
    check_size(width, height);
    stride_ = static_cast<std::size_t>(width) * 4;
    const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    owned_color_.reset(new std::uint8_t[pixels * 4]());
    color_ = owned_color_.get();
    if (with_depth) {
        owned_depth_.reset(new float[pixels]);
        for (std::size_t i = 0; i < pixels; ++i) owned_depth_[i] = 1.0f;
        depth_ = owned_depth_.get();
    }
}

Framebuffer::Framebuffer(int width, int height, PixelFormat format, void* color, std::size_t stride_bytes,
                         float* depth)
    : width_(width), height_(height), format_(format), stride_(stride_bytes),
      color_(static_cast<std::uint8_t*>(color)), depth_(depth) {
    check_size(width, height);
    if (!color) throw Error("framebuffer: color memory is null");
    if (stride_bytes < static_cast<std::size_t>(width) * 4)
        throw Error("framebuffer: stride_bytes " + std::to_string(stride_bytes) + " is less than 4 * width (" +
                    std::to_string(width * 4) + ")");
}

std::vector<std::uint8_t> Framebuffer::read_rgba8_top_down() const {
    const std::size_t row_bytes = static_cast<std::size_t>(width_) * 4;
    std::vector<std::uint8_t> out(row_bytes * static_cast<std::size_t>(height_));
    for (int y = 0; y < height_; ++y)
        std::memcpy(out.data() + static_cast<std::size_t>(height_ - 1 - y) * row_bytes, color_row(y), row_bytes);
    return out;
}

}  // namespace tessera
