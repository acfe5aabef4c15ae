// Textured draws end to end (public API): t = 0 is the texture's first row,
// texture coordinates are perspective-correct (against a double reference
// of the interpolation on a tilted quad), every SIMD level gives the same
// bytes, --stats names the textured kernel, untextured draws do not.
#include <tessera/tessera.h>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace {

using namespace tessera;

// An 8x8 texture whose texel (i, j) has red 16 i + 8, green 16 j + 8.
Texture coordinate_texture() {
    std::vector<std::uint8_t> px(8 * 8 * 4);
    for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 8; ++i) {
            std::uint8_t* p = px.data() + (j * 8 + i) * 4;
            p[0] = std::uint8_t(16 * i + 8);
            p[1] = std::uint8_t(16 * j + 8);
            p[2] = 77;
            p[3] = 255;
        }
    return Texture(8, 8, px.data());
}

struct Quad {
    std::array<glm::vec4, 4> positions;
    std::array<glm::vec2, 4> texcoords{glm::vec2(0, 0), glm::vec2(1, 0), glm::vec2(1, 1), glm::vec2(0, 1)};
    std::array<std::uint32_t, 6> indices{0, 1, 2, 0, 2, 3};
    Draw draw(const Texture* tex) const {
        Draw d;
        d.mesh.positions = positions.data();
        d.mesh.vertex_count = 4;
        d.mesh.indices = indices.data();
        d.mesh.index_count = 6;
        d.mesh.texcoords = texcoords.data();
        d.state.lighting = false;
        d.state.texture_unit.texture = tex;
        d.state.texture_unit.min_filter = TextureFilter::Nearest;
        d.state.texture_unit.mag_filter = TextureFilter::Nearest;
        d.state.texture_unit.env = TextureEnv::Replace;
        return d;
    }
};

std::vector<std::uint8_t> render(const Frame& frame, int w, int h, SimdLevel level = SimdLevel::Auto,
                                 FrameStats* stats = nullptr) {
    DeviceOptions o;
    o.simd = level;
    Device device(o);
    Framebuffer fb(w, h);
    device.submit(frame, fb, stats).wait();
    std::vector<std::uint8_t> out;
    for (int y = 0; y < h; ++y) out.insert(out.end(), fb.color_row(y), fb.color_row(y) + 4 * w);  // bottom row first
    return out;
}

TEST(TextureDraw, ScreenAlignedQuadShowsEveryTexelOnce) {
    const Texture tex = coordinate_texture();
    Quad q;
    q.positions = {glm::vec4(-1, -1, 0, 1), glm::vec4(1, -1, 0, 1), glm::vec4(1, 1, 0, 1), glm::vec4(-1, 1, 0, 1)};
    Frame frame;
    frame.draws.push_back(q.draw(&tex));
    const auto px = render(frame, 8, 8);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            const std::uint8_t* p = px.data() + (y * 8 + x) * 4;
            EXPECT_EQ(int(p[0]), 16 * x + 8) << x << "," << y;
            EXPECT_EQ(int(p[1]), 16 * y + 8) << x << "," << y;  // window row 0 (bottom) is t = 0
            EXPECT_EQ(int(p[2]), 77);
        }
}

// A quad tilted away from the viewer: each pixel center's texture
// coordinates, interpolated perspective-correctly in double, name the
// texel the pixel must show (nearest), away from texel boundaries.
TEST(TextureDraw, TexcoordsArePerspectiveCorrect) {
    const Texture tex = coordinate_texture();
    const glm::mat4 mvp = glm::perspective(glm::radians(60.0f), 1.0f, 0.5f, 10.0f) *
                          glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -2.5f)) *
                          glm::rotate(glm::mat4(1.0f), glm::radians(-60.0f), glm::vec3(1, 0, 0));
    Quad q;
    const glm::vec4 obj[4] = {{-1, -1, 0, 1}, {1, -1, 0, 1}, {1, 1, 0, 1}, {-1, 1, 0, 1}};
    for (int i = 0; i < 4; ++i) q.positions[i] = mvp * obj[i];  // clip space, identity matrices below
    Frame frame;
    frame.draws.push_back(q.draw(&tex));
    const int n = 96;
    const auto px = render(frame, n, n);

    // Reference: invert the projection of the quad's plane per pixel in double.
    int checked = 0, wrong = 0;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const glm::dvec2 ndc((x + 0.5) / n * 2 - 1, (y + 0.5) / n * 2 - 1);
            // Barycentrics of the two triangles in screen space, then perspective.
            for (int tri = 0; tri < 2; ++tri) {
                const int ids[2][3] = {{0, 1, 2}, {0, 2, 3}};
                glm::dvec2 s[3];
                double w[3];
                for (int k = 0; k < 3; ++k) {
                    const glm::dvec4 c(q.positions[ids[tri][k]]);
                    s[k] = glm::dvec2(c) / c.w;
                    w[k] = c.w;
                }
                const double area = (s[1].x - s[0].x) * (s[2].y - s[0].y) - (s[2].x - s[0].x) * (s[1].y - s[0].y);
                const double b1 = ((ndc.x - s[0].x) * (s[2].y - s[0].y) - (s[2].x - s[0].x) * (ndc.y - s[0].y)) / area;
                const double b2 = ((s[1].x - s[0].x) * (ndc.y - s[0].y) - (ndc.x - s[0].x) * (s[1].y - s[0].y)) / area;
                const double b0 = 1 - b1 - b2;
                if (b0 < 1e-3 || b1 < 1e-3 || b2 < 1e-3) continue;  // near or outside an edge
                const double bw[3] = {b0 / w[0], b1 / w[1], b2 / w[2]};
                const double sum = bw[0] + bw[1] + bw[2];
                glm::dvec2 st(0.0);
                for (int k = 0; k < 3; ++k) st += bw[k] / sum * glm::dvec2(q.texcoords[ids[tri][k]]);
                const double fi = st.x * 8, fj = st.y * 8;
                if (std::abs(fi - std::round(fi)) < 0.02 || std::abs(fj - std::round(fj)) < 0.02) continue;
                const std::uint8_t* p = px.data() + (y * n + x) * 4;
                ++checked;
                wrong += int(p[0]) != 16 * int(fi) + 8 || int(p[1]) != 16 * int(fj) + 8;
            }
        }
    EXPECT_GT(checked, 2000);
    EXPECT_EQ(wrong, 0) << "of " << checked << " pixels";
}

TEST(TextureDraw, SimdLevelsAgreeAndStatsNameTheVariant) {
    const Texture tex = coordinate_texture();
    Quad q;
    q.positions = {glm::vec4(-1, -1, 0, 1), glm::vec4(1, -0.8f, 0.2f, 1.5f), glm::vec4(0.9f, 1, 0, 1),
                   glm::vec4(-1, 0.7f, 0, 2)};
    q.texcoords = {glm::vec2(-0.3f, 0), glm::vec2(2.2f, 0.1f), glm::vec2(1.8f, 3), glm::vec2(0, 2.5f)};
    Frame frame;
    for (TextureFilter f : {TextureFilter::LinearMipmapLinear, TextureFilter::NearestMipmapNearest}) {
        Draw d = q.draw(&tex);
        d.state.texture_unit.min_filter = f;
        d.state.texture_unit.mag_filter = TextureFilter::Linear;
        d.state.texture_unit.env = TextureEnv::Modulate;
        frame.draws.push_back(d);
    }
    FrameStats stats;  // requested: draw_kernels filled
    const auto ref = render(frame, 64, 48, SimdLevel::Scalar, &stats);
    for (SimdLevel l : {SimdLevel::SSE4, SimdLevel::AVX2, SimdLevel::AVX512}) {
        if (int(l) > int(detect_simd_level())) continue;
        EXPECT_EQ(render(frame, 64, 48, l), ref) << to_string(l);
    }
    ASSERT_EQ(stats.draw_kernels.size(), 2u);
    EXPECT_NE(stats.draw_kernels[0].find("/texture"), std::string::npos) << stats.draw_kernels[0];
    // The same draw untextured runs a kernel without texturing.
    frame.draws.resize(1);
    frame.draws[0].state.texture_unit.texture = nullptr;
    FrameStats plain;
    render(frame, 64, 48, SimdLevel::Auto, &plain);
    ASSERT_EQ(plain.draw_kernels.size(), 1u);
    EXPECT_EQ(plain.draw_kernels[0].find("texture"), std::string::npos) << plain.draw_kernels[0];
}

// A point takes the texel at its vertex's texture coordinates over its
// whole square (OpenGL ES 1.1 without point sprites); a line interpolates
// them along its length, perspective-correct like any varying.
TEST(TextureDraw, PointsTakeTheirVertexTexelLinesInterpolate) {
    const Texture tex = coordinate_texture();
    // Window-space orthographic clip coordinates: x_ndc = 2 x / 64 - 1.
    auto ndc = [](float x, float y) { return glm::vec4(x / 32.0f - 1.0f, y / 32.0f - 1.0f, 0, 1); };
    const std::array<glm::vec4, 2> pts{ndc(10.5f, 10.5f), ndc(40.5f, 50.5f)};
    const std::array<glm::vec2, 2> pst{glm::vec2(2.5f / 8, 6.5f / 8), glm::vec2(7.5f / 8, 0.5f / 8)};
    Draw points;
    points.mesh.primitive = Primitive::Points;
    points.mesh.positions = pts.data();
    points.mesh.vertex_count = 2;
    points.mesh.texcoords = pst.data();
    points.state.lighting = false;
    points.state.point_size = 5;
    points.state.texture_unit.texture = &tex;
    points.state.texture_unit.min_filter = TextureFilter::Nearest;
    points.state.texture_unit.mag_filter = TextureFilter::Nearest;
    points.state.texture_unit.env = TextureEnv::Replace;
    // A horizontal line at y = 30.5 from x = 0 to 64, s from 0 to 1.
    const std::array<glm::vec4, 2> ends{ndc(0, 30.5f), ndc(64, 30.5f)};
    const std::array<glm::vec2, 2> lst{glm::vec2(0, 0.3f), glm::vec2(1, 0.3f)};
    Draw line = points;
    line.mesh.primitive = Primitive::Lines;
    line.mesh.positions = ends.data();
    line.mesh.texcoords = lst.data();
    Frame frame;
    frame.draws = {points, line};
    const auto px = render(frame, 64, 64);
    auto at = [&](int x, int y) { return px.data() + (y * 64 + x) * 4; };
    for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx) {
            EXPECT_EQ(int(at(10 + dx, 10 + dy)[0]), 16 * 2 + 8);
            EXPECT_EQ(int(at(10 + dx, 10 + dy)[1]), 16 * 6 + 8);
            EXPECT_EQ(int(at(40 + dx, 50 + dy)[0]), 16 * 7 + 8);
            EXPECT_EQ(int(at(40 + dx, 50 + dy)[1]), 16 * 0 + 8);
        }
    for (int x = 0; x < 64; ++x) {
        const double s = (x + 0.5) / 64.0;  // exact along the line
        const int texel = int(s * 8);
        if (std::abs(s * 8 - std::round(s * 8)) < 0.05) continue;
        EXPECT_EQ(int(at(x, 30)[0]), 16 * texel + 8) << x;
        EXPECT_EQ(int(at(x, 30)[1]), 16 * 2 + 8) << x;
    }
}

// Extreme texture coordinates and geometry: huge, NaN and infinite s and
// t, a quad crossing the eye plane and one vertex at w = 1e-7, every
// filter and wrap: it draws (no crash, no out-of-range texel read, which
// the ASan build checks) and gives the same bytes at every level.
TEST(TextureDraw, ExtremeCoordinatesStayFiniteAndAgreeAcrossLevels) {
    const Texture tex = coordinate_texture();
    Quad q;
    q.positions = {glm::vec4(-1, -1, 0.5f, 1), glm::vec4(1, -1, -2, -0.5f), glm::vec4(1, 1, 0.3f, 1e-7f),
                   glm::vec4(-1, 1, 0, 1)};
    const float inf = INFINITY, nan = NAN;
    const std::array<std::array<glm::vec2, 4>, 3> coords{{
        {glm::vec2(1e30f, -1e30f), glm::vec2(3e9f, 0), glm::vec2(-7e20f, 1e-30f), glm::vec2(0.5f, 1e38f)},
        {glm::vec2(nan, 0.5f), glm::vec2(0.5f, nan), glm::vec2(inf, -inf), glm::vec2(0, 0)},
        {glm::vec2(1e-38f, -1e-38f), glm::vec2(1e6f, 1e6f), glm::vec2(-1e6f, 2e6f), glm::vec2(0.25f, 0.75f)},
    }};
    for (TextureWrap wrap : {TextureWrap::Repeat, TextureWrap::ClampToEdge})
        for (TextureFilter f : {TextureFilter::Nearest, TextureFilter::Linear, TextureFilter::NearestMipmapNearest,
                                TextureFilter::LinearMipmapLinear}) {
            Frame frame;
            for (const auto& c : coords) {
                q.texcoords = c;
                Draw d = q.draw(&tex);
                d.state.texture_unit.min_filter = f;
                d.state.texture_unit.mag_filter = TextureFilter::Linear;
                d.state.texture_unit.wrap_s = d.state.texture_unit.wrap_t = wrap;
                d.state.texture_unit.env = TextureEnv::Modulate;
                d.state.blend = BlendMode::Add;  // every draw's pixels count
                frame.draws.push_back(d);
            }
            // Each draw points into its own copy of the quad's arrays.
            std::vector<Quad> quads(coords.size(), q);
            for (std::size_t k = 0; k < coords.size(); ++k) {
                quads[k].texcoords = coords[k];
                frame.draws[k].mesh.positions = quads[k].positions.data();
                frame.draws[k].mesh.texcoords = quads[k].texcoords.data();
                frame.draws[k].mesh.indices = quads[k].indices.data();
            }
            FrameStats stats;
            const auto ref = render(frame, 32, 32, SimdLevel::Scalar, &stats);
            EXPECT_GT(stats.pixels_shaded, 0u);
            for (SimdLevel l : {SimdLevel::SSE4, SimdLevel::AVX2, SimdLevel::AVX512}) {
                if (int(l) > int(detect_simd_level())) continue;
                EXPECT_EQ(render(frame, 32, 32, l), ref) << to_string(l) << " filter " << int(f);
            }
        }
}

// Per-pixel (Phong) lighting with a texture: where the lighting is the
// same at every point (no lights, only the scene ambient), Phong and
// Gouraud give the same textured bytes within 1/255, and --stats names a
// Phong kernel that textures.
TEST(TextureDraw, PhongKernelsTexture) {
    const Texture tex = coordinate_texture();
    Quad q;
    q.positions = {glm::vec4(-1, -1, 0, 1), glm::vec4(1, -0.8f, 0.2f, 1.5f), glm::vec4(0.9f, 1, 0, 1),
                   glm::vec4(-1, 0.7f, 0, 2)};
    auto frame_with = [&](ShadeModel m) {
        Draw d = q.draw(&tex);
        d.state.lighting = true;
        d.state.light_model.ambient = glm::vec4(0.6f, 0.5f, 0.4f, 1.0f);
        d.state.front_material.ambient = glm::vec4(1.0f);
        d.state.shade_model = m;
        d.state.texture_unit.env = TextureEnv::Modulate;
        d.state.texture_unit.mag_filter = TextureFilter::Linear;
        Frame f;
        f.draws.push_back(d);
        return f;
    };
    FrameStats stats;
    const auto phong = render(frame_with(ShadeModel::Phong), 48, 48, SimdLevel::Auto, &stats);
    const auto gouraud = render(frame_with(ShadeModel::Smooth), 48, 48);
    ASSERT_EQ(phong.size(), gouraud.size());
    int worst = 0, textured = 0;
    for (std::size_t i = 0; i < phong.size(); ++i) worst = std::max(worst, std::abs(int(phong[i]) - int(gouraud[i])));
    for (std::size_t i = 0; i + 3 < phong.size(); i += 4) textured += phong[i] != phong[4] || phong[i + 1] != phong[5];
    EXPECT_LE(worst, 1);
    EXPECT_GT(textured, 100);  // the texture shows: not one flat color
    ASSERT_EQ(stats.draw_kernels.size(), 1u);
    EXPECT_NE(stats.draw_kernels[0].find("raster=phong"), std::string::npos) << stats.draw_kernels[0];
    EXPECT_NE(stats.draw_kernels[0].find("/texture"), std::string::npos) << stats.draw_kernels[0];
}

}  // namespace
