// An independent double-precision evaluation of pipeline.md sections 1 and
// 2 for one vertex, written straight from the spec (it shares no code with
// engine/src/vertex), to check the kernels against.
#pragma once

#include <tessera/state.h>

#include <glm/glm.hpp>

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace tessera::test {

struct ReferenceVertex {
    glm::dvec4 clip{};
    glm::dvec4 front{}, back{};
    double clip_dist[kMaxClipPlanes] = {};
    // Within `margin` of a discontinuity of the equation (n.l = 0 with a
    // highlight, a spot cone's edge): float and double may take different
    // sides, so value comparisons skip such vertices.
    bool near_discontinuity = false;
};

inline glm::dvec3 ref_normalize(const glm::dvec3& v) {
    const double len = glm::length(v);
    return len * len >= double(FLT_MIN) ? v / len : glm::dvec3(0.0);
}

inline double ref_pow(double x, double y) { return y == 0.0 ? 1.0 : std::pow(x, y); }  // 0^0 = 1

inline ReferenceVertex reference_vertex(const DrawState& s, const glm::vec4& position, const glm::vec3* normal,
                                        const glm::vec4* color, double margin = 1e-4) {
    ReferenceVertex r;
    const glm::dmat4 vm = glm::dmat4(s.view) * glm::dmat4(s.model);
    const glm::dvec4 eye = vm * glm::dvec4(position);
    r.clip = glm::dmat4(s.projection) * eye;
    const glm::dmat4 inv_vm = glm::inverse(vm);
    for (int i = 0; i < s.clip_plane_count; ++i) {
        const glm::dvec4 p_eye = glm::dvec4(s.clip_planes[std::size_t(i)]) * inv_vm;  // row vector times inverse
        r.clip_dist[i] = glm::dot(p_eye, eye);
    }

    const glm::dvec4 c = color ? glm::dvec4(*color) : glm::dvec4(s.color);
    auto clamp01 = [](glm::dvec4 v) { return glm::clamp(v, glm::dvec4(0.0), glm::dvec4(1.0)); };
    if (!s.lighting) {
        r.front = clamp01(c);
        return r;
    }

    const glm::dmat3 inv3 = glm::inverse(glm::dmat3(vm));
    glm::dvec3 n = glm::transpose(inv3) * glm::dvec3(normal ? *normal : glm::vec3(0, 0, 1));
    if (s.normalize == NormalizeMode::Rescale)
        n *= 1.0 / std::sqrt(inv3[0][2] * inv3[0][2] + inv3[1][2] * inv3[1][2] + inv3[2][2] * inv3[2][2]);
    else if (s.normalize == NormalizeMode::Normalize)
        n = ref_normalize(n);
    const glm::dvec3 P = glm::dvec3(eye) / eye.w;
    const glm::dvec3 view = s.light_model.local_viewer ? ref_normalize(-P) : glm::dvec3(0, 0, 1);

    auto light_side = [&](const Material& m, const glm::dvec3& nn) {
        const glm::dvec3 a = s.color_material ? glm::dvec3(c) : glm::dvec3(m.ambient);
        const glm::dvec3 d = s.color_material ? glm::dvec3(c) : glm::dvec3(m.diffuse);
        glm::dvec3 I = glm::dvec3(m.emission) + a * glm::dvec3(s.light_model.ambient);
        for (int i = 0; i < s.light_count; ++i) {
            const Light& L = s.lights[std::size_t(i)];
            glm::dvec3 l;
            double att = 1.0, spot = 1.0;
            if (L.position.w == 0.0f) {
                l = ref_normalize(glm::dvec3(L.position));
            } else {
                const glm::dvec3 to_light = glm::dvec3(L.position) / double(L.position.w) - P;
                const double dist = glm::length(to_light);
                l = ref_normalize(to_light);
                const double denom = L.attenuation.x + L.attenuation.y * dist + L.attenuation.z * dist * dist;
                att = 1.0 / std::max(denom, double(FLT_MIN));
            }
            // The spot cone applies to positional lights only (as in Mesa).
            if (L.spot_cutoff != 180.0f && L.position.w != 0.0f) {
                const double cos_angle = glm::dot(-l, ref_normalize(glm::dvec3(L.spot_direction)));
                const double cos_cutoff = std::cos(double(L.spot_cutoff) * M_PI / 180.0);
                spot = cos_angle >= cos_cutoff ? ref_pow(std::max(cos_angle, 0.0), L.spot_exponent) : 0.0;
                if (std::fabs(cos_angle - cos_cutoff) < margin) r.near_discontinuity = true;
            }
            const glm::dvec3 h = ref_normalize(l + view);
            const double n_dot_l = glm::dot(nn, l);
            const double f = n_dot_l > 0.0 ? 1.0 : 0.0;
            if (std::fabs(n_dot_l) < margin && glm::length(glm::dvec3(m.specular) * glm::dvec3(L.specular)) > 0.0)
                r.near_discontinuity = true;
            const glm::dvec3 term = a * glm::dvec3(L.ambient) + d * glm::dvec3(L.diffuse) * std::max(n_dot_l, 0.0) +
                                    f * glm::dvec3(m.specular) * glm::dvec3(L.specular) *
                                        ref_pow(std::max(glm::dot(nn, h), 0.0), m.shininess);
            I += att * spot * term;
        }
        const double alpha = s.color_material ? c.w : m.diffuse.w;
        return clamp01(glm::dvec4(I, alpha));
    };
    r.front = light_side(s.front_material, n);
    if (s.light_model.two_sided) r.back = light_side(s.back_material, -n);
    return r;
}

}  // namespace tessera::test
