// Fog (state.h Fog) end to end through the public API: every mode against a
// double-precision evaluation of the eye depth and the fog equation per
// pixel, flat shading, clipping, w != 1, and fog that changes nothing.
#include "quad_draw.h"
#include "support/simd_levels.h"

#include <tessera/tessera.h>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <ostream>
#include <string>
#include <vector>

namespace {

using namespace tessera;

constexpr int kW = 96, kH = 72;

// A floor y_e = -1 under a perspective camera at the origin looking down -z,
// from z_e = +4 (behind the eye: clipped at the near plane) to -40 (beyond
// the far plane: clipped there), so the eye depth spans the whole frustum.
struct Floor {
    pipeline_test::Quad quad{{glm::vec4(-40, -1, 4, 1), glm::vec4(40, -1, 4, 1), glm::vec4(40, -1, -40, 1),
                              glm::vec4(-40, -1, -40, 1)}};
    glm::mat4 projection = glm::perspective(glm::radians(60.0f), float(kW) / kH, 0.5f, 30.0f);

    Draw draw(glm::vec4 color, const Fog& fog) const {
        Draw d = quad.draw(color);
        d.state.projection = projection;
        d.state.fog = fog;
        return d;
    }

    // |z_e| where the ray through pixel (x, y)'s center meets the floor, or
    // a negative value if it does not (above the horizon).
    double eye_depth(int x, int y) const {
        const double nx = (x + 0.5) / kW * 2 - 1, ny = (y + 0.5) / kH * 2 - 1;
        const double dy = ny / projection[1][1];  // the ray is (nx / P00, dy, -1): x does not matter
        (void)nx;
        if (dy >= 0) return -1;
        return 1.0 / -dy;  // t with t * dy = -1; z_e = -t
    }
};

double fog_factor(const Fog& f, double z) {
    double v = 0;
    switch (f.mode) {
        case FogMode::Linear: v = (double(f.end) - z) / (double(f.end) - double(f.start)); break;
        case FogMode::Exp: v = std::exp(-double(f.density) * z); break;
        case FogMode::Exp2: v = std::exp(-std::pow(double(f.density) * z, 2.0)); break;
    }
    return std::clamp(v, 0.0, 1.0);
}

std::vector<std::uint8_t> render(const Frame& frame, DeviceOptions options = {}, FrameStats* stats = nullptr) {
    Device device(options);
    Framebuffer fb(kW, kH);
    device.submit(frame, fb, stats).wait();
    std::vector<std::uint8_t> out;
    for (int y = 0; y < kH; ++y) out.insert(out.end(), fb.color_row(y), fb.color_row(y) + 4 * kW);
    return out;
}

Frame frame_of(const Draw& d) {
    Frame f;
    f.clear_color = {0, 0, 0, 0};  // alpha 0: uncovered (fog leaves alpha 1)
    f.draws.push_back(d);
    return f;
}

// Every covered pixel within 1/255 of f c + (1 - f) fog.color, f from the
// exact eye depth; every level gives the same bytes.
void expect_fog_matches_double(const Fog& fog, ShadeModel shade) {
    const Floor floor;
    const glm::vec4 color{0.9f, 0.6f, 0.2f, 1.0f};
    Draw d = floor.draw(color, fog);
    d.state.shade_model = shade;
    std::vector<std::uint8_t> first;
    for (SimdLevel level : test::supported_levels()) {
        DeviceOptions o;
        o.simd = level;
        FrameStats st;
        const std::vector<std::uint8_t> img = render(frame_of(d), o, &st);
        if (first.empty()) {
            first = img;
        } else {
            EXPECT_EQ(img, first) << "level " << int(level);
        }
        int covered = 0, worst = 0;
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x) {
                const std::uint8_t* p = &img[4 * (y * kW + x)];
                const double z = floor.eye_depth(x, y);
                if (p[3] == 0) {
                    // Uncovered: above the horizon, or beyond the far plane (z_e < -30).
                    EXPECT_TRUE(z < 0 || z > 29.5) << x << "," << y;
                    continue;
                }
                ASSERT_GT(z, 0.4) << x << "," << y;
                ++covered;
                const double f = fog_factor(fog, z);
                for (int k = 0; k < 3; ++k) {
                    const double c = f * color[k] + (1 - f) * std::clamp(fog.color[k], 0.0f, 1.0f);
                    const int want = int(std::nearbyint(c * 255));
                    worst = std::max(worst, std::abs(int(p[k]) - want));
                    ASSERT_LE(std::abs(int(p[k]) - want), 1) << "pixel " << x << "," << y << " channel " << k
                                                             << " z_e " << z << " f " << f;
                }
                EXPECT_EQ(p[3], 255);
            }
        EXPECT_GT(covered, kW * kH / 3);
        EXPECT_GT(st.triangles_clipped, 0u);
    }
}

// Every mode, and flat shading (whose fog still follows the interpolated depth).
struct FogCase {
    const char* name;
    Fog fog;
    ShadeModel shade;
};
void PrintTo(const FogCase& c, std::ostream* os) { *os << c.name; }

class FogMatchesDouble : public ::testing::TestWithParam<FogCase> {};

TEST_P(FogMatchesDouble, PerPixel) { expect_fog_matches_double(GetParam().fog, GetParam().shade); }

INSTANTIATE_TEST_SUITE_P(
    Fog, FogMatchesDouble,
    ::testing::Values(
        FogCase{"Linear", {true, FogMode::Linear, {0.2f, 0.4f, 0.8f, 1.0f}, 1.0f, 2.0f, 14.0f}, ShadeModel::Smooth},
        FogCase{"Exp", {true, FogMode::Exp, {0.2f, 0.4f, 0.8f, 1.0f}, 0.15f, 0.0f, 1.0f}, ShadeModel::Smooth},
        FogCase{"Exp2", {true, FogMode::Exp2, {1.0f, 1.0f, 1.0f, 1.0f}, 0.12f, 0.0f, 1.0f}, ShadeModel::Smooth},
        FogCase{"FlatShadingStillInterpolatesTheDepth",
                {true, FogMode::Linear, {0.0f, 0.0f, 0.0f, 1.0f}, 1.0f, 1.0f, 25.0f},
                ShadeModel::Flat}),
    [](const ::testing::TestParamInfo<FogCase>& c) { return std::string(c.param.name); });

TEST(Fog, ColorIsClampedAndAlphaUntouched) {
    // Fog color outside [0, 1] is clamped; linear fog reaching 0 gives the fog color.
    Fog fog{true, FogMode::Linear, {2.0f, -1.0f, 0.5f, 0.0f}, 1.0f, 0.0f, 0.25f};  // f = 0 everywhere
    const Floor floor;
    const std::vector<std::uint8_t> img = render(frame_of(floor.draw({0.1f, 0.9f, 0.3f, 0.6f}, fog)));
    int covered = 0;
    for (int i = 0; i < kW * kH; ++i) {
        if (img[4 * i + 3] == 0) continue;
        ++covered;
        ASSERT_EQ(img[4 * i + 0], 255);
        ASSERT_EQ(img[4 * i + 1], 0);
        ASSERT_EQ(img[4 * i + 2], 128);  // 0.5 * 255 = 127.5: ties to even
        ASSERT_EQ(img[4 * i + 3], 153);  // 0.6 * 255: the fragment's alpha
    }
    EXPECT_GT(covered, 0);
}

TEST(Fog, FactorOneLeavesTheImageUnchanged) {
    // exp with density 0 is f = 1: the same bytes as without fog (the
    // varying mechanism does not disturb colors, coverage or depth).
    const Floor floor;
    const glm::vec4 color{0.3f, 0.7f, 0.11f, 1.0f};
    for (ShadeModel shade : {ShadeModel::Smooth, ShadeModel::Flat}) {
        Draw plain = floor.draw(color, Fog{});
        plain.state.shade_model = shade;
        Draw fogged = floor.draw(color, Fog{true, FogMode::Exp, {1, 0, 0, 1}, 0.0f, 0.0f, 1.0f});
        fogged.state.shade_model = shade;
        FrameStats a, b;
        EXPECT_EQ(render(frame_of(plain), {}, &a), render(frame_of(fogged), {}, &b));
        EXPECT_EQ(a.pixels_shaded, b.pixels_shaded);
    }
}

TEST(Fog, HomogeneousPositionsUseEyeDepthOverW) {
    // (2x, 2y, 2z, 2) is the same point: the same fog (|z_e / w_e|).
    Floor floor;
    Fog fog{true, FogMode::Linear, {0, 0, 1, 1}, 1.0f, 1.0f, 20.0f};
    const std::vector<std::uint8_t> one = render(frame_of(floor.draw({1, 1, 0, 1}, fog)));
    for (glm::vec4& p : floor.quad.positions) p *= 2.0f;
    const std::vector<std::uint8_t> two = render(frame_of(floor.draw({1, 1, 0, 1}, fog)));
    ASSERT_EQ(one.size(), two.size());
    int differing = 0;
    for (std::size_t i = 0; i < one.size(); ++i) {
        ASSERT_LE(std::abs(int(one[i]) - int(two[i])), 1) << i;
        differing += one[i] != two[i];
    }
    EXPECT_LT(differing, int(one.size() / 100));
}

TEST(Fog, KernelNameSaysTheMode) {
    const Floor floor;
    const std::pair<FogMode, const char*> modes[] = {
        {FogMode::Linear, "/fog_linear"}, {FogMode::Exp, "/fog_exp"}, {FogMode::Exp2, "/fog_exp2"}};
    for (const auto& [mode, name] : modes) {
        Device device;
        Framebuffer fb(kW, kH);
        FrameStats st;
        Frame f = frame_of(floor.draw({1, 1, 1, 1}, Fog{true, mode, {0, 0, 0, 1}, 1.0f, 0.0f, 10.0f}));
        f.draws.push_back(floor.draw({1, 1, 1, 1}, Fog{}));
        device.submit(f, fb, &st).wait();
        ASSERT_EQ(st.draw_kernels.size(), 2u);
        EXPECT_NE(st.draw_kernels[0].find(name), std::string::npos) << st.draw_kernels[0];
        EXPECT_EQ(st.draw_kernels[1].find("fog"), std::string::npos) << st.draw_kernels[1];
    }
}

TEST(Fog, InvalidParametersAreErrors) {
    const Floor floor;
    Device device;
    Framebuffer fb(kW, kH);
    for (Fog bad : {Fog{true, FogMode::Exp, {0, 0, 0, 1}, -1.0f, 0.0f, 1.0f},
                    Fog{true, FogMode::Linear, {0, 0, 0, 1}, 1.0f, NAN, 1.0f},
                    Fog{true, FogMode::Linear, {0, 0, 0, 1}, 1.0f, 0.0f, INFINITY}}) {
        try {
            const Frame frame = frame_of(floor.draw({1, 1, 1, 1}, bad));
            device.submit(frame, fb).wait();
            ADD_FAILURE() << "accepted";
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find("draws[0]: state.fog."), std::string::npos) << e.what();
        }
    }
}

}  // namespace
