#include "texture_objects.h"

#include <tessera/error.h>

namespace tessera::gles1 {

bool texture_format_of(GLenum format, TextureFormat& out) {
    switch (format) {
        case GL_RGBA: case GL_BGRA_EXT: out = TextureFormat::RGBA; return true;
        case GL_RGB: out = TextureFormat::RGB; return true;
        case GL_LUMINANCE: out = TextureFormat::Luminance; return true;
        case GL_LUMINANCE_ALPHA: out = TextureFormat::LuminanceAlpha; return true;
        case GL_ALPHA: out = TextureFormat::Alpha; return true;
        default: return false;
    }
}

bool texel_type_matches(GLenum format, GLenum type) {
    switch (type) {
        case GL_UNSIGNED_BYTE: return true;
        case GL_UNSIGNED_SHORT_5_6_5: return format == GL_RGB;
        case GL_UNSIGNED_SHORT_4_4_4_4: case GL_UNSIGNED_SHORT_5_5_5_1: return format == GL_RGBA;
        default: return false;
    }
}

std::size_t texel_bytes(GLenum format, GLenum type) {
    if (type != GL_UNSIGNED_BYTE) return 2;
    switch (format) {
        case GL_RGBA: case GL_BGRA_EXT: return 4;
        case GL_RGB: return 3;
        case GL_LUMINANCE_ALPHA: return 2;
        default: return 1;
    }
}

namespace {

// An n-bit channel to 8 bits, as GL's conversion to [0, 1] then to 8 bits.
std::uint8_t expand(unsigned v, int bits) {
    const unsigned max = (1u << bits) - 1;
    return std::uint8_t((v * 255 + max / 2) / max);
}

void unpack_texel(GLenum format, GLenum type, const std::uint8_t* s, std::uint8_t* d) {
    if (type != GL_UNSIGNED_BYTE) {
        const unsigned v = unsigned(s[0]) | unsigned(s[1]) << 8;  // native (little-endian) 16-bit texel
        switch (type) {
            case GL_UNSIGNED_SHORT_5_6_5:
                d[0] = expand(v >> 11, 5), d[1] = expand((v >> 5) & 63, 6), d[2] = expand(v & 31, 5), d[3] = 255;
                return;
            case GL_UNSIGNED_SHORT_4_4_4_4:
                d[0] = expand(v >> 12, 4), d[1] = expand((v >> 8) & 15, 4), d[2] = expand((v >> 4) & 15, 4);
                d[3] = expand(v & 15, 4);
                return;
            default:  // GL_UNSIGNED_SHORT_5_5_5_1
                d[0] = expand(v >> 11, 5), d[1] = expand((v >> 6) & 31, 5), d[2] = expand((v >> 1) & 31, 5);
                d[3] = (v & 1) ? 255 : 0;
                return;
        }
    }
    switch (format) {
        case GL_RGBA: d[0] = s[0]; d[1] = s[1]; d[2] = s[2]; d[3] = s[3]; break;
        case GL_BGRA_EXT: d[0] = s[2]; d[1] = s[1]; d[2] = s[0]; d[3] = s[3]; break;
        case GL_RGB: d[0] = s[0]; d[1] = s[1]; d[2] = s[2]; d[3] = 255; break;
        case GL_LUMINANCE: d[0] = d[1] = d[2] = s[0]; d[3] = 255; break;
        case GL_LUMINANCE_ALPHA: d[0] = d[1] = d[2] = s[0]; d[3] = s[1]; break;
        default: d[0] = d[1] = d[2] = 0; d[3] = s[0]; break;  // GL_ALPHA
    }
}

}  // namespace

std::vector<std::uint8_t> unpack_texels(GLenum format, GLenum type, int width, int height, int alignment,
                                        const void* pixels) {
    std::vector<std::uint8_t> rgba(std::size_t(width) * height * 4, 0);
    if (!pixels) return rgba;
    const std::size_t bytes = texel_bytes(format, type);
    const std::size_t row = std::size_t(width) * bytes;
    const std::size_t stride = (row + alignment - 1) / std::size_t(alignment) * alignment;
    const auto* src_rows = static_cast<const std::uint8_t*>(pixels);
    for (int y = 0; y < height; ++y) {
        const std::uint8_t* s = src_rows + std::size_t(y) * stride;  // GL: the first row is t = 0
        std::uint8_t* d = rgba.data() + std::size_t(y) * width * 4;
        for (int x = 0; x < width; ++x, s += bytes, d += 4) unpack_texel(format, type, s, d);
    }
    return rgba;
}

std::shared_ptr<const Texture> TextureObject::complete_texture() {
    if (built_valid) return built;
    built_valid = true;
    built.reset();
    if (levels.empty() || !levels[0].defined) return built;
    const Image& l0 = levels[0];
    const bool mipmapped = min_filter != TextureFilter::Nearest && min_filter != TextureFilter::Linear;
    if (!mipmapped || generate_mipmap) {
        // One level sampled, or the chain generated from level 0 by the same
        // box filter as tessera::Texture's.
        built = std::make_shared<const Texture>(TextureImage{l0.width, l0.height, l0.rgba.data()}, l0.format);
        return built;
    }
    std::vector<TextureImage> chain;
    int w = l0.width, h = l0.height;
    for (std::size_t n = 0;; ++n) {
        if (n >= levels.size() || !levels[n].defined || levels[n].width != w || levels[n].height != h ||
            levels[n].format != l0.format)
            return built;  // incomplete
        chain.push_back(TextureImage{w, h, levels[n].rgba.data()});
        if (w == 1 && h == 1) break;
        w = w > 1 ? w / 2 : 1;
        h = h > 1 ? h / 2 : 1;
    }
    built = std::make_shared<const Texture>(Texture::from_levels(chain, l0.format));
    return built;
}

}  // namespace tessera::gles1
