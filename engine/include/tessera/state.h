/// @file
/// tessera: the fixed-function pipeline state of one draw.
///
/// Every field mirrors a key of the scene format (docs/scene-format.md, installed
/// in share/doc/tessera) and has the meaning given in docs/pipeline.md. Defaults are the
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

/// Limits of DrawState (and of the scene format and the GL facade).
inline constexpr int kMaxLights = 8;
inline constexpr int kMaxClipPlanes = 6;
/// Point sizes and line widths in pixels (DrawState::point_size, line_width).
inline constexpr float kMinPointSize = 1.0f, kMaxPointSize = 64.0f;
inline constexpr float kMinLineWidth = 1.0f, kMaxLineWidth = 64.0f;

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
/// Smooth (Gouraud) and Flat are OpenGL's. Phong is tessera's extension:
/// the lighting equation evaluated per pixel, from the eye-space normal and
/// eye position interpolated perspective-correctly (the normal renormalized
/// per pixel under NormalizeMode::Normalize). Without lighting it is Smooth.
enum class ShadeModel : std::uint8_t { Smooth, Flat, Phong };
enum class NormalizeMode : std::uint8_t { None, Rescale, Normalize };
enum class CompareFunc : std::uint8_t { Never, Less, Equal, LEqual, Greater, NotEqual, GEqual, Always };
enum class BlendMode : std::uint8_t { None, Alpha, Add };
enum class FogMode : std::uint8_t { Linear, Exp, Exp2 };

/// Fog (applied after texturing, before the alpha test and blending). With
/// z = |z_e| of the fragment (z_e / w_e per vertex for homogeneous eye
/// positions, as lighting uses P / w, interpolated perspective-correctly,
/// then the absolute value: exact also on triangles clipped at the eye
/// plane), the fog factor is
/// f = (end - z) / (end - start) (Linear), exp(-density z) (Exp) or
/// exp(-(density z)^2) (Exp2), clamped to [0, 1], and the fragment color
/// becomes f * color + (1 - f) * fog color; alpha is untouched.
/// Linear fog with start == end is a step: f = 1 for z < end, else 0.
struct Fog {
    bool enabled = false;
    FogMode mode = FogMode::Exp;                ///< GL_EXP is OpenGL's default
    glm::vec4 color{0.0f, 0.0f, 0.0f, 0.0f};    ///< clamped to [0, 1]
    float density = 1.0f;                       ///< finite, >= 0
    float start = 0.0f, end = 1.0f;             ///< finite
};

/// Alpha test (before blending): a fragment is kept iff `alpha func ref`
/// holds, alpha and ref both compared as the 8-bit values they would be
/// stored as (round(clamp(x, 0, 1) * 255), ties to even). A discarded
/// fragment writes neither color nor depth.
struct AlphaTest {
    bool enabled = false;
    CompareFunc func = CompareFunc::Always;
    float ref = 0.0f;  ///< in [0, 1]
};

/// Scissor: only pixels whose centers lie in [x, x + width) x [y, y + height)
/// (window pixels, origin at the bottom left as in OpenGL) are drawn. The
/// rectangle may extend beyond the framebuffer; width and height must be
/// >= 0 (0: nothing is drawn).
struct Scissor {
    bool enabled = false;
    int x = 0, y = 0, width = 0, height = 0;
};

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
    Fog fog{};
    AlphaTest alpha_test{};
    Scissor scissor{};

    /// Points and lines (docs/pipeline.md section 4): finite, in
    /// [kMinPointSize, kMaxPointSize] and [kMinLineWidth, kMaxLineWidth]
    /// pixels (1 to 64), rounded to whole pixels when drawn.
    float point_size = 1.0f, line_width = 1.0f;
};

}  // namespace tessera
