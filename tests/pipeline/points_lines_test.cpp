// Points and lines through the public API: validation of sizes, lighting
// (front material, no culling, no back colors), incomplete primitives, stats.
#include <tessera/tessera.h>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace {

using tessera::Draw;
using tessera::Frame;
using tessera::FrameStats;
using tessera::Framebuffer;
using tessera::Primitive;

struct Rendered {
    std::vector<std::uint8_t> image;
    FrameStats stats;
};

Rendered render(const Draw& d, int size = 32) {
    tessera::Device device;
    Framebuffer fb(size, size);
    Frame f;
    f.draws.push_back(d);
    Rendered r;
    device.submit(f, fb, &r.stats).wait();
    r.image = fb.read_rgba8_top_down();
    return r;
}

std::size_t lit_pixels(const std::vector<std::uint8_t>& img) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < img.size(); i += 4) n += (img[i] | img[i + 1] | img[i + 2]) != 0;
    return n;
}

struct Geometry {
    std::vector<glm::vec4> positions{{-0.5f, -0.5f, 0, 1}, {0.5f, 0.3f, 0, 1}, {0.1f, 0.6f, 0, 1}, {-0.6f, 0.2f, 0, 1}};
    std::vector<glm::vec3> normals{{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    Draw draw(Primitive p, std::size_t count = 4) const {
        Draw d;
        d.mesh.primitive = p;
        d.mesh.positions = positions.data();
        d.mesh.normals = normals.data();
        d.mesh.vertex_count = count;
        d.state.lights[0].position = glm::vec4(0, 0, 1, 0);
        d.state.light_count = 1;
        return d;
    }
};

TEST(PointsLinesApi, SizesOutsideOneToSixtyFourAreErrors) {
    const Geometry g;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (float bad : {0.0f, 0.5f, 64.5f, nan, std::numeric_limits<float>::infinity()}) {
        Draw d = g.draw(Primitive::Points);
        d.state.point_size = bad;
        try {
            render(d);
            ADD_FAILURE() << "point_size " << bad << " accepted";
        } catch (const tessera::Error& e) {
            EXPECT_EQ(std::string(e.what()), "draws[0]: state.point_size must be a finite number in [1, 64]");
        }
        d = g.draw(Primitive::Lines);
        d.state.line_width = bad;
        EXPECT_THROW(render(d), tessera::Error);
    }
    Draw d = g.draw(Primitive::Lines);
    d.state.line_width = 64.0f;
    EXPECT_NO_THROW(render(d));
}

TEST(PointsLinesApi, SizesRoundToWholePixels) {
    const Geometry g;
    for (auto [size, pixels] : {std::pair{1.0f, 4u}, std::pair{1.49f, 4u}, std::pair{1.5f, 16u}, std::pair{2.4f, 16u},
                                std::pair{3.0f, 36u}}) {
        Draw d = g.draw(Primitive::Points);
        d.state.point_size = size;
        EXPECT_EQ(lit_pixels(render(d).image), pixels) << size;  // 4 points of size^2
    }
}

// Front material only: two-sided lighting gives no back colors, whichever
// way the normal faces, and culling never removes points or lines.
TEST(PointsLinesApi, LitWithTheFrontMaterialAndNeverCulled) {
    Geometry g;
    for (Primitive p : {Primitive::Points, Primitive::Lines, Primitive::LineStrip, Primitive::LineLoop}) {
        Draw one = g.draw(p);
        one.state.front_material.diffuse = glm::vec4(0.9f, 0.2f, 0.1f, 1);
        Draw two = one;
        two.state.light_model.two_sided = true;
        two.state.back_material.diffuse = glm::vec4(0, 1, 0, 1);
        two.state.cull_face = tessera::CullFace::FrontAndBack;
        const Rendered a = render(one), b = render(two);
        EXPECT_GT(lit_pixels(a.image), 0u);
        EXPECT_EQ(a.image, b.image);
        EXPECT_EQ(b.stats.triangles_culled, 0u);
    }
    // A normal facing away: the front material, lit from behind (ambient only).
    for (glm::vec3& n : g.normals) n = glm::vec3(0, 0, -1);
    Draw d = g.draw(Primitive::Points);
    d.state.light_model.two_sided = true;
    d.state.back_material.diffuse = glm::vec4(0, 1, 0, 1);
    d.state.light_model.ambient = glm::vec4(0);
    EXPECT_EQ(lit_pixels(render(d).image), 0u);
}

TEST(PointsLinesApi, IncompletePrimitivesDrawWhatIsComplete) {
    const Geometry g;
    EXPECT_EQ(render(g.draw(Primitive::Lines, 3)).stats.triangles_in, 1u);
    EXPECT_EQ(render(g.draw(Primitive::LineStrip, 1)).stats.triangles_in, 0u);
    EXPECT_EQ(render(g.draw(Primitive::LineLoop, 1)).stats.triangles_in, 0u);
    EXPECT_EQ(render(g.draw(Primitive::LineLoop, 3)).stats.triangles_in, 3u);
    EXPECT_EQ(render(g.draw(Primitive::Points, 0)).stats.triangles_in, 0u);
    EXPECT_EQ(render(g.draw(Primitive::Points, 3)).stats.triangles_drawn, 3u);
}

}  // namespace

// Fog reaches points and lines through the varyings: the eye depth |z_e| of
// a point is its own, and along a line it is interpolated perspective-
// correctly, under smooth and flat shading alike (flat fixes the color, not
// the fog).
struct FoggedScene {
    std::vector<glm::vec4> positions;
    Draw draw(Primitive p, tessera::FogMode mode) const {
        Draw d;
        d.mesh.primitive = p;
        d.mesh.positions = positions.data();
        d.mesh.vertex_count = positions.size();
        d.state.lighting = false;
        d.state.color = glm::vec4(1.0f);
        d.state.projection = glm::ortho(-1.0f, 1.0f, -1.0f, 1.0f, 0.5f, 10.0f);
        d.state.fog.enabled = true;
        d.state.fog.mode = mode;
        d.state.fog.color = glm::vec4(1.0f, 0.0f, 0.0f, 1.0f);
        d.state.fog.start = 2.0f;
        d.state.fog.end = 4.0f;
        return d;
    }
};

TEST(PointsLinesApi, FogAppliesToPointsByTheirEyeDepth) {
    const FoggedScene s{{{0.0f, 0.0f, -3.0f, 1.0f}}};
    Draw d = s.draw(Primitive::Points, tessera::FogMode::Exp);
    d.state.point_size = 4.0f;
    const Rendered r = render(d);
    // f = exp(-1 * 3); fog color red: G = B = f, R = 1.
    const int expected = int(std::lround(std::exp(-3.0) * 255.0));
    std::size_t seen = 0;
    for (std::size_t i = 0; i < r.image.size(); i += 4) {
        if (r.image[i] == 0) continue;
        ++seen;
        EXPECT_EQ(r.image[i], 255);
        EXPECT_NEAR(r.image[i + 1], expected, 1);
        EXPECT_NEAR(r.image[i + 2], expected, 1);
    }
    EXPECT_EQ(seen, 16u);
}

TEST(PointsLinesApi, FogFollowsTheDepthAlongALineSmoothAndFlat) {
    // From |z_e| = 2 (no fog) at x = -0.8 to |z_e| = 4 (all fog) at x = 0.8.
    const FoggedScene s{{{-0.8f, 0.0f, -2.0f, 1.0f}, {0.8f, 0.0f, -4.0f, 1.0f}}};
    for (auto shade : {tessera::ShadeModel::Smooth, tessera::ShadeModel::Flat}) {
        Draw d = s.draw(Primitive::Lines, tessera::FogMode::Linear);
        d.state.shade_model = shade;
        d.state.line_width = 3.0f;
        const Rendered r = render(d);
        std::size_t seen = 0;
        for (int row = 0; row < 32; ++row)
            for (int col = 0; col < 32; ++col) {
                const std::uint8_t* px = &r.image[4 * (std::size_t(row) * 32 + col)];
                if (px[0] == 0) continue;
                ++seen;
                const double x_ndc = (col + 0.5) / 16.0 - 1.0;
                const double f = std::clamp(1.0 - (x_ndc + 0.8) / 1.6, 0.0, 1.0);
                EXPECT_NEAR(px[1], f * 255.0, 3.0) << "column " << col;
                EXPECT_EQ(px[1], px[2]);
            }
        EXPECT_GT(seen, 60u);
    }
}

// The scissor rectangle cuts points and lines like triangles (their quads
// are set up against the scissored pixel rectangle).
TEST(PointsLinesApi, ScissorCutsPointsAndLines) {
    const Geometry g;
    for (Primitive p : {Primitive::Points, Primitive::LineLoop}) {
        Draw d = g.draw(p);
        d.state.point_size = 9.0f;
        d.state.line_width = 5.0f;
        const std::size_t unscissored = lit_pixels(render(d).image);
        d.state.scissor.enabled = true;
        d.state.scissor.x = 4;
        d.state.scissor.y = 6;
        d.state.scissor.width = 20;
        d.state.scissor.height = 15;
        const Rendered r = render(d);
        std::size_t inside = 0;
        for (int row = 0; row < 32; ++row)
            for (int col = 0; col < 32; ++col) {
                const std::uint8_t* px = &r.image[4 * (std::size_t(row) * 32 + col)];
                if ((px[0] | px[1] | px[2]) == 0) continue;
                const int y = 31 - row;  // window rows are bottom first
                EXPECT_TRUE(col >= 4 && col < 24 && y >= 6 && y < 21) << "pixel " << col << "," << y;
                ++inside;
            }
        EXPECT_GT(inside, 0u);
        EXPECT_LT(inside, unscissored);
    }
}
