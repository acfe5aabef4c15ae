#include "camera.h"

#include <cmath>
#include <numbers>

namespace tessera::scene::detail {

glm::dmat4 perspective_matrix(double fovy_deg, double aspect, double near, double far) {
    // gluPerspective: f = cot(fovy/2).
    const double f = 1.0 / std::tan(fovy_deg * std::numbers::pi / 360.0);
    glm::dmat4 m(0.0);
    m[0][0] = f / aspect;
    m[1][1] = f;
    m[2][2] = (far + near) / (near - far);
    m[2][3] = -1.0;
    m[3][2] = 2.0 * far * near / (near - far);
    return m;
}

glm::dmat4 frustum_matrix(double l, double r, double b, double t, double n, double f) {
    glm::dmat4 m(0.0);
    m[0][0] = 2.0 * n / (r - l);
    m[1][1] = 2.0 * n / (t - b);
    m[2][0] = (r + l) / (r - l);
    m[2][1] = (t + b) / (t - b);
    m[2][2] = -(f + n) / (f - n);
    m[2][3] = -1.0;
    m[3][2] = -2.0 * f * n / (f - n);
    return m;
}

glm::dmat4 ortho_matrix(double l, double r, double b, double t, double n, double f) {
    glm::dmat4 m(1.0);
    m[0][0] = 2.0 / (r - l);
    m[1][1] = 2.0 / (t - b);
    m[2][2] = -2.0 / (f - n);
    m[3][0] = -(r + l) / (r - l);
    m[3][1] = -(t + b) / (t - b);
    m[3][2] = -(f + n) / (f - n);
    return m;
}

glm::dmat4 look_at_matrix(const glm::dvec3& eye, const glm::dvec3& center, const glm::dvec3& up) {
    // gluLookAt: rows s, u, -f, then a translation by -eye.
    const glm::dvec3 f = glm::normalize(center - eye);
    const glm::dvec3 s = glm::normalize(glm::cross(f, up));
    const glm::dvec3 u = glm::cross(s, f);
    glm::dmat4 m(1.0);
    for (int c = 0; c < 3; ++c) {
        m[c][0] = s[c];
        m[c][1] = u[c];
        m[c][2] = -f[c];
    }
    m[3][0] = -glm::dot(s, eye);
    m[3][1] = -glm::dot(u, eye);
    m[3][2] = glm::dot(f, eye);
    return m;
}

namespace {

// The six planes shared by frustum and ortho; frustum also needs
// 0 < near < far.
glm::dmat4 parse_box(const Value& v, bool is_frustum) {
    const ObjectReader o(v, {"left", "right", "bottom", "top", "near", "far"});
    const double l = as_number(o.require("left")), r = as_number(o.require("right"));
    const double b = as_number(o.require("bottom")), t = as_number(o.require("top"));
    const double n = as_number(o.require("near")), f = as_number(o.require("far"));
    if (l == r) fail(o.require("right").path, "must differ from left");
    if (b == t) fail(o.require("top").path, "must differ from bottom");
    if (is_frustum) {
        if (!(n > 0)) fail(o.require("near").path, "must be > 0");
        if (!(f > n)) fail(o.require("far").path, "must be > near");
        return frustum_matrix(l, r, b, t, n, f);
    }
    if (n == f) fail(o.require("far").path, "must differ from near");
    return ortho_matrix(l, r, b, t, n, f);
}

glm::dmat4 parse_perspective(const Value& v, int width, int height) {
    const ObjectReader o(v, {"fovy", "near", "far", "aspect"});
    const Value fovy_v = o.require("fovy");
    const double fovy = as_number(fovy_v);
    if (!(fovy > 0 && fovy < 180)) fail(fovy_v.path, "must be in (0, 180) degrees");
    const double n = as_number(o.require("near")), f = as_number(o.require("far"));
    if (!(n > 0)) fail(o.require("near").path, "must be > 0");
    if (!(f > n)) fail(o.require("far").path, "must be > near");
    const std::optional<Value> aspect_v = o.find("aspect");
    const double aspect = aspect_v ? as_positive_number(*aspect_v) : double(width) / double(height);
    return perspective_matrix(fovy, aspect, n, f);
}

glm::dmat4 parse_look_at(const Value& v) {
    const ObjectReader o(v, {"eye", "center", "up"});
    const glm::dvec3 eye = as_dvec3(o.require("eye"));
    const glm::dvec3 center = as_dvec3(o.require("center"));
    const glm::dvec3 up = as_dvec3(o.require("up"));
    if (eye == center) fail(o.require("center").path, "must differ from eye");
    // Parallel (or zero) up: the cross product vanishes, up to rounding of
    // the inputs (a relative tolerance, so scale does not matter).
    const glm::dvec3 f = center - eye;
    const double cross = glm::length(glm::cross(f, up));
    if (!(cross > 1e-12 * glm::length(f) * glm::length(up)))
        fail(o.require("up").path, "must not be zero or parallel to center - eye");
    return look_at_matrix(eye, center, up);
}

glm::dmat4 parse_explicit_matrix(const Value& v) {
    // as_matrix rejects non-finite entries (JSON itself cannot hold them, but
    // an overflowing literal would otherwise become infinity).
    return as_matrix(v);
}

}  // namespace

Camera parse_camera(const Value& camera, int width, int height) {
    const ObjectReader o(camera, {"projection", "view", "perspective", "frustum", "ortho", "look_at"});
    // One projection description and at most one view description; the
    // second one given (in document order) is the error.
    std::string projection_key, view_key;
    for (const auto& [key, value] : camera->items()) {
        const bool is_projection = key != "view" && key != "look_at";
        std::string& slot = is_projection ? projection_key : view_key;
        if (!slot.empty())
            fail(member_path(camera.path, key), std::string("only one ") + (is_projection ? "projection" : "view") +
                                                     " may be given (the camera already has \"" + slot + "\")");
        slot = key;
    }
    if (projection_key.empty())
        fail(camera.path, "needs a projection: one of \"projection\", \"perspective\", \"frustum\" or \"ortho\"");

    glm::dmat4 projection(1.0), view(1.0);
    const Value p = o.require(projection_key);
    if (projection_key == "projection") projection = parse_explicit_matrix(p);
    else if (projection_key == "perspective") projection = parse_perspective(p, width, height);
    else projection = parse_box(p, projection_key == "frustum");
    if (!view_key.empty()) {
        const Value v = o.require(view_key);
        view = view_key == "view" ? parse_explicit_matrix(v) : parse_look_at(v);
    }
    return Camera{glm::mat4(projection), glm::mat4(view)};
}

}  // namespace tessera::scene::detail
