// Per-draw constants of the vertex stage, derived once from DrawState (see
// make_vertex_uniforms) so the per-vertex kernels do no redundant work.
#pragma once

#include <tessera/mesh.h>
#include <tessera/state.h>

#include <glm/glm.hpp>

#include <cstdint>

namespace tessera::detail {

struct LightUniforms {
    glm::vec4 position;      // eye space, as given (w == 0: directional)
    glm::vec3 direction;     // directional: normalize(position.xyz)
    glm::vec3 half_vector;   // directional and !local_viewer: normalize(direction + (0,0,1))
    glm::vec3 spot_direction;  // unit, eye space
    float spot_cos_cutoff;     // cos(cutoff); spot only
    float spot_exponent;
    glm::vec3 attenuation;     // k_c, k_l, k_q (point/spot lights)
    bool directional;
    bool spot;                 // cutoff != 180
    bool attenuated;           // point/spot light with attenuation != (1,0,0)
    // Light colors: raw (for color_material) ...
    glm::vec4 ambient, diffuse, specular;
    // ... and premultiplied by the front/back material (a*I_ai, d*I_di, s*I_si).
    glm::vec4 front_ambient, front_diffuse, front_specular;
    glm::vec4 back_ambient, back_diffuse, back_specular;
};

struct VertexUniforms {
    glm::mat4 modelview;     // V * M
    glm::mat4 mvp;           // P * V * M
    glm::mat3 normal_matrix; // inverse transpose of the upper 3x3 of V * M
    float rescale = 1.0f;    // GL_RESCALE_NORMAL factor (1 unless normalize == Rescale)
    NormalizeMode normalize = NormalizeMode::None;

    bool lighting = true;
    bool color_material = false;
    bool two_sided = false;
    bool local_viewer = false;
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

VertexUniforms make_vertex_uniforms(const DrawState& state);

// The vertex attributes of a draw (AoS, as the caller gave them).
struct VertexInput {
    const glm::vec4* positions = nullptr;
    const glm::vec3* normals = nullptr;  // null: (0,0,1)
    const glm::vec4* colors = nullptr;   // null: current_color
};

}  // namespace tessera::detail
