// The `camera` table: projection and view matrices (gluPerspective,
// glFrustum, glOrtho, gluLookAt or explicit matrices).
#pragma once

#include "json_reader.h"

#include <glm/glm.hpp>

namespace tessera::scene::detail {

struct Camera {
    glm::mat4 projection{1.0f};
    glm::mat4 view{1.0f};
};

// width / height give perspective's default aspect.
Camera parse_camera(const Value& camera, int width, int height);

// The matrices of the GL/GLU calls, computed in double precision.
glm::dmat4 perspective_matrix(double fovy_deg, double aspect, double near, double far);
glm::dmat4 frustum_matrix(double left, double right, double bottom, double top, double near, double far);
glm::dmat4 ortho_matrix(double left, double right, double bottom, double top, double near, double far);
glm::dmat4 look_at_matrix(const glm::dvec3& eye, const glm::dvec3& center, const glm::dvec3& up);

}  // namespace tessera::scene::detail
