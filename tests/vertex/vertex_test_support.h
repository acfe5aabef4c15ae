// Shared by the vertex-stage tests: the four kernel copies, output buffers
// with a guard zone, and random draw states.
#pragma once

#include "reference_vertex.h"
#include "vertex/vertex_kernels.h"
#include "vertex/vertex_uniforms.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cstddef>
#include <cstring>
#include <memory>
#include <random>
#include <vector>

namespace tessera::test {

using detail::ShadedVertices;
using detail::VertexInput;
using detail::VertexUniforms;

struct KernelCopy {
    const char* name;
    int level;  // 1 scalar, 2 SSE4.1, 3 AVX2, 4 AVX-512
    detail::ShadeVerticesFn shade;
};
inline const KernelCopy kKernelCopies[] = {
    {"scalar", 1, &detail::isa_scalar::shade_vertices},
    {"sse4", 2, &detail::isa_sse4::shade_vertices},
    {"avx2", 3, &detail::isa_avx2::shade_vertices},
    {"avx512", 4, &detail::isa_avx512::shade_vertices},
};
inline bool cpu_runs(const KernelCopy& k) {
    __builtin_cpu_init();
    if (k.level >= 4)
        return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
               __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq");
    if (k.level >= 3) return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    if (k.level == 2) return __builtin_cpu_supports("sse4.1");
    return true;
}
inline void PrintTo(const KernelCopy& k, std::ostream* os) { *os << k.name; }
inline std::string kernel_name(const testing::TestParamInfo<KernelCopy>& info) { return info.param.name; }
#define TESSERA_SKIP_UNLESS_CPU_RUNS(k) \
    if (!cpu_runs(k)) GTEST_SKIP() << (k).name << " is not supported by this CPU"

inline constexpr float kSentinel = -12345.0f;
inline constexpr std::size_t kGuard = 32;  // floats after the padded end that must stay untouched

// ShadedVertices over owned arrays of padded_vertex_count(n) floats plus a
// guard zone filled with kSentinel.
struct OutputBuffers {
    std::size_t n = 0, padded = 0;
    std::vector<std::vector<float>> arrays;
    ShadedVertices out;

    OutputBuffers(std::size_t count, bool two_sided, int planes, const detail::VaryingLayout& varyings = {})
        : n(count), padded(detail::padded_vertex_count(count)) {
        auto make = [&] {
            arrays.emplace_back(padded + kGuard, kSentinel);
            return arrays.back().data();
        };
        arrays.reserve(32);  // pointers into it are kept: no reallocation
        out.count = count;
        for (float*& p : out.clip) p = make();
        for (float*& p : out.front) p = make();
        if (two_sided)
            for (float*& p : out.back) p = make();
        for (int i = 0; i < planes; ++i) out.clip_dist[i] = make();
        out.varyings = varyings;
        for (int i = 0; i < varyings.count; ++i) out.varying[i] = make();
    }
    bool guard_intact() const {
        for (const auto& a : arrays)
            for (std::size_t k = padded; k < a.size(); ++k)
                if (std::memcmp(&a[k], &kSentinel, sizeof(float)) != 0) return false;
        return true;
    }
};

// Caller-style input arrays, exactly sized (no padding).
struct Mesh {
    std::vector<glm::vec4> positions;
    std::vector<glm::vec3> normals;
    std::vector<glm::vec4> colors;
    VertexInput input() const {
        return {positions.data(), normals.empty() ? nullptr : normals.data(), colors.empty() ? nullptr : colors.data()};
    }
    const glm::vec3* normal(std::size_t i) const { return normals.empty() ? nullptr : &normals[i]; }
    const glm::vec4* color(std::size_t i) const { return colors.empty() ? nullptr : &colors[i]; }
};

inline OutputBuffers shade(const KernelCopy& k, const DrawState& s, const Mesh& m, std::size_t first = 0,
                           std::size_t count = std::size_t(-1)) {
    if (count == std::size_t(-1)) count = m.positions.size() - first;
    OutputBuffers b(m.positions.size(), s.lighting && s.light_model.two_sided, s.clip_plane_count);
    const VertexUniforms u = detail::make_vertex_uniforms(s);
    const VertexInput in = m.input();
    k.shade(u, in, first, count, b.out);
    return b;
}

struct Random {
    std::mt19937 rng;
    explicit Random(unsigned seed) : rng(seed) {}
    float uniform(float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng); }
    bool coin(double p = 0.5) { return std::bernoulli_distribution(p)(rng); }
    int below(int n) { return int(rng() % unsigned(n)); }
    glm::vec3 vec3(float lo, float hi) { return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)}; }
    glm::vec4 color(float hi = 1.0f) { return {uniform(0, hi), uniform(0, hi), uniform(0, hi), uniform(0, 1)}; }
    glm::vec3 unit() {
        for (;;) {
            const glm::vec3 v = vec3(-1, 1);
            const float l = glm::length(v);
            if (l > 0.1f && l <= 1.0f) return v / l;
        }
    }
    glm::mat4 rotation() { return glm::rotate(glm::mat4(1.0f), uniform(0.0f, 6.283f), unit()); }
};

// A random but well-conditioned draw: every feature of section 2 appears.
inline DrawState random_state(Random& r) {
    DrawState s;
    const glm::vec3 scale = r.coin() ? glm::vec3(r.uniform(0.5f, 2.0f)) : r.vec3(0.5f, 2.0f);
    s.model = glm::translate(glm::mat4(1.0f), r.vec3(-1, 1)) * r.rotation() * glm::scale(glm::mat4(1.0f), scale);
    s.view = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -6)) * r.rotation();
    s.projection = glm::perspective(0.9f, 1.3f, 0.5f, 50.0f);
    auto material = [&] {
        Material m;
        m.ambient = r.color();
        m.diffuse = r.color();
        m.specular = r.coin(0.8) ? r.color() : glm::vec4(0, 0, 0, 1);
        m.emission = r.coin(0.3) ? r.color(0.3f) : glm::vec4(0, 0, 0, 1);
        m.shininess = r.coin(0.1) ? 0.0f : r.uniform(0.0f, 128.0f);
        return m;
    };
    s.front_material = material();
    s.back_material = material();
    s.light_model.ambient = r.color(0.3f);
    s.light_model.local_viewer = r.coin();
    s.light_model.two_sided = r.coin();
    s.color_material = r.coin(0.3);
    s.normalize = NormalizeMode(r.below(3));
    s.light_count = 1 + r.below(kMaxLights);
    for (int i = 0; i < s.light_count; ++i) {
        Light& l = s.lights[std::size_t(i)];
        const int kind = r.below(3);  // directional, point, spot
        l.position = kind == 0 ? glm::vec4(r.unit(), 0.0f) : glm::vec4(r.vec3(-4, 4), 1.0f) * (r.coin() ? 1.0f : 2.0f);
        l.ambient = r.color(0.3f);
        l.diffuse = r.color(r.coin(0.2) ? 3.0f : 1.0f);  // some overbright
        l.specular = r.color();
        if (kind != 0) l.attenuation = glm::vec3(r.uniform(0.2f, 1.0f), r.uniform(0, 0.5f), r.uniform(0, 0.2f));
        if (kind == 2) {
            l.spot_direction = r.vec3(-1, 1);
            l.spot_cutoff = r.uniform(5.0f, 90.0f);
            l.spot_exponent = r.coin(0.2) ? 0.0f : r.uniform(0.0f, 128.0f);
        }
    }
    s.clip_plane_count = r.below(kMaxClipPlanes + 1);
    for (int i = 0; i < s.clip_plane_count; ++i)
        s.clip_planes[std::size_t(i)] = glm::vec4(r.unit(), r.uniform(-1, 1));
    s.lighting = !r.coin(0.1);
    s.color = r.color(1.5f);
    return s;
}

inline Mesh random_mesh(Random& r, std::size_t n, bool normals, bool colors) {
    Mesh m;
    for (std::size_t i = 0; i < n; ++i) {
        const float w = r.coin(0.2) ? r.uniform(0.5f, 2.0f) : 1.0f;
        m.positions.push_back(glm::vec4(r.vec3(-2, 2) * w, w));
        if (normals) m.normals.push_back(r.coin(0.7) ? r.unit() : r.vec3(-1.5f, 1.5f));
        if (colors) m.colors.push_back(r.color(r.coin(0.2) ? 2.0f : 1.0f));
    }
    return m;
}

}  // namespace tessera::test
