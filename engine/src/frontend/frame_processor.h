// Runs one frame through the pipeline stages, in batches of consecutive
// chunks of triangles (a batch may end inside a draw):
//   vertex shading and per-vertex window positions of the draws a batch
//   starts (whole draws, in parallel blocks)
//   -> setup + binning of the batch's chunks (in parallel) into one of two
//      FrameBins, until its bins reach DeviceOptions::bin_budget_bytes
//   -> tile rasterization of the batch (all tiles in parallel, heaviest
//      first), while the next batch is shaded, set up and binned into the
//      other FrameBins.
// Batch k+1's tiles start only after all of batch k's are done, so every
// pixel sees the triangles in submission order.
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
    // variants), the speed knobs, bin_budget_bytes and precise_reference
    // (already applied to `level` by the device; here it picks the double
    // vertex kernel).
    FrameProcessor(SimdLevel level, int tile_size, const DeviceOptions& options = {});

    // Draws `frame` into `target`; must be called inside the worker arena.
    // kernel_names: fill stats.draw_kernels (only when the caller asked for
    // stats: the strings allocate).
    void run(const Frame& frame, Framebuffer& target, FrameStats& stats, bool kernel_names = false);

private:
    struct FrameWork;  // one frame's draws and chunks (frame_processor.cpp)

    // Shades, sets up and bins the next chunks of `fw` into bins_[slot] until
    // the budget is reached, then orders its tiles.
    void prepare_batch(FrameWork& fw, int slot);
    void shade_new_draws(FrameWork& fw, std::size_t chunk_begin, std::size_t chunk_end, int vertex_arena);
    void rasterize_batch(FrameWork& fw, int slot, bool first);

    // Per-thread counters (one cache line each, indexed by the arena slot),
    // kept across frames so that a frame allocates none (a
    // tbb::enumerable_thread_specific would allocate its copies every frame).
    struct alignas(64) StatsSlot {
        FrameStats stats;
    };
    FrameStats& local_stats();

    SimdLevel level_;
    int tile_size_;
    bool generic_kernels_;
    DeviceOptions knobs_;
    std::vector<StatsSlot> stats_slots_;
    Arena arena_;  // per-draw records and work lists, reset each frame
    // Shaded vertices. A draw's are kept until its last chunk is set up:
    // new draws of a batch go to the arena that does not hold the draw
    // carried over from the previous batch, which is reset first.
    Arena vertex_arenas_[2];
    FrameBins bins_[2];                 // double buffer: batch k rasterizes from one, k+1 bins into the other
    std::vector<int> tile_order_[2];    // tiles of each batch to rasterize, heaviest first
    std::vector<float> block_zmax_;     // early depth bounds of every tile, carried across batches
    double bin_bytes_per_triangle_;     // measured by the last step, sizes the next (kept across frames)
};

}  // namespace tessera::detail
