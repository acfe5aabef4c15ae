// FrameBins' storage (see frame_bins.h for the memory budget).
//
// Per chunk (filled by one task, no locks): the triangle records and the
// (tile, record) bin entries, grouped by tile at the end of setup_chunk. After
// setup, finalize() builds one index over all chunks: for every tile the
// list of (chunk, entry range) runs in chunk order, so a tile replays its
// triangles in submission order (pipeline.md 7). Everything is kept in
// vectors that are cleared, never shrunk, so steady-state frames allocate
// nothing.
#pragma once

#include "binner/frame_bins.h"
#include "setup/triangle_batch.h"
#include "setup/triangle_record.h"

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

namespace tessera::detail {

struct BinChunk {
    const DrawSetup* draw = nullptr;
    // records[0, record_count) are this frame's; the vector only grows (its
    // size is a high-water mark, so setup writes records in place).
    std::vector<TriangleRecord> records;
    std::size_t record_count = 0;
    // One-block triangles in their compact form (entries name them with
    // kBlockRecordIndex, raster_kernels.h): blocks[0, block_count), the
    // vector's size a high-water mark like records' (batches write in place).
    std::vector<BlockRecord> blocks;
    std::size_t block_count = 0;
    // Side array of the draw's varyings (shaded_vertices.h): the planes of
    // records[i] are varying_planes[i * n .. (i + 1) * n), n =
    // draw->varyings.count; grows like records, unused without varyings.
    std::vector<AttributePlane> varying_planes;
    // (tile << 32) | record index; grouped by tile after setup by a stable
    // counting sort, so the records of one tile stay in submission order.
    std::vector<std::uint64_t> entries;
    std::vector<std::uint64_t> unsorted;     // entries in binning order (scratch)
    std::vector<std::uint32_t> tile_cursor;  // counting sort: entries per tile, then write positions
};

// A run of entries of one chunk that belong to one tile.
struct TileRun {
    std::uint32_t chunk;
    std::uint32_t begin, end;  // into BinChunk::entries
};

struct FrameBins::Impl {
    TargetInfo target;
    int tiles_x = 0, tiles_y = 0;
    int tile_shift = 6;  // log2(tile_size)
    TriangleBatchKernels batch_kernels;  // of target.setup_level

    std::vector<std::unique_ptr<BinChunk>> chunk_pool;  // grows only; [0, chunk_count) in use
    std::size_t chunk_count = 0;

    // Built by finalize(): runs of tile t are runs[tile_begin[t] .. tile_begin[t+1]).
    std::vector<std::uint32_t> tile_begin;
    std::vector<TileRun> runs;
    std::vector<std::uint32_t> load;  // triangles per tile

    std::mutex finalize_mutex;
    std::atomic<bool> finalized{false};

    void finalize();  // idempotent, thread-safe
};

}  // namespace tessera::detail
