// Image files for the tools, through OpenImageIO (format from the extension).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace tessera::apps {

// True if OpenImageIO knows a writer for the file's extension.
bool can_write_format(const std::string& path);

// Writes tightly packed RGBA8, top row first. Throws std::runtime_error with
// OpenImageIO's message (e.g. unknown extension, unwritable folder).
void write_rgba8(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgba);

}  // namespace tessera::apps
