// Whole-file reads, gzip-aware.
#pragma once

#include "source_mesh.h"

#include <filesystem>
#include <string>

namespace tessera::scene::detail {

// The file's bytes; a gzip file (.gz) is decompressed. Throws MeshFileError
// naming the path if it cannot be opened or is corrupt.
std::string read_file_bytes(const std::filesystem::path& path);

}  // namespace tessera::scene::detail
