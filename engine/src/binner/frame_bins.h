// The binner's hand-off to the tile workers: every set-up triangle of a
// frame, sorted into screen tiles, in submission order.
//
// Work is split into chunks (a run of consecutive triangles of one draw).
// Chunks are set up in parallel, each into its own storage (no lock per
// triangle); a tile walks the chunks in index order, so every pixel sees the
// triangles in the order they were submitted whatever the thread count.
//
// Memory of a frame of N set-up triangles (records; a clipped triangle may
// give several), B of them inside one 8x8 block, touching E (tile, triangle)
// pairs in total, over R (chunk, tile) pairs and T tiles, all kept and
// reused by later frames:
//   (N - B) * sizeof(TriangleRecord)  (288 bytes: 3 edges of 16, pixel box
//                                16, plane origin 16, flags 8, block mask 8,
//                                6 planes of 32)
// + B * sizeof(BlockRecord)    (96 bytes: coverage mask 8, block 4, 4 unused,
//                                depth bounds 8, 6 float planes of 12)
// + N * V * 32 bytes           (draws with V varyings only: their planes, a
//                                side array beside the records; such draws
//                                keep TriangleRecords for one-block triangles)
// + E * 8 bytes                (one uint64 bin entry: tile << 32 | record)
// + R * 12 bytes + T * 8 bytes (the per-tile index built by finish_binning)
// A one-block triangle (most of a dense mesh's) takes 104 bytes, a bigger
// one 296 bytes per tile it touches and more; one that covers no pixel
// center gets no record. Both record kinds give the same pixels: a
// BlockRecord holds exactly the values the kernels would compute from the
// TriangleRecord (make_block_record).
// setup_chunk allocates nothing once the chunks' vectors have grown to the
// frame's size (they are cleared, never shrunk).
#pragma once

#include "setup/draw_setup.h"
#include "vertex/shaded_vertices.h"

#include <tessera/device.h>

#include <cstddef>
#include <memory>
#include <vector>

namespace tessera::detail {

struct TargetInfo {
    int width = 0, height = 0;  // viewport = whole framebuffer
    int tile_size = 64;         // power of two, 16..256
};

class FrameBins {
public:
    FrameBins();
    ~FrameBins();
    FrameBins(const FrameBins&) = delete;
    FrameBins& operator=(const FrameBins&) = delete;

    // Starts a frame; keeps the memory of earlier frames for reuse.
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
};

// Draws every triangle binned for `tile` into `fb` (clearing the tile first
// if asked). Tiles may be rasterized concurrently (they touch disjoint
// pixels). Adds pixels_shaded to stats. `level` selects the kernels;
// generic_kernels forces the unspecialized one (DeviceOptions).
void rasterize_tile(const FrameBins& bins, int tile, const ClearState& clear, Framebuffer& fb,
                    SimdLevel level, FrameStats& stats, bool generic_kernels = false);

}  // namespace tessera::detail
