/// @file
/// tessera::scene: the `tessera-scene/1` loader (docs/scene-format.md).
///
/// A separate library (target tessera::scene): an embedder that draws its own
/// geometry links only tessera::engine and never JSON or mesh parsing.
///
/// Errors: load_scene / parse_scene throw tessera::scene::SceneError whose
/// message starts with the JSON path of the offending value, e.g.
/// "objects[2].material.shininess: must be a finite number >= 0", or names the
/// file that could not be read or parsed. Non-finite coordinates in mesh files
/// are not errors (the engine drops and counts those triangles).
#pragma once

#include <tessera/device.h>
#include <tessera/error.h>
#include <tessera/export.h>
#include <tessera/mesh.h>
#include <tessera/state.h>
#include <tessera/texture.h>

#include <glm/glm.hpp>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tessera::scene {

class TESSERA_API SceneError : public tessera::Error {
public:
    explicit SceneError(const std::string& what) : tessera::Error(what) {}
};

/// Primitive kinds of the format: the engine's (tessera/mesh.h).
using PrimitiveKind = tessera::Primitive;

/// Geometry owned by the scene: the engine's MeshBuffer (tessera/mesh.h),
/// drawn through its view(). Arrays that a mesh does not have are empty;
/// `indices` may be empty (vertices taken in order).
/// The loader gives every triangle mesh as an indexed triangle list: strips,
/// fans (inline, PLY tristrips) and polygons are converted when read, with the
/// provoking vertex kept last (odd strip triangle i is (i+1, i, i+2)). Points
/// and lines keep their primitive and their indices as given. Colors are as
/// in the file (clamping is the engine's job).
using MeshData = tessera::MeshBuffer;

// The engine's texture enums (tessera/texture.h), under the scene's names too.
using tessera::TextureEnv;
using tessera::TextureFilter;
using tessera::TextureWrap;
using FogMode = tessera::FogMode;  ///< the engine's (state.h)

struct TextureDesc {
    std::filesystem::path file;  ///< resolved against the scene file's folder
    TextureFilter min_filter = TextureFilter::NearestMipmapLinear;
    TextureFilter mag_filter = TextureFilter::Linear;
    TextureWrap wrap_s = TextureWrap::Repeat, wrap_t = TextureWrap::Repeat;
    TextureEnv env = TextureEnv::Modulate;
    glm::vec4 env_color{0.0f};  ///< clamped to [0,1]
    /// The file's texels and mip chain, read when the scene is loaded.
    std::shared_ptr<const tessera::Texture> image;
};

struct FogDesc {
    FogMode mode = FogMode::Linear;
    glm::vec4 color{0.0f};  ///< clamped to [0,1]
    float density = 1.0f, start = 0.0f, end = 1.0f;
};

struct AlphaTestDesc {
    CompareFunc func = CompareFunc::Always;
    float ref = 0.0f;
};

struct Object {
    MeshData mesh;
    /// Complete per-draw state: model/view/projection, materials, the scene's
    /// lights already in eye space, light model, every per-object key.
    DrawState state;
    /// The keys texture, alpha_test, fog and scissor (docs/scene-format.md); point_size
    /// and line_width are in `state`.
    std::optional<TextureDesc> texture;
    std::optional<AlphaTestDesc> alpha_test;
    std::optional<FogDesc> fog;
    std::optional<glm::ivec4> scissor;  ///< x, y, width, height
};

struct TESSERA_API Scene {
    int width = 0, height = 0;
    glm::vec4 clear_color{0.0f, 0.0f, 0.0f, 1.0f};  ///< clamped to [0,1]
    float clear_depth = 1.0f;
    glm::mat4 projection{1.0f};
    glm::mat4 view{1.0f};
    LightModel light_model{};
    std::vector<Light> world_lights;  ///< as in the file (world space)
    std::vector<Object> objects;

    /// The frame that draws this scene; it references this Scene's meshes,
    /// which must outlive it.
    tessera::Frame make_frame() const;
};

/// Reads and validates a scene file; relative paths resolve against its folder.
TESSERA_API Scene load_scene(const std::filesystem::path& file);
/// Same, from JSON text; relative paths resolve against base_dir.
TESSERA_API Scene parse_scene(std::string_view json, const std::filesystem::path& base_dir);

}  // namespace tessera::scene
