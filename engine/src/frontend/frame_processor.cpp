#include "frontend/frame_processor.h"

#include "framebuffer/pixel_formats.h"
#include "raster/raster_kernels.h"
#include "setup/assembly.h"
#include "setup/draw_reject.h"
#include "setup/draw_setup.h"
#include "setup/window_vertices.h"
#include "vertex/varyings.h"
#include "vertex/vertex_kernels.h"

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>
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

struct DrawWork {
    ShadedVertices verts;
    DrawSetup setup;
    VertexInput input;
    VertexUniforms uniforms;
    WindowParams window;
    std::size_t first_chunk = 0;
    std::size_t chunk_count = 0;
    std::size_t triangles = 0;
    bool rejected = false;  // bounding box outside the view volume: not shaded, not set up
};

std::size_t vertex_blocks(const DrawWork& w) {
    return w.rejected ? 0 : (w.verts.count + kVerticesPerBlock - 1) / kVerticesPerBlock;
}

float* alloc_floats(Arena& arena, std::size_t n) { return arena.allocate_array<float>(n); }

void allocate_outputs(Arena& arena, const DrawState& state, std::size_t vertex_count, ShadedVertices& v) {
    const std::size_t n = padded_vertex_count(vertex_count);
    v.count = vertex_count;
    for (float*& p : v.clip) p = alloc_floats(arena, n);
    for (float*& p : v.front) p = alloc_floats(arena, n);
    if (state.lighting && state.light_model.two_sided && state.shade_model != ShadeModel::Phong)
        for (float*& p : v.back) p = alloc_floats(arena, n);
    for (int i = 0; i < state.clip_plane_count; ++i) v.clip_dist[i] = alloc_floats(arena, n);
    v.outcode = arena.allocate_array<std::uint32_t>(n);
    v.window_x = arena.allocate_array<std::int32_t>(n);
    v.window_y = arena.allocate_array<std::int32_t>(n);
    v.window_z = alloc_floats(arena, n);
    v.varyings = varying_layout_of(state);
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

FrameProcessor::FrameProcessor(SimdLevel level, int tile_size, const DeviceOptions& options)
    : level_(level), tile_size_(tile_size), generic_kernels_(options.generic_kernels), knobs_(options) {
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
    bins_.begin_frame(TargetInfo{target.width(), target.height(), tile_size_});
    const VertexKernels kernels = knobs_.precise_reference ? vertex_kernels_reference() : vertex_kernels_for(level_);
    const WindowVerticesFn window_vertices = window_vertices_for(level_);

    // Per-draw records live in the arena (no allocation once warmed up).
    const std::size_t draw_count = frame.draws.size();
    DrawWork* work = arena_.allocate_array<DrawWork>(draw_count ? draw_count : 1);
    struct VertexBlock { std::uint32_t draw; std::uint32_t block; };
    std::size_t block_total = 0;
    for (std::size_t d = 0; d < draw_count; ++d) {
        const Draw& draw = frame.draws[d];
        DrawWork* w = new (&work[d]) DrawWork{};
        w->setup = make_draw_setup(draw, static_cast<std::uint32_t>(d));
        w->setup.affine = knobs_.interpolation == Interpolation::Affine;
        w->setup.subpixel_bits = knobs_.subpixel_bits;
        w->triangles = primitive_count(w->setup.primitives);
        const bool outside_view = draw_outside_view(draw);
        w->rejected = outside_view || draw_outside_scissor(draw, target.width(), target.height());
        if (w->rejected) {
            // The same counts as if every triangle had been rejected by its outcodes.
            ++stats.draws_rejected;
            stats.triangles_in += w->triangles;
            stats.triangles_clipped += w->triangles;
            stats.triangles_rejected += w->triangles;
            w->triangles = 0;
            if (kernel_names)
                stats.draw_kernels.emplace_back(outside_view ? "rejected: bounding box outside the frustum"
                                                             : "rejected: bounding box outside the scissor");
            continue;
        }
        w->uniforms = make_vertex_uniforms(lit_state(draw));
        w->uniforms.force_generic = generic_kernels_;
        w->window = make_window_params(draw.state.clip_plane_count, target.width(), target.height(),
                                       knobs_.subpixel_bits);
        w->uniforms.fast_rsqrt = knobs_.fast_rsqrt;
        w->uniforms.fast_pow = knobs_.fast_pow;
        if (w->uniforms.phong) w->setup.phong = &w->uniforms;  // the raster lights per pixel
        w->input = VertexInput{draw.mesh.positions, draw.mesh.normals, draw.mesh.colors, draw.mesh.texcoords};
        if (draw.state.texture_unit.texture)
            w->setup.sampler = new (arena_.allocate_array<SamplerUniforms>(1))
                SamplerUniforms(make_sampler_uniforms(draw.state.texture_unit));
        allocate_outputs(arena_, lit_state(draw), draw.mesh.vertex_count, w->verts);
        block_total += vertex_blocks(*w);
        if (kernel_names) {
            const std::string vertex = knobs_.precise_reference
                                           ? std::string("reference_double")
                                           : std::string(vertex_kernel_name(w->uniforms)) + vertex_math_name(w->uniforms);
            stats.draw_kernels.push_back(
                "vertex=" + vertex + " " +
                raster_kernel_name(pixel_state_of(w->setup, target.depth() != nullptr), generic_kernels_));
        }
    }

    // 1. Vertex shading: every block of every draw is one task.
    VertexBlock* blocks = arena_.allocate_array<VertexBlock>(block_total ? block_total : 1);
    std::size_t b = 0;
    for (std::size_t d = 0; d < draw_count; ++d) {
        const std::size_t n = vertex_blocks(work[d]);
        for (std::size_t k = 0; k < n; ++k) blocks[b++] = {std::uint32_t(d), std::uint32_t(k)};
    }
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, block_total, 1), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
            DrawWork& w = work[blocks[i].draw];
            const std::size_t first = std::size_t(blocks[i].block) * kVerticesPerBlock;
            const std::size_t count = std::min(kVerticesPerBlock, w.verts.count - first);
            kernels.shade_vertices(w.uniforms, w.input, first, count, w.verts);
            write_texcoords(w.input, first, count, w.verts);
            window_vertices(w.window, first, count, w.verts);  // while the block is in cache
        }
    });

    // 2. Setup and binning: chunks are numbered in submission order, which
    // is the order every tile replays them in.
    std::size_t chunk_total = 0;
    for (std::size_t d = 0; d < draw_count; ++d) {
        DrawWork& w = work[d];
        w.chunk_count = (w.triangles + kTrianglesPerChunk - 1) / kTrianglesPerChunk;
        w.first_chunk = bins_.add_chunks(w.chunk_count);
        chunk_total += w.chunk_count;
    }
    struct ChunkRef { std::uint32_t draw; std::uint32_t index; };
    ChunkRef* chunks = arena_.allocate_array<ChunkRef>(chunk_total ? chunk_total : 1);
    std::size_t c = 0;
    for (std::size_t d = 0; d < draw_count; ++d)
        for (std::size_t k = 0; k < work[d].chunk_count; ++k) chunks[c++] = {std::uint32_t(d), std::uint32_t(k)};

    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunk_total, 1), [&](const tbb::blocked_range<std::size_t>& r) {
        FrameStats& s = local_stats();
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
            const DrawWork& w = work[chunks[i].draw];
            const std::size_t begin = std::size_t(chunks[i].index) * kTrianglesPerChunk;
            const std::size_t end = std::min(begin + kTrianglesPerChunk, w.triangles);
            bins_.setup_chunk(w.first_chunk + chunks[i].index, w.setup, w.verts, begin, end, s);
        }
    });

    bins_.finish_binning();

    // 3. Rasterization: heavy tiles first, so the last task to finish is short.
    ClearState clear;
    clear.clear = frame.clear;
    for (int i = 0; i < 4; ++i) clear.color[i] = float_to_unorm8(frame.clear_color[i]);
    clear.depth = frame.clear_depth;
    const int tile_count = bins_.tiles_x() * bins_.tiles_y();
    tile_order_.resize(static_cast<std::size_t>(tile_count));
    for (int t = 0; t < tile_count; ++t) tile_order_[static_cast<std::size_t>(t)] = t;
    std::stable_sort(tile_order_.begin(), tile_order_.end(),
                     [&](int a, int b2) { return bins_.tile_load(a) > bins_.tile_load(b2); });
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, tile_order_.size(), 1),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                          FrameStats& s = local_stats();
                          for (std::size_t i = r.begin(); i != r.end(); ++i)
                              rasterize_tile(bins_, tile_order_[i], clear, target, level_, s, generic_kernels_);
                      });

    for (const StatsSlot& s : stats_slots_) add(stats, s.stats);
}

}  // namespace tessera::detail
