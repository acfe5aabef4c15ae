// GL ES 1.1 texture calls of the facade: names, uploads, parameters and the
// texture environment with GL's error semantics; completeness (a mipmapped
// min filter needs every level, or GL_GENERATE_MIPMAP) and what is drawn.
#include "gl_context_test.h"

#include <tessera/gles1.h>

#include <gtest/gtest.h>

#include <array>
#include <vector>

namespace {

class Gles1Texture : public gles1_test::GlContextTest {
protected:
    Gles1Texture() : GlContextTest(8, 8) {}


    // As ints, to compare with brace lists.
    std::array<int, 4> pixel(int x, int y) const {
        const std::uint8_t* p = fb_.color_row(y) + 4 * x;
        return {p[0], p[1], p[2], p[3]};
    }
    // A full-screen quad with texture coordinates 0..st_max, unlit, white,
    // over a cleared framebuffer.
    void draw_textured_quad(float st_max = 1.0f) {
        static const GLfloat quad[] = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
        const GLfloat st[] = {0, 0, st_max, 0, st_max, st_max, 0, st_max};
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT);
        glEnableClientState(GL_VERTEX_ARRAY);
        glVertexPointer(3, GL_FLOAT, 0, quad);
        glEnableClientState(GL_TEXTURE_COORD_ARRAY);
        glTexCoordPointer(2, GL_FLOAT, 0, st);
        glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
        glFinish();
    }

};

const std::uint8_t kRed4x4[4 * 4 * 4] = {
#define R 200, 0, 0, 255
    R, R, R, R, R, R, R, R, R, R, R, R, R, R, R, R
#undef R
};

TEST_F(Gles1Texture, NamesBindAndDelete) {
    GLuint names[3] = {};
    glGenTextures(3, names);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    EXPECT_NE(names[0], 0u);
    EXPECT_NE(names[0], names[1]);
    EXPECT_NE(names[1], names[2]);
    EXPECT_TRUE(glIsTexture(names[1]));
    glDeleteTextures(1, &names[1]);
    EXPECT_FALSE(glIsTexture(names[1]));
    EXPECT_FALSE(glIsTexture(0));
    glGenTextures(-1, names);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glDeleteTextures(-1, names);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glBindTexture(0x1234, names[0]);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glBindTexture(GL_TEXTURE_2D, 77);  // an unused name becomes a texture when bound
    EXPECT_TRUE(glIsTexture(77));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(Gles1Texture, TexImageErrors) {
    glTexImage2D(0x1234, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, kRed4x4);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, 0x1234, GL_UNSIGNED_BYTE, kRed4x4);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_FLOAT, kRed4x4);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glTexImage2D(GL_TEXTURE_2D, -1, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, kRed4x4);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, -4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, kRed4x4);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, kRed4x4);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glTexImage2D(GL_TEXTURE_2D, 0, 3, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, kRed4x4);  // desktop-style count
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, kRed4x4);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, kRed4x4);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    glPixelStorei(GL_UNPACK_ALIGNMENT, 3);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glPixelStorei(0x1234, 4);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
}

TEST_F(Gles1Texture, ParameterAndEnvErrors) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR);  // not a mag filter
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, 0x2900);  // GL_CLAMP: not in GL ES
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glTexParameterf(0x1234, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glTexParameteri(GL_TEXTURE_2D, 0x1234, GL_LINEAR);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GLfloat(GL_CLAMP_TO_EDGE));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, 0x1234);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, 1.0f);  // a vector: only glTexEnvfv
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glTexEnvi(0x1234, GL_TEXTURE_ENV_MODE, GL_DECAL);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    const GLfloat color[4] = {1, 0.5f, 0, 2};
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, color);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    glTexCoordPointer(1, GL_FLOAT, 0, color);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glTexCoordPointer(2, GL_UNSIGNED_BYTE, 0, color);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glEnable(GL_TEXTURE_2D);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    EXPECT_TRUE(glIsEnabled(GL_TEXTURE_2D));
    EXPECT_TRUE(glIsEnabled(GL_TEXTURE_COORD_ARRAY));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// A 4x4 texture with the default min filter (GL_NEAREST_MIPMAP_LINEAR)
// needs levels 1 and 2: without them it is incomplete and the quad is drawn
// as if texturing were off (white), even where it is magnified.
TEST_F(Gles1Texture, IncompleteMipmappedTextureDrawsUntextured) {
    GLuint name = 0;
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_2D, name);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, kRed4x4);
    glEnable(GL_TEXTURE_2D);  // default min filter: GL_NEAREST_MIPMAP_LINEAR, levels 1, 2 missing
    draw_textured_quad();
    EXPECT_EQ(pixel(3, 3), (std::array<int, 4>{255, 255, 255, 255}));
    // The missing levels, uploaded: complete, red (all levels are red).
    glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, kRed4x4);
    glTexImage2D(GL_TEXTURE_2D, 2, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, kRed4x4);
    draw_textured_quad();
    EXPECT_EQ(pixel(3, 3), (std::array<int, 4>{200, 0, 0, 255}));
    // A level of the wrong size makes it incomplete again.
    glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, kRed4x4);
    draw_textured_quad();
    EXPECT_EQ(pixel(3, 3), (std::array<int, 4>{255, 255, 255, 255}));
    // A non-mipmapped min filter needs level 0 only.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    draw_textured_quad();
    EXPECT_EQ(pixel(3, 3), (std::array<int, 4>{200, 0, 0, 255}));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// GL_GENERATE_MIPMAP makes the levels from level 0 (tessera's box filter):
// a 2x2 checker minified to its 1x1 level is the mean color.
TEST_F(Gles1Texture, GenerateMipmapMakesTheLevels) {
    const std::uint8_t checker[16] = {255, 0, 0, 255, 0, 0, 255, 255, 0, 0, 255, 255, 255, 0, 0, 255};
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, checker);
    glEnable(GL_TEXTURE_2D);
    // 2 texels over 8 pixels is magnification: shrink the quad to 1 pixel
    // per 2 texels by texture coordinates 0..8 (repeat).
    draw_textured_quad(8.0f);
    EXPECT_EQ(pixel(2, 5), (std::array<int, 4>{128, 0, 128, 255}));  // (255 + 0 + 0 + 255) / 4, rounded
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// An RGB texture has no alpha: GL_REPLACE takes its color and keeps the
// fragment's alpha. Rows are padded to GL_UNPACK_ALIGNMENT (4 by default).
TEST_F(Gles1Texture, RgbReplaceKeepsFragmentAlphaAndRowsAreAligned) {
    // 1x2 RGB: each row is 3 bytes, padded to 4.
    const std::uint8_t rgb[8] = {10, 20, 30, 0xEE, 40, 50, 60, 0xEE};
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 1, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glColor4f(1, 1, 1, 0.5f);
    draw_textured_quad();
    EXPECT_EQ(pixel(3, 1), (std::array<int, 4>{10, 20, 30, 128}));  // t < 1/2: row 0
    EXPECT_EQ(pixel(3, 6), (std::array<int, 4>{40, 50, 60, 128}));  // row 1, read past the padding
    // GL_TEXTURE_2D off: untextured.
    glDisable(GL_TEXTURE_2D);
    draw_textured_quad();
    EXPECT_EQ(pixel(3, 6), (std::array<int, 4>{255, 255, 255, 128}));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

}  // namespace
