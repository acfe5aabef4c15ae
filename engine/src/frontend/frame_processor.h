// Runs one frame through the pipeline stages:
//   vertex shading and per-vertex window positions (all draws, in parallel blocks)
//   -> setup + binning (all draws, in parallel chunks of triangles)
//   -> tile rasterization (all tiles in parallel, heaviest first).
// Owns the memory a frame needs and keeps it from frame to frame, so the
// steady-state frame loop allocates nothing.
#pragma once

#include "binner/frame_bins.h"
#include "core/arena.h"

#include <tessera/device.h>

#include <oneapi/tbb/task_arena.h>

#include <vector>

namespace tessera::detail {

class FrameProcessor {
public:
    // From `options`: generic_kernels (no state-specialized vertex or raster
    // variants), the speed knobs and precise_reference (already applied to
    // `level` by the device; here it picks the double vertex kernel).
    FrameProcessor(SimdLevel level, int tile_size, const DeviceOptions& options = {});

    // Draws `frame` into `target`; must be called inside the worker arena.
    // kernel_names: fill stats.draw_kernels (only when the caller asked for
    // stats: the strings allocate).
    void run(const Frame& frame, Framebuffer& target, FrameStats& stats, bool kernel_names = false);

private:
    // Per-thread counters (one cache line each, indexed by the arena slot),
    // kept across frames: tbb::enumerable_thread_specific allocated per frame.
    struct alignas(64) StatsSlot {
        FrameStats stats;
    };
    FrameStats& local_stats();

    SimdLevel level_;
    int tile_size_;
    bool generic_kernels_;
    DeviceOptions knobs_;
    std::vector<StatsSlot> stats_slots_;
    Arena arena_;  // shaded vertices and per-draw setup, reset each frame
    FrameBins bins_;
    std::vector<int> tile_order_;
};

}  // namespace tessera::detail
