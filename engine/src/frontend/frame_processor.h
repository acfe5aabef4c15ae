// Runs one frame through the pipeline stages:
//   vertex shading (all draws, in parallel blocks)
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
    FrameProcessor(SimdLevel level, int tile_size);

    // Draws `frame` into `target`; must be called inside the worker arena.
    void run(const Frame& frame, Framebuffer& target, FrameStats& stats);

private:
    SimdLevel level_;
    int tile_size_;
    Arena arena_;  // shaded vertices and per-draw setup, reset each frame
    FrameBins bins_;
    std::vector<int> tile_order_;
};

}  // namespace tessera::detail
