// Per-draw constants of the vertex stage (pipeline.md section 1 and 2).
#include "vertex/vertex_uniforms.h"

#include <glm/glm.hpp>

#include <cfloat>
#include <cmath>

namespace tessera::detail {
namespace {

bool all_finite(const glm::dmat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

// Inverse transpose of a 3x3 matrix with columns a, b, c: the columns
// (b x c, c x a, a x b) / det. Without the division it is the cofactor
// matrix, which stays finite (and keeps the normals' directions) when the
// matrix is singular.
glm::dmat3 inverse_transpose_or_cofactor(const glm::dmat3& m) {
    const glm::dvec3 a = m[0], b = m[1], c = m[2];
    glm::dmat3 cof(glm::cross(b, c), glm::cross(c, a), glm::cross(a, b));
    const double det = glm::dot(a, glm::cross(b, c));
    if (std::isnormal(det)) {
        const glm::dmat3 it = cof * (1.0 / det);
        bool finite = true;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) finite = finite && std::isfinite(it[i][j]);
        if (finite) return it;
    }
    return cof;
}

glm::vec3 normalize_or_zero(const glm::dvec3& v) {
    const double len = glm::length(v);
    return len > 0.0 && std::isfinite(len) ? glm::vec3(v / len) : glm::vec3(0.0f);
}

// Products of colors can overflow for overbright inputs: keep them finite so
// that the lighting never computes 0 * inf.
glm::vec4 finite_product(const glm::vec4& a, const glm::vec4& b) {
    const glm::dvec4 p = glm::dvec4(a) * glm::dvec4(b);
    return glm::vec4(glm::clamp(p, glm::dvec4(-FLT_MAX), glm::dvec4(FLT_MAX)));
}

bool nonzero_rgb(const glm::vec4& c) { return c.r != 0.0f || c.g != 0.0f || c.b != 0.0f; }

// cos(cutoff) with the endpoints exact, so that cutoff 90 keeps exactly the
// half space -l.s >= 0 and cutoff 0 exactly the axis.
float cos_degrees(float degrees) {
    if (degrees == 90.0f) return 0.0f;
    if (degrees == 0.0f) return 1.0f;
    return float(std::cos(double(degrees) * (3.14159265358979323846 / 180.0)));
}

}  // namespace

VertexUniforms make_vertex_uniforms(const DrawState& s) {
    VertexUniforms u{};
    // V * M in double, rounded to float once; everything else derives from
    // that float modelview, so a caller that passes V * M premultiplied the
    // same way (the GL ES facade, with view = identity) gets identical bits.
    u.modelview = glm::mat4(glm::dmat4(s.view) * glm::dmat4(s.model));
    const glm::dmat4 vm(u.modelview);
    u.mvp = glm::mat4(glm::dmat4(s.projection) * vm);

    const glm::dmat3 vm3(vm);
    const glm::dmat3 normal_matrix = inverse_transpose_or_cofactor(vm3);
    u.normal_matrix = glm::mat3(normal_matrix);
    u.normalize = s.normalize;
    if (s.normalize == NormalizeMode::Rescale) {
        // Third row of inverse(vm3) = third column of its inverse transpose.
        const double len = glm::length(normal_matrix[2]);
        u.rescale = len > 0.0 && std::isfinite(1.0 / len) ? float(1.0 / len) : 1.0f;
    }

    u.lighting = s.lighting;
    u.color_material = s.lighting && s.color_material;
    u.two_sided = s.lighting && s.light_model.two_sided;
    u.local_viewer = s.lighting && s.light_model.local_viewer;
    u.phong = s.lighting && s.shade_model == ShadeModel::Phong;
    u.current_color = s.color;
    u.front = s.front_material;
    u.back = s.light_model.two_sided ? s.back_material : s.front_material;
    u.global_ambient = s.light_model.ambient;
    const glm::vec4 e_front = u.front.emission, e_back = u.back.emission;
    u.front_scene_color = glm::clamp(e_front + finite_product(u.front.ambient, u.global_ambient), -FLT_MAX, FLT_MAX);
    u.back_scene_color = glm::clamp(e_back + finite_product(u.back.ambient, u.global_ambient), -FLT_MAX, FLT_MAX);

    unsigned features = 0;
    if (s.lighting) features |= kFeatureLighting;
    if (u.color_material) features |= kFeatureColorMaterial;
    if (u.two_sided) features |= kFeatureTwoSided;
    if (u.local_viewer) features |= kFeatureLocalViewer;

    u.light_count = s.lighting ? s.light_count : 0;
    for (int i = 0; i < u.light_count; ++i) {
        const Light& in = s.lights[std::size_t(i)];
        LightUniforms& l = u.lights[i];
        l.position = in.position;
        l.directional = in.position.w == 0.0f;
        l.point = l.directional ? glm::vec3(0.0f) : glm::vec3(glm::dvec3(in.position) / double(in.position.w));
        l.direction = normalize_or_zero(glm::dvec3(in.position));
        l.half_vector = normalize_or_zero(glm::dvec3(l.direction) + glm::dvec3(0.0, 0.0, 1.0));
        l.spot_direction = normalize_or_zero(glm::dvec3(in.spot_direction));
        // A directional light is never a spot light: OpenGL implementations
        // (Mesa's fixed-function program among them) apply the cone only to
        // positional lights; pipeline.md is silent, tests pin this choice.
        l.spot = in.spot_cutoff != 180.0f && !l.directional;
        l.spot_cos_cutoff = l.spot ? cos_degrees(in.spot_cutoff) : -1.0f;
        l.spot_exponent = in.spot_exponent;
        l.attenuation = in.attenuation;
        l.attenuated = !l.directional && in.attenuation != glm::vec3(1.0f, 0.0f, 0.0f);
        l.ambient = in.ambient;
        l.diffuse = in.diffuse;
        l.specular = in.specular;
        l.front_ambient = finite_product(u.front.ambient, in.ambient);
        l.front_diffuse = finite_product(u.front.diffuse, in.diffuse);
        l.front_specular = finite_product(u.front.specular, in.specular);
        l.back_ambient = finite_product(u.back.ambient, in.ambient);
        l.back_diffuse = finite_product(u.back.diffuse, in.diffuse);
        l.back_specular = finite_product(u.back.specular, in.specular);
        l.has_specular = nonzero_rgb(l.front_specular) || (u.two_sided && nonzero_rgb(l.back_specular));
        if (l.has_specular) features |= kFeatureSpecular;
        if (!l.directional) features |= kFeaturePointLights;
        if (l.spot) features |= kFeatureSpot;
    }

    // A plane p (row vector) keeps p . v_obj >= 0; in eye space that is
    // p * inverse(VM) . v_eye, i.e. transpose(inverse(VM)) * p. A singular VM
    // flattens the draw to zero area; its planes then keep everything.
    u.clip_plane_count = s.clip_plane_count;
    if (s.clip_plane_count > 0) features |= kFeatureClipPlanes;
    const glm::dmat4 inv = glm::inverse(vm);
    const bool invertible = all_finite(inv);
    for (int i = 0; i < s.clip_plane_count; ++i) {
        const glm::dvec4 p(s.clip_planes[std::size_t(i)]);
        u.eye_clip_planes[i] = invertible ? glm::vec4(glm::transpose(inv) * p) : glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    }
    // Phong: the vertex stage only passes normals and eye positions on; the
    // raster lights with all the uniforms above (raster/pixel_phong.h).
    if (u.phong) features = kFeatureLighting | kFeaturePhong | (features & kFeatureClipPlanes);
    u.features = features;
    return u;
}

}  // namespace tessera::detail
