// Primitive setup has two ways to the same records: from per-vertex
// outcodes and window positions computed once after vertex shading
// (window_vertices.h, what the Device does), or per triangle from the clip
// positions (the clip path). Both must give the same records and counts,
// at every SIMD level, for every kind of triangle.
#include "raster_harness.h"
#include "support/expect_stats.h"

#include "setup/primitive_setup.h"
#include "setup/window_vertices.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace tessera {
namespace {

using detail::TriangleRecord;

constexpr int kW = 173, kH = 97;  // odd sizes: no accidental symmetry

void expect_plane_eq(const detail::AttributePlane& a, const detail::AttributePlane& b, const char* what) {
    EXPECT_EQ(a.v0, b.v0) << what;
    EXPECT_EQ(a.ddx, b.ddx) << what;
    EXPECT_EQ(a.ddy, b.ddy) << what;
    EXPECT_EQ(a.fdx, b.fdx) << what;
    EXPECT_EQ(a.fdy, b.fdy) << what;
}

void expect_record_eq(const TriangleRecord& a, const TriangleRecord& b) {
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(a.edge[i].a, b.edge[i].a);
        EXPECT_EQ(a.edge[i].b, b.edge[i].b);
        EXPECT_EQ(a.edge[i].c, b.edge[i].c);
    }
    EXPECT_EQ(a.x0, b.x0);
    EXPECT_EQ(a.y0, b.y0);
    EXPECT_EQ(a.x1, b.x1);
    EXPECT_EQ(a.y1, b.y1);
    EXPECT_EQ(a.origin_x, b.origin_x);
    EXPECT_EQ(a.origin_y, b.origin_y);
    ASSERT_EQ(a.flags, b.flags);
    if (a.flags & detail::kTriangleBlockMask) {
        EXPECT_EQ(a.block_mask, b.block_mask);
    }
    expect_plane_eq(a.z, b.z, "z");
    expect_plane_eq(a.q, b.q, "q");
    for (int k = 0; k < 4; ++k) expect_plane_eq(a.color[k], b.color[k], "color");
}

// Vertices of every kind: on screen, near the screen, beyond the guard
// band, behind the eye, across near and far, tiny w, and non-finite.
glm::vec4 random_clip(std::mt19937& rng) {
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    const float w = std::exp(3.0f * u(rng)) * (rng() % 16 == 0 ? -1.0f : 1.0f);
    switch (rng() % 12) {
        case 0: return {u(rng) * 3e4f * w, u(rng) * w, u(rng) * w, w};  // beyond the guard band in x
        case 1: return {u(rng) * w, u(rng) * 1e5f * w, u(rng) * w, w};  // in y
        case 2: return {u(rng) * w, u(rng) * w, (1.0f + 0.2f * u(rng)) * w, w};  // around far
        case 3: return {u(rng) * w, u(rng) * w, -(1.0f + 0.2f * u(rng)) * w, w};  // around near
        case 4: return {u(rng), u(rng), u(rng), 1e-31f};  // below kMinW
        case 5: {
            const float bad[] = {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                                 -std::numeric_limits<float>::infinity()};
            glm::vec4 v{u(rng) * w, u(rng) * w, u(rng) * w, w};
            v[int(rng() % 4)] = bad[rng() % 3];
            return v;
        }
        default: return {1.3f * u(rng) * w, 1.3f * u(rng) * w, 0.9f * u(rng) * w, w};
    }
}

struct Case {
    CullFace cull;
    FrontFace front;
    ShadeModel shade;
    bool two_sided;
    int planes;
    int subpixel_bits = 8;  // DeviceOptions' knobs
    bool affine = false;
};

void check_paths(SimdLevel level, const Case& c, std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    test::VertexSoup soup;
    soup.two_sided = c.two_sided;
    soup.planes = c.planes;
    std::vector<std::uint32_t> indices;
    for (int t = 0; t < 3000; ++t) {
        // Small triangles around a random vertex (one-block masks, culling of
        // tiny slivers), and triangles of three independent vertices.
        const glm::vec4 a = random_clip(rng);
        for (int i = 0; i < 3; ++i) {
            glm::vec4 p = a;
            if (t % 2 == 0 || i == 0) {
                if (i) p += glm::vec4(u(rng), u(rng), 0.0f, 0.0f) * (0.1f * std::abs(a.w));
            } else {
                p = random_clip(rng);
            }
            std::array<float, kMaxClipPlanes> dist{};
            for (int k = 0; k < c.planes; ++k) dist[std::size_t(k)] = u(rng) + 0.6f;
            const glm::vec4 col{0.5f + 0.5f * u(rng), 0.5f + 0.5f * u(rng), 0.5f + 0.5f * u(rng), 1.0f};
            indices.push_back(soup.add(p, col, glm::vec4(1.0f) - col, dist));
        }
    }
    detail::DrawSetup draw;
    draw.primitives = test::primitive_stream(Primitive::Triangles, indices, soup.count);
    draw.cull_face = c.cull;
    draw.front_face = c.front;
    draw.shade_model = c.shade;
    draw.two_sided = c.two_sided;
    draw.clip_plane_count = c.planes;
    draw.subpixel_bits = c.subpixel_bits;
    draw.affine = c.affine;

    detail::ShadedVertices slow = soup.view();
    detail::ShadedVertices fast = slow;
    test::WindowVertexArrays window;
    window.attach(fast);
    detail::window_vertices_for(level)(detail::make_window_params(c.planes, kW, kH, c.subpixel_bits), 0, fast.count,
                                       fast);

    const detail::PrimitiveContext ctx_slow = detail::make_primitive_context(draw, slow, kW, kH);
    const detail::PrimitiveContext ctx_fast = detail::make_primitive_context(draw, fast, kW, kH);
    FrameStats s_slow, s_fast;
    TriangleRecord r_slow[detail::kMaxTrianglesPerPrimitive], r_fast[detail::kMaxTrianglesPerPrimitive];
    std::size_t records = 0;
    for (std::size_t t = 0; t < detail::primitive_count(draw.primitives); ++t) {
        const int ns = detail::setup_primitive(ctx_slow, t, r_slow, s_slow);
        const int nf = detail::setup_primitive(ctx_fast, t, r_fast, s_fast);
        ASSERT_EQ(ns, nf) << "triangle " << t;
        for (int i = 0; i < ns; ++i) expect_record_eq(r_slow[i], r_fast[i]);
        records += std::size_t(ns);
        if (::testing::Test::HasFailure()) FAIL() << "triangle " << t;
    }
    test::expect_same_triangle_counts(s_slow, s_fast);
    // The mix really has every kind of triangle.
    EXPECT_GT(s_fast.triangles_dropped, 0u);
    EXPECT_GT(s_fast.triangles_rejected, 0u);
    EXPECT_GT(s_fast.triangles_clipped, s_fast.triangles_rejected);
    EXPECT_GT(records, 300u);
}

TEST(SetupPaths, PrecomputedWindowVerticesGiveTheClipPathsRecords) {
    const Case cases[] = {
        {CullFace::None, FrontFace::CCW, ShadeModel::Smooth, false, 0},
        {CullFace::Back, FrontFace::CCW, ShadeModel::Smooth, true, 0},
        {CullFace::Front, FrontFace::CW, ShadeModel::Flat, true, 2},
        {CullFace::None, FrontFace::CW, ShadeModel::Flat, false, 6},
        {CullFace::Back, FrontFace::CCW, ShadeModel::Smooth, true, 1, 4, false},  // 4-bit subpixels
        {CullFace::None, FrontFace::CCW, ShadeModel::Smooth, false, 0, 8, true},  // affine
        {CullFace::None, FrontFace::CCW, ShadeModel::Smooth, false, 0, 4, true},
    };
    for (SimdLevel level : test::supported_levels())
        for (std::size_t k = 0; k < std::size(cases); ++k) {
            SCOPED_TRACE("level " + std::to_string(int(level)) + " case " + std::to_string(k));
            check_paths(level, cases[k], std::uint32_t(17 + k));
            if (::testing::Test::HasFailure()) return;
        }
}

// Window positions and outcodes are the same bits at every level.
TEST(SetupPaths, WindowVerticesAreBitIdenticalAcrossLevels) {
    std::mt19937 rng(5);
    test::VertexSoup soup;
    soup.planes = 3;
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (int i = 0; i < 4099; ++i) soup.add(random_clip(rng), glm::vec4(1.0f), glm::vec4(0.0f), {u(rng), u(rng), u(rng)});
    std::vector<std::vector<std::uint32_t>> out;
    for (SimdLevel level : test::supported_levels()) {
        detail::ShadedVertices v = soup.view();
        test::WindowVertexArrays window;
        window.attach(v);
        // Two calls over blocks, as the frame does.
        const detail::WindowParams p = detail::make_window_params(3, 1920, 1080);
        detail::window_vertices_for(level)(p, 0, 2048, v);
        detail::window_vertices_for(level)(p, 2048, v.count - 2048, v);
        std::vector<std::uint32_t> all;
        for (std::size_t i = 0; i < v.count; ++i) {
            std::uint32_t zbits;
            std::memcpy(&zbits, &window.z[i], 4);
            all.insert(all.end(), {window.outcode[i], std::uint32_t(window.x[i]), std::uint32_t(window.y[i]), zbits});
        }
        out.push_back(all);
    }
    for (std::size_t l = 1; l < out.size(); ++l) EXPECT_EQ(out[l], out[0]) << "level index " << l;
}

}  // namespace
}  // namespace tessera
