// The `light_model`, `lights[i]` and `material` tables.
#pragma once

#include "json_reader.h"

#include <tessera/state.h>

#include <glm/glm.hpp>

namespace tessera::scene::detail {

LightModel parse_light_model(const Value& v);
Light parse_light(const Value& v);  // world space, as in the file
Material parse_material(const Value& v);

// The light as glLightfv stores it with `view` current: the position goes
// through view, the spot direction through its upper 3x3.
Light light_to_eye_space(const Light& world, const glm::mat4& view);

}  // namespace tessera::scene::detail
