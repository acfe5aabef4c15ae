// GL ES 1.1 error semantics of the facade: the first error sticks until
// glGetError reads it, and an erroneous call changes nothing.
#include "gl_context_test.h"

#include <tessera/gles1.h>

#include <gtest/gtest.h>

#include <array>

namespace {

class Gles1 : public gles1_test::GlContextTest {
protected:
    void draw_full_screen_quad() { draw_quad(0.0f); }
};

TEST_F(Gles1, FirstErrorSticksUntilRead) {
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    glEnable(0x1234);              // GL_INVALID_ENUM
    glMatrixMode(GL_MODELVIEW);
    glPopMatrix();                 // GL_STACK_UNDERFLOW, but the first error wins
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(Gles1, MatrixStackLimits) {
    glMatrixMode(GL_PROJECTION);
    for (int i = 0; i < 3; ++i) glPushMatrix();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    glPushMatrix();
    EXPECT_EQ(glGetError(), GLenum(GL_STACK_OVERFLOW));
    for (int i = 0; i < 3; ++i) glPopMatrix();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    glPopMatrix();
    EXPECT_EQ(glGetError(), GLenum(GL_STACK_UNDERFLOW));
}

TEST_F(Gles1, InvalidValuesAreRejectedAndChangeNothing) {
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 120.0f);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, -1.0f);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 129.0f);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glLightf(GL_LIGHT0 + 8, GL_SPOT_CUTOFF, 10.0f);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glDrawArrays(GL_TRIANGLES, 0, -1);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, nullptr);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glClear(0x80000000u);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glBlendFunc(GL_SRC_COLOR, GL_ZERO);  // GL_SRC_COLOR is a destination factor only
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
}

TEST_F(Gles1, ClearAndDrawReachTheFramebuffer) {
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    EXPECT_EQ(pixel(3, 3)[2], 255);
    glColor4f(1, 0, 0, 1);
    draw_full_screen_quad();
    glFinish();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    EXPECT_EQ(pixel(3, 3)[0], 255);
    EXPECT_EQ(pixel(3, 3)[2], 0);
}

TEST_F(Gles1, VertexArraysAreReadAtTheDrawCall) {
    GLfloat quad[] = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor4f(0, 1, 0, 1);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, quad);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
    for (GLfloat& v : quad) v *= 0.0f;  // changing the array after the call must not matter
    glFinish();
    EXPECT_EQ(pixel(0, 0)[1], 255);
    EXPECT_EQ(pixel(15, 15)[1], 255);
}

TEST_F(Gles1, EnableStateIsQueryable) {
    EXPECT_EQ(glIsEnabled(GL_LIGHTING), GL_FALSE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT3);
    EXPECT_EQ(glIsEnabled(GL_LIGHTING), GL_TRUE);
    EXPECT_EQ(glIsEnabled(GL_LIGHT3), GL_TRUE);
    glDisable(GL_LIGHT3);
    EXPECT_EQ(glIsEnabled(GL_LIGHT3), GL_FALSE);
}

// 16x16 framebuffer: window pixel (i, j) is at NDC ((i + 0.5) / 8 - 1, ...).
TEST_F(Gles1, PointsAndLinesWithSizes) {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor4f(1, 0, 0, 1);
    const GLfloat point[] = {(4.5f / 8) - 1, (4.5f / 8) - 1, 0};  // the center of pixel (4, 4)
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, point);
    glPointSize(3.2f);  // rounds to 3
    glDrawArrays(GL_POINTS, 0, 1);
    glColor4f(0, 1, 0, 1);
    const GLfloat line[] = {(1.5f / 8) - 1, (12.5f / 8) - 1, 0, (14.5f / 8) - 1, (12.5f / 8) - 1, 0};
    glVertexPointer(3, GL_FLOAT, 0, line);
    glLineWidth(2.0f);
    const GLubyte idx[] = {0, 1};
    glDrawElements(GL_LINES, 2, GL_UNSIGNED_BYTE, idx);
    glFinish();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    int red = 0, green = 0;
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            red += pixel(x, y)[0] == 255;
            green += pixel(x, y)[1] == 255;
        }
    EXPECT_EQ(red, 9);                   // 3 x 3 around pixel (4, 4)
    EXPECT_EQ(pixel(3, 5)[0], 255);
    EXPECT_EQ(green, 13 * 2);            // columns 1..13, rows 11 and 12 (centers in [11.5, 13.5))
    EXPECT_EQ(pixel(1, 12)[1], 255);
    EXPECT_EQ(pixel(13, 11)[1], 255);
    EXPECT_EQ(pixel(14, 12)[1], 0);      // the end point's pixel: the diamond-exit rule
}

TEST_F(Gles1, LineStripsAndLoops) {
    // Corners at the centers of pixels (4, 4) and (11, 11): inside diamonds.
    const GLfloat square[] = {-0.4375f, -0.4375f, 0, 0.4375f, -0.4375f, 0, 0.4375f, 0.4375f, 0, -0.4375f, 0.4375f, 0};
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, square);
    const auto count = [&](GLenum mode) {
        glClearColor(0, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glDrawArrays(mode, 0, 4);
        glFinish();
        int n = 0;
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 16; ++x) n += pixel(x, y)[0] != 0;
        return n;
    };
    const int strip = count(GL_LINE_STRIP), loop = count(GL_LINE_LOOP);
    EXPECT_EQ(strip, 3 * 7);  // three sides of 7 pixels: each corner drawn once, by the side leaving it
    EXPECT_EQ(loop, 4 * 7);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(Gles1, PointSizeAndLineWidthErrorsAndClamping) {
    for (GLfloat bad : {0.0f, -1.0f, __builtin_nanf("")}) {
        glPointSize(bad);
        EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE)) << bad;
        glLineWidth(bad);
        EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE)) << bad;
    }
    // Above the range: clamped to 64 (no error), so a 64-pixel point covers everything.
    glPointSize(1000.0f);
    glLineWidth(0.25f);  // below 1: clamped to 1
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    const GLfloat center[] = {0, 0, 0};
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, center);
    glDrawArrays(GL_POINTS, 0, 1);
    glFinish();
    EXPECT_EQ(pixel(0, 0)[0], 255);
    EXPECT_EQ(pixel(15, 15)[0], 255);
    // An invalid mode is still GL_INVALID_ENUM.
    glDrawArrays(0x0007, 0, 1);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
}

TEST(Gles1NoContext, CallsWithoutAContextSetInvalidOperation) {
    tessera::gles1::make_current(nullptr);
    glEnable(GL_LIGHTING);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

}  // namespace
