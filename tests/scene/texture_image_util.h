// Writes small test images through OpenImageIO (rows given top row first,
// as in the file).
#pragma once

#include <OpenImageIO/imageio.h>

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace scene_test {

inline void write_image(const std::filesystem::path& path, int w, int h, int channels,
                        const std::vector<std::uint8_t>& top_down) {
    auto out = OIIO::ImageOutput::create(path.string());
    OIIO::ImageSpec spec(w, h, channels, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:UnassociatedAlpha", 1);  // the values as given, not un-premultiplied
    if (!out || !out->open(path.string(), spec) ||
        !out->write_image(OIIO::TypeDesc::UINT8, top_down.data()) || !out->close())
        throw std::runtime_error("cannot write test image " + path.string());
}

// The same with float pixels (EXR, TIFF, ...): stored as `format`.
inline void write_float_image(const std::filesystem::path& path, int w, int h, int channels,
                              const std::vector<float>& top_down, OIIO::TypeDesc format) {
    auto out = OIIO::ImageOutput::create(path.string());
    OIIO::ImageSpec spec(w, h, channels, format);
    if (!out || !out->open(path.string(), spec) ||
        !out->write_image(OIIO::TypeDesc::FLOAT, top_down.data()) || !out->close())
        throw std::runtime_error("cannot write test image " + path.string());
}

// A 2x2 RGBA PNG.
inline void write_png_2x2(const std::filesystem::path& path) {
    write_image(path, 2, 2, 4, {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 128});
}

}  // namespace scene_test
