// Texture images from files, through OpenImageIO (PNG, JPEG, EXR, TIFF, ...).
#pragma once

#include <tessera/texture.h>

#include <filesystem>
#include <memory>
#include <string>

namespace tessera::scene::detail {

// Reads `file` as RGBA8 (gray to RGB, missing alpha 1, as OpenGL fills
// missing channels; float images clamped to [0,1]), rows flipped so that
// t = 0 is the file's bottom row, with the full mip chain. Throws
// SceneError "<json_path>: cannot read '<file>': <why>".
std::shared_ptr<const Texture> read_texture_file(const std::filesystem::path& file, const std::string& json_path);

}  // namespace tessera::scene::detail
