// Batched triangle setup (setup/triangle_batch.h) against the per-triangle
// path (setup_primitive): the same pixels and the same counts for every kind
// of triangle a batch mixes (small ones of every size and position, ones
// the lanes must hand over, culled, empty, non-finite), at every SIMD level
// and under every state that changes setup's decisions.
#include "raster_harness.h"
#include "support/expect_stats.h"

#include "binner/frame_bins_impl.h"
#include "setup/primitive_setup.h"
#include "setup/triangle_batch.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <random>
#include <string>

namespace tessera {
namespace {

constexpr int kW = 203, kH = 117;  // odd sizes: no accidental alignment with blocks or tiles

struct Case {
    CullFace cull = CullFace::None;
    FrontFace front = FrontFace::CCW;
    ShadeModel shade = ShadeModel::Smooth;
    bool two_sided = false;
    Primitive primitive = Primitive::Triangles;
    bool indexed = true;
    int subpixel_bits = 8;
    bool affine = false;
    bool scissor = false;
    CompareFunc depth = CompareFunc::Less;
};

// Triangles of a dense mesh and everything that may sit beside them in one
// batch: sub-pixel to 12-pixel triangles anywhere on and around the screen
// (empty, one block, straddling 2 or 4 blocks, bigger than 8 x 8), slivers,
// long triangles whose clipped box is small (extents on both sides of the
// int32 bound), and vertices behind the eye, beyond the guard band or not
// finite.
struct Mesh {
    test::VertexSoup soup;
    std::vector<std::uint32_t> indices;
};

Mesh make_mesh(std::uint32_t seed, bool two_sided) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    Mesh m;
    m.soup.two_sided = two_sided;
    const auto color = [&] { return glm::vec4(u(rng), u(rng), u(rng), 0.5f + 0.5f * u(rng)); };
    const auto add = [&](float x, float y, float z, float w) {
        const glm::vec4 c = color();
        const std::uint32_t i = m.soup.add_window(x, y, z, w, kW, kH, c);
        m.soup.a[8 + 0][i] = 1.0f - c.r;  // back colors differ from the front ones
        return i;
    };
    for (int t = 0; t < 4000; ++t) {
        const int kind = int(rng() % 16);
        const float cx = -8.0f + (kW + 16.0f) * u(rng), cy = -8.0f + (kH + 16.0f) * u(rng);
        float size = kind < 10 ? 0.3f + 5.0f * u(rng) : kind < 13 ? 12.0f * u(rng) : 0.0f;
        if (kind == 13) size = 40.0f + 50.0f * u(rng);  // about the 64-pixel extent bound, over a corner
        for (int i = 0; i < 3; ++i) {
            const float w = 0.5f + 2.0f * u(rng);
            if (kind == 14 && i == 2) {  // one vertex needs clipping or is dropped
                const float bad[] = {std::numeric_limits<float>::quiet_NaN(), -1.0f, 1e-31f, 1e9f};
                const float b = bad[rng() % 4];
                m.indices.push_back(m.soup.add({b * w, 0.5f * w, 0.0f, b > 1e8f ? w : b}, color()));
                continue;
            }
            const float x = kind == 13 ? (i == 0 ? 2.0f : -size) : cx + size * (u(rng) - 0.5f);
            const float y = kind == 13 ? (i == 1 ? 2.0f : -size * u(rng)) : cy + size * (u(rng) - 0.5f);
            if (kind == 15 && i == 2) {  // a sliver: the third vertex on the line of the first two
                const std::uint32_t a = m.indices[m.indices.size() - 2], b = m.indices.back();
                const float mx = 0.5f * (m.soup.a[0][a] / m.soup.a[3][a] + m.soup.a[0][b] / m.soup.a[3][b]);
                const float my = 0.5f * (m.soup.a[1][a] / m.soup.a[3][a] + m.soup.a[1][b] / m.soup.a[3][b]);
                m.indices.push_back(m.soup.add({mx * w, my * w, 0.1f * w, w}, color()));
                continue;
            }
            m.indices.push_back(add(x, y, u(rng), w));
        }
    }
    return m;
}

FrameStats render(Mesh& m, const Case& c, SimdLevel level, bool batches, std::size_t chunk, Framebuffer& fb) {
    test::TestDraw d;
    d.verts = &m.soup;
    if (c.indexed) d.indices = m.indices;
    d.setup.primitives.primitive = c.primitive;
    d.setup.cull_face = c.cull;
    d.setup.front_face = c.front;
    d.setup.shade_model = c.shade;
    d.setup.subpixel_bits = c.subpixel_bits;
    d.setup.affine = c.affine;
    d.setup.depth_func = c.depth;
    if (c.scissor) d.setup.scissor = Scissor{true, 13, 9, 150, 61};
    d.setup.blend = BlendMode::Alpha;  // overlaps show in the colors, in submission order
    std::vector<test::TestDraw> draws{d};
    test::RenderOptions o;
    o.level = level;
    o.triangle_batches = batches;
    o.chunk_triangles = chunk;
    o.tile_size = 32;
    return test::render(fb, draws, o);
}

// Draws the mesh on the per-triangle path, then batched at every level and
// chunk size, and checks the same bytes and counts. Returns the
// per-triangle path's counts.
FrameStats expect_batches_draw_the_same(Mesh& mesh, const Case& c, std::initializer_list<std::size_t> chunks) {
    Framebuffer expected(kW, kH);
    const FrameStats want = render(mesh, c, SimdLevel::Scalar, false, 700, expected);
    for (SimdLevel level : test::supported_levels())
        for (std::size_t chunk : chunks) {
            SCOPED_TRACE("level " + std::to_string(int(level)) + " chunk " + std::to_string(chunk));
            Framebuffer got(kW, kH);
            const FrameStats s = render(mesh, c, level, true, chunk, got);
            test::expect_same_triangle_counts(s, want);
            EXPECT_EQ(s.pixels_shaded, want.pixels_shaded);
            EXPECT_TRUE(test::bytes(got) == test::bytes(expected));
            if (::testing::Test::HasFailure()) return want;
        }
    return want;
}

// A mesh's draw as setup sees it: the shaded vertices with their outcodes
// and window positions.
struct SetupInput {
    detail::DrawSetup draw;
    detail::ShadedVertices verts;
    test::WindowVertexArrays window;

    explicit SetupInput(Mesh& mesh) {
        draw.primitives = test::primitive_stream(Primitive::Triangles, mesh.indices, mesh.soup.count);
        verts = mesh.soup.view();
        window.attach(verts);
        detail::window_vertices_for(SimdLevel::Scalar)(detail::make_window_params(0, kW, kH), 0, verts.count, verts);
    }
    SetupInput(const SetupInput&) = delete;  // verts points into window
    SetupInput& operator=(const SetupInput&) = delete;
};

// The records of the whole draw set up in one chunk, batched or not.
struct ChunkCounts {
    std::size_t blocks = 0, records = 0;
};
ChunkCounts set_up_in_one_chunk(const SetupInput& in, bool batched) {
    detail::FrameBins bins;
    bins.begin_batch(detail::TargetInfo{kW, kH, 64, SimdLevel::Auto, batched});
    const std::size_t first = bins.add_chunks(1);
    FrameStats stats;
    bins.setup_chunk(first, in.draw, in.verts, 0, detail::primitive_count(in.draw.primitives), stats);
    const detail::BinChunk& ch = *bins.impl().chunk_pool[first];
    return ChunkCounts{ch.block_count, ch.record_count};
}

TEST(SetupBatch, BatchesDrawThePerTrianglePathsPixelsAndCounts) {
    const Case cases[] = {
        {},
        {.cull = CullFace::Back},
        {.cull = CullFace::Front, .front = FrontFace::CW, .shade = ShadeModel::Flat},
        {.cull = CullFace::FrontAndBack},
        {.two_sided = true},
        {.front = FrontFace::CW, .two_sided = true, .indexed = false},
        {.shade = ShadeModel::Flat, .primitive = Primitive::TriangleStrip},
        {.primitive = Primitive::TriangleFan, .indexed = false},
        {.subpixel_bits = 4},
        {.affine = true},
        {.scissor = true},
        {.depth = CompareFunc::Always},
    };
    std::uint32_t seed = 3;
    for (const Case& c : cases) {
        SCOPED_TRACE("case seed " + std::to_string(seed));
        Mesh mesh = make_mesh(seed++, c.two_sided);
        const FrameStats want = expect_batches_draw_the_same(mesh, c, {5, 700});  // tails and whole batches
        if (::testing::Test::HasFailure()) return;
        // The mix has every kind of triangle.
        if (c.cull != CullFace::FrontAndBack) {
            EXPECT_GT(want.triangles_drawn, 1000u);
            EXPECT_GT(want.pixels_shaded, 1000u);
        }
        if (c.cull != CullFace::None) {
            EXPECT_GT(want.triangles_culled, 500u);
        }
        EXPECT_GT(want.triangles_dropped, 0u);
        EXPECT_GT(want.triangles_clipped, want.triangles_rejected);
    }
}

// The batches really take the triangles: a dense mesh's small triangles
// become BlockRecords (also those straddling blocks, which the per-triangle
// path keeps as TriangleRecords), and only the others are set up one by one.
TEST(SetupBatch, SmallTrianglesBecomeBlockRecords) {
    Mesh mesh = make_mesh(11, false);
    const SetupInput in(mesh);
    const ChunkCounts per_triangle = set_up_in_one_chunk(in, false), batched = set_up_in_one_chunk(in, true);
    EXPECT_GT(per_triangle.blocks, 500u);
    EXPECT_GT(per_triangle.records, 200u);
    EXPECT_GT(batched.blocks, per_triangle.blocks + 300);    // the straddling ones, in 2 or 4 pieces
    EXPECT_LT(batched.records, per_triangle.records / 2);  // bigger boxes and handed-over triangles
    EXPECT_GT(batched.records, 100u);
}

// A run of triangles bigger than 8x8 pixels makes the batches hand the
// next ones straight to the per-triangle path; small triangles after it are
// classified in lanes again. Either way the same pixels and counts.
TEST(SetupBatch, BigTrianglesSkipTheLanesAndSmallOnesBringThemBack) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    Mesh mesh;
    for (int part = 0; part < 3; ++part)  // big, small, big
        for (int t = 0; t < 1500; ++t) {
            const float size = part == 1 ? 0.5f + 4.0f * u(rng) : 20.0f + 20.0f * u(rng);
            const float cx = kW * u(rng), cy = kH * u(rng);
            for (int i = 0; i < 3; ++i)
                mesh.indices.push_back(mesh.soup.add_window(cx + size * (u(rng) - 0.5f), cy + size * (u(rng) - 0.5f),
                                                            u(rng), 1.0f + u(rng), kW, kH,
                                                            glm::vec4(u(rng), u(rng), u(rng), 0.7f)));
        }
    expect_batches_draw_the_same(mesh, Case{}, {100000});
    // The small middle part was classified in lanes: its straddling
    // triangles became several BlockRecords, which the per-triangle path
    // keeps as TriangleRecords.
    const SetupInput in(mesh);
    EXPECT_GT(set_up_in_one_chunk(in, true).blocks, set_up_in_one_chunk(in, false).blocks + 50);
}

// The lanes' BlockRecords are bit for bit those of the per-triangle record
// (setup_primitive) cut into its blocks (make_block_record), at every level,
// smooth and flat, two-sided, affine.
TEST(SetupBatch, SmallTriangleBlocksAreThePerTriangleRecordsBlocks) {
    for (int variant = 0; variant < 4; ++variant) {
        Mesh mesh = make_mesh(21 + std::uint32_t(variant), variant == 2);
        SetupInput input(mesh);
        input.draw.shade_model = variant == 1 ? ShadeModel::Flat : ShadeModel::Smooth;
        input.draw.two_sided = variant == 2;
        input.draw.affine = variant == 3;
        const detail::PrimitiveContext ctx = detail::make_primitive_context(input.draw, input.verts, kW, kH);

        const detail::TriangleBatchInputs in = detail::make_batch_inputs(ctx);
        const std::size_t triangles = mesh.indices.size() / 3;
        std::size_t compared = 0;
        for (SimdLevel level : test::supported_levels()) {
            const detail::TriangleBatchKernels kernels = detail::triangle_batch_kernels_for(level);
            for (std::size_t first = 0; first + detail::kTriangleBatch <= triangles; first += detail::kTriangleBatch) {
                detail::TriangleBatch batch;
                for (int i = 0; i < detail::kTriangleBatch; ++i)
                    for (int k = 0; k < 3; ++k) batch.v[k][i] = std::int32_t(mesh.indices[3 * (first + i) + k]);
                kernels.classify(in, detail::kTriangleBatch, batch);
                detail::BlockRecord got[4 * detail::kTriangleBatch];
                const int made = kernels.small_blocks(in, detail::kTriangleBatch, batch, got);
                int next = 0;
                for (int i = 0; i < detail::kTriangleBatch; ++i) {
                    if (batch.kind[i] != detail::kTriangleSmall) continue;
                    detail::TriangleRecord t[detail::kMaxTrianglesPerPrimitive];
                    FrameStats stats;
                    ASSERT_EQ(detail::setup_primitive(ctx, first + std::size_t(i), t, stats), 1);
                    // t's exact coverage in each block its box overlaps.
                    int blocks = 0;
                    // Left blocks first, top first (the kernel's order).
                    for (int bx = t[0].x0 & ~7; bx < t[0].x1; bx += 8)
                        for (int by = t[0].y0 & ~7; by < t[0].y1; by += 8) {
                            std::uint64_t mask = 0;
                            for (int y = std::max(by, t[0].y0); y < std::min(by + 8, t[0].y1); ++y)
                                for (int x = std::max(bx, t[0].x0); x < std::min(bx + 8, t[0].x1); ++x) {
                                    bool in_all = true;
                                    for (const detail::EdgeFunction& e : t[0].edge)
                                        in_all = in_all && detail::edge_at(e, std::int64_t(x) * 256, std::int64_t(y) * 256) >= 0;
                                    if (in_all) mask |= std::uint64_t(1) << (8 * (y - by) + (x - bx));
                                }
                            if (!mask) continue;
                            const detail::BlockRecord want = detail::make_block_record(t[0], bx, by, mask);
                            ASSERT_LT(next, made);
                            ASSERT_EQ(std::memcmp(&want, &got[next], sizeof want), 0)
                                << "level " << int(level) << " triangle " << first + std::size_t(i) << " block " << bx
                                << "," << by;
                            ++next;
                            ++blocks;
                            ++compared;
                        }
                    ASSERT_EQ(blocks, batch.blocks[i]);
                }
                ASSERT_EQ(next, made);
            }
        }
        EXPECT_GT(compared, 1000u);
    }
}

}  // namespace
}  // namespace tessera
