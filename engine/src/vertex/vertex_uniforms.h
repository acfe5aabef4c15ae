// Per-draw constants of the vertex stage, derived once from DrawState (see
// make_vertex_uniforms) so the per-vertex kernels do no redundant work.
#pragma once

#include <tessera/device.h>
#include <tessera/mesh.h>
#include <tessera/state.h>

#include <glm/glm.hpp>

#include <cstdint>

namespace tessera::detail {

// Features of the vertex stage that a kernel variant may compile away (the
// NTTP of lighting.h's templates). A variant compiled with a feature bit
// decides at run time, from the uniforms, whether to use it; one compiled
// without it must only be given draws that do not need it.
// VertexUniforms::features is the set a draw needs; a variant F can run it
// when (features & ~F) == 0.
enum VertexFeature : unsigned {
    kFeatureLighting = 1u << 0,       // lighting is on (else the unlit color path only)
    kFeatureSpecular = 1u << 1,       // some light has a non-zero specular product
    kFeaturePointLights = 1u << 2,    // some light is positional (per-vertex l, attenuation)
    kFeatureSpot = 1u << 3,           // some light has spot_cutoff != 180
    kFeatureLocalViewer = 1u << 4,    // v = normalize(-P) instead of (0,0,1)
    kFeatureTwoSided = 1u << 5,       // back colors with -n and the back material
    kFeatureColorMaterial = 1u << 6,  // the vertex color replaces ambient and diffuse
    kFeatureClipPlanes = 1u << 7,     // user clip distances are written
    kFeaturePhong = 1u << 8,          // ShadeModel::Phong: normals and P as varyings, no lighting here
    kFeaturesGeneric = (1u << 9) - 1, // everything, decided at run time
};

struct LightUniforms {
    glm::vec4 position;      // eye space, as given (w == 0: directional)
    glm::vec3 point;         // positional lights: position.xyz / position.w
    glm::vec3 direction;     // directional: normalize(position.xyz)
    glm::vec3 half_vector;   // directional and !local_viewer: normalize(direction + (0,0,1))
    glm::vec3 spot_direction;  // unit, eye space
    float spot_cos_cutoff;     // cos(cutoff); spot only
    float spot_exponent;
    glm::vec3 attenuation;     // k_c, k_l, k_q (point/spot lights)
    bool directional;
    bool spot;                 // cutoff != 180 (directional lights too: pipeline.md
                               // section 2 exempts them from att_i only)
    bool attenuated;           // point/spot light with attenuation != (1,0,0)
    bool has_specular;         // front (or, two-sided, back) specular product is not zero
    // Light colors: raw (for color_material) ...
    glm::vec4 ambient, diffuse, specular;
    // ... and premultiplied by the front/back material (a*I_ai, d*I_di, s*I_si),
    // each clamped to +-FLT_MAX so that no product is infinite.
    glm::vec4 front_ambient, front_diffuse, front_specular;
    glm::vec4 back_ambient, back_diffuse, back_specular;
};

// Immutable once made; shared by every thread that shades the draw.
struct VertexUniforms {
    unsigned features = kFeaturesGeneric;  // VertexFeature bits this draw needs
    // Shade with the generic variant whatever the features (DeviceOptions::
    // generic_kernels, set by the frontend): for A/B tests and benchmarks.
    bool force_generic = false;
    // Approximate 1/sqrt and pow (DeviceOptions, set by the frontend): the
    // math policy of lighting.h the kernel is compiled with.
    FastRsqrt fast_rsqrt = FastRsqrt::Off;
    bool fast_pow = false;
    glm::mat4 modelview;     // V * M
    glm::mat4 mvp;           // P * V * M
    glm::mat3 normal_matrix; // inverse transpose of the upper 3x3 of V * M (its
                             // cofactor matrix when V * M is singular: finite, same directions)
    float rescale = 1.0f;    // GL_RESCALE_NORMAL factor (1 unless normalize == Rescale)
    NormalizeMode normalize = NormalizeMode::None;

    bool lighting = true;
    bool color_material = false;
    bool two_sided = false;  // lighting && light_model.two_sided: ShadedVertices::back is written
    bool local_viewer = false;
    // ShadeModel::Phong with lighting: the vertex stage does not light; it
    // passes the eye normal and eye position on as varyings and the vertex
    // color (unclamped) as its front (and back) color; the raster lights
    // (raster/pixel_phong.h).
    bool phong = false;
    glm::vec4 current_color{1.0f};

    Material front, back;
    // e + a * I_a (the light-independent part), per material; with
    // color_material only e is constant and a * I_a is per vertex.
    glm::vec4 front_scene_color, back_scene_color;
    glm::vec4 global_ambient;

    int light_count = 0;
    LightUniforms lights[kMaxLights];

    int clip_plane_count = 0;
    glm::vec4 eye_clip_planes[kMaxClipPlanes];  // user planes in eye space
};

// Derives the uniforms of one draw (in double precision where it matters:
// matrix products and inverses). `state` must be valid (validated by the
// frontend); the result is finite for every finite state.
VertexUniforms make_vertex_uniforms(const DrawState& state);

// The vertex attributes of a draw (AoS, as the caller gave them).
struct VertexInput {
    const glm::vec4* positions = nullptr;
    const glm::vec3* normals = nullptr;  // null: (0,0,1)
    const glm::vec4* colors = nullptr;   // null: current_color
    const glm::vec2* texcoords = nullptr;  // textured draws: copied to varyings (vertex/varyings.h)
};

}  // namespace tessera::detail
