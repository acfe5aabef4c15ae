// Rendering a Scene through the public API, timed, and the lit sphere and
// torus scenes that the analytic reference (analytic_reference.h) can check.
#pragma once

#include "analytic_reference.h"
#include "image_compare.h"
#include "support/simd_levels.h"

#include <tessera/scene/scene.h>
#include <tessera/tessera.h>

#include <cstdint>
#include <string>
#include <vector>

namespace tessera::reference {

struct TimedRender {
    std::vector<std::uint8_t> rgba;  // top row first
    FrameStats stats;                // of the last run
    double median_ms = 0.0;          // submit to fence, median over the runs
};

// Renders `scene` `runs` times (at least 1) on one Device made with `options`.
TimedRender render_scene(const scene::Scene& scene, const DeviceOptions& options, int runs = 1);

// A lit procedural sphere or torus, seen from an oblique camera, with a
// directional light, a positional light and a Blinn-Phong highlight: the
// scene of the accuracy tests and of tessera-report. The clear color has
// alpha 0 so that alpha tells which pixels tessera drew (mask_from_alpha).
struct ProceduralScene {
    ShapeKind kind = ShapeKind::Sphere;
    int segments = 32;   // sphere slices (stacks = segments/2); torus rings (sides = segments/2)
    bool flat = false;   // shade_model "flat" instead of "smooth"
    bool phong = false;  // shade_model "phong" (per-pixel lighting) instead of "smooth"
    int width = 256, height = 256;
    double shininess = 24.0;

    std::string json() const;  // a tessera-scene/1 document
    AnalyticShape shape() const;
};

// Every SIMD level this CPU runs, scalar first.
using test::supported_levels;

// The analytic objects of a loaded scene: object i with shapes[i].
std::vector<AnalyticObject> analytic_objects(const scene::Scene& scene, const std::vector<AnalyticShape>& shapes);

// The analytic reference of a ProceduralScene (one sample per pixel center).
ReferenceImage render_reference(const ProceduralScene& p, int samples_per_axis = 1);

// Error of `rgba` (a render of a ProceduralScene, top row first) against
// its analytic reference over the pixels both cover: drawn by tessera
// (alpha != 0) and fully covered in the reference, eroded by `erode_pixels`
// when > 0. A coarse silhouette does not count, only the shading inside it.
conformance::ImageDiff error_inside_both(const std::vector<std::uint8_t>& rgba, const ReferenceImage& ref, int width,
                                         int height, int erode_pixels = 0);

}  // namespace tessera::reference
