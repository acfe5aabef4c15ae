// Image files for the tools and the tests, through OpenImageIO (the format
// from the file's extension). Pixels are RGBA8, tightly packed, top row
// first, and a file holds them as they are: RGB is never multiplied or
// divided by alpha (docs/pipeline.md, section 7).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace tessera::apps {

// True if OpenImageIO knows a writer for the file's extension.
bool can_write_format(const std::string& path);

// Writes the bytes unchanged. Formats with alpha get RGBA, marked as
// unassociated (straight) alpha where the format records which (PNG, TIFF,
// TGA); formats without alpha (PPM, JPEG) get RGB. OpenEXR gets byte / 255
// as half floats: its convention is associated alpha, which these colors
// are not. Throws std::runtime_error with OpenImageIO's message (e.g. an
// unknown extension, an unwritable folder).
void write_rgba8(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgba);

struct Rgba8Image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;  // top row first
};

// An image file's pixels as stored, not multiplied by alpha: a gray image
// fills R, G and B, a missing alpha is 255, channels past the fourth are
// dropped. Throws std::runtime_error naming the file.
Rgba8Image read_rgba8(const std::string& path);

}  // namespace tessera::apps
