// Vertex shading throughput (vertices/s) per lighting configuration and
// instruction set, through the internal kernels (one thread, blocks of 1024
// vertices as the frame processor hands them out). Each configuration also
// runs with the generic kernel (every feature decided at run time), to show
// what the specialized variants buy.
//
// Names: vertex/<config>/<isa>/<specialized|generic> (generic: with
// VertexUniforms::force_generic). The label is the variant that ran
// (vertex_kernel_name).
#include "bench_common.h"

#include "vertex/shaded_vertices.h"
#include "vertex/vertex_kernels.h"
#include "vertex/vertex_uniforms.h"

#include <benchmark/benchmark.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace {

using namespace tessera;

constexpr std::size_t kVertices = 16384;  // about 1 MiB in and out: stays in L2
constexpr std::size_t kBlock = 1024;

DrawState base_state() {
    DrawState s;
    s.view = glm::lookAt(glm::vec3(0, 0, 4), glm::vec3(0), glm::vec3(0, 1, 0));
    s.projection = glm::perspective(glm::radians(45.0f), 16.0f / 9.0f, 0.5f, 20.0f);
    s.model = glm::rotate(glm::mat4(1.0f), 0.3f, glm::vec3(0, 1, 0));
    s.front_material.diffuse = {0.7f, 0.6f, 0.5f, 1.0f};
    return s;
}

// base_state() with a Blinn-Phong highlight in the material.
DrawState specular_state() {
    DrawState s = base_state();
    s.front_material.specular = {0.6f, 0.6f, 0.6f, 1.0f};
    s.front_material.shininess = 32.0f;
    return s;
}

Light directional(glm::vec3 from, bool specular) {
    Light l;
    l.position = glm::vec4(glm::normalize(from), 0.0f);
    l.diffuse = {0.8f, 0.8f, 0.75f, 1.0f};
    l.specular = specular ? glm::vec4(1.0f) : glm::vec4(0, 0, 0, 1);
    return l;
}

Light point(glm::vec3 at) {
    Light l;
    l.position = glm::vec4(at, 1.0f);
    l.diffuse = {0.5f, 0.4f, 0.3f, 1.0f};
    l.attenuation = {1.0f, 0.05f, 0.01f};
    return l;
}

Light spot(glm::vec3 at, glm::vec3 dir) {
    Light l = point(at);
    l.spot_direction = dir;
    l.spot_cutoff = 30.0f;
    l.spot_exponent = 8.0f;
    return l;
}

struct Config {
    const char* name;
    std::function<DrawState()> make;
};

std::vector<Config> configs() {
    return {
        {"unlit", [] {
             DrawState s = base_state();
             s.lighting = false;
             return s;
         }},
        {"directional_diffuse", [] {
             DrawState s = base_state();
             s.lights[0] = directional({1, 1, 1}, false);
             s.light_count = 1;
             return s;
         }},
        {"3_lights_specular_point_spot", [] {
             DrawState s = specular_state();
             s.lights[0] = directional({1, 1, 1}, true);
             s.lights[1] = point({-2, 1, 2});
             s.lights[2] = spot({2, 2, 2}, {-1, -1, -1});
             s.light_count = 3;
             return s;
         }},
        {"8_lights", [] {
             DrawState s = specular_state();
             for (int i = 0; i < 8; ++i) {
                 const float a = 0.785f * float(i);
                 const glm::vec3 p(2.0f * std::cos(a), 1.0f, 2.0f * std::sin(a));
                 s.lights[std::size_t(i)] = i % 3 == 0 ? directional(p, true) : i % 3 == 1 ? point(p) : spot(p, -p);
             }
             s.light_count = 8;
             return s;
         }},
    };
}

// A unit sphere's worth of positions and normals (values do not matter for
// the timing as long as they are finite and varied).
struct Input {
    std::vector<glm::vec4> positions;
    std::vector<glm::vec3> normals;
    Input() : positions(kVertices), normals(kVertices) {
        for (std::size_t i = 0; i < kVertices; ++i) {
            const float t = 0.001f * float(i), p = 0.37f * float(i);
            const glm::vec3 n(std::sin(t) * std::cos(p), std::cos(t), std::sin(t) * std::sin(p));
            normals[i] = n;
            positions[i] = glm::vec4(n, 1.0f);
        }
    }
};

struct Output {
    std::vector<float> storage;
    detail::ShadedVertices verts;
    Output() : storage(detail::padded_vertex_count(kVertices) * (4 + 4 + 4 + kMaxClipPlanes)) {
        const std::size_t n = detail::padded_vertex_count(kVertices);
        float* p = storage.data();
        verts.count = kVertices;
        for (float*& a : verts.clip) a = p, p += n;
        for (float*& a : verts.front) a = p, p += n;
        for (float*& a : verts.back) a = p, p += n;
        for (float*& a : verts.clip_dist) a = p, p += n;
    }
};

void BM_Vertex(benchmark::State& state, const Config& config, SimdLevel level, bool generic) {
    if (!bench::simd_supported(level)) {
        state.SkipWithError("SIMD level not supported by this CPU");
        return;
    }
    static const Input input;
    Output out;
    detail::VertexUniforms u = detail::make_vertex_uniforms(config.make());
    u.force_generic = generic;
    const detail::VertexInput in{input.positions.data(), input.normals.data(), nullptr};
    const auto kernels = detail::vertex_kernels_for(level);
    for (auto _ : state) {
        for (std::size_t first = 0; first < kVertices; first += kBlock)
            kernels.shade_vertices(u, in, first, std::min(kBlock, kVertices - first), out.verts);
        benchmark::DoNotOptimize(out.verts.front[0][kVertices - 1]);
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(kVertices));
    state.SetLabel(detail::vertex_kernel_name(u));
}

}  // namespace

int main(int argc, char** argv) {
    static const std::vector<Config> all = configs();
    for (const Config& c : all)
        for (SimdLevel level : bench::explicit_levels())
            for (bool generic : {false, true})
                benchmark::RegisterBenchmark(
                    (std::string("vertex/") + c.name + "/" + to_string(level) + (generic ? "/generic" : "/specialized"))
                        .c_str(),
                    BM_Vertex, std::cref(c), level, generic)
                    ->Unit(benchmark::kMicrosecond);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
