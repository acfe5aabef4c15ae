// Texture: the RGBA8 mip chain (texture.h documents the level sizes and
// the box filter).
#include "texture/mip_chain.h"

#include <tessera/error.h>
#include <tessera/texture.h>

#include <cstring>
#include <string>

namespace tessera {

namespace {

void check_image(const TextureImage& image, const std::string& what) {
    if (image.width < 1 || image.width > Texture::kMaxSize || image.height < 1 || image.height > Texture::kMaxSize)
        throw Error(what + ": size " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                    " is outside 1.." + std::to_string(Texture::kMaxSize));
    if (!image.rgba) throw Error(what + ": texels are null");
    if (image.row_stride != 0 && image.row_stride < std::size_t(image.width) * 4)
        throw Error(what + ": row_stride " + std::to_string(image.row_stride) + " is below width * 4 = " +
                    std::to_string(std::size_t(image.width) * 4));
}

}  // namespace

void Texture::append_level(const TextureImage& image, const char* what) {
    check_image(image, what);
    const std::size_t stride = image.row_stride ? image.row_stride : std::size_t(image.width) * 4;
    const std::size_t offset = texels_.size();
    texels_.resize(offset + std::size_t(image.width) * image.height);
    for (int y = 0; y < image.height; ++y)
        std::memcpy(texels_.data() + offset + std::size_t(y) * image.width, image.rgba + std::size_t(y) * stride,
                    std::size_t(image.width) * 4);
    levels_.push_back(Level{image.width, image.height, offset});
}

Texture::Texture(const TextureImage& level0, TextureFormat format) : format_(format) {
    append_level(level0, "texture level 0");
    while (levels_.back().width > 1 || levels_.back().height > 1) {
        const Level src = levels_.back();
        const int w = detail::next_level_size(src.width), h = detail::next_level_size(src.height);
        const std::size_t offset = texels_.size();
        texels_.resize(offset + std::size_t(w) * h);
        detail::box_filter_level(texels_.data() + src.offset, src.width, src.height, texels_.data() + offset, w, h);
        levels_.push_back(Level{w, h, offset});
    }
}

Texture::Texture(int width, int height, const std::uint8_t* rgba, std::size_t row_stride, TextureFormat format)
    : Texture(TextureImage{width, height, rgba, row_stride}, format) {}

Texture Texture::from_levels(const std::vector<TextureImage>& levels, TextureFormat format) {
    if (levels.empty()) throw Error("texture levels: none given");
    Texture t;
    t.format_ = format;
    const int w0 = levels[0].width, h0 = levels[0].height;
    t.append_level(levels[0], "texture level 0");
    const int count = detail::mip_level_count(w0, h0);
    if (int(levels.size()) != count)
        throw Error("texture levels: a " + std::to_string(w0) + "x" + std::to_string(h0) + " texture has " +
                    std::to_string(count) + " levels, got " + std::to_string(levels.size()));
    for (int n = 1; n < count; ++n) {
        const int w = detail::level_size(w0, n), h = detail::level_size(h0, n);
        const std::string what = "texture level " + std::to_string(n);
        if (levels[n].width != w || levels[n].height != h)
            throw Error(what + ": must be " + std::to_string(w) + "x" + std::to_string(h) + ", got " +
                        std::to_string(levels[n].width) + "x" + std::to_string(levels[n].height));
        t.append_level(levels[n], what.c_str());
    }
    return t;
}

glm::u8vec4 Texture::texel(int level, int x, int y) const {
    const Level& l = levels_.at(level);
    if (x < 0 || x >= l.width || y < 0 || y >= l.height) throw Error("Texture::texel: outside the level");
    const std::uint32_t v = texels_[l.offset + std::size_t(y) * l.width + x];
    return glm::u8vec4(v & 0xffu, (v >> 8) & 0xffu, (v >> 16) & 0xffu, v >> 24);
}

}  // namespace tessera
