#include "binner/frame_bins_impl.h"

#include "setup/triangle_batch.h"
#include "setup/primitive_setup.h"
#include "setup/raster_limits.h"
#include "setup/triangle_setup.h"

#include <algorithm>
#include <bit>

namespace tessera::detail {

namespace {

// Appends the (tile, record) entries of one record: every tile of its pixel
// box that is not entirely outside one of its edges (exact corner test: the
// tile's pixel center that maximizes the edge function).
void bin_record(const FrameBins::Impl& im, const TriangleRecord& r, std::uint32_t index,
                std::vector<std::uint64_t>& entries) {
    const int shift = im.tile_shift;
    const int tx0 = r.x0 >> shift, tx1 = (r.x1 - 1) >> shift;
    const int ty0 = r.y0 >> shift, ty1 = (r.y1 - 1) >> shift;
    if (tx0 == tx1 && ty0 == ty1) {
        entries.push_back((std::uint64_t(std::uint32_t(ty0 * im.tiles_x + tx0)) << 32) | index);
        return;
    }
    const int size = 1 << shift;
    for (int ty = ty0; ty <= ty1; ++ty) {
        const std::int64_t py0 = std::max(ty * size, r.y0), py1 = std::min(ty * size + size, r.y1) - 1;
        for (int tx = tx0; tx <= tx1; ++tx) {
            const std::int64_t px0 = std::max(tx * size, r.x0), px1 = std::min(tx * size + size, r.x1) - 1;
            bool outside = false;
            for (const EdgeFunction& e : r.edge) {
                const std::int64_t x = e.a > 0 ? px1 : px0, y = e.b > 0 ? py1 : py0;
                if (edge_at(e, x * kSubpixelOne, y * kSubpixelOne) < 0) {
                    outside = true;
                    break;
                }
            }
            if (!outside) entries.push_back((std::uint64_t(std::uint32_t(ty * im.tiles_x + tx)) << 32) | index);
        }
    }
}

// Room for n more blocks at block_count.
void reserve_blocks(BinChunk& ch, std::size_t n) {
    if (ch.blocks.size() < ch.block_count + n) ch.blocks.resize(std::max(ch.blocks.size() * 2, ch.block_count + n));
}

// The entry of block `index` of the chunk (one 8x8 block, so one tile:
// blocks never straddle tiles).
void bin_block(const FrameBins::Impl& im, BinChunk& ch, std::size_t index) {
    const BlockRecord& b = ch.blocks[index];
    const auto tile = std::uint32_t((b.by >> im.tile_shift) * im.tiles_x + (b.bx >> im.tile_shift));
    ch.unsorted.push_back((std::uint64_t(tile) << 32) | (kBlockRecordIndex | static_cast<std::uint32_t>(index)));
}

// Appends a block record and its entry.
void push_block(const FrameBins::Impl& im, BinChunk& ch, const BlockRecord& b) {
    reserve_blocks(ch, 1);
    ch.blocks[ch.block_count] = b;
    bin_block(im, ch, ch.block_count++);
}

// Stable counting sort of the chunk's entries by tile (O(entries + tiles);
// std::sort's O(E log E) comparisons were a tenth of the bunny's frame).
void group_by_tile(BinChunk& ch, std::size_t tiles) {
    ch.tile_cursor.assign(tiles, 0);
    for (const std::uint64_t e : ch.unsorted) ++ch.tile_cursor[std::size_t(e >> 32)];
    std::uint32_t sum = 0;
    for (std::uint32_t& c : ch.tile_cursor) {
        const std::uint32_t n = c;
        c = sum;
        sum += n;
    }
    ch.entries.resize(ch.unsorted.size());
    for (const std::uint64_t e : ch.unsorted) ch.entries[ch.tile_cursor[std::size_t(e >> 32)]++] = e;
}

}  // namespace

FrameBins::FrameBins() : impl_(std::make_unique<Impl>()) {}
FrameBins::~FrameBins() = default;

void FrameBins::begin_frame(const TargetInfo& target) {
    Impl& im = *impl_;
    im.target = target;
    im.batch_kernels = triangle_batch_kernels_for(target.setup_level == SimdLevel::Auto ? detect_simd_level()
                                                                                         : target.setup_level);
    im.tile_shift = std::countr_zero(static_cast<unsigned>(target.tile_size));
    im.tiles_x = (target.width + target.tile_size - 1) >> im.tile_shift;
    im.tiles_y = (target.height + target.tile_size - 1) >> im.tile_shift;
    im.chunk_count = 0;
    im.finalized.store(false, std::memory_order_relaxed);
}

std::size_t FrameBins::add_chunks(std::size_t n) {
    Impl& im = *impl_;
    const std::size_t first = im.chunk_count;
    im.chunk_count += n;
    while (im.chunk_pool.size() < im.chunk_count) im.chunk_pool.push_back(std::make_unique<BinChunk>());
    for (std::size_t c = first; c < im.chunk_count; ++c) {
        BinChunk& ch = *im.chunk_pool[c];
        ch.draw = nullptr;
        ch.record_count = 0;
        ch.block_count = 0;
        ch.entries.clear();
    }
    return first;
}

namespace {

// Appends the records of primitive t of a draw (setup_primitive), with room
// for a whole fan set up in place (no copy of the records).
void setup_one_primitive(const FrameBins::Impl& im, BinChunk& ch, const PrimitiveContext& ctx, std::size_t t,
                         std::size_t nv, FrameStats& stats) {
    if (ch.records.size() < ch.record_count + kMaxTrianglesPerPrimitive)
        ch.records.resize(std::max(ch.records.size() * 2, ch.record_count + kMaxTrianglesPerPrimitive));
    if (ch.varying_planes.size() < ch.records.size() * nv) ch.varying_planes.resize(ch.records.size() * nv);
    TriangleRecord* out = ch.records.data() + ch.record_count;
    AttributePlane* out_varyings = nv ? ch.varying_planes.data() + ch.record_count * nv : nullptr;
    const int n = setup_primitive(ctx, t, out, stats, out_varyings);
    int kept = 0;  // pieces that stay TriangleRecords, moved down over the block ones
    for (int i = 0; i < n; ++i) {
        // Draws with varyings keep TriangleRecords (their side array is
        // indexed like the records), so no piece moves.
        if (nv == 0 && (out[i].flags & kTriangleBlockMask)) {
            push_block(im, ch, make_block_record(out[i]));
            continue;
        }
        if (kept != i) out[kept] = out[i];
        bin_record(im, out[kept], static_cast<std::uint32_t>(ch.record_count + std::size_t(kept)), ch.unsorted);
        ++kept;
    }
    ch.record_count += std::size_t(kept);
}

// Triangles [t, t + count) of a draw without varyings, classified in SIMD
// lanes first (triangle_batch.h), small ones set up in lanes too: the same
// pixels, counts and order as setup_one_primitive for each.
// Returns how many of them the lanes decided (the others took
// setup_one_primitive).
int setup_triangle_batch(const FrameBins::Impl& im, BinChunk& ch, const PrimitiveContext& ctx,
                         const TriangleBatchInputs& inputs, std::size_t t, int count, TriangleBatch& batch,
                         FrameStats& stats) {
    const PrimitiveStream& prims = ctx.draw->primitives;
    for (int i = 0; i < count; ++i) {
        const std::array<std::uint32_t, 3> idx = triangle_vertices(prims, t + std::size_t(i));
        for (int k = 0; k < 3; ++k) batch.v[k][i] = static_cast<std::int32_t>(idx[k]);
    }
    im.batch_kernels.classify(inputs, count, batch);
    // The small triangles' blocks go in place; blocks of the per-triangle
    // path come after them.
    reserve_blocks(ch, 4 * std::size_t(count));
    std::size_t next_block = ch.block_count;
    ch.block_count += std::size_t(im.batch_kernels.small_blocks(inputs, count, batch, ch.blocks.data() + next_block));
    int decided = count;
    for (int i = 0; i < count; ++i) {
        switch (batch.kind[i]) {
            case kTriangleCulled: ++stats.triangles_culled; break;
            case kTriangleNoPixels: ++stats.triangles_drawn; break;
            case kTriangleSmall:
                ++stats.triangles_drawn;
                for (int k = 0; k < batch.blocks[i]; ++k) bin_block(im, ch, next_block++);
                break;
            default:
                setup_one_primitive(im, ch, ctx, t + std::size_t(i), 0, stats);
                --decided;
                break;
        }
    }
    return decided;
}

}  // namespace

void FrameBins::setup_chunk(std::size_t chunk, const DrawSetup& draw, const ShadedVertices& verts,
                            std::size_t tri_begin, std::size_t tri_end, FrameStats& stats) {
    Impl& im = *impl_;
    BinChunk& ch = *im.chunk_pool[chunk];
    ch.draw = &draw;
    ch.record_count = 0;
    ch.block_count = 0;
    ch.unsorted.clear();
    const PrimitiveContext ctx = make_primitive_context(draw, verts, im.target.width, im.target.height);
    stats.triangles_in += tri_end - tri_begin;
    const std::size_t nv = std::size_t(verts.varyings.count);
    // Batches need the per-vertex outcodes and window positions, and
    // BlockRecords (no varyings); their planes know no polygon offset.
    if (im.target.triangle_batches && nv == 0 && verts.outcode && is_triangle_primitive(draw.primitives.primitive) &&
        !draw.polygon_offset.fill) {
        const TriangleBatchInputs inputs = make_batch_inputs(ctx);
        TriangleBatch batch;
        // Where the lanes decide almost nothing (triangles bigger than 8x8
        // pixels, or clipped), classifying is wasted: the next kSkip
        // batches' worth go straight to setup_one_primitive (the same
        // records either way), then the lanes try again.
        constexpr int kSkip = 7;
        int skip = 0;
        for (std::size_t t = tri_begin; t < tri_end; t += kTriangleBatch) {
            const int count = int(std::min<std::size_t>(kTriangleBatch, tri_end - t));
            if (skip > 0) {
                --skip;
                for (int i = 0; i < count; ++i) setup_one_primitive(im, ch, ctx, t + std::size_t(i), 0, stats);
                continue;
            }
            if (8 * setup_triangle_batch(im, ch, ctx, inputs, t, count, batch, stats) < count) skip = kSkip;
        }
    } else {
        for (std::size_t t = tri_begin; t < tri_end; ++t) setup_one_primitive(im, ch, ctx, t, nv, stats);
    }
    group_by_tile(ch, std::size_t(im.tiles_x) * std::size_t(im.tiles_y));
}

std::size_t FrameBins::chunk_bytes(std::size_t chunk) const {
    const BinChunk& ch = *impl_->chunk_pool[chunk];
    const std::size_t nv = ch.draw ? std::size_t(ch.draw->varyings.count) : 0;
    return ch.record_count * (sizeof(TriangleRecord) + nv * sizeof(AttributePlane)) +
           ch.block_count * sizeof(BlockRecord) + (ch.entries.size() + ch.unsorted.size()) * sizeof(std::uint64_t);
}

void FrameBins::Impl::finalize() {
    std::lock_guard<std::mutex> lock(finalize_mutex);
    if (finalized.load(std::memory_order_relaxed)) return;
    const std::size_t tiles = std::size_t(tiles_x) * std::size_t(tiles_y);
    tile_begin.assign(tiles + 1, 0);
    load.assign(tiles, 0);
    // Pass 1: runs and triangles per tile.
    for (std::size_t c = 0; c < chunk_count; ++c) {
        const std::vector<std::uint64_t>& e = chunk_pool[c]->entries;
        for (std::size_t i = 0; i < e.size();) {
            const std::uint32_t tile = std::uint32_t(e[i] >> 32);
            std::size_t j = i + 1;
            while (j < e.size() && std::uint32_t(e[j] >> 32) == tile) ++j;
            ++tile_begin[tile + 1];
            load[tile] += std::uint32_t(j - i);
            i = j;
        }
    }
    for (std::size_t t = 0; t < tiles; ++t) tile_begin[t + 1] += tile_begin[t];
    runs.resize(tile_begin[tiles]);
    // Pass 2: fill, chunks in index (= submission) order. `load` is reused as
    // the write cursor and rebuilt from the runs afterwards.
    std::vector<std::uint32_t>& cursor = load;
    for (std::size_t t = 0; t < tiles; ++t) cursor[t] = tile_begin[t];
    for (std::size_t c = 0; c < chunk_count; ++c) {
        const std::vector<std::uint64_t>& e = chunk_pool[c]->entries;
        for (std::size_t i = 0; i < e.size();) {
            const std::uint32_t tile = std::uint32_t(e[i] >> 32);
            std::size_t j = i + 1;
            while (j < e.size() && std::uint32_t(e[j] >> 32) == tile) ++j;
            runs[cursor[tile]++] = TileRun{std::uint32_t(c), std::uint32_t(i), std::uint32_t(j)};
            i = j;
        }
    }
    for (std::size_t t = 0; t < tiles; ++t) {
        std::uint32_t n = 0;
        for (std::uint32_t k = tile_begin[t]; k < tile_begin[t + 1]; ++k) n += runs[k].end - runs[k].begin;
        load[t] = n;
    }
    finalized.store(true, std::memory_order_release);
}

void FrameBins::finish_binning() const {
    if (!impl_->finalized.load(std::memory_order_acquire)) impl_->finalize();
}

const TargetInfo& FrameBins::target() const { return impl_->target; }
int FrameBins::tiles_x() const { return impl_->tiles_x; }
int FrameBins::tiles_y() const { return impl_->tiles_y; }

std::size_t FrameBins::tile_load(int tile) const {
    finish_binning();
    return impl_->load[static_cast<std::size_t>(tile)];
}

}  // namespace tessera::detail
