// The binner's hand-off to the tile workers: the set-up triangles of one
// batch of a frame (consecutive chunks of its draws, frame_processor.h),
// sorted into screen tiles, in submission order.
//
// Work is split into chunks (a run of consecutive triangles of one draw).
// Chunks are set up in parallel, each into its own storage (no lock per
// triangle); a tile walks the chunks in index order, so every pixel sees the
// triangles in the order they were submitted whatever the thread count.
//
// Memory of a batch of N set-up triangles (records; a clipped triangle may
// give several), B of them small (a pixel box of at most 8x8 pixels, so in
// 1 to 4 blocks: triangle_batch.h; or inside one block, on the per-triangle
// path), in P (triangle, block) pieces, touching E (tile, record) pairs in
// total, over R (chunk, tile) pairs and T tiles, all kept and reused by
// later batches and frames:
//   (N - B) * sizeof(TriangleRecord)  (288 bytes: 3 edges of 16, pixel box
//                                16, plane origin 16, flags 8, block mask 8,
//                                6 planes of 32)
// + P * sizeof(BlockRecord)    (96 bytes: coverage mask 8, block 4, 4 unused,
//                                depth bounds 8, 6 float planes of 12)
// + N * V * 32 bytes           (draws with V varyings only: their planes, a
//                                side array beside the records; such draws
//                                keep TriangleRecords for small triangles)
// + E * 16 bytes               (one uint64 bin entry: tile << 32 | record,
//                                and its copy in binning order)
// + R * 12 bytes + T * 8 bytes (the per-tile index built by finish_binning)
// A small triangle (most of a dense mesh's) takes 112 bytes per block it
// covers, a bigger one 304 bytes per tile it touches and more; one that
// covers no pixel center gets no record. Both record kinds give the same
// pixels: a BlockRecord holds exactly the values the kernels would compute
// from the TriangleRecord for its block (make_block_record). chunk_bytes()
// counts all but the per-tile index; the frontend closes a batch when the
// sum reaches DeviceOptions::bin_budget_bytes and keeps two FrameBins (double
// buffering), so a frame of any size holds at most two batches of bins.
// Each chunk's vectors keep their high-water capacity (up to twice what they
// hold, as vectors grow).
// setup_chunk allocates nothing once the chunks' vectors have grown to the
// batch's size (they are cleared, never shrunk).
#pragma once

#include "setup/draw_setup.h"
#include "vertex/shaded_vertices.h"

#include <tessera/device.h>

#include <cmath>
#include <cstddef>
#include <memory>
#include <vector>

namespace tessera::detail {

struct TargetInfo {
    int width = 0, height = 0;  // viewport = whole framebuffer
    int tile_size = 64;         // power of two, 16..256
    // The lanes of setup's triangle classification (triangle_batch.h); Auto:
    // the CPU's best.
    SimdLevel setup_level = SimdLevel::Auto;
    // false: every triangle takes the per-triangle path (setup_primitive).
    // Both give the same chunks; tests compare them.
    bool triangle_batches = true;
};

class FrameBins {
public:
    FrameBins();
    ~FrameBins();
    FrameBins(const FrameBins&) = delete;
    FrameBins& operator=(const FrameBins&) = delete;

    // Starts a frame or a batch of one (empty bins); keeps the memory of
    // earlier ones for reuse.
    void begin_frame(const TargetInfo& target);

    // Appends n empty chunks and returns the index of the first. Called by
    // the frontend thread only, between parallel setup phases.
    std::size_t add_chunks(std::size_t n);

    // Clips, culls, sets up and bins triangles [tri_begin, tri_end) of a draw
    // into chunk `chunk`. Different chunks may be filled concurrently.
    // `draw` and `verts` must stay valid until the frame's tiles are done.
    // Adds to stats: triangles_in, _dropped, _culled, _clipped, _rejected, _drawn.
    void setup_chunk(std::size_t chunk, const DrawSetup& draw, const ShadedVertices& verts,
                     std::size_t tri_begin, std::size_t tri_end, FrameStats& stats);

    // Bytes a set-up chunk holds: records, block records, varying planes
    // and bin entries (the memory budget above, without the per-tile index).
    std::size_t chunk_bytes(std::size_t chunk) const;

    // Ends the setup phase: builds the per-tile index over all chunks
    // (O(entries + tiles)). Optional: the first tile_load() or
    // rasterize_tile() of a frame calls it (thread-safe, once per frame).
    // No setup_chunk() may follow it within the frame.
    void finish_binning() const;

    const TargetInfo& target() const;
    int tiles_x() const;
    int tiles_y() const;
    // Number of binned triangles in a tile (for scheduling heavy tiles first).
    std::size_t tile_load(int tile) const;

    struct Impl;
    const Impl& impl() const { return *impl_; }

private:
    std::unique_ptr<Impl> impl_;
};

struct ClearState {
    bool clear = true;
    std::uint8_t color[4] = {0, 0, 0, 255};  // already converted to RGBA8
    float depth = 1.0f;
    std::uint8_t stencil = 0;
};

// Early depth rejection needs an upper bound of the stored depth of each
// 8x8 block of a tile: the clear depth after a clear, +inf (unknown: the
// caller's memory) otherwise.
inline float initial_block_zmax(const ClearState& clear) { return clear.clear ? clear.depth : INFINITY; }
// Floats of one tile's block bounds.
inline std::size_t block_zmax_per_tile(int tile_size) { return std::size_t(tile_size / 8) * std::size_t(tile_size / 8); }

// Draws every triangle binned for `tile` into `fb` (clearing the tile first
// if asked). Tiles may be rasterized concurrently (they touch disjoint
// pixels). Adds pixels_shaded to stats. `level` selects the kernels;
// generic_kernels forces the unspecialized one (DeviceOptions).
// block_zmax: the tile's block bounds (block_zmax_per_tile floats) carried
// from batch to batch of a frame, filled by the caller with
// initial_block_zmax(clear) before the frame's first batch; the depth buffer
// changes only through the kernels, which keep the bounds, so a later batch
// starts from what the previous one left. Null: a local array starting at
// initial_block_zmax(clear) (one batch per frame).
void rasterize_tile(const FrameBins& bins, int tile, const ClearState& clear, Framebuffer& fb,
                    SimdLevel level, FrameStats& stats, bool generic_kernels = false,
                    float* block_zmax = nullptr);

}  // namespace tessera::detail
