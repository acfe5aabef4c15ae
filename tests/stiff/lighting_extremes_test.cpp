// Extreme lighting parameters: every pixel checked against the
// double-precision lighting equation (tests/vertex/reference_vertex.h).
// Each probe is a flat-shaded triangle whose provoking (last) vertex is the
// probe, so its pixels show exactly that vertex's lit color.
#include "stiff_harness.h"
#include "vertex/reference_vertex.h"

#include <tessera/scene/scene.h>

#include <gtest/gtest.h>

#include <cfloat>
#include <string>

namespace stiff {
namespace {

constexpr int kSize = 64;  // 8 x 8 cells of 8 x 8 pixels, one probe each

struct Probe {
    glm::vec3 position;  // eye space = window pixels (x, y) and a depth z in [-50, 50]
    glm::vec3 normal;
};

DrawState lit_state() {
    DrawState s;
    s.projection = glm::ortho(0.0f, float(kSize), 0.0f, float(kSize), -100.0f, 100.0f);
    s.shade_model = ShadeModel::Flat;
    s.front_material.ambient = {0.2f, 0.3f, 0.4f, 1};
    s.front_material.diffuse = {0.6f, 0.5f, 0.4f, 1};
    s.front_material.specular = {0.7f, 0.7f, 0.7f, 1};
    s.front_material.emission = {0.05f, 0.0f, 0.1f, 1};
    s.light_model.ambient = {0.1f, 0.1f, 0.1f, 1};
    s.light_count = 1;
    s.depth_test = false;  // probes at different depths never hide each other
    return s;
}

// Probe i sits at the top-left corner of cell i; its triangle fills the cell's lower-left half.
glm::vec3 cell_corner(int i, float z) { return {float(i % 8) * 8.0f, float(i / 8) * 8.0f + 8.0f, z}; }

// Renders the probes and checks each against the reference: every channel
// within 1/255 (float against double), unless the reference says the vertex
// is within 1e-4 of a discontinuity (cone edge, terminator with highlight).
void expect_probes_match(const DrawState& s, const std::vector<Probe>& probes, const std::string& what) {
    ASSERT_LE(probes.size(), 64u);
    Geometry g;
    for (const Probe& p : probes) {
        for (glm::vec3 q : {p.position + glm::vec3(0, -8, 0), p.position + glm::vec3(8, -8, 0), p.position}) {
            g.positions.emplace_back(q, 1.0f);
            g.normals.push_back(p.normal);
        }
    }
    const Result r = render(kSize, kSize, {{g, s}});
    std::size_t skipped = 0;
    for (std::size_t i = 0; i < probes.size(); ++i) {
        const tessera::test::ReferenceVertex ref =
            tessera::test::reference_vertex(s, glm::vec4(probes[i].position, 1.0f), &probes[i].normal, nullptr);
        if (ref.near_discontinuity && ++skipped) continue;
        const glm::vec3 corner = probes[i].position;
        const std::uint8_t* px = r.at(int(corner.x) + 1, int(corner.y) - 7);
        for (int c = 0; c < 4; ++c) {
            const int expected = int(std::nearbyint(std::clamp(ref.front[c], 0.0, 1.0) * 255.0));
            EXPECT_NEAR(int(px[c]), expected, 1) << what << ", probe " << i << ", channel " << c;
        }
    }
    EXPECT_LE(skipped, probes.size() / 4) << what << ": too few probes away from a discontinuity";
}

// Normals fanning out from +z, for a directional light and highlight along +z.
std::vector<Probe> tilted_normals(float z = 0.0f) {
    std::vector<Probe> probes;
    for (int i = 0; i < 64; ++i) {
        const double a = glm::radians(i * 1.5), b = glm::radians(i * 37.0);
        probes.push_back({cell_corner(i, z), glm::vec3(std::sin(a) * std::cos(b), std::sin(a) * std::sin(b),
                                                       std::cos(a))});
    }
    return probes;
}

TEST(LightingExtremes, Shininess) {
    for (float shininess : {0.0f, 0.5f, 128.0f, 1e4f}) {
        DrawState s = lit_state();
        s.lights[0].position = {0.3f, 0.2f, 1, 0};
        s.front_material.shininess = shininess;
        expect_probes_match(s, tilted_normals(), "shininess " + std::to_string(shininess));
    }
}

TEST(LightingExtremes, SpotCutoffAndExponent) {
    for (float cutoff : {0.0f, 1.0f, 45.0f, 90.0f})
        for (float exponent : {0.0f, 1.0f, 128.0f}) {
            DrawState s = lit_state();
            s.lights[0].position = {32, 32, 40, 1};
            s.lights[0].spot_direction = {0.1f, -0.05f, -1};
            s.lights[0].spot_cutoff = cutoff;
            s.lights[0].spot_exponent = exponent;
            s.lights[0].ambient = {0.2f, 0.2f, 0.2f, 1};
            std::vector<Probe> probes;
            for (int i = 0; i < 64; ++i) probes.push_back({cell_corner(i, float(i % 5) * 10 - 20), {0, 0, 1}});
            // The probe straight down the spot axis (cutoff 0 lights only it).
            probes[27].position = glm::vec3(32, 32, 40) + 40.0f * glm::vec3(0.1f, -0.05f, -1);
            expect_probes_match(s, probes,
                                "cutoff " + std::to_string(cutoff) + " exponent " + std::to_string(exponent));
        }
}

TEST(LightingExtremes, PointLightAtTheVertexWithoutConstantAttenuation) {
    // d = 0 and k_c = 0: 1/max(0, FLT_MIN) is huge but finite; l = normalize(0) = 0,
    // so only the light's ambient term is scaled (to saturation).
    for (glm::vec3 att : {glm::vec3(0, 1, 0), glm::vec3(0, 0, 1), glm::vec3(0, 1e-30f, 1e-30f)})
        for (float light_ambient : {0.0f, 0.1f}) {
            DrawState s = lit_state();
            s.lights[0].attenuation = att;
            s.lights[0].ambient = {light_ambient, light_ambient, light_ambient, 1};
            s.front_material.shininess = 10;
            std::vector<Probe> probes = tilted_normals();
            for (int i = 0; i < 64; i += 9) {
                s.lights[0].position = glm::vec4(probes[std::size_t(i)].position, 1.0f);  // exactly at probe i
                expect_probes_match(s, probes, "light at probe " + std::to_string(i));
            }
        }
}

TEST(LightingExtremes, OverbrightLights) {
    DrawState s = lit_state();
    s.light_count = 2;
    s.lights[0].position = {0, 0, 1, 0};
    s.lights[0].diffuse = {50, 0.2f, 3, 1};
    s.lights[0].specular = {100, 100, 100, 1};
    s.lights[1].position = {20, 40, 30, 1};
    s.lights[1].diffuse = {-2, 5, 1e6f, 1};  // negative and enormous channels
    s.front_material.shininess = 30;
    expect_probes_match(s, tilted_normals(), "overbright");
}

TEST(LightingExtremes, ZeroAndDenormalNormalsLeaveAmbientAndEmission) {
    for (NormalizeMode mode : {NormalizeMode::None, NormalizeMode::Rescale, NormalizeMode::Normalize})
        for (glm::vec3 n : {glm::vec3(0), glm::vec3(1e-40f, 0, 0), glm::vec3(0, 0, 1e-42f),
                            glm::vec3(-1e-39f, 1e-39f, 1e-39f)}) {
            DrawState s = lit_state();
            s.normalize = mode;
            s.lights[0].position = {0, 0, 1, 0};
            s.lights[0].ambient = {0.1f, 0.2f, 0.0f, 1};
            s.front_material.shininess = 10;
            std::vector<Probe> probes;
            for (int i = 0; i < 16; ++i) probes.push_back({cell_corner(i, 0), n});
            Geometry g;
            for (const Probe& p : probes)
                for (glm::vec3 q : {p.position + glm::vec3(0, -8, 0), p.position + glm::vec3(8, -8, 0), p.position}) {
                    g.positions.emplace_back(q, 1.0f);
                    g.normals.push_back(n);
                }
            const Result r = render(kSize, kSize, {{g, s}});
            const Material& m = s.front_material;
            const glm::vec4 expected = m.emission + m.ambient * s.light_model.ambient + m.ambient * s.lights[0].ambient;
            for (std::size_t i = 0; i < probes.size(); ++i) {
                const std::uint8_t* px = r.at(int(probes[i].position.x) + 1, int(probes[i].position.y) - 7);
                for (int c = 0; c < 3; ++c)
                    EXPECT_NEAR(int(px[c]), int(std::nearbyint(expected[c] * 255.0f)), 1)
                        << "normalize mode " << int(mode) << ", normal (" << n.x << "," << n.y << "," << n.z
                        << "), channel " << c;
            }
        }
}

TEST(LightingExtremes, LoaderRejectsZeroAttenuationWithItsPath) {
    const std::string doc = R"({"format": "tessera-scene/1", "width": 8, "height": 8,
      "camera": {"ortho": {"left": -1, "right": 1, "bottom": -1, "top": 1, "near": -1, "far": 1}},
      "lights": [{"position": [0, 0, 1, 0]}, {"position": [0, 0, 1, 1], "attenuation": [0, 0, 0]}],
      "objects": [{"mesh": {"sphere": {}}}]})";
    try {
        tessera::scene::parse_scene(doc, ".");
        ADD_FAILURE() << "attenuation [0,0,0] accepted";
    } catch (const tessera::scene::SceneError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("lights[1].attenuation", 0), 0u) << e.what();
    }
}

}  // namespace
}  // namespace stiff
