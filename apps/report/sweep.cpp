#include "sweep.h"

#include "analytic_reference.h"
#include "scene_render.h"

#include <tessera/scene/scene.h>

#include <cmath>
#include <thread>

namespace tessera::report {

namespace {

Knob device_knob(std::string value, std::function<void(DeviceOptions&)> f) {
    return {std::move(value), [f](RenderConfig& c) { f(c.device); }};
}

// The most precise settings, for the reference of scene files: smooth
// shading, tessera's pipeline with the vertex stage in double precision,
// scalar, one thread (DeviceOptions::precise_reference).
RenderConfig precise_config() {
    RenderConfig c;
    c.device.precise_reference = true;
    return c;
}

struct PreparedScene {
    scene::Scene scene;
    reference::ReferenceImage reference;
};

scene::Scene build_scene(const SceneCase& sc, const RenderConfig& c, const SweepOptions& o) {
    scene::Scene s;
    if (sc.procedural) {
        reference::ProceduralScene p;
        p.kind = sc.torus ? reference::ShapeKind::Torus : reference::ShapeKind::Sphere;
        p.segments = c.segments;
        p.flat = c.flat;
        p.width = p.height = o.procedural_size;
        s = scene::parse_scene(p.json(), ".");
    } else {
        s = scene::load_scene(sc.file);
        s.width = std::max(1, int(std::lround(s.width * o.file_scale)));
        s.height = std::max(1, int(std::lround(s.height * o.file_scale)));
        for (auto& obj : s.objects)
            if (c.flat) obj.state.shade_model = ShadeModel::Flat;
    }
    for (auto& obj : s.objects)
        for (const auto& patch : c.state_patches) patch(obj.state);
    return s;
}

reference::ReferenceImage build_reference(const SceneCase& sc, const SweepOptions& o) {
    if (sc.procedural) {
        reference::ProceduralScene p;
        p.kind = sc.torus ? reference::ShapeKind::Torus : reference::ShapeKind::Sphere;
        p.width = p.height = o.procedural_size;
        return reference::render_reference(p);
    }
    const scene::Scene s = build_scene(sc, precise_config(), o);
    const reference::TimedRender r = reference::render_scene(s, precise_config().device);
    reference::ReferenceImage img;
    img.width = s.width;
    img.height = s.height;
    img.rgba = r.rgba;
    img.coverage.assign(std::size_t(s.width) * std::size_t(s.height), 255);  // every pixel is comparable
    return img;
}

// Per-vertex (Gouraud) or per-pixel (Phong) lighting, both with
// GL_NORMALIZE (Phong renormalizes the interpolated normal per pixel only
// then; the meshes' unit normals are unchanged by it).
void shading(RenderConfig& c, ShadeModel m) {
    c.state_patches.push_back([m](DrawState& s) {
        s.shade_model = m;
        s.normalize = NormalizeMode::Normalize;
    });
}

}  // namespace

std::vector<KnobFamily> knob_families(bool quick) {
    std::vector<KnobFamily> f;
    const std::vector<int> segments =
        quick ? std::vector<int>{8, 16, 32, 64, 128, 256} : std::vector<int>{8, 16, 32, 64, 128, 256, 512};
    KnobFamily tess{"tessellation", {}, true};
    for (int n : segments) tess.values.push_back({std::to_string(n), [n](RenderConfig& c) { c.segments = n; }});
    f.push_back(tess);
    // The same tessellations lit per pixel: Phong against Gouraud at equal
    // tessellation, and what its per-pixel lighting costs.
    KnobFamily phong_tess{"phong_tessellation", {}, true};
    for (int n : segments)
        phong_tess.values.push_back({std::to_string(n), [n](RenderConfig& c) {
                                         c.segments = n;
                                         shading(c, ShadeModel::Phong);
                                     }});
    f.push_back(phong_tess);

    f.push_back({"shade_model",
                 {{"flat", [](RenderConfig& c) { c.flat = true; }}, {"smooth", [](RenderConfig& c) { c.flat = false; }}}});
    // Only against the analytic shapes: a scene file's reference is its own
    // per-vertex render, from which Phong differs by design, not by error.
    f.push_back({"shading",
                 {{"gouraud", [](RenderConfig& c) { shading(c, ShadeModel::Smooth); }},
                  {"phong", [](RenderConfig& c) { shading(c, ShadeModel::Phong); }}},
                 true});

    KnobFamily simd{"simd", {}};
    const SimdLevel best = detect_simd_level();
    for (SimdLevel l : {SimdLevel::Scalar, SimdLevel::SSE4, SimdLevel::AVX2, SimdLevel::AVX512})
        if (int(l) <= int(best)) simd.values.push_back(device_knob(to_string(l), [l](DeviceOptions& d) { d.simd = l; }));
    f.push_back(simd);

    KnobFamily threads{"threads", {}};
    const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
    for (int t = 1; t <= cores; t *= 2) threads.values.push_back(device_knob(std::to_string(t), [t](DeviceOptions& d) { d.threads = t; }));
    if ((cores & (cores - 1)) != 0) threads.values.push_back(device_knob(std::to_string(cores), [cores](DeviceOptions& d) { d.threads = cores; }));
    f.push_back(threads);

    KnobFamily tiles{"tile_size", {}};
    for (int t : {16, 32, 64, 128, 256}) tiles.values.push_back(device_knob(std::to_string(t), [t](DeviceOptions& d) { d.tile_size = t; }));
    f.push_back(tiles);

    // The speed knobs of DeviceOptions (defaults first: perspective, exact, 8).
    f.push_back({"interpolation",
                 {device_knob("perspective",
                              [](DeviceOptions& d) { d.interpolation = Interpolation::PerspectiveCorrect; }),
                  device_knob("affine", [](DeviceOptions& d) { d.interpolation = Interpolation::Affine; })}});
    f.push_back({"fast_math",
                 {device_knob("exact", [](DeviceOptions&) {}),
                  device_knob("rsqrt_newton", [](DeviceOptions& d) { d.fast_rsqrt = FastRsqrt::NewtonStep; }),
                  device_knob("rsqrt_raw", [](DeviceOptions& d) { d.fast_rsqrt = FastRsqrt::Raw; }),
                  device_knob("pow_fast", [](DeviceOptions& d) { d.fast_pow = true; }),
                  device_knob("rsqrt_raw+pow_fast", [](DeviceOptions& d) {
                      d.fast_rsqrt = FastRsqrt::Raw;
                      d.fast_pow = true;
                  })}});
    f.push_back({"subpixel_bits",
                 {device_knob("8", [](DeviceOptions& d) { d.subpixel_bits = 8; }),
                  device_knob("4", [](DeviceOptions& d) { d.subpixel_bits = 4; })}});
    return f;
}

std::vector<SceneCase> scene_cases(const std::string& scenes_dir) {
    return {{"sphere", true, false, ""}, {"torus", true, true, ""}, {"bunny", false, false, scenes_dir + "/bunny.json"}};
}

std::vector<Measurement> run_sweep(const std::vector<SceneCase>& scenes, const std::vector<KnobFamily>& families,
                                   const SweepOptions& o, const Progress& progress) {
    std::size_t total = 0;
    for (const SceneCase& sc : scenes)
        for (const KnobFamily& f : families)
            if (sc.procedural || !f.needs_procedural) total += f.values.size();

    std::vector<Measurement> out;
    for (const SceneCase& sc : scenes) {
        const reference::ReferenceImage ref = build_reference(sc, o);
        const auto ref_mask = reference::mask_full_coverage(ref);
        for (const KnobFamily& f : families) {
            if (!sc.procedural && f.needs_procedural) continue;
            for (const Knob& k : f.values) {
                RenderConfig c;
                k.apply(c);
                const scene::Scene s = build_scene(sc, c, o);
                const reference::TimedRender r = reference::render_scene(s, c.device, o.runs + 1);
                Measurement m{sc.name, f.name, k.value, r.median_ms, r.stats.triangles_in, {}};
                // Procedural scenes clear to alpha 0: alpha marks what tessera drew.
                const auto mask = sc.procedural ? reference::mask_and(reference::mask_from_alpha(r.rgba), ref_mask)
                                                : ref_mask;
                m.diff = conformance::compare_rgba8_masked(r.rgba, ref.rgba, s.width, s.height, mask);
                out.push_back(m);
                if (progress) progress(out.size(), total, m);
            }
        }
    }
    return out;
}

}  // namespace tessera::report
