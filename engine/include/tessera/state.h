/// @file
/// tessera: the fixed-function pipeline state of one draw.
///
/// Every field mirrors a key of the scene format (../shared/spec/scene-format.md)
/// and has the meaning given in ../shared/spec/pipeline.md. Defaults are the
/// defaults of the scene format (which are OpenGL ES 1.1's).
///
/// Coordinate conventions: matrices are column-major glm::mat4 (OpenGL).
/// Light positions and spot directions in DrawState are in EYE space (the
/// caller, e.g. the scene loader, applies the view matrix, as glLightfv does).
/// Clip planes are in the object's own coordinates; the engine transforms them.
#pragma once

#include <tessera/texture.h>

#include <glm/glm.hpp>

#include <array>
#include <cstdint>

namespace tessera {

inline constexpr int kMaxLights = 8;
inline constexpr int kMaxClipPlanes = 6;

struct Material {
    glm::vec4 ambient{0.2f, 0.2f, 0.2f, 1.0f};
    glm::vec4 diffuse{0.8f, 0.8f, 0.8f, 1.0f};
    glm::vec4 specular{0.0f, 0.0f, 0.0f, 1.0f};
    glm::vec4 emission{0.0f, 0.0f, 0.0f, 1.0f};
    float shininess = 0.0f;  ///< finite, >= 0; values above 128 are allowed
};

struct Light {
    /// Eye space, homogeneous: w == 0 is a directional light coming from
    /// (x,y,z); otherwise a point (or spot) light at (x,y,z)/w.
    glm::vec4 position{0.0f, 0.0f, 1.0f, 0.0f};
    glm::vec4 ambient{0.0f, 0.0f, 0.0f, 1.0f};
    glm::vec4 diffuse{1.0f, 1.0f, 1.0f, 1.0f};
    glm::vec4 specular{1.0f, 1.0f, 1.0f, 1.0f};
    glm::vec3 spot_direction{0.0f, 0.0f, -1.0f};  ///< eye space; need not be unit
    float spot_exponent = 0.0f;                   ///< [0, 128]
    float spot_cutoff = 180.0f;                   ///< degrees: 180, or [0, 90]
    glm::vec3 attenuation{1.0f, 0.0f, 0.0f};      ///< k_c, k_l, k_q
};

struct LightModel {
    glm::vec4 ambient{0.2f, 0.2f, 0.2f, 1.0f};
    bool local_viewer = false;
    bool two_sided = false;
};

enum class CullFace : std::uint8_t { None, Back, Front, FrontAndBack };
enum class FrontFace : std::uint8_t { CCW, CW };
enum class ShadeModel : std::uint8_t { Smooth, Flat };
enum class NormalizeMode : std::uint8_t { None, Rescale, Normalize };
enum class CompareFunc : std::uint8_t { Never, Less, Equal, LEqual, Greater, NotEqual, GEqual, Always };
enum class BlendMode : std::uint8_t { None, Alpha, Add };

/// Everything a draw needs besides its mesh.
struct DrawState {
    glm::mat4 model{1.0f};
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};

    Material front_material{};
    Material back_material{};  ///< used only with light_model.two_sided
    LightModel light_model{};
    std::array<Light, kMaxLights> lights{};
    int light_count = 0;  ///< lights[0 .. light_count) are enabled

    bool lighting = true;
    bool color_material = false;
    glm::vec4 color{1.0f, 1.0f, 1.0f, 1.0f};  ///< current color for meshes without colors
    ShadeModel shade_model = ShadeModel::Smooth;
    NormalizeMode normalize = NormalizeMode::None;

    CullFace cull_face = CullFace::None;
    FrontFace front_face = FrontFace::CCW;

    std::array<glm::vec4, kMaxClipPlanes> clip_planes{};  ///< object space (a,b,c,d)
    int clip_plane_count = 0;

    bool depth_test = true;
    CompareFunc depth_func = CompareFunc::Less;
    bool depth_write = true;
    BlendMode blend = BlendMode::None;

    /// Texturing (texture.h): on when texture_unit.texture is set; the mesh
    /// then needs texcoords.
    TextureUnit texture_unit{};
};

}  // namespace tessera
