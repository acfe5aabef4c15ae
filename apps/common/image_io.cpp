#include "image_io.h"

#include <OpenImageIO/imageio.h>

#include <stdexcept>

namespace tessera::apps {

bool can_write_format(const std::string& path) { return OIIO::ImageOutput::create(path) != nullptr; }

void write_rgba8(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgba) {
    auto out = OIIO::ImageOutput::create(path);
    if (!out) throw std::runtime_error(path + ": cannot write this image format (" + OIIO::geterror() + ")");
    const OIIO::ImageSpec spec(width, height, 4, OIIO::TypeDesc::UINT8);
    if (!out->open(path, spec)) throw std::runtime_error(path + ": " + out->geterror());
    // OpenImageIO converts to the file's pixel type where needed (EXR: half).
    if (!out->write_image(OIIO::TypeDesc::UINT8, rgba.data())) throw std::runtime_error(path + ": " + out->geterror());
    if (!out->close()) throw std::runtime_error(path + ": " + out->geterror());
}

}  // namespace tessera::apps
