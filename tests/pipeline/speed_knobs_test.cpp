// The speed knobs of DeviceOptions that move pixels, through the public API:
// affine interpolation and 4-bit subpixels. (Fast math: tests/reference.)
#include "support/simd_levels.h"

#include <tessera/tessera.h>

#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace {

using namespace tessera;

// Unlit triangles given directly in clip space (identity matrices).
struct ClipMesh : MeshBuffer {
    BlendMode blend = BlendMode::None;

    Frame frame() const {
        Draw d;
        d.mesh = view();
        d.state.lighting = false;
        d.state.depth_test = false;
        d.state.blend = blend;
        Frame f;
        f.clear_color = glm::vec4(0.0f);
        f.draws.push_back(d);
        return f;
    }
};

std::vector<std::uint8_t> render(const ClipMesh& m, int w, int h, const DeviceOptions& o,
                                 std::string* kernels = nullptr) {
    Device device(o);
    Framebuffer fb(w, h);
    const Frame f = m.frame();
    FrameStats stats;
    device.submit(f, fb, &stats).wait();
    if (kernels && !stats.draw_kernels.empty()) *kernels = stats.draw_kernels[0];
    std::vector<std::uint8_t> out(std::size_t(w) * std::size_t(h) * 4);
    for (int y = 0; y < h; ++y) std::copy_n(fb.color_row(y), 4 * w, out.begin() + std::ptrdiff_t(4 * w * y));
    return out;  // bottom row first
}

// ---- Interpolation -------------------------------------------------------

constexpr int kW = 96, kH = 96;

// One triangle whose apex is 6 times farther away than its base: in window
// space it covers most of the image, and 1/w varies by 6x across it.
ClipMesh tilted_triangle(float w_apex) {
    ClipMesh m;
    m.positions = {{-0.95f, -0.95f, 0.0f, 1.0f}, {0.95f, -0.95f, 0.0f, 1.0f}, {0.0f, 0.95f * w_apex, 0.0f, w_apex}};
    m.colors = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}};
    return m;
}
ClipMesh screen_parallel_triangle() {  // the same in window space, every w = 2
    ClipMesh m;
    m.positions = {{-1.9f, -1.9f, 0.0f, 2.0f}, {1.9f, -1.9f, 0.0f, 2.0f}, {0.0f, 1.9f, 0.0f, 2.0f}};
    m.colors = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}};
    return m;
}

// The exact perspective-correct color at pixel (x, y): barycentrics of the
// clip-space triangle along the pixel center's ray, sum(l_i (x_i - X w_i)) = 0
// and the same for y, with sum(l_i) = 1 (in double).
bool exact_color(const ClipMesh& m, int x, int y, glm::dvec3& color) {
    const double X = (x + 0.5) / kW * 2 - 1, Y = (y + 0.5) / kH * 2 - 1;
    glm::dmat3 a;
    for (int i = 0; i < 3; ++i) {
        const glm::dvec4 p(m.positions[std::size_t(i)]);
        a[i] = glm::dvec3(p.x - X * p.w, p.y - Y * p.w, 1.0);
    }
    const glm::dvec3 l = glm::inverse(a) * glm::dvec3(0, 0, 1);
    if (l.x < 1e-3 || l.y < 1e-3 || l.z < 1e-3) return false;  // outside or at an edge
    color = glm::dvec3(0);
    for (int i = 0; i < 3; ++i) color += l[i] * glm::dvec3(m.colors[std::size_t(i)]);
    return true;
}

int max_error(const ClipMesh& m, const std::vector<std::uint8_t>& img, int& pixels) {
    int worst = 0;
    pixels = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            glm::dvec3 c;
            if (!exact_color(m, x, y, c)) continue;
            ++pixels;
            for (int k = 0; k < 3; ++k)
                worst = std::max(worst, int(std::lround(std::fabs(img[std::size_t(4 * (kW * y + x) + k)] - 255.0 * c[k]))));
        }
    return worst;
}

TEST(AffineInterpolation, IsWorseThanPerspectiveCorrectOnATiltedPlane) {
    const ClipMesh m = tilted_triangle(6.0f);
    for (SimdLevel level : test::supported_levels()) {
        DeviceOptions persp;
        persp.simd = level;
        DeviceOptions affine = persp;
        affine.interpolation = Interpolation::Affine;
        std::string name;
        int n_persp, n_affine;
        const int e_persp = max_error(m, render(m, kW, kH, persp), n_persp);
        const int e_affine = max_error(m, render(m, kW, kH, affine, &name), n_affine);
        EXPECT_GT(n_persp, 3000);
        EXPECT_EQ(n_persp, n_affine);
        EXPECT_LE(e_persp, 1) << to_string(level);
        // Affine weighs the far apex like the near base: off by a large
        // fraction of the color range in the middle of the triangle.
        EXPECT_GE(e_affine, 40) << to_string(level);
        EXPECT_NE(name.find("raster=smooth_affine/"), std::string::npos) << name;
        std::printf("%s: max error perspective-correct %d/255, affine %d/255\n", to_string(level), e_persp, e_affine);
    }
}

TEST(AffineInterpolation, IsIdenticalOnAPlaneParallelToTheScreen) {
    const ClipMesh m = screen_parallel_triangle();
    for (SimdLevel level : test::supported_levels()) {
        DeviceOptions persp;
        persp.simd = level;
        DeviceOptions affine = persp;
        affine.interpolation = Interpolation::Affine;
        const auto a = render(m, kW, kH, persp), b = render(m, kW, kH, affine);
        EXPECT_EQ(a, b) << to_string(level);
        int n;
        EXPECT_LE(max_error(m, a, n), 1);
        EXPECT_GT(n, 3000);
    }
}

// ---- Subpixel precision --------------------------------------------------

constexpr int kFanW = 61, kFanH = 45;
constexpr float kHit = 16.0f / 255.0f;  // each covering triangle adds 16 (blend add)

void expect_every_pixel_hit_once(const std::vector<std::uint8_t>& img, int w, int h, const char* what) {
    int bad = 0;
    for (int i = 0; i < w * h; ++i)
        if (img[std::size_t(4 * i)] != 16 && ++bad <= 5)
            ADD_FAILURE() << what << ": pixel (" << i % w << "," << i / w << ") hit " << img[std::size_t(4 * i)] / 16.0
                          << " times";
    EXPECT_EQ(bad, 0) << what;
}

glm::vec4 window_to_clip(float xw, float yw, float w, int width, int height) {
    return {(xw / (width * 0.5f) - 1.0f) * w, (yw / (height * 0.5f) - 1.0f) * w, 0.0f, w};
}

TEST(SubpixelBits, FourBitsStayWatertight) {
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> jitter(-0.2f, 0.2f), wdist(0.5f, 2.0f);
    for (SimdLevel level : test::supported_levels()) {
        DeviceOptions o;
        o.simd = level;
        o.subpixel_bits = 4;
        o.tile_size = 16;
        // A fan around an off-grid point, larger than the image.
        ClipMesh fan;
        fan.primitive = Primitive::TriangleFan;
        fan.blend = BlendMode::Add;
        constexpr int n = 97;
        fan.positions.push_back(window_to_clip(30.3f, 21.7f, 1.0f, kFanW, kFanH));
        for (int i = 0; i <= n; ++i) {
            const float a = 6.2831853f * float(i % n) / float(n);
            fan.positions.push_back(
                window_to_clip(30.3f + 400.0f * std::cos(a), 21.7f + 400.0f * std::sin(a), 1.0f, kFanW, kFanH));
        }
        fan.colors.assign(fan.positions.size(), glm::vec4(kHit, 0, 0, 1));
        expect_every_pixel_hit_once(render(fan, kFanW, kFanH, o), kFanW, kFanH, "fan");

        // A jittered grid mesh with random w (perspective does not move vertices).
        ClipMesh grid;
        grid.blend = BlendMode::Add;
        constexpr int nx = 37, ny = 33;
        const float dx = (kFanW + 12.0f) / (nx - 1), dy = (kFanH + 10.0f) / (ny - 1);
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                const bool inner = i > 0 && j > 0 && i < nx - 1 && j < ny - 1;
                const float x = -6.0f + i * dx + (inner ? jitter(rng) * dx : 0.0f);
                const float y = -5.0f + j * dy + (inner ? jitter(rng) * dy : 0.0f);
                grid.positions.push_back(window_to_clip(x, y, wdist(rng), kFanW, kFanH));
            }
        for (int j = 0; j + 1 < ny; ++j)
            for (int i = 0; i + 1 < nx; ++i) {
                const std::uint32_t a = std::uint32_t(j * nx + i), b = a + 1, c = a + nx, d = c + 1;
                if (jitter(rng) < 0) grid.indices.insert(grid.indices.end(), {a, b, d, a, d, c});
                else grid.indices.insert(grid.indices.end(), {a, b, c, b, d, c});
            }
        grid.colors.assign(grid.positions.size(), glm::vec4(kHit, 0, 0, 1));
        expect_every_pixel_hit_once(render(grid, kFanW, kFanH, o), kFanW, kFanH, "grid");
    }
}

// Distance from p to segment ab.
double segment_distance(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
    const glm::dvec2 ab = b - a;
    const double t = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
    return glm::length(p - (a + t * ab));
}

// Snapping to 1/16 pixel moves each vertex by at most 1/32 pixel per axis
// (1/512 at 8 bits), so an edge moves by at most (1/32 + 1/512) sqrt(2) <
// 0.047 pixel: only pixel centers that close to an edge may change.
TEST(SubpixelBits, FourBitsChangeCoverageOnlyNearEdges) {
    constexpr int w = 64, h = 64;
    std::mt19937 rng(21);
    std::uniform_real_distribution<float> pos(-4.0f, 68.0f);
    int changed = 0, covered = 0;
    for (int t = 0; t < 300; ++t) {
        ClipMesh m;
        glm::dvec2 win[3];
        for (auto& v : win) {
            v = glm::dvec2(pos(rng), pos(rng));
            m.positions.push_back(window_to_clip(float(v.x), float(v.y), 1.0f, w, h));
            // The float vertex is what gets snapped: measure from it.
            v = glm::dvec2((m.positions.back().x + 1.0) * w * 0.5, (m.positions.back().y + 1.0) * h * 0.5);
        }
        m.colors.assign(3, glm::vec4(1));
        DeviceOptions fine, coarse;
        coarse.subpixel_bits = 4;
        const auto a = render(m, w, h, fine), b = render(m, w, h, coarse);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const bool in_a = a[std::size_t(4 * (w * y + x))] != 0, in_b = b[std::size_t(4 * (w * y + x))] != 0;
                covered += in_a;
                if (in_a == in_b) continue;
                ++changed;
                const glm::dvec2 p(x + 0.5, y + 0.5);
                const double d = std::min({segment_distance(p, win[0], win[1]), segment_distance(p, win[1], win[2]),
                                           segment_distance(p, win[2], win[0])});
                EXPECT_LT(d, 0.047) << "triangle " << t << " pixel (" << x << "," << y << ")";
            }
    }
    std::printf("4-bit subpixels: %d of %d covered pixels changed\n", changed, covered);
    EXPECT_GT(changed, 20);  // the knob does something
    EXPECT_LT(changed, covered / 50);
}

TEST(SubpixelBits, OnlyFourAndEightAreAccepted) {
    for (int bits : {0, 3, 5, 9}) {
        DeviceOptions o;
        o.subpixel_bits = bits;
        EXPECT_THROW(Device d(o), Error) << bits;
    }
}

}  // namespace
