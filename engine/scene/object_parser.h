// The `objects[i]` table: mesh, normals, transform, materials, every
// per-object state key, and the keys of issue 6 (points, lines, texture,
// alpha test, fog, scissor).
#pragma once

#include "json_reader.h"
#include "mesh_spec.h"

#include <tessera/scene/scene.h>

namespace tessera::scene::detail {

// What every object's DrawState shares.
struct SceneState {
    glm::mat4 projection{1.0f};
    glm::mat4 view{1.0f};
    LightModel light_model{};
    std::vector<Light> eye_lights;  // already in eye space
};

Object parse_object(const Value& v, const SceneState& scene, MeshContext& meshes);

// The `transform` key: a 16-number matrix, or operations applied in order
// (model = T1 * T2 * ...), in double precision.
glm::dmat4 parse_transform(const Value& v);

}  // namespace tessera::scene::detail
