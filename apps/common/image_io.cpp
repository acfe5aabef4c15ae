#include "image_io.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <stdexcept>

namespace tessera::apps {

namespace {

// OpenImageIO takes 8-bit buffers with alpha as associated (premultiplied)
// unless told otherwise, and then divides RGB by alpha when a format stores
// straight alpha (PNG, TGA) or labels the file associated (TIFF). tessera's
// colors are straight: this attribute keeps them as they are, in both
// directions.
constexpr const char* kUnassociatedAlpha = "oiio:UnassociatedAlpha";

std::size_t pixel_count(int width, int height) {
    return static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
}

}  // namespace

bool can_write_format(const std::string& path) { return OIIO::ImageOutput::create(path) != nullptr; }

void write_rgba8(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgba) {
    if (width < 1 || height < 1 || rgba.size() != pixel_count(width, height) * 4)
        throw std::invalid_argument(path + ": the pixels are not " + std::to_string(width) + "x" +
                                    std::to_string(height) + " RGBA8");
    auto out = OIIO::ImageOutput::create(path);
    if (!out) throw std::runtime_error(path + ": cannot write this image format (" + OIIO::geterror() + ")");
    const int channels = out->supports("alpha") ? 4 : 3;
    OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
    if (channels == 4) spec.attribute(kUnassociatedAlpha, 1);
    if (!out->open(path, spec)) throw std::runtime_error(path + ": " + out->geterror());
    // Without alpha, the stride skips it. OpenImageIO converts to the file's
    // pixel type where needed (EXR: half).
    const OIIO::stride_t pixel_stride = 4;
    if (!out->write_image(OIIO::TypeDesc::UINT8, rgba.data(), pixel_stride))
        throw std::runtime_error(path + ": " + out->geterror());
    if (!out->close()) throw std::runtime_error(path + ": " + out->geterror());
}

Rgba8Image read_rgba8(const std::string& path) {
    OIIO::ImageSpec config;
    config.attribute(kUnassociatedAlpha, 1);
    auto in = OIIO::ImageInput::open(path, &config);
    if (!in) throw std::runtime_error("cannot read " + path + ": " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    Rgba8Image image{spec.width, spec.height, std::vector<std::uint8_t>(pixel_count(spec.width, spec.height) * 4, 255)};
    const int channels = std::min(spec.nchannels, 4);
    if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, image.rgba.data(), 4))
        throw std::runtime_error("cannot read " + path + ": " + in->geterror());
    if (channels <= 2)  // gray (and alpha): gray to R, G and B
        for (std::size_t p = 0; p < image.rgba.size(); p += 4) {
            if (channels == 2) image.rgba[p + 3] = image.rgba[p + 1];
            image.rgba[p + 1] = image.rgba[p + 2] = image.rgba[p];
        }
    return image;
}

}  // namespace tessera::apps
