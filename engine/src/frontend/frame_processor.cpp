#include "frontend/frame_processor.h"

#include "framebuffer/pixel_formats.h"
#include "raster/raster_kernels.h"
#include "setup/assembly.h"
#include "setup/draw_reject.h"
#include "setup/draw_setup.h"
#include "setup/viewport.h"
#include "setup/window_vertices.h"
#include "vertex/varyings.h"
#include "vertex/vertex_kernels.h"

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/parallel_invoke.h>
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <new>
#include <string>

namespace tessera::detail {

namespace {

// Work granularity. Vertex blocks are a multiple of kVertexPad (the kernels'
// contract); triangle chunks are large enough that per-chunk bin overhead
// (one counting sort over the tiles) stays small against the setup work.
constexpr std::size_t kVerticesPerBlock = 1024;
constexpr std::size_t kTrianglesPerChunk = 2048;
static_assert(kVerticesPerBlock % kVertexPad == 0);

// Bins of a drawn one-block triangle (BlockRecord and its two entries): the
// least a batch step expects per triangle, so a frame of culled triangles
// does not make the next step's estimate zero.
constexpr double kMinBinBytesPerTriangle = 112.0;
// First guess before anything was measured: a 288-byte record in two tiles.
constexpr double kInitialBinBytesPerTriangle = 320.0;

struct DrawWork {
    const Draw* draw = nullptr;
    ShadedVertices verts;
    DrawSetup setup;
    VertexInput input;
    VertexUniforms uniforms;
    WindowParams window;
    std::size_t chunk_count = 0;
    std::size_t triangles = 0;
    int vertex_arena = -1;  // which of FrameProcessor::vertex_arenas_ holds verts; -1: not shaded
    bool rejected = false;  // bounding box outside the view volume: not shaded, not set up
};

// Chunk `index` of draw `draw`: its triangles [index, index + 1) * kTrianglesPerChunk.
struct ChunkRef {
    std::uint32_t draw;
    std::uint32_t index;
};

std::size_t vertex_blocks(const DrawWork& w) { return (w.verts.count + kVerticesPerBlock - 1) / kVerticesPerBlock; }

float* alloc_floats(Arena& arena, std::size_t n) { return arena.allocate_array<float>(n); }

// The arrays a draw's vertex stage writes, as its uniforms and varyings say.
void allocate_outputs(Arena& arena, const VertexUniforms& u, const VaryingLayout& varyings, std::size_t vertex_count,
                      ShadedVertices& v) {
    const std::size_t n = padded_vertex_count(vertex_count);
    v.count = vertex_count;
    for (float*& p : v.clip) p = alloc_floats(arena, n);
    for (float*& p : v.front) p = alloc_floats(arena, n);
    if (u.two_sided && !u.phong)  // Phong lights back faces in the raster
        for (float*& p : v.back) p = alloc_floats(arena, n);
    for (int i = 0; i < u.clip_plane_count; ++i) v.clip_dist[i] = alloc_floats(arena, n);
    v.outcode = arena.allocate_array<std::uint32_t>(n);
    v.window_x = arena.allocate_array<std::int32_t>(n);
    v.window_y = arena.allocate_array<std::int32_t>(n);
    v.window_z = alloc_floats(arena, n);
    v.varyings = varyings;
    for (int i = 0; i < v.varyings.count; ++i) v.varying[i] = alloc_floats(arena, n);
}

DrawSetup make_draw_setup(const Draw& draw, std::uint32_t index) {
    const DrawState& s = draw.state;
    DrawSetup d;
    d.draw_index = index;
    d.primitives.primitive = draw.mesh.primitive;
    d.primitives.indices = draw.mesh.indices;
    d.primitives.element_count = draw.mesh.indices ? draw.mesh.index_count : draw.mesh.vertex_count;
    d.cull_face = s.cull_face;
    d.front_face = s.front_face;
    d.shade_model = s.shade_model;
    d.two_sided = s.lighting && s.light_model.two_sided && is_triangle_primitive(draw.mesh.primitive);
    d.clip_plane_count = s.clip_plane_count;
    d.depth_test = s.depth_test;
    d.depth_func = s.depth_func;
    d.depth_write = s.depth_write;
    d.blend = s.blend;
    d.blend_src = s.blend_src;
    d.blend_dst = s.blend_dst;
    d.color_mask = s.color_mask;
    d.logic_op_enabled = s.logic_op_enabled;
    d.logic_op = s.logic_op;
    d.stencil = s.stencil;
    d.stencil.ref = std::clamp(s.stencil.ref, 0, 255);
    d.polygon_offset = s.polygon_offset;
    d.polygon_offset.fill = s.polygon_offset.fill && is_triangle_primitive(draw.mesh.primitive);
    d.viewport = s.viewport;
    d.varyings = varying_layout_of(s);
    d.fog = s.fog;
    d.fog.color = glm::clamp(s.fog.color, 0.0f, 1.0f);
    d.alpha_test = s.alpha_test;
    d.scissor = s.scissor;
    d.point_size = whole_pixels(s.point_size);
    d.line_width = whole_pixels(s.line_width);
    return d;
}

// Points and lines are lit with the front material only (no back colors).
DrawState lit_state(const Draw& draw) {
    DrawState s = draw.state;
    if (!is_triangle_primitive(draw.mesh.primitive)) s.light_model.two_sided = false;
    return s;
}

void add(FrameStats& into, const FrameStats& s) {
    into.triangles_in += s.triangles_in;
    into.triangles_dropped += s.triangles_dropped;
    into.triangles_culled += s.triangles_culled;
    into.triangles_clipped += s.triangles_clipped;
    into.triangles_rejected += s.triangles_rejected;
    into.triangles_drawn += s.triangles_drawn;
    into.pixels_shaded += s.pixels_shaded;
}

}  // namespace

struct FrameProcessor::FrameWork {
    Framebuffer* target = nullptr;
    TargetInfo target_info;
    VertexKernels kernels;
    WindowVerticesFn window_vertices = nullptr;
    DrawWork* work = nullptr;
    ChunkRef* chunks = nullptr;  // every chunk of the frame, in submission order
    std::size_t chunk_total = 0;
    std::size_t next_chunk = 0;  // first chunk not yet set up
    ClearState first_clear;      // the frame's clear, for its first batch
    ClearState later_clear;      // no clear
    std::uint64_t batches = 0;
    std::uint64_t batch_bin_bytes_max = 0;

    std::size_t chunk_triangles(std::size_t c) const {
        const std::size_t begin = std::size_t(chunks[c].index) * kTrianglesPerChunk;
        return std::min(kTrianglesPerChunk, work[chunks[c].draw].triangles - begin);
    }
};

FrameProcessor::FrameProcessor(SimdLevel level, int tile_size, const DeviceOptions& options)
    : level_(level), tile_size_(tile_size), generic_kernels_(options.generic_kernels), knobs_(options),
      bin_bytes_per_triangle_(kInitialBinBytesPerTriangle) {
    knobs_.arena = nullptr;  // not ours to keep
}

FrameStats& FrameProcessor::local_stats() {
    const int slot = tbb::this_task_arena::current_thread_index();
    return stats_slots_[slot >= 0 && std::size_t(slot) < stats_slots_.size() ? std::size_t(slot) : 0].stats;
}

void FrameProcessor::run(const Frame& frame, Framebuffer& target, FrameStats& stats, bool kernel_names) {
    arena_.reset();
    // Slot 0 doubles as the fallback for a thread without an arena slot; it
    // is only written from inside the arena, where every thread has one.
    const std::size_t slots = std::size_t(tbb::this_task_arena::max_concurrency()) + 1;
    if (stats_slots_.size() < slots) stats_slots_.resize(slots);
    for (StatsSlot& s : stats_slots_) s.stats = FrameStats{};
    FrameWork fw;
    fw.target = &target;
    fw.target_info = TargetInfo{target.width(), target.height(), tile_size_, level_};
    fw.kernels = knobs_.precise_reference ? vertex_kernels_reference() : vertex_kernels_for(level_);
    fw.window_vertices = window_vertices_for(level_);

    // Per-draw records live in the arena (no allocation once warmed up).
    const std::size_t draw_count = frame.draws.size();
    DrawWork* work = arena_.allocate_array<DrawWork>(draw_count ? draw_count : 1);
    fw.work = work;
    for (std::size_t d = 0; d < draw_count; ++d) {
        const Draw& draw = frame.draws[d];
        DrawWork* w = new (&work[d]) DrawWork{};
        w->draw = &draw;
        w->setup = make_draw_setup(draw, static_cast<std::uint32_t>(d));
        w->setup.affine = knobs_.interpolation == Interpolation::Affine;
        w->setup.subpixel_bits = knobs_.subpixel_bits;
        w->triangles = primitive_count(w->setup.primitives);
        const bool outside_viewport = draw_outside_viewport(draw, target.width(), target.height());
        const bool outside_view = !outside_viewport && draw_outside_view(draw);
        w->rejected = outside_viewport || outside_view || draw_outside_scissor(draw, target.width(), target.height());
        if (w->rejected) {
            // The same counts as if every triangle had been rejected by its outcodes.
            ++stats.draws_rejected;
            stats.triangles_in += w->triangles;
            stats.triangles_clipped += w->triangles;
            stats.triangles_rejected += w->triangles;
            w->triangles = 0;
            if (kernel_names)
                stats.draw_kernels.emplace_back(outside_viewport ? "rejected: viewport outside the framebuffer"
                                                : outside_view   ? "rejected: bounding box outside the frustum"
                                                                 : "rejected: bounding box outside the scissor");
            continue;
        }
        w->uniforms = make_vertex_uniforms(lit_state(draw));
        w->uniforms.force_generic = generic_kernels_;
        w->window = make_window_params(draw.state.clip_plane_count,
                                       resolve_viewport(draw.state.viewport, target.width(), target.height()),
                                       target.width(), target.height(), knobs_.subpixel_bits);
        w->uniforms.fast_rsqrt = knobs_.fast_rsqrt;
        w->uniforms.fast_pow = knobs_.fast_pow;
        if (w->uniforms.phong) w->setup.phong = &w->uniforms;  // the raster lights per pixel
        w->input = VertexInput{draw.mesh.positions, draw.mesh.normals, draw.mesh.colors, draw.mesh.texcoords};
        if (draw.state.texture_unit.texture)
            w->setup.sampler = new (arena_.allocate_array<SamplerUniforms>(1))
                SamplerUniforms(make_sampler_uniforms(draw.state.texture_unit));
        if (kernel_names) {
            const std::string vertex = knobs_.precise_reference
                                           ? std::string("reference_double")
                                           : std::string(vertex_kernel_name(w->uniforms)) + vertex_math_name(w->uniforms);
            stats.draw_kernels.push_back(
                "vertex=" + vertex + " " +
                raster_kernel_name(pixel_state_of(w->setup, target.depth() != nullptr, target.stencil() != nullptr),
                                   generic_kernels_));
        }
    }

    // Chunks are numbered in submission order, which is the order the
    // batches take them in and every tile replays them in. A draw without
    // triangles has no chunk and is never shaded.
    for (std::size_t d = 0; d < draw_count; ++d) {
        DrawWork& w = work[d];
        w.chunk_count = (w.triangles + kTrianglesPerChunk - 1) / kTrianglesPerChunk;
        fw.chunk_total += w.chunk_count;
    }
    fw.chunks = arena_.allocate_array<ChunkRef>(fw.chunk_total ? fw.chunk_total : 1);
    std::size_t c = 0;
    for (std::size_t d = 0; d < draw_count; ++d)
        for (std::size_t k = 0; k < work[d].chunk_count; ++k) fw.chunks[c++] = {std::uint32_t(d), std::uint32_t(k)};

    fw.first_clear.clear = frame.clear;
    for (int i = 0; i < 4; ++i) fw.first_clear.color[i] = float_to_unorm8(frame.clear_color[i]);
    fw.first_clear.depth = frame.clear_depth;
    fw.first_clear.stencil = frame.clear_stencil;
    fw.later_clear = fw.first_clear;
    fw.later_clear.clear = false;
    // Early depth bounds start from the frame's clear and are carried from
    // batch to batch (rasterize_tile).
    const std::size_t tiles = std::size_t((target.width() + tile_size_ - 1) / tile_size_) *
                              std::size_t((target.height() + tile_size_ - 1) / tile_size_);
    block_zmax_.assign(tiles * block_zmax_per_tile(tile_size_), initial_block_zmax(fw.first_clear));

    // Batch k rasterizes from bins_[k % 2] while batch k + 1 is prepared in
    // the other; the first batch always exists (it clears).
    prepare_batch(fw, 0);
    for (int slot = 0, batch = 0;; slot ^= 1, ++batch) {
        if (fw.next_chunk == fw.chunk_total) {
            rasterize_batch(fw, slot, batch == 0);
            break;
        }
        tbb::parallel_invoke([&] { rasterize_batch(fw, slot, batch == 0); }, [&] { prepare_batch(fw, slot ^ 1); });
    }

    for (const StatsSlot& s : stats_slots_) add(stats, s.stats);
    stats.batches = fw.batches;
    stats.batch_bin_bytes_max = fw.batch_bin_bytes_max;
}

void FrameProcessor::shade_new_draws(FrameWork& fw, std::size_t chunk_begin, std::size_t chunk_end,
                                     int vertex_arena) {
    // The draws whose first chunk is in the step, shaded whole (indices may
    // name any vertex): every block of every such draw is one task.
    std::size_t block_total = 0;
    for (std::size_t c = chunk_begin; c < chunk_end; ++c) {
        if (fw.chunks[c].index != 0) continue;
        DrawWork& w = fw.work[fw.chunks[c].draw];
        allocate_outputs(vertex_arenas_[vertex_arena], w.uniforms, w.setup.varyings, w.draw->mesh.vertex_count, w.verts);
        w.vertex_arena = vertex_arena;
        block_total += vertex_blocks(w);
    }
    if (block_total == 0) return;
    struct VertexBlock { std::uint32_t draw; std::uint32_t block; };
    VertexBlock* blocks = arena_.allocate_array<VertexBlock>(block_total);
    std::size_t b = 0;
    for (std::size_t c = chunk_begin; c < chunk_end; ++c) {
        if (fw.chunks[c].index != 0) continue;
        const std::uint32_t d = fw.chunks[c].draw;
        const std::size_t n = vertex_blocks(fw.work[d]);
        for (std::size_t k = 0; k < n; ++k) blocks[b++] = {d, std::uint32_t(k)};
    }
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, block_total, 1), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
            DrawWork& w = fw.work[blocks[i].draw];
            const std::size_t first = std::size_t(blocks[i].block) * kVerticesPerBlock;
            const std::size_t count = std::min(kVerticesPerBlock, w.verts.count - first);
            fw.kernels.shade_vertices(w.uniforms, w.input, first, count, w.verts);
            write_texcoords(w.input, first, count, w.verts);
            fw.window_vertices(w.window, first, count, w.verts);  // while the block is in cache
        }
    });
}

void FrameProcessor::prepare_batch(FrameWork& fw, int slot) {
    FrameBins& bins = bins_[slot];
    bins.begin_frame(fw.target_info);
    // A draw carried over from the previous batch keeps its vertices; every
    // other draw in the other arena has all its chunks set up already.
    int fresh = 0;
    if (fw.next_chunk < fw.chunk_total && fw.chunks[fw.next_chunk].index != 0)
        fresh = 1 - fw.work[fw.chunks[fw.next_chunk].draw].vertex_arena;
    vertex_arenas_[fresh].reset();

    // Steps of chunks, each sized by the bytes per triangle the previous
    // one measured to fill what is left of the budget.
    const std::size_t budget = knobs_.bin_budget_bytes;
    std::size_t bytes = 0;
    while (fw.next_chunk < fw.chunk_total && bytes < budget) {
        const double want = double(budget - bytes) / bin_bytes_per_triangle_;
        const std::size_t begin = fw.next_chunk;
        std::size_t end = begin, triangles = 0;
        do triangles += fw.chunk_triangles(end++);
        while (end < fw.chunk_total && double(triangles) < want);

        shade_new_draws(fw, begin, end, fresh);
        const std::size_t first = bins.add_chunks(end - begin);
        tbb::parallel_for(tbb::blocked_range<std::size_t>(begin, end, 1), [&](const tbb::blocked_range<std::size_t>& r) {
            FrameStats& s = local_stats();
            for (std::size_t i = r.begin(); i != r.end(); ++i) {
                const DrawWork& w = fw.work[fw.chunks[i].draw];
                const std::size_t tri_begin = std::size_t(fw.chunks[i].index) * kTrianglesPerChunk;
                bins.setup_chunk(first + (i - begin), w.setup, w.verts, tri_begin, tri_begin + fw.chunk_triangles(i), s);
            }
        });
        std::size_t step_bytes = 0;
        for (std::size_t i = 0; i < end - begin; ++i) step_bytes += bins.chunk_bytes(first + i);
        bytes += step_bytes;
        bin_bytes_per_triangle_ = std::max(kMinBinBytesPerTriangle, double(step_bytes) / double(triangles));
        fw.next_chunk = end;
    }
    ++fw.batches;
    fw.batch_bin_bytes_max = std::max<std::uint64_t>(fw.batch_bin_bytes_max, bytes);

    // Tiles to draw, heavy first so the last task to finish is short: all of
    // them when the batch clears, else those with triangles. Ties keep tile
    // order (std::sort: std::stable_sort would allocate).
    bins.finish_binning();
    std::vector<int>& order = tile_order_[slot];
    order.clear();
    const int tile_count = bins.tiles_x() * bins.tiles_y();
    const bool clears = fw.batches == 1 && fw.first_clear.clear;
    for (int t = 0; t < tile_count; ++t)
        if (clears || bins.tile_load(t) > 0) order.push_back(t);
    std::sort(order.begin(), order.end(), [&](int a, int b) {
        const std::size_t la = bins.tile_load(a), lb = bins.tile_load(b);
        return la != lb ? la > lb : a < b;
    });
}

void FrameProcessor::rasterize_batch(FrameWork& fw, int slot, bool first) {
    const FrameBins& bins = bins_[slot];
    const std::vector<int>& order = tile_order_[slot];
    const ClearState& clear = first ? fw.first_clear : fw.later_clear;
    const std::size_t zmax_per_tile = block_zmax_per_tile(tile_size_);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, order.size(), 1), [&](const tbb::blocked_range<std::size_t>& r) {
        FrameStats& s = local_stats();
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
            const int tile = order[i];
            rasterize_tile(bins, tile, clear, *fw.target, level_, s, generic_kernels_,
                           block_zmax_.data() + std::size_t(tile) * zmax_per_tile);
        }
    });
}

}  // namespace tessera::detail
