// The accuracy/speed sweep of tessera-report: scenes, knobs, measurements.
//
// A knob is one entry of a table: a family name, a value label and a
// function that changes a RenderConfig: a DeviceOptions field (one device
// per knob setting) or a patch of every object's DrawState
// (RenderConfig::state_patches).
#pragma once

#include "image_compare.h"

#include <tessera/tessera.h>

#include <functional>
#include <string>
#include <vector>

namespace tessera::report {

struct RenderConfig {
    int segments = 64;   // procedural tessellation (sphere slices, torus rings; half as many stacks/sides)
    bool flat = false;   // shade_model "flat" on every object
    DeviceOptions device;
    std::vector<std::function<void(DrawState&)>> state_patches;  // applied to every object's state
};

struct Knob {
    std::string value;
    std::function<void(RenderConfig&)> apply;
};

struct KnobFamily {
    std::string name;
    std::vector<Knob> values;
    bool needs_procedural = false;  // only meaningful on the procedural scenes (tessellation)
};

// The families: tessellation (Gouraud and Phong), shade model, shading
// (Gouraud or Phong, GL_NORMALIZE), SIMD level (those the CPU has),
// thread count, tile size, and DeviceOptions' speed knobs: interpolation,
// fast math (rsqrt, pow), subpixel bits.
std::vector<KnobFamily> knob_families(bool quick);

struct SceneCase {
    std::string name;
    bool procedural = false;  // sphere / torus against the analytic reference
    bool torus = false;
    std::string file;         // otherwise: a scene file, against a precise render of itself
};

std::vector<SceneCase> scene_cases(const std::string& scenes_dir);

struct SweepOptions {
    bool quick = false;
    int runs = 21;            // frame_ms is the median of this many frames (after one warm-up)
    int procedural_size = 512;
    double file_scale = 1.0;  // scene files' width and height are scaled by this
};

struct Measurement {
    std::string scene, family, value;
    double frame_ms = 0;
    std::uint64_t triangles = 0;
    conformance::ImageDiff diff;  // over the pixels both images cover
};

using Progress = std::function<void(std::size_t done, std::size_t total, const Measurement&)>;

std::vector<Measurement> run_sweep(const std::vector<SceneCase>& scenes, const std::vector<KnobFamily>& families,
                                   const SweepOptions& options, const Progress& progress);

}  // namespace tessera::report
