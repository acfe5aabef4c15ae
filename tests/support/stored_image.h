// Image files read back the way tests need them: the pixels as the file
// stores them, through OpenImageIO told not to multiply RGB by alpha, and
// whether the file records its alpha as unassociated (straight). Independent
// of tessera's own writer (apps/common/image_io.h), which it checks.
#pragma once

#include <OpenImageIO/imageio.h>

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace tessera::test {

struct StoredImage {
    int width = 0, height = 0, channels = 0;
    bool says_unassociated_alpha = false;
    std::vector<std::uint8_t> bytes;  // top row first, `channels` per pixel
};

inline StoredImage read_stored_image(const std::filesystem::path& file) {
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(file.string(), &config);
    if (!in) throw std::runtime_error(file.string() + ": " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    StoredImage image{spec.width, spec.height, spec.nchannels,
                      spec.get_int_attribute("oiio:UnassociatedAlpha") == 1, {}};
    image.bytes.resize(std::size_t(spec.width) * std::size_t(spec.height) * std::size_t(spec.nchannels));
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, image.bytes.data()))
        throw std::runtime_error(file.string() + ": " + in->geterror());
    return image;
}

}  // namespace tessera::test
