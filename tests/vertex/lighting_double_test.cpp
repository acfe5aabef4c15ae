// lighting.h instantiated with vdouble1 (a precise reference pipeline running
// the same template in double) against the independent reference: only the
// float uniforms (matrices, products) separate them. The modelview is rounded
// to float once and the normal matrix derived from it (so that callers who
// premultiply V * M get identical bits): a relative 6e-8 on the normal,
// raised to shininess up to 128, bounds the difference by about 1e-5.
#include "vertex/lighting.h"

#include "vertex_test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace tessera::test {
namespace {

using simd::vdouble1;

TEST(LightingInDouble, TheTemplateMatchesTheReference) {
    double worst = 0.0;
    for (unsigned seed = 2000; seed < 2200; ++seed) {
        Random r(seed);
        DrawState s = random_state(r);
        s.lighting = true;
        const Mesh m = random_mesh(r, 8, true, true);
        const VertexUniforms u = detail::make_vertex_uniforms(s);
        for (std::size_t i = 0; i < m.positions.size(); ++i) {
            const ReferenceVertex ref = reference_vertex(s, m.positions[i], &m.normals[i], &m.colors[i]);
            if (ref.near_discontinuity) continue;
            const glm::dvec4 eye = glm::dmat4(u.modelview) * glm::dvec4(m.positions[i]);
            const detail::Vec3<vdouble1> P{eye.x / eye.w, eye.y / eye.w, eye.z / eye.w};
            const glm::vec3& n = m.normals[i];
            const detail::Vec3<vdouble1> n_eye = detail::eye_normal<detail::kFeaturesGeneric>(
                u, detail::Vec3<vdouble1>{n.x, n.y, n.z});
            const glm::vec4& c = m.colors[i];
            detail::Vec4<vdouble1> front, back;
            detail::light_vertices<detail::kFeaturesGeneric>(u, P, n_eye, detail::Vec4<vdouble1>{c.x, c.y, c.z, c.w},
                                                             front, back);
            const double got[4] = {front.x.v, front.y.v, front.z.v, front.w.v};
            for (int q = 0; q < 4; ++q) {
                worst = std::max(worst, std::fabs(got[q] - ref.front[q]));
                ASSERT_NEAR(got[q], ref.front[q], 1e-5) << "seed " << seed << " vertex " << i << " channel " << q;
            }
            if (s.light_model.two_sided) {
                const double got_back[4] = {back.x.v, back.y.v, back.z.v, back.w.v};
                for (int q = 0; q < 4; ++q) ASSERT_NEAR(got_back[q], ref.back[q], 1e-5) << "seed " << seed;
            }
        }
    }
    std::printf("lighting.h in double vs reference: max color error %.2e (float uniforms)\n", worst);
}

}  // namespace
}  // namespace tessera::test
