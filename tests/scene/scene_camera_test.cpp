// `camera`: the matrices of gluPerspective, glFrustum, glOrtho, gluLookAt
// and explicit matrices, their combinations and errors.
#include "scene_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

using namespace scene_test;

Scene with_camera(const std::string& camera) {
    return parse(R"({"format": "tessera-scene/1", "width": 200, "height": 100, "camera": )" + camera +
                 R"(, "objects": []})");
}

std::string camera_error(const std::string& camera) {
    return error_of(R"({"format": "tessera-scene/1", "width": 200, "height": 100, "camera": )" + camera +
                    R"(, "objects": []})");
}

#define EXPECT_CAMERA_ERROR(camera, prefix) EXPECT_TRUE(starts_with(camera_error(camera), prefix))

void expect_near(const glm::mat4& a, const glm::dmat4& b) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(a[c][r], b[c][r], 1e-6 * (1 + std::abs(b[c][r]))) << c << "," << r;
}

TEST(SceneCamera, PerspectiveIsGluPerspectiveWithDefaultAspect) {
    const Scene s = with_camera(R"({"perspective": {"fovy": 90, "near": 1, "far": 3}})");
    // f = cot(45 deg) = 1, aspect = 200/100.
    glm::dmat4 expected(0.0);
    expected[0][0] = 0.5;
    expected[1][1] = 1;
    expected[2][2] = (3.0 + 1.0) / (1.0 - 3.0);
    expected[2][3] = -1;
    expected[3][2] = 2.0 * 3 * 1 / (1.0 - 3.0);
    expect_near(s.projection, expected);
    EXPECT_EQ(s.view, glm::mat4(1.0f));
    const Scene a = with_camera(R"({"perspective": {"fovy": 90, "near": 1, "far": 3, "aspect": 1}})");
    EXPECT_FLOAT_EQ(a.projection[0][0], 1.0f);
}

TEST(SceneCamera, FrustumAndOrthoAreTheGlMatrices) {
    const Scene f = with_camera(R"({"frustum": {"left": -1, "right": 3, "bottom": -2, "top": 2, "near": 1, "far": 5}})");
    glm::dmat4 fe(0.0);
    fe[0][0] = 2.0 / 4;
    fe[1][1] = 2.0 / 4;
    fe[2][0] = 2.0 / 4;
    fe[2][1] = 0;
    fe[2][2] = -6.0 / 4;
    fe[2][3] = -1;
    fe[3][2] = -10.0 / 4;
    expect_near(f.projection, fe);

    const Scene o = with_camera(R"({"ortho": {"left": 0, "right": 200, "bottom": 0, "top": 100, "near": -1, "far": 1}})");
    glm::dmat4 oe(1.0);
    oe[0][0] = 2.0 / 200;
    oe[1][1] = 2.0 / 100;
    oe[2][2] = -1;
    oe[3][0] = -1;
    oe[3][1] = -1;
    oe[3][2] = 0;
    expect_near(o.projection, oe);
}

TEST(SceneCamera, LookAtIsGluLookAt) {
    const Scene s = with_camera(R"({"perspective": {"fovy": 45, "near": 1, "far": 10},
                                    "look_at": {"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0]}})");
    glm::dmat4 expected(1.0);
    expected[3][2] = -5;  // a translation only
    expect_near(s.view, expected);

    // Looking down -x from (3, 0, 0) with z up: x_eye = y, y_eye = z.
    const Scene t = with_camera(R"({"perspective": {"fovy": 45, "near": 1, "far": 10},
                                    "look_at": {"eye": [3, 0, 0], "center": [0, 0, 0], "up": [0, 0, 7]}})");
    const glm::vec4 p = t.view * glm::vec4(1, 2, 3, 1);
    EXPECT_NEAR(p.x, 2, 1e-6);
    EXPECT_NEAR(p.y, 3, 1e-6);
    EXPECT_NEAR(p.z, -(3 - 1), 1e-6);
}

TEST(SceneCamera, ExplicitMatricesAreColumnMajorAndCombine) {
    const std::string m = "[1,2,3,4, 5,6,7,8, 9,10,11,12, 13,14,15,16]";
    const Scene s = with_camera(R"({"projection": )" + m + R"(, "view": )" + m + "}");
    EXPECT_EQ(s.projection[0][1], 2.0f);  // column 0, row 1
    EXPECT_EQ(s.projection[3][0], 13.0f);
    EXPECT_EQ(s.view, s.projection);
    // Explicit projection with look_at; a description with an explicit view.
    const Scene a = with_camera(R"({"projection": )" + m +
                                R"(, "look_at": {"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0]}})");
    EXPECT_EQ(a.view[3][2], -5.0f);
    const Scene b = with_camera(R"({"ortho": {"left": -1, "right": 1, "bottom": -1, "top": 1, "near": -1, "far": 1},
                                    "view": )" + m + "}");
    EXPECT_EQ(b.view[1][1], 6.0f);
    // A projection alone: view is identity.
    EXPECT_EQ(with_camera(R"({"projection": )" + m + "}").view, glm::mat4(1.0f));
}

TEST(SceneCamera, TwoProjectionsOrTwoViewsAreErrors) {
    EXPECT_CAMERA_ERROR(R"({"perspective": {"fovy": 45, "near": 1, "far": 10},
                            "ortho": {"left": -1, "right": 1, "bottom": -1, "top": 1, "near": -1, "far": 1}})",
                        "camera.ortho: only one projection may be given (the camera already has \"perspective\")");
    EXPECT_CAMERA_ERROR(R"({"projection": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1], "frustum": {}})",
                        "camera.frustum: only one projection");
    EXPECT_CAMERA_ERROR(R"({"perspective": {"fovy": 45, "near": 1, "far": 10}, "view": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1],
                            "look_at": {"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0]}})",
                        "camera.look_at: only one view may be given (the camera already has \"view\")");
    EXPECT_CAMERA_ERROR(R"({"look_at": {"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0]}})",
                        "camera: needs a projection");
    EXPECT_CAMERA_ERROR(R"({})", "camera: needs a projection");
    EXPECT_CAMERA_ERROR(R"({"fovy": 45})", "camera.fovy: unknown key");
}

TEST(SceneCamera, PerspectiveErrors) {
    EXPECT_CAMERA_ERROR(R"({"perspective": {"fovy": 0, "near": 1, "far": 10}})",
                        "camera.perspective.fovy: must be in (0, 180) degrees");
    EXPECT_CAMERA_ERROR(R"({"perspective": {"fovy": 180, "near": 1, "far": 10}})", "camera.perspective.fovy: ");
    EXPECT_CAMERA_ERROR(R"({"perspective": {"fovy": 45, "near": 0, "far": 10}})",
                        "camera.perspective.near: must be > 0");
    EXPECT_CAMERA_ERROR(R"({"perspective": {"fovy": 45, "near": 2, "far": 2}})",
                        "camera.perspective.far: must be > near");
    EXPECT_CAMERA_ERROR(R"({"perspective": {"fovy": 45, "near": 1, "far": 10, "aspect": 0}})",
                        "camera.perspective.aspect: must be a finite number > 0");
    EXPECT_CAMERA_ERROR(R"({"perspective": {"near": 1, "far": 10}})", "camera.perspective.fovy: missing (required)");
    EXPECT_CAMERA_ERROR(R"({"perspective": {"fovy": 45, "far": 10}})", "camera.perspective.near: missing (required)");
}

TEST(SceneCamera, FrustumAndOrthoErrors) {
    const std::string box = R"("left": -1, "right": 1, "bottom": -1, "top": 1, )";
    EXPECT_CAMERA_ERROR(R"({"frustum": {"left": 1, "right": 1, "bottom": -1, "top": 1, "near": 1, "far": 2}})",
                        "camera.frustum.right: must differ from left");
    EXPECT_CAMERA_ERROR(R"({"ortho": {"left": -1, "right": 1, "bottom": 2, "top": 2, "near": 1, "far": 2}})",
                        "camera.ortho.top: must differ from bottom");
    EXPECT_CAMERA_ERROR(R"({"frustum": {)" + box + R"("near": -1, "far": 2}})", "camera.frustum.near: must be > 0");
    EXPECT_CAMERA_ERROR(R"({"frustum": {)" + box + R"("near": 1, "far": 0.5}})", "camera.frustum.far: must be > near");
    EXPECT_CAMERA_ERROR(R"({"ortho": {)" + box + R"("near": 1, "far": 1}})", "camera.ortho.far: must differ from near");
    EXPECT_NO_THROW(with_camera(R"({"ortho": {)" + box + R"("near": 5, "far": -5}})"));  // reversed depth is allowed
    EXPECT_CAMERA_ERROR(R"({"ortho": {)" + box + R"("near": 1}})", "camera.ortho.far: missing (required)");
}

TEST(SceneCamera, LookAtErrors) {
    const std::string p = R"("perspective": {"fovy": 45, "near": 1, "far": 10}, )";
    EXPECT_CAMERA_ERROR("{" + p + R"("look_at": {"eye": [1, 2, 3], "center": [1, 2, 3], "up": [0, 1, 0]}})",
                        "camera.look_at.center: must differ from eye");
    EXPECT_CAMERA_ERROR("{" + p + R"("look_at": {"eye": [0, 5, 0], "center": [0, 0, 0], "up": [0, 2, 0]}})",
                        "camera.look_at.up: must not be zero or parallel to center - eye");
    EXPECT_CAMERA_ERROR("{" + p + R"("look_at": {"eye": [0, 5, 0], "center": [0, 0, 0], "up": [0, 0, 0]}})",
                        "camera.look_at.up: must not be zero or parallel");
    EXPECT_CAMERA_ERROR("{" + p + R"("look_at": {"eye": [0, 5], "center": [0, 0, 0], "up": [0, 1, 0]}})",
                        "camera.look_at.eye: must be an array of 3 finite numbers");
    EXPECT_CAMERA_ERROR("{" + p + R"("look_at": {"eye": [0, 5, 1], "center": [0, 0, 0]}})",
                        "camera.look_at.up: missing (required)");
}

TEST(SceneCamera, MatrixErrors) {
    EXPECT_CAMERA_ERROR(R"({"projection": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0]})",
                        "camera.projection: must be an array of 16 finite numbers");
    EXPECT_CAMERA_ERROR(R"({"projection": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,null]})",
                        "camera.projection[15]: must be a finite number");
    EXPECT_CAMERA_ERROR(R"({"projection": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1], "view": "identity"})",
                        "camera.view: must be an array of 16");
}

}  // namespace
