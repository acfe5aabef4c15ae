// Points and lines through the public API: validation of sizes, lighting
// (front material, no culling, no back colors), incomplete primitives, stats.
#include <tessera/tessera.h>

#include <gtest/gtest.h>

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
