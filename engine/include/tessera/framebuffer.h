/// @file
/// tessera: color and depth targets.
///
/// A Framebuffer either owns its memory or wraps caller memory (borrowed: the
/// caller keeps it alive while any frame drawing into it is in flight).
/// Rows are stored bottom row first (row 0 is window y = 0, as OpenGL);
/// `stride_bytes` is the distance between rows. Color formats: RGBA8 and
/// BGRA8 (one byte per channel, in that order in memory) and RGBA32F (four
/// floats). The pipeline computes 8-bit colors (pipeline.md 6): an RGBA32F
/// target receives exactly the 8-bit values divided by 255, and blending
/// reads it back as 8-bit values. Depth is 32-bit float, or absent (then the
/// depth test always passes and nothing is written, as in GL without a
/// depth buffer). Stencil is an optional 8-bit buffer (one byte per pixel,
/// tightly packed, bottom row first; owned ones start at 0); without one the
/// stencil test always passes (DrawState::stencil).
#pragma once

#include <tessera/export.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace tessera {

enum class PixelFormat : std::uint8_t { RGBA8, BGRA8, RGBA32F };

/// Bytes of one pixel of `format`.
TESSERA_API std::size_t bytes_per_pixel(PixelFormat format);

class TESSERA_API Framebuffer {
public:
    /// Owned storage: width x height color (and depth, if with_depth;
    /// stencil, if with_stencil). Throws tessera::Error if width or height is
    /// outside 1..16384.
    Framebuffer(int width, int height, bool with_depth = true, PixelFormat format = PixelFormat::RGBA8,
                bool with_stencil = false);

    /// Borrowed storage. `color` must hold height rows of stride_bytes each
    /// (stride_bytes >= bytes_per_pixel(format) * width); `depth` may be null (no depth buffer) or
    /// hold width * height floats, tightly packed, bottom row first.
    Framebuffer(int width, int height, PixelFormat format, void* color, std::size_t stride_bytes,
                float* depth);
    /// Borrowed storage with a stencil buffer: `stencil` may be null (none) or
    /// hold width * height bytes, tightly packed, bottom row first.
    Framebuffer(int width, int height, PixelFormat format, void* color, std::size_t stride_bytes,
                float* depth, std::uint8_t* stencil);

    Framebuffer(const Framebuffer&) = delete;
    Framebuffer& operator=(const Framebuffer&) = delete;
    Framebuffer(Framebuffer&&) noexcept = default;
    Framebuffer& operator=(Framebuffer&&) noexcept = default;

    int width() const { return width_; }
    int height() const { return height_; }
    PixelFormat format() const { return format_; }
    std::size_t stride_bytes() const { return stride_; }
    std::uint8_t* color_row(int y) { return color_ + static_cast<std::size_t>(y) * stride_; }
    const std::uint8_t* color_row(int y) const { return color_ + static_cast<std::size_t>(y) * stride_; }
    float* depth() { return depth_; }  // null without a depth buffer
    const float* depth() const { return depth_; }
    std::uint8_t* stencil() { return stencil_; }  // null without a stencil buffer
    const std::uint8_t* stencil() const { return stencil_; }

    /// Copy of the color buffer as tightly packed RGBA8 (converted from the
    /// format), TOP row first (the order image files use).
    std::vector<std::uint8_t> read_rgba8_top_down() const;

private:
    int width_ = 0, height_ = 0;
    PixelFormat format_ = PixelFormat::RGBA8;
    std::size_t stride_ = 0;
    std::uint8_t* color_ = nullptr;
    float* depth_ = nullptr;
    std::uint8_t* stencil_ = nullptr;
    std::unique_ptr<std::uint8_t[]> owned_color_;
    std::unique_ptr<float[]> owned_depth_;
    std::unique_ptr<std::uint8_t[]> owned_stencil_;
};

}  // namespace tessera
