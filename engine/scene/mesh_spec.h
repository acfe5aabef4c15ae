// The `mesh` table: a file (OBJ, PLY, gzip), a procedural mesh or an inline
// mesh, read into a SourceMesh.
#pragma once

#include "json_reader.h"
#include "source_mesh.h"

#include <filesystem>
#include <map>
#include <memory>

namespace tessera::scene::detail {

struct MeshContext {
    std::filesystem::path base_dir;  // relative file paths resolve against it
    // Files already read by this scene (objects often share one file).
    std::map<std::filesystem::path, std::shared_ptr<const SourceMesh>> files;
};

std::shared_ptr<const SourceMesh> parse_mesh(const Value& mesh, MeshContext& context);

// Resolves a path of the scene file against its folder, for messages and
// for opening.
std::filesystem::path resolve_scene_path(const std::filesystem::path& base_dir, const std::string& path);

}  // namespace tessera::scene::detail
