// rasterize_tile (frame_bins.h): clear the tile, then replay its bins in
// submission order through the kernels chosen per draw state.
#include "binner/frame_bins_impl.h"
#include "raster/raster_kernels.h"
#include "setup/raster_limits.h"

#include <tessera/framebuffer.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace tessera::detail {

namespace {

void clear_tile(const ClearState& clear, const TileTarget& tt) {
    std::uint32_t pixel;
    std::memcpy(&pixel, clear.color, 4);
    for (int y = tt.y0; y < tt.y1; ++y) {
        auto* row = reinterpret_cast<std::uint32_t*>(tt.color + std::size_t(y) * tt.color_stride);
        std::fill(row + tt.x0, row + tt.x1, pixel);
        if (tt.depth) {
            float* d = tt.depth + std::size_t(y) * tt.depth_stride;
            std::fill(d + tt.x0, d + tt.x1, clear.depth);
        }
        if (tt.stencil) {
            std::uint8_t* s = tt.stencil + std::size_t(y) * tt.stencil_stride;
            std::fill(s + tt.x0, s + tt.x1, clear.stencil);
        }
    }
}

}  // namespace

void rasterize_tile(const FrameBins& bins, int tile, const ClearState& clear, Framebuffer& fb, SimdLevel level,
                    FrameStats& stats, bool generic_kernels, float* block_zmax) {
    bins.finish_binning();
    const FrameBins::Impl& im = bins.impl();
    const int size = 1 << im.tile_shift;
    TileTarget tt;
    tt.color = fb.color_row(0);
    tt.color_stride = fb.stride_bytes();
    tt.depth = fb.depth();
    tt.depth_stride = std::size_t(fb.width());
    tt.stencil = fb.stencil();
    tt.stencil_stride = std::size_t(fb.width());
    tt.x0 = (tile % im.tiles_x) * size;
    tt.y0 = (tile / im.tiles_x) * size;
    tt.x1 = std::min(tt.x0 + size, std::min(fb.width(), im.target.width));
    tt.y1 = std::min(tt.y0 + size, std::min(fb.height(), im.target.height));
    if (clear.clear) clear_tile(clear, tt);

    // Early depth rejection per 8x8 block (frame_bins.h): the caller's bounds
    // carried over from earlier batches, or fresh ones.
    constexpr int kBlocksPerRow = kMaxTileSize / int(kBlockSize);
    float local_zmax[kBlocksPerRow * kBlocksPerRow];
    if (tt.depth) {
        const int bw = (tt.x1 - tt.x0 + int(kBlockSize) - 1) / int(kBlockSize);
        const int bh = (tt.y1 - tt.y0 + int(kBlockSize) - 1) / int(kBlockSize);
        if (!block_zmax) {
            block_zmax = local_zmax;
            std::fill(block_zmax, block_zmax + bw * bh, initial_block_zmax(clear));
        }
        tt.block_zmax = block_zmax;
        tt.block_zmax_stride = bw;
    }

    std::uint64_t written = 0;
    const std::size_t t = static_cast<std::size_t>(tile);
    const DrawSetup* last_draw = nullptr;
    DrawTrianglesFn draw = nullptr;
    PixelState ps;
    for (std::uint32_t k = im.tile_begin[t]; k < im.tile_begin[t + 1]; ++k) {
        const TileRun& run = im.runs[k];
        const BinChunk& chunk = *im.chunk_pool[run.chunk];
        if (chunk.draw != last_draw) {  // consecutive chunks usually share a draw
            last_draw = chunk.draw;
            ps = pixel_state_of(*chunk.draw, tt.depth != nullptr, tt.stencil != nullptr);
            draw = select_draw_triangles(level, ps, generic_kernels);
        }
        const ChunkRecords records{chunk.records.data(), chunk.blocks.data(), chunk.varying_planes.data()};
        written += draw(records, chunk.entries.data() + run.begin, run.end - run.begin, ps, tt);
    }
    stats.pixels_shaded += written;
}

}  // namespace tessera::detail
