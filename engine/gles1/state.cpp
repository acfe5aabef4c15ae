// GL ES 1.1 state whose setters only validate and store: the depth range,
// stencil, color mask, logic op, polygon offset, multisample coverage,
// hints, point parameters and texture units. current_state() turns what
// the engine implements into DrawState; queries.cpp returns all of it.
#include "context.h"

#include <algorithm>
#include <cmath>

namespace tessera::gles1 {

namespace {

bool is_compare_func(GLenum f) { return f >= GL_NEVER && f <= GL_ALWAYS; }

bool is_stencil_op(GLenum op) {
    switch (op) {
        case GL_KEEP: case GL_ZERO: case GL_REPLACE: case GL_INCR: case GL_DECR: case GL_INVERT: return true;
        default: return false;
    }
}

}  // namespace

void Context::depth_range(GLfloat n, GLfloat f) {
    // GL clamps both to [0, 1]; NaN has no meaning and reads as 0.
    depth_range_[0] = std::isnan(n) ? 0.0f : std::clamp(n, 0.0f, 1.0f);
    depth_range_[1] = std::isnan(f) ? 0.0f : std::clamp(f, 0.0f, 1.0f);
}

void Context::stencil_func(GLenum func, GLint ref, GLuint mask) {
    if (!is_compare_func(func)) return set_error(GL_INVALID_ENUM);
    stencil_func_ = func;
    stencil_ref_ = ref;  // stored as given; clamped to [0, 2^s - 1] where used
    stencil_value_mask_ = mask;
}

void Context::stencil_op(GLenum fail, GLenum zfail, GLenum zpass) {
    if (!is_stencil_op(fail) || !is_stencil_op(zfail) || !is_stencil_op(zpass)) return set_error(GL_INVALID_ENUM);
    stencil_fail_ = fail;
    stencil_zfail_ = zfail;
    stencil_zpass_ = zpass;
}

void Context::logic_op(GLenum op) {
    if (op < GL_CLEAR || op > GL_SET) return set_error(GL_INVALID_ENUM);
    logic_op_ = op;
}

void Context::sample_coverage(GLfloat value, bool invert) {
    sample_coverage_value_ = std::isnan(value) ? 0.0f : std::clamp(value, 0.0f, 1.0f);
    sample_coverage_invert_ = invert;
}

void Context::hint(GLenum target, GLenum mode) {
    if (mode != GL_FASTEST && mode != GL_NICEST && mode != GL_DONT_CARE) return set_error(GL_INVALID_ENUM);
    switch (target) {
        case GL_PERSPECTIVE_CORRECTION_HINT: hint_perspective_ = mode; break;
        case GL_POINT_SMOOTH_HINT: hint_point_smooth_ = mode; break;
        case GL_LINE_SMOOTH_HINT: hint_line_smooth_ = mode; break;
        case GL_FOG_HINT: hint_fog_ = mode; break;
        case GL_GENERATE_MIPMAP_HINT: hint_generate_mipmap_ = mode; break;
        default: return set_error(GL_INVALID_ENUM);
    }
}

void Context::point_parameter(GLenum pname, const GLfloat* p, int count) {
    switch (pname) {
        case GL_POINT_SIZE_MIN:
        case GL_POINT_SIZE_MAX:
        case GL_POINT_FADE_THRESHOLD_SIZE:
            if (!(p[0] >= 0.0f)) return set_error(GL_INVALID_VALUE);
            (pname == GL_POINT_SIZE_MIN ? point_size_min_
             : pname == GL_POINT_SIZE_MAX ? point_size_max_ : point_fade_threshold_) = p[0];
            return;
        case GL_POINT_DISTANCE_ATTENUATION:
            if (count != 3) return set_error(GL_INVALID_ENUM);  // a vector: the v forms only
            point_distance_attenuation_ = {p[0], p[1], p[2]};
            return;
        default: return set_error(GL_INVALID_ENUM);
    }
}

// One texture unit (GL_MAX_TEXTURE_UNITS is 1, see tessera/gles1.h).
void Context::active_texture(GLenum unit) {
    if (unit != GL_TEXTURE0) return set_error(GL_INVALID_ENUM);
}

void Context::client_active_texture(GLenum unit) {
    if (unit != GL_TEXTURE0) return set_error(GL_INVALID_ENUM);
}

void Context::multi_tex_coord(GLenum unit, const glm::vec4& st) {
    // The specification lists no error for a unit beyond the implementation's
    // (Mesa masks it); tessera sets nothing for it.
    if (unit != GL_TEXTURE0) return;
    current_texcoord_ = st;
}

void Context::point_size_pointer(GLenum type, GLsizei stride, const void* p) {
    if (stride < 0) return set_error(GL_INVALID_VALUE);
    if (type != GL_FLOAT && type != GL_FIXED) return set_error(GL_INVALID_ENUM);
    set_array(point_size_array_, 1, type, stride, p);
}

}  // namespace tessera::gles1
