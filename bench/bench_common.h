// Helpers shared by the benchmark programs: scene loading (cached, outside
// every timed loop) and the instruction sets the running CPU supports.
#pragma once

#include <tessera/scene/scene.h>
#include <tessera/tessera.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace tessera::bench {

// apps/scenes/<name>, loaded once per process.
inline const scene::Scene& cached_scene(const std::string& name) {
    static std::map<std::string, std::unique_ptr<scene::Scene>> cache;
    auto& slot = cache[name];
    if (!slot) slot = std::make_unique<scene::Scene>(scene::load_scene(std::string(TESSERA_SCENES_DIR) + "/" + name));
    return *slot;
}

inline bool simd_supported(SimdLevel level) {
    return static_cast<int>(level) <= static_cast<int>(detect_simd_level());
}

inline std::vector<SimdLevel> explicit_levels() {
    return {SimdLevel::Scalar, SimdLevel::SSE4, SimdLevel::AVX2, SimdLevel::AVX512};
}

// The standard scenes of issue 3, in the order of the README table.
inline std::vector<std::string> standard_scenes() {
    return {"bench_vertex_bound.json", "bench_fill_bound.json", "bench_real_mesh.json"};
}

}  // namespace tessera::bench
