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
/// Smooth (Gouraud) and Flat are OpenGL's. Phong is tessera's extension:
/// the lighting equation evaluated per pixel, from the eye-space normal and
/// eye position interpolated perspective-correctly (the normal renormalized
/// per pixel under NormalizeMode::Normalize). Without lighting it is Smooth.
enum class ShadeModel : std::uint8_t { Smooth, Flat, Phong };
enum class NormalizeMode : std::uint8_t { None, Rescale, Normalize };
enum class CompareFunc : std::uint8_t { Never, Less, Equal, LEqual, Greater, NotEqual, GEqual, Always };
/// Blending of the fragment's color into the stored one (after the alpha,
/// stencil and depth tests), on 8-bit values as llvmpipe does it: source
/// and destination as their 8-bit values s, d, each product x * f / 255
/// rounded (mul8, raster/pixel_shading.h), the sum clamped to 255.
/// None: no blending. Alpha: s * a_s + d * (1 - a_s) (every channel, alpha
/// too). Add: s + d. Factors: s * DrawState::blend_src + d *
/// DrawState::blend_dst (glBlendFunc; Alpha is Factors with SrcAlpha,
/// OneMinusSrcAlpha and Add with One, One, byte for byte).
enum class BlendMode : std::uint8_t { None, Alpha, Add, Factors };
/// glBlendFunc's factors. Every factor is allowed as source and as
/// destination (desktop GL's rule; GL ES 1.1 forbids SrcColor and
/// OneMinusSrcColor as source and DstColor, OneMinusDstColor and
/// SrcAlphaSaturate as destination: the GL layer checks that).
/// SrcAlphaSaturate is min(a_s, 1 - a_d) for red, green and blue and 1 for
/// alpha.
enum class BlendFactor : std::uint8_t {
    Zero, One, SrcColor, OneMinusSrcColor, DstColor, OneMinusDstColor,
    SrcAlpha, OneMinusSrcAlpha, DstAlpha, OneMinusDstAlpha, SrcAlphaSaturate
};

/// glLogicOp's 16 operations, applied bitwise to the 8-bit source (s) and
/// stored (d) values when DrawState::logic_op_enabled (GL_COLOR_LOGIC_OP):
/// Clear 0, And s & d, AndReverse s & ~d, Copy s, AndInverted ~s & d,
/// Noop d, Xor s ^ d, Or s | d, Nor ~(s | d), Equiv ~(s ^ d), Invert ~d,
/// OrReverse s | ~d, CopyInverted ~s, OrInverted ~s | d, Nand ~(s & d),
/// Set all ones. It replaces blending (GL: blending is then ignored).
enum class LogicOp : std::uint8_t {
    Clear, And, AndReverse, Copy, AndInverted, Noop, Xor, Or, Nor, Equiv,
    Invert, OrReverse, CopyInverted, OrInverted, Nand, Set
};

/// glColorMask: the channels a fragment writes (the others keep their
/// stored value; blending and the logic op still read them).
struct ColorMask {
    bool r = true, g = true, b = true, a = true;
};

/// glViewport and glDepthRangef. The window position of a vertex with
/// normalized device coordinates (x, y, z) is
///   x_w = (x + 1) * width / 2 + x0, y_w = (y + 1) * height / 2 + y0,
///   z_w = depth_near + (depth_far - depth_near) * (z + 1) / 2
/// (in float, in that order: with the defaults the same bits as before
/// viewports existed). The rectangle may extend beyond the framebuffer or
/// lie off it; only pixels inside both the framebuffer and the viewport are
/// drawn (also for wide points and lines, as llvmpipe scissors them). width
/// and height: -1 (both) means the whole framebuffer (x and y are then
/// ignored); otherwise 0..16384 (GL_MAX_VIEWPORT_DIMS: the GL layer clamps
/// to it; 0 draws nothing). depth_near and depth_far in [0, 1] (the GL
/// layer clamps); depth_near > depth_far is allowed (reversed depth).
struct Viewport {
    int x = 0, y = 0, width = -1, height = -1;  ///< -1: the whole framebuffer
    float depth_near = 0.0f, depth_far = 1.0f;
};

/// The stencil test (glStencilFunc, glStencilOp, glStencilMask), on the
/// framebuffer's 8-bit stencil buffer, after the alpha test and before the
/// depth test. A fragment passes iff (ref & value_mask) func (stored &
/// value_mask), ref clamped to [0, 255]. Then the stored value becomes
/// op(stored) in the bits of write_mask, with op = fail (the stencil test
/// failed: the fragment is discarded), depth_fail (stencil passed, depth
/// failed: discarded) or pass (both passed, or stencil passed and there is
/// no depth test or buffer). Incr and Decr clamp to [0, 255]; Replace
/// writes ref; Invert flips every bit. Without a stencil buffer the test
/// always passes and nothing is written (GL).
enum class StencilOp : std::uint8_t { Keep, Zero, Replace, Incr, Decr, Invert };
struct Stencil {
    bool enabled = false;
    CompareFunc func = CompareFunc::Always;
    int ref = 0;
    std::uint8_t value_mask = 0xFF, write_mask = 0xFF;
    StencilOp fail = StencilOp::Keep, depth_fail = StencilOp::Keep, pass = StencilOp::Keep;
};

/// glPolygonOffset with GL_POLYGON_OFFSET_FILL: the window depth of every
/// fragment of a triangle (not of points and lines) is raised by
///   factor * max(|dz_w/dx_w|, |dz_w/dy_w|) + units * r
/// before the depth test, and clamped to [0, 1] with it. r, the minimum
/// resolvable difference, is that of the 32-bit float depth buffer as
/// OpenGL defines it for floating-point depth (and llvmpipe computes it):
/// r = 2^(e - 23), e the exponent of the largest |z_w| of the triangle's
/// vertices (z_w in [0.5, 1): 2^-24, like a 24-bit fixed-point buffer;
/// smaller near 0). factor and units finite.
struct PolygonOffset {
    bool fill = false;
    float factor = 0.0f, units = 0.0f;
};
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
    BlendFactor blend_src = BlendFactor::One, blend_dst = BlendFactor::Zero;  ///< with BlendMode::Factors
    ColorMask color_mask{};
    bool logic_op_enabled = false;  ///< GL_COLOR_LOGIC_OP: logic_op replaces blending
    LogicOp logic_op = LogicOp::Copy;
    Stencil stencil{};
    PolygonOffset polygon_offset{};
    Viewport viewport{};

    /// Texturing (texture.h): on when texture_unit.texture is set; the mesh
    /// then needs texcoords.
    TextureUnit texture_unit{};
    Fog fog{};
    AlphaTest alpha_test{};
    Scissor scissor{};

    /// Points and lines (pipeline.md, scene-format.md): finite, in [1, 64]
    /// pixels, rounded to whole pixels when drawn.
    float point_size = 1.0f, line_width = 1.0f;
};

}  // namespace tessera
