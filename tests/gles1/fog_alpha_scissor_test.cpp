// The facade's fog, alpha test and scissor calls: GL ES 1.1 error semantics,
// glIsEnabled, and what they draw (the scissored glClear included).
#include "gl_context_test.h"

#include <tessera/gles1.h>

#include <gtest/gtest.h>

#include <array>

namespace {

class Gles1Fragment : public gles1_test::GlContextTest {};

using Rgba = std::array<std::uint8_t, 4>;

TEST_F(Gles1Fragment, CapabilitiesStartOffAndToggle) {
    for (GLenum cap : {GL_FOG, GL_ALPHA_TEST, GL_SCISSOR_TEST}) {
        EXPECT_EQ(glIsEnabled(cap), GL_FALSE);
        glEnable(cap);
        EXPECT_EQ(glIsEnabled(cap), GL_TRUE);
        glDisable(cap);
        EXPECT_EQ(glIsEnabled(cap), GL_FALSE);
    }
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(Gles1Fragment, FogErrors) {
    glFogf(GL_FOG_MODE, 0.5f);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glFogf(GL_FOG_DENSITY, -1.0f);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glFogf(GL_FOG_COLOR, 1.0f);  // scalar form: not a scalar parameter
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glFogf(0x1234, 1.0f);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glFogf(GL_FOG_START, 1.0f / 0.0f);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glFogx(GL_FOG_MODE, GL_EXP2);
    glFogx(GL_FOG_DENSITY, 1 << 15);  // 0.5
    const GLfixed color[4] = {1 << 16, 0, 0, 1 << 16};
    glFogxv(GL_FOG_COLOR, color);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(Gles1Fragment, FogMixesTheFogColor) {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_FOG);
    glFogf(GL_FOG_MODE, GLfloat(GL_LINEAR));
    glFogf(GL_FOG_START, -1.0f);
    glFogf(GL_FOG_END, 3.0f);  // identity matrices: |z_e| = 1 for z = -1 ... f = (3 - 1) / 4 = 0.5
    const GLfloat fog_color[4] = {0, 0, 2, 1};  // clamped to 1
    glFogfv(GL_FOG_COLOR, fog_color);
    glColor4f(1, 0, 0, 1);
    draw_quad(-1.0f);  // z_e = -1 is the near plane of the identity projection: still inside
    glFinish();
    EXPECT_EQ(pixel(5, 5), (Rgba{128, 0, 128, 255}));  // 127.5: ties to even
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(Gles1Fragment, AlphaFuncErrorsAndClamp) {
    glAlphaFunc(0x1234, 0.5f);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GEQUAL, 7.0f);  // clamped to 1
    glColor4f(0, 1, 0, 0.999f);    // 254.7 -> 255: passes alpha >= 255
    draw_quad(0.0f);
    glFinish();
    EXPECT_EQ(pixel(3, 3), (Rgba{0, 255, 0, 255}));
    glColor4f(1, 0, 0, 0.997f);  // 254.2 -> 254: fails
    draw_quad(0.0f);
    glFinish();
    EXPECT_EQ(pixel(3, 3), (Rgba{0, 255, 0, 255}));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(Gles1Fragment, ScissorErrorsAndDrawing) {
    glScissor(0, 0, -1, 4);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glScissor(0, 0, 4, -1);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(4, 2, 3, 5);  // pixels [4, 7) x [2, 7)
    glColor4f(1, 1, 1, 1);
    draw_quad(0.0f);
    glFinish();
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            const bool in = x >= 4 && x < 7 && y >= 2 && y < 7;
            ASSERT_EQ(pixel(x, y), in ? (Rgba{255, 255, 255, 255}) : (Rgba{0, 0, 0, 255})) << x << "," << y;
        }
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(Gles1Fragment, ClearHonoursTheScissor) {
    glClearColor(0, 0, 1, 1);
    glClearDepthf(1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(-3, 10, 8, 100);  // partly outside: pixels [0, 5) x [10, 16)
    glClearColor(1, 0, 0, 0.5f);
    glClearDepthf(0.25f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glScissor(10, 0, 6, 4);
    glClearDepthf(0.5f);
    glClear(GL_DEPTH_BUFFER_BIT);  // depth only: color unchanged
    glFinish();
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            const bool red = x < 5 && y >= 10, depth_only = x >= 10 && y < 4;
            ASSERT_EQ(pixel(x, y), red ? (Rgba{255, 0, 0, 128}) : (Rgba{0, 0, 255, 255})) << x << "," << y;
            ASSERT_EQ(depth(x, y), red ? 0.25f : depth_only ? 0.5f : 1.0f) << x << "," << y;
        }
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

}  // namespace
