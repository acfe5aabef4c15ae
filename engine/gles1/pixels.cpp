// Pixel transfers: glReadPixels, the texture sub-image and copy calls,
// paletted compressed textures (decoded at upload) and OES_draw_texture.
#include "context.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace tessera::gles1 {

namespace {

std::size_t padded(std::size_t row, int alignment) {
    return (row + std::size_t(alignment) - 1) / std::size_t(alignment) * std::size_t(alignment);
}

// RGBA8 texels as `format` stores them (tessera keeps RGBA8 with luminance in
// R, G and B): what a copy from the framebuffer gives (OpenGL ES 1.1 3.7.2).
void convert_to_format(std::vector<std::uint8_t>& rgba, GLenum format) {
    for (std::size_t i = 0; i < rgba.size(); i += 4) {
        std::uint8_t* p = &rgba[i];
        switch (format) {
            case GL_RGB: p[3] = 255; break;
            case GL_LUMINANCE: p[1] = p[2] = p[0]; p[3] = 255; break;
            case GL_LUMINANCE_ALPHA: p[1] = p[2] = p[0]; break;
            case GL_ALPHA: p[0] = p[1] = p[2] = 0; break;
            default: break;  // GL_RGBA
        }
    }
}

struct PaletteFormat {
    int index_bits;     // 4 or 8
    int entry_bytes;    // 3, 4 or 2
    GLenum format;      // GL_RGB or GL_RGBA
    GLenum type;        // of an entry: GL_UNSIGNED_BYTE or a 16-bit type
};

bool palette_format(GLenum f, PaletteFormat& out) {
    if (f < GL_PALETTE4_RGB8_OES || f > GL_PALETTE8_RGB5_A1_OES) return false;
    const int k = int(f - GL_PALETTE4_RGB8_OES);
    static const PaletteFormat kEntries[5] = {{0, 3, GL_RGB, GL_UNSIGNED_BYTE}, {0, 4, GL_RGBA, GL_UNSIGNED_BYTE},
                                              {0, 2, GL_RGB, GL_UNSIGNED_SHORT_5_6_5},
                                              {0, 2, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4},
                                              {0, 2, GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1}};
    out = kEntries[k % 5];
    out.index_bits = k < 5 ? 4 : 8;
    return true;
}

}  // namespace

std::vector<std::uint8_t> Context::read_framebuffer(GLint x, GLint y, GLsizei w, GLsizei h) {
    finish();
    std::vector<std::uint8_t> out(std::size_t(w) * h * 4, 0);
    if (!target_) return out;
    for (GLsizei r = 0; r < h; ++r) {
        const std::int64_t fy = std::int64_t(y) + r;
        if (fy < 0 || fy >= target_->height()) continue;
        const std::uint8_t* row = target_->color_row(int(fy));
        for (GLsizei c = 0; c < w; ++c) {
            const std::int64_t fx = std::int64_t(x) + c;
            if (fx < 0 || fx >= target_->width()) continue;
            std::uint8_t* d = &out[(std::size_t(r) * w + c) * 4];
            switch (target_->format()) {
                case PixelFormat::RGBA8: std::memcpy(d, row + fx * 4, 4); break;
                case PixelFormat::BGRA8: {
                    const std::uint8_t* s = row + fx * 4;
                    d[0] = s[2], d[1] = s[1], d[2] = s[0], d[3] = s[3];
                    break;
                }
                case PixelFormat::RGBA32F: {
                    float f[4];
                    std::memcpy(f, row + fx * 16, 16);
                    for (int k = 0; k < 4; ++k) d[k] = std::uint8_t(std::lround(std::clamp(f[k], 0.0f, 1.0f) * 255.0f));
                    break;
                }
            }
        }
    }
    return out;
}

void Context::read_pixels(GLint x, GLint y, GLsizei w, GLsizei h, GLenum format, GLenum type, void* pixels) {
    if (format != GL_RGBA && format != GL_RGB && format != GL_ALPHA && format != GL_LUMINANCE &&
        format != GL_LUMINANCE_ALPHA)
        return set_error(GL_INVALID_ENUM);
    if (type != GL_UNSIGNED_BYTE && type != GL_UNSIGNED_SHORT_5_6_5 && type != GL_UNSIGNED_SHORT_4_4_4_4 &&
        type != GL_UNSIGNED_SHORT_5_5_5_1)
        return set_error(GL_INVALID_ENUM);
    if (w < 0 || h < 0) return set_error(GL_INVALID_VALUE);
    // GL ES: RGBA/UNSIGNED_BYTE, and the implementation's format (also RGBA/UNSIGNED_BYTE).
    if (format != GL_RGBA || type != GL_UNSIGNED_BYTE) return set_error(GL_INVALID_OPERATION);
    if (!pixels || w == 0 || h == 0) return;
    const std::vector<std::uint8_t> rgba = read_framebuffer(x, y, w, h);
    const std::size_t row = std::size_t(w) * 4, stride = padded(row, pack_alignment_);
    auto* out = static_cast<std::uint8_t*>(pixels);
    // Pixels outside the framebuffer are undefined in GL; tessera leaves the caller's bytes.
    for (GLsizei r = 0; r < h; ++r) {
        const std::int64_t fy = std::int64_t(y) + r;
        if (!target_ || fy < 0 || fy >= target_->height()) continue;
        const std::int64_t x0 = std::max<std::int64_t>(0, -std::int64_t(x));
        const std::int64_t x1 = std::min<std::int64_t>(w, std::int64_t(target_->width()) - x);
        if (x1 > x0) std::memcpy(out + r * stride + x0 * 4, &rgba[r * row + x0 * 4], std::size_t(x1 - x0) * 4);
    }
}

void Context::tex_sub_image_2d(GLenum target, GLint level, GLint x, GLint y, GLsizei w, GLsizei h, GLenum format,
                               GLenum type, const void* pixels) {
    if (target != GL_TEXTURE_2D) return set_error(GL_INVALID_ENUM);
    TextureFormat tf;
    if (!texture_format_of(format, tf)) return set_error(GL_INVALID_ENUM);
    if (type != GL_UNSIGNED_BYTE && type != GL_UNSIGNED_SHORT_5_6_5 && type != GL_UNSIGNED_SHORT_4_4_4_4 &&
        type != GL_UNSIGNED_SHORT_5_5_5_1)
        return set_error(GL_INVALID_ENUM);
    if (level < 0 || level > kMaxTextureLevel || w < 0 || h < 0) return set_error(GL_INVALID_VALUE);
    TextureObject& tex = *bound_texture_;
    if (std::size_t(level) >= tex.levels.size() || !tex.levels[level].defined) return set_error(GL_INVALID_OPERATION);
    TextureObject::Image& img = tex.levels[level];
    if (x < 0 || y < 0 || std::int64_t(x) + w > img.width || std::int64_t(y) + h > img.height)
        return set_error(GL_INVALID_VALUE);
    if (!texel_type_matches(format, type) || tf != img.format) return set_error(GL_INVALID_OPERATION);
    if (w == 0 || h == 0 || !pixels) return;
    const std::vector<std::uint8_t> texels = unpack_texels(format, type, w, h, unpack_alignment_, pixels);
    for (GLsizei r = 0; r < h; ++r)
        std::memcpy(&img.rgba[((std::size_t(y) + r) * img.width + x) * 4], &texels[std::size_t(r) * w * 4],
                    std::size_t(w) * 4);
    tex.built_valid = false;
}

void Context::copy_tex_image_2d(GLenum target, GLint level, GLenum internalformat, GLint x, GLint y, GLsizei w,
                                GLsizei h, GLint border) {
    if (target != GL_TEXTURE_2D) return set_error(GL_INVALID_ENUM);
    TextureFormat tf;
    if (internalformat == GL_BGRA_EXT || !texture_format_of(internalformat, tf)) return set_error(GL_INVALID_ENUM);
    if (level < 0 || level > kMaxTextureLevel || w < 0 || h < 0 || border != 0 || w > Texture::kMaxSize ||
        h > Texture::kMaxSize)
        return set_error(GL_INVALID_VALUE);
    if (!target_) return set_error(GL_INVALID_OPERATION);  // no framebuffer to read (OES_framebuffer_object's rule)
    std::vector<std::uint8_t> rgba = read_framebuffer(x, y, w, h);
    convert_to_format(rgba, internalformat);
    define_level(level, w, h, tf, std::move(rgba));
}

void Context::copy_tex_sub_image_2d(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x, GLint y,
                                    GLsizei w, GLsizei h) {
    if (target != GL_TEXTURE_2D) return set_error(GL_INVALID_ENUM);
    if (level < 0 || level > kMaxTextureLevel || w < 0 || h < 0) return set_error(GL_INVALID_VALUE);
    TextureObject& tex = *bound_texture_;
    if (std::size_t(level) >= tex.levels.size() || !tex.levels[level].defined) return set_error(GL_INVALID_OPERATION);
    TextureObject::Image& img = tex.levels[level];
    if (xoffset < 0 || yoffset < 0 || std::int64_t(xoffset) + w > img.width || std::int64_t(yoffset) + h > img.height)
        return set_error(GL_INVALID_VALUE);
    if (!target_) return set_error(GL_INVALID_OPERATION);
    if (w == 0 || h == 0) return;
    std::vector<std::uint8_t> rgba = read_framebuffer(x, y, w, h);
    const GLenum format = img.format == TextureFormat::RGBA ? GL_RGBA
                          : img.format == TextureFormat::RGB ? GL_RGB
                          : img.format == TextureFormat::Luminance ? GL_LUMINANCE
                          : img.format == TextureFormat::LuminanceAlpha ? GL_LUMINANCE_ALPHA : GL_ALPHA;
    convert_to_format(rgba, format);
    for (GLsizei r = 0; r < h; ++r)
        std::memcpy(&img.rgba[((std::size_t(yoffset) + r) * img.width + xoffset) * 4], &rgba[std::size_t(r) * w * 4],
                    std::size_t(w) * 4);
    tex.built_valid = false;
}

// OES_compressed_paletted_texture: a palette, then the indices of level 0
// and of the -level further levels (each half the size), decoded to RGBA8.
void Context::compressed_tex_image_2d(GLenum target, GLint level, GLenum internalformat, GLsizei w, GLsizei h,
                                      GLint border, GLsizei size, const void* data) {
    if (target != GL_TEXTURE_2D) return set_error(GL_INVALID_ENUM);
    PaletteFormat pf;
    if (!palette_format(internalformat, pf)) return set_error(GL_INVALID_ENUM);
    if (level > 0 || -level > kMaxTextureLevel || w < 0 || h < 0 || border != 0 || w > Texture::kMaxSize ||
        h > Texture::kMaxSize || size < 0)
        return set_error(GL_INVALID_VALUE);
    const std::size_t entries = pf.index_bits == 4 ? 16 : 256;
    const std::size_t palette_bytes = entries * std::size_t(pf.entry_bytes);
    std::size_t needed = palette_bytes;
    for (int n = 0, lw = w, lh = h; n <= -level; ++n, lw = std::max(1, lw / 2), lh = std::max(1, lh / 2))
        needed += (std::size_t(lw) * lh * pf.index_bits + 7) / 8;
    if (std::size_t(size) != needed) return set_error(GL_INVALID_VALUE);
    if (!data) return set_error(GL_INVALID_VALUE);
    const auto* bytes = static_cast<const std::uint8_t*>(data);
    const std::vector<std::uint8_t> palette = unpack_texels(pf.format, pf.type, int(entries), 1, 1, bytes);
    TextureFormat tf;
    texture_format_of(pf.format, tf);
    const std::uint8_t* indices = bytes + palette_bytes;
    for (int n = 0, lw = w, lh = h; n <= -level; ++n, lw = std::max(1, lw / 2), lh = std::max(1, lh / 2)) {
        const std::size_t count = std::size_t(lw) * lh;
        std::vector<std::uint8_t> rgba(count * 4);
        for (std::size_t i = 0; i < count; ++i) {
            // 4-bit indices: the first texel in the high nibble.
            const unsigned k = pf.index_bits == 8 ? indices[i] : (i & 1) ? indices[i / 2] & 15 : indices[i / 2] >> 4;
            std::memcpy(&rgba[i * 4], &palette[k * 4], 4);
        }
        define_level(n, lw, lh, tf, std::move(rgba));
        indices += (count * pf.index_bits + 7) / 8;
    }
}

void Context::compressed_tex_sub_image_2d(GLenum target, GLint level, GLint, GLint, GLsizei w, GLsizei h,
                                          GLenum format, GLsizei size, const void*) {
    if (target != GL_TEXTURE_2D) return set_error(GL_INVALID_ENUM);
    PaletteFormat pf;
    if (!palette_format(format, pf)) return set_error(GL_INVALID_ENUM);
    if (level < 0 || w < 0 || h < 0 || size < 0) return set_error(GL_INVALID_VALUE);
    set_error(GL_INVALID_OPERATION);  // OES_compressed_paletted_texture: no sub-images
}

void Context::tex_crop_rect(GLenum target, const GLint* rect) {
    if (target != GL_TEXTURE_2D) return set_error(GL_INVALID_ENUM);
    if (rect) std::copy(rect, rect + 4, bound_texture_->crop);
}

// OES_draw_texture: a window-aligned rectangle at (x, y), w x h pixels, at
// depth z (0: the near end of the depth range, 1: the far end), textured
// through the crop rectangle, colored by the current color; no lighting,
// clipping or texture matrix.
void Context::draw_tex(GLfloat x, GLfloat y, GLfloat z, GLfloat w, GLfloat h) {
    if (!(w > 0.0f) || !(h > 0.0f)) return set_error(GL_INVALID_VALUE);
    if (!target_) return;
    const float fw = float(target_->width()), fh = float(target_->height());
    const float zw = z <= 0.0f ? depth_range_[0] : z >= 1.0f ? depth_range_[1]
                                                            : depth_range_[0] + z * (depth_range_[1] - depth_range_[0]);
    const float zn = 2.0f * zw - 1.0f;
    const float x0 = 2.0f * x / fw - 1.0f, x1 = 2.0f * (x + w) / fw - 1.0f;
    const float y0 = 2.0f * y / fh - 1.0f, y1 = 2.0f * (y + h) / fh - 1.0f;
    auto storage = std::make_unique<DrawStorage>();
    storage->positions = {{x0, y0, zn, 1}, {x1, y0, zn, 1}, {x1, y1, zn, 1}, {x0, y1, zn, 1}};
    storage->indices = {0, 1, 2, 0, 2, 3};
    const TextureObject& tex = *bound_texture_;
    if (texture_2d_ && !tex.levels.empty() && tex.levels[0].defined) {
        const float tw = float(tex.levels[0].width), th = float(tex.levels[0].height);
        const float s0 = float(tex.crop[0]) / tw, s1 = float(tex.crop[0] + tex.crop[2]) / tw;
        const float t0 = float(tex.crop[1]) / th, t1 = float(tex.crop[1] + tex.crop[3]) / th;
        storage->texcoords = {{s0, t0}, {s1, t0}, {s1, t1}, {s0, t1}};
    } else {
        storage->texcoords.assign(4, glm::vec2(0.0f));
    }
    draw_window_quad_ = true;  // record(): identity transforms, no lighting
    record(GL_TRIANGLES, std::move(storage));
    draw_window_quad_ = false;
}

}  // namespace tessera::gles1
