// `light_model`, `lights[i]` (world to eye space), `material` and
// `back_material`.
#include "scene_test_util.h"

#include <gtest/gtest.h>

namespace {

using namespace scene_test;

const std::string kLookAt = R"({"perspective": {"fovy": 45, "near": 1, "far": 10},
                                "look_at": {"eye": [5, 0, 0], "center": [0, 0, 0], "up": [0, 1, 0]}})";

std::string with_lights(const std::string& lights) { return document(object(kTriangle), R"("lights": )" + lights + ", "); }

TEST(SceneLighting, LightDefaults) {
    const Scene s = parse(with_lights("[{}]"));
    ASSERT_EQ(s.world_lights.size(), 1u);
    const tessera::Light& l = s.world_lights[0];
    EXPECT_EQ(l.position, glm::vec4(0, 0, 1, 0));
    EXPECT_EQ(l.ambient, glm::vec4(0, 0, 0, 1));
    EXPECT_EQ(l.diffuse, glm::vec4(1, 1, 1, 1));
    EXPECT_EQ(l.specular, glm::vec4(1, 1, 1, 1));
    EXPECT_EQ(l.spot_direction, glm::vec3(0, 0, -1));
    EXPECT_EQ(l.spot_exponent, 0.0f);
    EXPECT_EQ(l.spot_cutoff, 180.0f);
    EXPECT_EQ(l.attenuation, glm::vec3(1, 0, 0));
    EXPECT_EQ(s.objects[0].state.light_count, 1);
}

TEST(SceneLighting, LightsAreReadAndConvertedToEyeSpace) {
    const Scene s = parse(document(object(kTriangle) + "," + object(kTriangle),
                                   R"("lights": [{"position": [1, 2, 3, 1], "ambient": [0.1, 0.2, 0.3, 0.4],
                                                  "diffuse": [2, 0, -1, 1], "specular": [0, 0, 0, 1],
                                                  "spot_direction": [-1, 0, 0], "spot_exponent": 128,
                                                  "spot_cutoff": 90, "attenuation": [0, 0, 0.5]},
                                                 {"position": [0, 1, 0, 0]}], )",
                                   kLookAt));
    ASSERT_EQ(s.world_lights.size(), 2u);
    EXPECT_EQ(s.world_lights[0].position, glm::vec4(1, 2, 3, 1));  // as in the file
    EXPECT_EQ(s.world_lights[0].spot_direction, glm::vec3(-1, 0, 0));
    EXPECT_EQ(s.world_lights[0].diffuse, glm::vec4(2, 0, -1, 1));  // overbright and negative allowed
    EXPECT_EQ(s.world_lights[0].attenuation, glm::vec3(0, 0, 0.5f));
    for (const auto& o : s.objects) {
        const tessera::DrawState& st = o.state;
        ASSERT_EQ(st.light_count, 2);
        // The eye at (5,0,0) looking at the origin: eye x = -world z,
        // eye y = world y, eye z = world x - 5.
        const tessera::Light& l = st.lights[0];
        EXPECT_NEAR(l.position.x, -3, 1e-6);
        EXPECT_NEAR(l.position.y, 2, 1e-6);
        EXPECT_NEAR(l.position.z, 1 - 5, 1e-6);
        EXPECT_EQ(l.position.w, 1.0f);
        EXPECT_NEAR(l.spot_direction.x, 0, 1e-6);
        EXPECT_NEAR(l.spot_direction.z, -1, 1e-6);  // a direction: no translation
        EXPECT_EQ(l.spot_cutoff, 90.0f);
        EXPECT_EQ(l.spot_exponent, 128.0f);
        EXPECT_EQ(l.ambient, glm::vec4(0.1f, 0.2f, 0.3f, 0.4f));
        const tessera::Light& d = st.lights[1];
        EXPECT_NEAR(d.position.y, 1, 1e-6);
        EXPECT_EQ(d.position.w, 0.0f);  // directional: rotated only
        EXPECT_EQ(st.view, s.view);
        EXPECT_EQ(st.projection, s.projection);
    }
}

TEST(SceneLighting, ZeroToEightLights) {
    std::string eight = "[{}";
    for (int i = 1; i < 8; ++i) eight += ",{}";
    EXPECT_EQ(parse(with_lights(eight + "]")).objects[0].state.light_count, 8);
    EXPECT_EQ(parse(with_lights("[]")).objects[0].state.light_count, 0);
    EXPECT_SCENE_ERROR(with_lights(eight + ",{}]"), "lights: at most 8 lights, got 9");
}

TEST(SceneLighting, LightErrors) {
    EXPECT_SCENE_ERROR(with_lights(R"([{}, {"spot_exponent": 129}])"), "lights[1].spot_exponent: must be a finite number in [0, 128]");
    EXPECT_SCENE_ERROR(with_lights(R"([{"spot_exponent": -1}])"), "lights[0].spot_exponent: ");
    EXPECT_SCENE_ERROR(with_lights(R"([{"spot_cutoff": 91}])"), "lights[0].spot_cutoff: must be 180 or in [0, 90]");
    EXPECT_SCENE_ERROR(with_lights(R"([{"spot_cutoff": -1}])"), "lights[0].spot_cutoff: must be 180 or in [0, 90]");
    EXPECT_SCENE_ERROR(with_lights(R"([{"spot_cutoff": 179.5}])"), "lights[0].spot_cutoff: ");
    EXPECT_NO_THROW(parse(with_lights(R"([{"spot_cutoff": 0}, {"spot_cutoff": 180}])")));
    EXPECT_SCENE_ERROR(with_lights(R"([{"spot_cutoff": 30, "spot_direction": [0, 0, 0]}])"),
                       "lights[0].spot_direction: must not be zero on a spot light");
    EXPECT_NO_THROW(parse(with_lights(R"([{"spot_direction": [0, 0, 0]}])")));  // not a spot light
    EXPECT_SCENE_ERROR(with_lights(R"([{"attenuation": [0, 0, 0]}])"), "lights[0].attenuation: must not be all 0");
    EXPECT_SCENE_ERROR(with_lights(R"([{"attenuation": [1, -0.5, 0]}])"),
                       "lights[0].attenuation[1]: must be a finite number >= 0");
    EXPECT_SCENE_ERROR(with_lights(R"([{"attenuation": [1, 0]}])"), "lights[0].attenuation: must be an array of 3");
    EXPECT_SCENE_ERROR(with_lights(R"([{"position": [1, 2, 3]}])"), "lights[0].position: must be an array of 4");
    EXPECT_SCENE_ERROR(with_lights(R"([{"diffuse": [1, 1, 1, "a"]}])"), "lights[0].diffuse[3]: must be a finite number");
    EXPECT_SCENE_ERROR(with_lights(R"([{"color": [1, 1, 1, 1]}])"), "lights[0].color: unknown key");
    EXPECT_SCENE_ERROR(with_lights(R"([3])"), "lights[0]: must be an object");
}

TEST(SceneLighting, LightModel) {
    const Scene s = parse(document(object(kTriangle),
                                   R"("light_model": {"ambient": [0, 0.5, 1, 1], "local_viewer": true, "two_sided": true}, )"));
    EXPECT_EQ(s.light_model.ambient, glm::vec4(0, 0.5f, 1, 1));
    EXPECT_TRUE(s.light_model.local_viewer);
    EXPECT_TRUE(s.light_model.two_sided);
    EXPECT_TRUE(s.objects[0].state.light_model.two_sided);
    EXPECT_EQ(s.objects[0].state.light_model.ambient, s.light_model.ambient);
    const Scene d = parse(document(object(kTriangle), R"("light_model": {"two_sided": true}, )"));
    EXPECT_EQ(d.light_model.ambient, glm::vec4(0.2f, 0.2f, 0.2f, 1));
    EXPECT_FALSE(d.light_model.local_viewer);
    EXPECT_SCENE_ERROR(document("", R"("light_model": {"two_sided": "yes"}, )"), "light_model.two_sided: must be true or false");
    EXPECT_SCENE_ERROR(document("", R"("light_model": {"ambiant": [0,0,0,1]}, )"), "light_model.ambiant: unknown key");
}

TEST(SceneLighting, MaterialDefaultsAndBackMaterial) {
    const Scene s = parse(document(object(kTriangle)));
    const tessera::Material& m = s.objects[0].state.front_material;
    EXPECT_EQ(m.ambient, glm::vec4(0.2f, 0.2f, 0.2f, 1));
    EXPECT_EQ(m.diffuse, glm::vec4(0.8f, 0.8f, 0.8f, 1));
    EXPECT_EQ(m.specular, glm::vec4(0, 0, 0, 1));
    EXPECT_EQ(m.emission, glm::vec4(0, 0, 0, 1));
    EXPECT_EQ(m.shininess, 0.0f);

    const Scene t = parse(document(object(kTriangle, R"("material": {"diffuse": [1, 0, 0, 0.5], "shininess": 200,
                                                                     "emission": [2, 2, 2, 1]})")));
    const tessera::DrawState& st = t.objects[0].state;
    EXPECT_EQ(st.front_material.diffuse, glm::vec4(1, 0, 0, 0.5f));
    EXPECT_EQ(st.front_material.shininess, 200.0f);  // above 128 is allowed
    EXPECT_EQ(st.front_material.ambient, glm::vec4(0.2f, 0.2f, 0.2f, 1));
    // back_material defaults to material.
    EXPECT_EQ(st.back_material.diffuse, st.front_material.diffuse);
    EXPECT_EQ(st.back_material.emission, st.front_material.emission);

    const Scene b = parse(document(object(kTriangle, R"("material": {"diffuse": [1, 0, 0, 1]},
                                                        "back_material": {"specular": [1, 1, 1, 1]})")));
    const tessera::DrawState& bs = b.objects[0].state;
    EXPECT_EQ(bs.front_material.diffuse, glm::vec4(1, 0, 0, 1));
    // A given back_material takes the table's defaults, not the front's.
    EXPECT_EQ(bs.back_material.diffuse, glm::vec4(0.8f, 0.8f, 0.8f, 1));
    EXPECT_EQ(bs.back_material.specular, glm::vec4(1, 1, 1, 1));
}

TEST(SceneLighting, MaterialErrors) {
    EXPECT_SCENE_ERROR(document(object(kTriangle) + "," + object(kTriangle) + "," +
                                object(kTriangle, R"("material": {"shininess": -1})")),
                       "objects[2].material.shininess: must be a finite number >= 0");
    EXPECT_SCENE_ERROR(document(object(kTriangle, R"("back_material": {"ambient": [1, 1, 1]})")),
                       "objects[0].back_material.ambient: must be an array of 4 finite numbers (RGBA)");
    EXPECT_SCENE_ERROR(document(object(kTriangle, R"("material": {"shininess": "high"})")),
                       "objects[0].material.shininess: must be a finite number >= 0");
}

}  // namespace
