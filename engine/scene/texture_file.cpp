#include "texture_file.h"

#include <tessera/scene/scene.h>

#include <OpenImageIO/imageio.h>

#include <cstdint>
#include <vector>

namespace tessera::scene::detail {

std::shared_ptr<const Texture> read_texture_file(const std::filesystem::path& file, const std::string& json_path) {
    const std::string name = file.string();
    const auto fail = [&](const std::string& why) -> std::shared_ptr<const Texture> {
        throw SceneError(json_path + ": cannot read '" + name + "': " + why);
    };
    // Texels as stored: OpenImageIO would otherwise premultiply PNG colors by alpha.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(name, &config);
    if (!in) return fail(OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    const int w = spec.width, h = spec.height, channels = spec.nchannels;
    if (w < 1 || h < 1 || w > Texture::kMaxSize || h > Texture::kMaxSize)
        return fail("size " + std::to_string(w) + "x" + std::to_string(h) + " is outside 1.." +
                    std::to_string(Texture::kMaxSize));
    if (channels < 1) return fail("no channels");
    std::vector<std::uint8_t> file_px(std::size_t(w) * h * channels);
    if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, file_px.data())) return fail(in->geterror());
    in->close();
    // Channels by count: 1 gray, 2 gray + alpha, 3 RGB, 4 or more RGBA (the rest ignored).
    std::vector<std::uint8_t> rgba(std::size_t(w) * h * 4);
    for (int y = 0; y < h; ++y) {
        const std::uint8_t* src = file_px.data() + std::size_t(h - 1 - y) * w * channels;  // file rows top first
        std::uint8_t* dst = rgba.data() + std::size_t(y) * w * 4;
        for (int x = 0; x < w; ++x, src += channels, dst += 4) {
            if (channels <= 2) {
                dst[0] = dst[1] = dst[2] = src[0];
                dst[3] = channels == 2 ? src[1] : 255;
            } else {
                dst[0] = src[0];
                dst[1] = src[1];
                dst[2] = src[2];
                dst[3] = channels >= 4 ? src[3] : 255;
            }
        }
    }
    return std::make_shared<const Texture>(w, h, rgba.data());
}

}  // namespace tessera::scene::detail
