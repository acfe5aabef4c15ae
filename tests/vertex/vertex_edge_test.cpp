// Edge cases of pipeline.md sections 1 and 2, for every kernel copy: each
// term and light kind in isolation, the values that are easy to get wrong
// (zero and denormal normals, 0^0, huge shininess, a light on the vertex),
// variants against the generic kernel, and non-finite input.
#include "vertex_test_support.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstring>

namespace tessera::test {
namespace {

constexpr double kTol = 2e-5;  // as vertex_kernel_test's color tolerance

// 19 copies of one vertex (a full AVX-512 batch plus a ragged tail; two full
// AVX2 batches): every copy must give the same result; returns vertex 0.
struct Shaded {
    glm::vec4 clip, front, back;
    float dist[kMaxClipPlanes];
};
Shaded shade_one(const KernelCopy& k, const DrawState& s, glm::vec4 p, const glm::vec3* n, const glm::vec4* c) {
    constexpr int kCopies = 19;
    Mesh m;
    for (int i = 0; i < kCopies; ++i) {
        m.positions.push_back(p);
        if (n) m.normals.push_back(*n);
        if (c) m.colors.push_back(*c);
    }
    const OutputBuffers b = shade(k, s, m);
    EXPECT_TRUE(b.guard_intact());
    Shaded r{};
    for (int i = 0; i < kCopies; ++i)
        for (std::size_t a = 0; a < b.arrays.size(); ++a)
            EXPECT_EQ(std::memcmp(&b.arrays[a][i], &b.arrays[a][0], 4), 0) << "copy " << i << " array " << a;
    for (int q = 0; q < 4; ++q) {
        r.clip[q] = b.out.clip[q][0];
        r.front[q] = b.out.front[q][0];
        r.back[q] = b.out.back[q] ? b.out.back[q][0] : NAN;
    }
    for (int j = 0; j < s.clip_plane_count; ++j) r.dist[j] = b.out.clip_dist[j][0];
    return r;
}

void expect_color(const glm::vec4& got, const glm::dvec4& want, const char* what, double tol = kTol) {
    for (int q = 0; q < 4; ++q) {
        EXPECT_TRUE(std::isfinite(got[q])) << what << " channel " << q;
        EXPECT_NEAR(got[q], want[q], tol) << what << " channel " << q;
    }
}

// One white directional light from +z, no global ambient.
DrawState lit_state() {
    DrawState s;
    s.light_model.ambient = {0, 0, 0, 1};
    s.light_count = 1;
    s.lights[0].position = {0, 0, 1, 0};
    s.lights[0].ambient = {0.1f, 0.2f, 0.3f, 1};
    s.front_material.specular = {0.5f, 0.5f, 0.5f, 1};
    s.front_material.emission = {0.05f, 0.0f, 0.1f, 1};
    return s;
}

class VertexEdges : public testing::TestWithParam<KernelCopy> {};

TEST_P(VertexEdges, ZeroAndDenormalNormalsKeepOnlyAmbientAndEmission) {
    const KernelCopy& k = GetParam();
    TESSERA_SKIP_UNLESS_CPU_RUNS(k);
    DrawState s = lit_state();
    s.light_model.ambient = {0.2f, 0.2f, 0.2f, 1};
    s.front_material.shininess = 0.0f;  // a leaked 0^0 would add the whole specular
    const Material& m = s.front_material;
    const glm::dvec4 want(m.emission.r + m.ambient.r * 0.2 + m.ambient.r * 0.1, m.emission.g + m.ambient.g * 0.2 + m.ambient.g * 0.2,
                          m.emission.b + m.ambient.b * 0.2 + m.ambient.b * 0.3, m.diffuse.a);
    // Perpendicular to l (n.l = 0): no diffuse, no highlight, in every mode.
    const glm::vec3 normals[] = {glm::vec3(0), glm::vec3(1e-40f, -1e-41f, 0), glm::vec3(1e-20f, 0, 0)};
    for (NormalizeMode mode : {NormalizeMode::None, NormalizeMode::Rescale, NormalizeMode::Normalize}) {
        s.normalize = mode;
        for (const glm::vec3& n : normals) {
            const Shaded r = shade_one(k, s, {0, 0, 0, 1}, &n, nullptr);
            expect_color(r.front, want, "zero/denormal normal");
        }
    }
    // Toward the light but too short to normalize: normalizing gives zero
    // (no NaN); unnormalized, n.l > 0 and shininess 0 give the full highlight.
    const glm::vec3 tiny(1e-45f, 0, 1e-45f);
    s.normalize = NormalizeMode::Normalize;
    expect_color(shade_one(k, s, {0, 0, 0, 1}, &tiny, nullptr).front, want, "denormal normal, normalized");
    s.normalize = NormalizeMode::None;
    const glm::dvec4 highlight = want + glm::dvec4(glm::dvec3(s.front_material.specular), 0.0);
    expect_color(shade_one(k, s, {0, 0, 0, 1}, &tiny, nullptr).front, highlight, "denormal normal, unnormalized");
}

TEST_P(VertexEdges, DirectionalDiffuseAndSpecularTerms) {
    const KernelCopy& k = GetParam();
    TESSERA_SKIP_UNLESS_CPU_RUNS(k);
    DrawState s = lit_state();
    const glm::vec3 tilted = glm::normalize(glm::vec3(0.3f, 0.2f, 0.9f));
    for (float shininess : {0.0f, 1.0f, 10.0f, 128.0f}) {
        s.front_material.shininess = shininess;
        for (glm::vec3 n : {glm::vec3(0, 0, 1), tilted, glm::vec3(0, 0, -1)}) {
            const Shaded r = shade_one(k, s, {0.5f, -0.5f, 0, 1}, &n, nullptr);
            expect_color(r.front, reference_vertex(s, {0.5f, -0.5f, 0, 1}, &n, nullptr).front, "directional");
        }
    }
    // Head-on: n.h = 1, so the highlight is s*I_s whatever the shininess.
    s.front_material.shininess = 1e4f;
    const glm::vec3 up(0, 0, 1);
    const Shaded r = shade_one(k, s, {0, 0, 0, 1}, &up, nullptr);
    const Material& m = s.front_material;
    expect_color(r.front, glm::clamp(glm::dvec4(glm::dvec3(m.emission + m.ambient * s.lights[0].ambient + m.diffuse + m.specular), m.diffuse.a), 0.0, 1.0), "head-on, shininess 1e4");
}

TEST_P(VertexEdges, ShininessZeroGivesTheFullHighlightEvenWhereNDotHIsZero) {
    const KernelCopy& k = GetParam();
    TESSERA_SKIP_UNLESS_CPU_RUNS(k);
    DrawState s = lit_state();
    s.lights[0].position = {1, 0, 0, 0};
    s.lights[0].ambient = {0, 0, 0, 1};
    s.front_material.diffuse = {0, 0, 0, 1};
    s.front_material.emission = {0, 0, 0, 1};
    s.front_material.ambient = {0, 0, 0, 1};
    s.front_material.shininess = 0.0f;
    const glm::vec3 n = glm::normalize(glm::vec3(0.6f, 0, -0.8f));  // n.l > 0, n.h < 0: max(n.h, 0)^0 = 0^0 = 1
    const Shaded r = shade_one(k, s, {0, 0, 0, 1}, &n, nullptr);
    expect_color(r.front, glm::dvec4(0.5, 0.5, 0.5, 1.0), "0^0");
    const glm::vec3 away(-1, 0, 0);  // n.l < 0: f = 0, no highlight
    expect_color(shade_one(k, s, {0, 0, 0, 1}, &away, nullptr).front, glm::dvec4(0, 0, 0, 1), "unlit side");
}

// Specular factors below 2^-64 are exactly 0 (lighting_pow: no subnormal
// arithmetic); just above, the highlight is there.
TEST_P(VertexEdges, InvisibleHighlightsAreExactlyZero) {
    const KernelCopy& k = GetParam();
    TESSERA_SKIP_UNLESS_CPU_RUNS(k);
    DrawState s = lit_state();
    s.lights[0].ambient = {0, 0, 0, 1};
    s.lights[0].specular = {1, 1, 1, 1};
    s.front_material = Material{};
    s.front_material.ambient = s.front_material.diffuse = s.front_material.emission = {0, 0, 0, 1};
    s.front_material.specular = {1, 1, 1, 1};
    s.front_material.shininess = 128.0f;
    auto highlight = [&](float n_dot_h) {
        // Light from +z, viewer at +z: h = (0,0,1); n at the angle whose cosine is n_dot_h.
        const glm::vec3 n(std::sqrt(1.0f - n_dot_h * n_dot_h), 0.0f, n_dot_h);
        return shade_one(k, s, {0, 0, 0, 1}, &n, nullptr).front;
    };
    const glm::vec4 invisible = highlight(0.6f);  // 0.6^128 = 4e-29 < 2^-64
    for (int q = 0; q < 3; ++q) EXPECT_EQ(invisible[q], 0.0f) << "channel " << q;
    const glm::vec4 faint = highlight(0.8f);  // 0.8^128 = 4e-13
    for (int q = 0; q < 3; ++q) EXPECT_NEAR(faint[q], std::pow(0.8, 128.0), 1e-14) << "channel " << q;
}

TEST_P(VertexEdges, HugeShininessStaysFiniteAndClose) {
    const KernelCopy& k = GetParam();
    TESSERA_SKIP_UNLESS_CPU_RUNS(k);
    DrawState s = lit_state();
    s.front_material.shininess = 1e4f;
    s.normalize = NormalizeMode::None;
    Random rnd(5);
    for (int i = 0; i < 200; ++i) {
        // Near the highlight (n.h within 1e-3 of 1) and, unnormalized, beyond 1 (pow overflows).
        glm::vec3 n = glm::normalize(glm::vec3(rnd.uniform(-0.03f, 0.03f), rnd.uniform(-0.03f, 0.03f), 1.0f));
        if (i % 4 == 0) n *= 3.0f;
        const Shaded r = shade_one(k, s, {0, 0, 0, 1}, &n, nullptr);
        // pow(x, 1e4) turns the float rounding of n.h (a few 1e-8) into ~1e-3.
        expect_color(r.front, reference_vertex(s, {0, 0, 0, 1}, &n, nullptr).front, "shininess 1e4", 2e-3);
    }
}

TEST_P(VertexEdges, PointLightsAttenuateAndStayFiniteOnTheVertex) {
    const KernelCopy& k = GetParam();
    TESSERA_SKIP_UNLESS_CPU_RUNS(k);
    DrawState s = lit_state();
    s.lights[0].position = {1, 2, 3, 1};
    s.lights[0].attenuation = {0.5f, 0.3f, 0.1f};
    const glm::vec3 n = glm::normalize(glm::vec3(0.2f, 0.5f, 1.0f));
    for (glm::vec4 p : {glm::vec4(0, 0, 0, 1), glm::vec4(-1, 0.5f, -2, 1), glm::vec4(2, 4, 6, 2)})
        expect_color(shade_one(k, s, p, &n, nullptr).front, reference_vertex(s, p, &n, nullptr).front, "point light");

    // The light exactly on the vertex with k_c = 0: d = 0, the denominator
    // clamps to FLT_MIN, attenuation 1/FLT_MIN: finite, ambient saturates.
    s.lights[0].attenuation = {0.0f, 1.0f, 0.0f};
    s.lights[0].ambient = {0.5f, 0.0f, 0.25f, 1};
    const Shaded r = shade_one(k, s, {1, 2, 3, 1}, &n, nullptr);
    expect_color(r.front, glm::dvec4(1.0, s.front_material.emission.g, 1.0, 1.0), "light on the vertex");
}

TEST_P(VertexEdges, SpotCutoffsAndExponent) {
    const KernelCopy& k = GetParam();
    TESSERA_SKIP_UNLESS_CPU_RUNS(k);
    DrawState s = lit_state();
    s.lights[0].position = {0, 0, 5, 1};
    s.lights[0].spot_direction = {0, 0, -1};
    s.lights[0].ambient = {0, 0, 0, 1};
    s.front_material.emission = {0, 0, 0, 1};
    const glm::vec3 n(0, 0, 1);
    const glm::dvec4 dark(0, 0, 0, 1);
    // Cutoff 0: only the axis is lit.
    s.lights[0].spot_cutoff = 0.0f;
    EXPECT_GT(shade_one(k, s, {0, 0, 0, 1}, &n, nullptr).front.r, 0.5f);
    expect_color(shade_one(k, s, {0.1f, 0, 0, 1}, &n, nullptr).front, dark, "outside a 0 degree cone");
    // Cutoff 90: the half space in front of the light.
    s.lights[0].spot_cutoff = 90.0f;
    EXPECT_GT(shade_one(k, s, {3, 0, 0, 1}, &n, nullptr).front.r, 0.0f);
    expect_color(shade_one(k, s, {0, 0, 6, 1}, &n, nullptr).front, dark, "behind a 90 degree spot");
    // A 30 degree cone with exponent 128 (and 0).
    s.lights[0].spot_cutoff = 30.0f;
    for (float e : {0.0f, 1.0f, 128.0f}) {
        s.lights[0].spot_exponent = e;
        for (float x : {0.0f, 0.3f, 1.0f, 2.5f, 3.0f}) {
            const glm::vec4 p(x, 0, 0, 1);
            expect_color(shade_one(k, s, p, &n, nullptr).front, reference_vertex(s, p, &n, nullptr).front, "spot");
        }
    }
    // A directional light ignores the spot cone (pipeline.md is silent; OpenGL
    // implementations, Mesa's llvmpipe included, apply it to positional lights
    // only): a narrow cone pointing away changes nothing.
    s.lights[0].position = {0, 0, 1, 0};
    s.lights[0].spot_direction = {0, 1, 0};
    s.lights[0].spot_cutoff = 5.0f;
    s.lights[0].spot_exponent = 4.0f;
    const glm::vec4 with_cone = shade_one(k, s, {0, 0, 0, 1}, &n, nullptr).front;
    s.lights[0].spot_cutoff = 180.0f;
    const glm::vec4 without_cone = shade_one(k, s, {0, 0, 0, 1}, &n, nullptr).front;
    EXPECT_GT(with_cone.r, 0.5f);
    EXPECT_EQ(with_cone, without_cone) << "directional light with a spot cone";
}

TEST_P(VertexEdges, LocalViewerMovesTheHighlight) {
    const KernelCopy& k = GetParam();
    TESSERA_SKIP_UNLESS_CPU_RUNS(k);
    DrawState s = lit_state();
    s.front_material.shininess = 20.0f;
    s.front_material.diffuse = {0.2f, 0.2f, 0.2f, 1};  // keep the sum below 1: no clamping
    s.view = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -3));
    const glm::vec3 n(0, 0, 1);
    const glm::vec4 p(1.5f, 0, 0, 1);
    const Shaded infinite = shade_one(k, s, p, &n, nullptr);
    s.light_model.local_viewer = true;
    const Shaded local = shade_one(k, s, p, &n, nullptr);
    expect_color(local.front, reference_vertex(s, p, &n, nullptr).front, "local viewer");
    EXPECT_GT(std::fabs(local.front.r - infinite.front.r), 0.05f);
}

TEST_P(VertexEdges, TwoSidedLightingUsesTheBackMaterialAndTheNegatedNormal) {
    const KernelCopy& k = GetParam();
    TESSERA_SKIP_UNLESS_CPU_RUNS(k);
    DrawState s = lit_state();
    s.light_model.two_sided = true;
    s.back_material.diffuse = {0.1f, 0.9f, 0.3f, 0.5f};
    s.back_material.specular = {0.2f, 0.0f, 0.7f, 1};
    s.back_material.shininess = 7.0f;
    s.back_material.emission = {0.0f, 0.0f, 0.0f, 1};
    const glm::vec3 away = glm::normalize(glm::vec3(0.1f, 0.2f, -1.0f));  // faces away from the light
    const ReferenceVertex ref = reference_vertex(s, {0, 0, 0, 1}, &away, nullptr);
    const Shaded r = shade_one(k, s, {0, 0, 0, 1}, &away, nullptr);
    expect_color(r.front, ref.front, "two-sided front");
    expect_color(r.back, ref.back, "two-sided back");
    EXPECT_GT(r.back.g, 0.8f);                // the back material's diffuse, lit through -n
    EXPECT_FLOAT_EQ(r.back.a, 0.5f);          // its alpha
    EXPECT_LT(r.front.g, 0.25f);              // the front sees only ambient and emission
}

TEST_P(VertexEdges, ColorMaterialReplacesAmbientAndDiffuseOfBothSides) {
    const KernelCopy& k = GetParam();
    TESSERA_SKIP_UNLESS_CPU_RUNS(k);
    DrawState s = lit_state();
    s.color_material = true;
    s.light_model.two_sided = true;
    s.light_model.ambient = {0.2f, 0.2f, 0.2f, 1};
    s.lights[0].diffuse = {0.3f, 0.3f, 0.3f, 1};
    const glm::vec3 n = glm::normalize(glm::vec3(0.3f, 0, 1));
    for (glm::vec4 c : {glm::vec4(0.9f, 0.1f, 0.4f, 0.6f), glm::vec4(2.0f, 2.0f, 2.0f, 1.0f)}) {  // 2: unclamped (GL 1.x)
        const ReferenceVertex ref = reference_vertex(s, {0, 0, 0, 1}, &n, &c);
        const Shaded r = shade_one(k, s, {0, 0, 0, 1}, &n, &c);
        expect_color(r.front, ref.front, "color material front");
        expect_color(r.back, ref.back, "color material back");
        EXPECT_FLOAT_EQ(r.front.a, std::min(c.a, 1.0f));
    }
    // Without vertex colors the current color is used.
    s.color = {0.5f, 0.25f, 1.0f, 0.75f};
    expect_color(shade_one(k, s, {0, 0, 0, 1}, &n, nullptr).front, reference_vertex(s, {0, 0, 0, 1}, &n, nullptr).front,
                 "color material, current color");
}

TEST_P(VertexEdges, OverbrightResultsAreClamped) {
    const KernelCopy& k = GetParam();
    TESSERA_SKIP_UNLESS_CPU_RUNS(k);
    DrawState s = lit_state();
    s.lights[0].diffuse = {10, 10, 10, 1};
    s.front_material.diffuse = {0.5f, 0.05f, 0.0f, 3.0f};
    const glm::vec3 n(0, 0, 1);
    const Shaded r = shade_one(k, s, {0, 0, 0, 1}, &n, nullptr);
    EXPECT_EQ(r.front.r, 1.0f);
    EXPECT_EQ(r.front.g, 1.0f);
    EXPECT_EQ(r.front.a, 1.0f);
    // Negative light colors clamp to 0.
    s.lights[0] = Light{};
    s.lights[0].diffuse = {-5, -5, -5, 1};
    s.front_material = Material{};
    expect_color(shade_one(k, s, {0, 0, 0, 1}, &n, nullptr).front, glm::dvec4(0, 0, 0, 1), "negative light");
}

TEST_P(VertexEdges, LightingOffUsesTheClampedVertexOrCurrentColor) {
    const KernelCopy& k = GetParam();
    TESSERA_SKIP_UNLESS_CPU_RUNS(k);
    DrawState s = lit_state();
    s.lighting = false;
    s.light_model.two_sided = true;  // ignored without lighting: no back colors
    const glm::vec4 c(-1.0f, 0.5f, 2.0f, 3.0f);
    const Shaded r = shade_one(k, s, {0, 0, 0, 1}, nullptr, &c);
    EXPECT_EQ(r.front, glm::vec4(0.0f, 0.5f, 1.0f, 1.0f));
    EXPECT_TRUE(std::isnan(r.back.r));  // not allocated, not written
    s.color = {0.25f, 1.5f, -0.5f, 0.5f};
    EXPECT_EQ(shade_one(k, s, {0, 0, 0, 1}, nullptr, nullptr).front, glm::vec4(0.25f, 1.0f, 0.0f, 0.5f));
}

TEST_P(VertexEdges, RescaleMatchesNormalizeForUniformScale) {
    const KernelCopy& k = GetParam();
    TESSERA_SKIP_UNLESS_CPU_RUNS(k);
    DrawState s = lit_state();
    s.model = glm::rotate(glm::scale(glm::mat4(1.0f), glm::vec3(2.5f)), 0.7f, glm::vec3(0.3f, 1, 0.2f));
    const glm::vec3 n = glm::normalize(glm::vec3(0.4f, 0.3f, 0.8f));
    s.normalize = NormalizeMode::Normalize;
    const Shaded normalized = shade_one(k, s, {0, 0, 0, 1}, &n, nullptr);
    s.normalize = NormalizeMode::Rescale;
    const Shaded rescaled = shade_one(k, s, {0, 0, 0, 1}, &n, nullptr);
    expect_color(rescaled.front, glm::dvec4(normalized.front), "rescale", 1e-6);
    expect_color(rescaled.front, reference_vertex(s, {0, 0, 0, 1}, &n, nullptr).front, "rescale vs reference");
    s.normalize = NormalizeMode::None;  // the normal is 1/2.5 long: darker
    const Shaded none = shade_one(k, s, {0, 0, 0, 1}, &n, nullptr);
    EXPECT_LT(none.front.g, normalized.front.g - 0.1f);
    expect_color(none.front, reference_vertex(s, {0, 0, 0, 1}, &n, nullptr).front, "none vs reference");
}

TEST_P(VertexEdges, ClipCoordinatesAndUserClipDistances) {
    const KernelCopy& k = GetParam();
    TESSERA_SKIP_UNLESS_CPU_RUNS(k);
    DrawState s;
    s.lighting = false;
    s.model = glm::translate(glm::rotate(glm::mat4(1.0f), 0.4f, glm::vec3(0, 1, 0)), glm::vec3(1, 2, 3));
    s.model = glm::scale(s.model, glm::vec3(2, 1, 0.5f));
    s.view = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -8));
    s.projection = glm::frustum(-1.0f, 1.0f, -1.0f, 1.0f, 1.0f, 20.0f);
    s.clip_plane_count = 2;
    s.clip_planes[0] = {1, 0, 0, -0.25f};   // object x >= 0.25
    s.clip_planes[1] = {0, 2, -1, 0.5f};
    for (glm::vec4 p : {glm::vec4(0, 0, 0, 1), glm::vec4(0.5f, -1, 2, 1), glm::vec4(1, 1, 1, 2)}) {
        const Shaded r = shade_one(k, s, p, nullptr, nullptr);
        const glm::vec4 want_clip = s.projection * s.view * s.model * p;
        for (int q = 0; q < 4; ++q) EXPECT_NEAR(r.clip[q], want_clip[q], 1e-5f * (1 + std::fabs(want_clip[q])));
        // p_eye . v_eye equals the object-space p . v_obj.
        for (int j = 0; j < 2; ++j) EXPECT_NEAR(r.dist[j], glm::dot(s.clip_planes[std::size_t(j)], p), 1e-5f) << "plane " << j;
    }
}

TEST_P(VertexEdges, NonFiniteInputDoesNotDisturbOtherVertices) {
    const KernelCopy& k = GetParam();
    TESSERA_SKIP_UNLESS_CPU_RUNS(k);
    Random rnd(3);
    DrawState s = random_state(rnd);
    s.lighting = true;
    Mesh m = random_mesh(rnd, 19, true, true);
    m.positions[2] = {NAN, 0, 0, 1};
    m.positions[5] = {INFINITY, 1, 1, 1};
    m.positions[9] = {0, 0, 0, 0};  // w = 0
    m.normals[11] = {NAN, NAN, NAN};
    m.normals[12] = {INFINITY, 0, 0};
    m.colors[13] = {NAN, INFINITY, -INFINITY, NAN};
    m.positions[17] = {3e38f, 3e38f, 3e38f, 1};
    const OutputBuffers b = shade(k, s, m);
    EXPECT_TRUE(b.guard_intact());
    for (std::size_t i : {0, 1, 3, 4, 6, 7, 8, 10, 14, 15, 16, 18}) {
        const ReferenceVertex r = reference_vertex(s, m.positions[i], m.normal(i), m.color(i));
        if (r.near_discontinuity) continue;
        for (int q = 0; q < 4; ++q) EXPECT_NEAR(b.out.front[q][i], r.front[q], kTol) << "vertex " << i;
    }
}

// The specialized variants give bit for bit what the generic kernel gives.
TEST_P(VertexEdges, VariantsAgreeWithTheGenericKernel) {
    const KernelCopy& k = GetParam();
    TESSERA_SKIP_UNLESS_CPU_RUNS(k);
    Random rnd(8);
    const Mesh m = random_mesh(rnd, 29, true, true);
    DrawState diffuse = lit_state();
    diffuse.front_material.specular = {0, 0, 0, 1};
    diffuse.light_count = 3;
    diffuse.lights[1].position = {0.3f, -1, 0.2f, 0};
    diffuse.lights[2].position = {-1, 0.5f, 0.5f, 0};
    DrawState specular = diffuse;
    specular.front_material.specular = {0.6f, 0.5f, 0.4f, 1};
    specular.front_material.shininess = 30.0f;
    specular.clip_plane_count = 1;
    specular.clip_planes[0] = {1, 1, 0, 0};
    DrawState unlit;
    unlit.lighting = false;
    struct Case { const DrawState* s; unsigned features; };
    for (const Case& c : {Case{&diffuse, detail::kFeatureLighting},
                          Case{&specular, detail::kFeatureLighting | detail::kFeatureSpecular | detail::kFeatureClipPlanes},
                          Case{&unlit, 0u}}) {
        VertexUniforms u = detail::make_vertex_uniforms(*c.s);
        EXPECT_EQ(u.features, c.features);
        OutputBuffers variant(29, false, c.s->clip_plane_count), generic(29, false, c.s->clip_plane_count);
        k.shade(u, m.input(), 0, 29, variant.out);
        u.features = detail::kFeaturesGeneric;
        k.shade(u, m.input(), 0, 29, generic.out);
        for (std::size_t a = 0; a < variant.arrays.size(); ++a)
            EXPECT_EQ(std::memcmp(variant.arrays[a].data(), generic.arrays[a].data(), 29 * sizeof(float)), 0) << "array " << a;
        for (std::size_t i = 0; i < 29; ++i) {
            const ReferenceVertex r = reference_vertex(*c.s, m.positions[i], m.normal(i), m.color(i));
            if (r.near_discontinuity) continue;
            for (int q = 0; q < 4; ++q) EXPECT_NEAR(variant.out.front[q][i], r.front[q], kTol);
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Isa, VertexEdges, testing::ValuesIn(kKernelCopies), kernel_name);

}  // namespace
}  // namespace tessera::test
