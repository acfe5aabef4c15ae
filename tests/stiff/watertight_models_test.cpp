// Watertightness of closed real meshes under many rotations: drawn once with
// front faces only and once with back faces only, each triangle adding 1 to
// the red byte of its own framebuffer. A closed surface seen from outside is
// crossed by every ray as often going in as coming out, so at every pixel
// the two counts are equal: a crack makes them differ, and so does a double
// hit on a shared edge.
#include "stiff_harness.h"

#include <tessera/scene/scene.h>

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <string>

namespace stiff {
namespace {

constexpr int kSize = 256, kRotations = 24;

class WatertightModel : public ::testing::TestWithParam<const char*> {};

TEST_P(WatertightModel, FrontAndBackCountsAgreeAtEveryPixel) {
    const std::string doc = R"({"format": "tessera-scene/1", "width": 8, "height": 8,
      "camera": {"ortho": {"left": -1, "right": 1, "bottom": -1, "top": 1, "near": -1, "far": 1}},
      "objects": [{"mesh": {"file": ")" + std::string(TESSERA_MODELS_DIR) + "/" + GetParam() +
                            R"("}, "lighting": false}]})";
    const tessera::scene::Scene scene = tessera::scene::parse_scene(doc, ".");
    const tessera::scene::MeshData& mesh = scene.objects.at(0).mesh;
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const glm::vec4& p : mesh.positions) {
        lo = glm::min(lo, glm::vec3(p));
        hi = glm::max(hi, glm::vec3(p));
    }
    const glm::vec3 center = 0.5f * (lo + hi);
    const float radius = 0.5f * glm::length(hi - lo);
    const Mesh view = mesh.view();

    std::size_t covered = 0;
    Device device;
    for (int i = 0; i < kRotations; ++i) {
        // Axes spread over the sphere (golden angle), angles over a full turn;
        // even i: orthographic, odd i: perspective from 3 radii away.
        const double z = 1.0 - 2.0 * (i + 0.5) / kRotations, phi = 2.39996323 * i;
        const glm::vec3 axis(std::sqrt(1 - z * z) * std::cos(phi), std::sqrt(1 - z * z) * std::sin(phi), z);
        const glm::mat4 model = glm::rotate(glm::mat4(1.0f), float(0.7 + 0.37 * i), axis) *
                                glm::scale(glm::mat4(1.0f), glm::vec3(1.0f / radius)) *
                                glm::translate(glm::mat4(1.0f), -center);
        const bool ortho = i % 2 == 0;
        const glm::mat4 proj = ortho ? glm::ortho(-1.05f, 1.05f, -1.05f, 1.05f, -2.0f, 2.0f)
                                     : glm::perspective(glm::radians(41.0f), 1.0f, 1.5f, 4.5f);
        const glm::mat4 cam = ortho ? glm::mat4(1.0f) : glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -3));
        DrawState front = counting(proj, cam), back = front;
        front.model = back.model = model;
        front.cull_face = CullFace::Back;
        back.cull_face = CullFace::Front;
        Result counts[2];
        for (int side = 0; side < 2; ++side) {
            Framebuffer fb(kSize, kSize);
            Frame frame;
            frame.clear_color = glm::vec4(0.0f);
            frame.draws.push_back({view, side == 0 ? front : back});
            device.submit(frame, fb, &counts[side].stats).wait();
            counts[side].width = counts[side].height = kSize;
            counts[side].rgba = fb.read_rgba8_top_down();
        }
        std::size_t mismatches = 0, first = 0;
        for (std::size_t p = 0; p < counts[0].rgba.size(); p += 4) {
            if (counts[0].rgba[p] != counts[1].rgba[p] && mismatches++ == 0) first = p / 4;
            covered += counts[0].rgba[p] != 0;
        }
        EXPECT_EQ(mismatches, 0u) << GetParam() << ", rotation " << i << (ortho ? " (ortho)" : " (perspective)")
                                  << ": first at pixel (" << first % kSize << ", " << first / kSize
                                  << " from the top), front " << int(counts[0].rgba[first * 4]) << " back "
                                  << int(counts[1].rgba[first * 4]);
    }
    EXPECT_GT(covered, std::size_t(kRotations) * 5000);  // the mesh fills a good part of the image
}

INSTANTIATE_TEST_SUITE_P(Models, WatertightModel, ::testing::Values("igea.ply.gz", "bunny-npm.obj.gz", "spot.obj.gz"),
                         [](const auto& p) {
                             std::string n = p.param;
                             return n.substr(0, n.find_first_of(".-"));
                         });

}  // namespace
}  // namespace stiff
