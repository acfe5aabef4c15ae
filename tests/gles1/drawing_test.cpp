// What the Common profile's data paths draw: every vertex array type and
// buffer objects give the same image as float client arrays; viewports,
// glReadPixels, texture sub-images, 16-bit and paletted texels,
// OES_draw_texture, OES_point_size_array; share groups and surfaceless
// contexts of the native API.
#include "gl_context_test.h"

#include <tessera/gles1.h>

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace {

using gles1_test::GlContextTest;

class Gles1Drawing : public GlContextTest {
protected:
    std::vector<std::uint8_t> image() const {
        std::vector<std::uint8_t> all;
        for (int y = 0; y < fb_.height(); ++y) all.insert(all.end(), fb_.color_row(y), fb_.color_row(y) + 4 * fb_.width());
        return all;
    }
    void clear() {
        glClearColor(0, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    }
    // A lit, colored triangle from the arrays set up by the caller; the frame's bytes.
    std::vector<std::uint8_t> draw_triangle() {
        clear();
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glEnable(GL_COLOR_MATERIAL);
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_NORMAL_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glFinish();
        EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
        return image();
    }
};

// Positions in units of 1/8 so that byte, short, fixed and float are exact;
// the projection scales them back.
const int kPositions[9] = {-7, -6, 0, 7, -5, 0, 0, 7, 0};
const int kNormals[9] = {0, 0, 126, 0, 90, 90, 90, 0, 90};  // byte values (normalized; 126: the short form fits)
const GLubyte kColors[12] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255};

TEST_F(Gles1Drawing, EveryVertexArrayTypeDrawsTheSameImage) {
    glMatrixMode(GL_PROJECTION);
    glScalef(1.0f / 8.0f, 1.0f / 8.0f, 1.0f);
    std::vector<GLfloat> pf(9), nf(9), cf(12);
    std::vector<GLshort> ps(9), ns(9);
    std::vector<GLbyte> pb(9), nb(9);
    std::vector<GLfixed> px(9), nx(9), cx(12);
    for (int i = 0; i < 9; ++i) {
        pf[i] = GLfloat(kPositions[i]);
        ps[i] = GLshort(kPositions[i]);
        pb[i] = GLbyte(kPositions[i]);
        px[i] = kPositions[i] * 65536;
        nb[i] = GLbyte(kNormals[i]);
        nf[i] = (2.0f * kNormals[i] + 1.0f) / 255.0f;  // GL ES 1.1 table 2.7's byte conversion
        nx[i] = GLfixed(nf[i] * 65536.0f);
        ns[i] = GLshort(kNormals[i] * 258 + 128);  // (2c + 1) / 65535 == (2 * 127-unit + 1) / 255
    }
    for (int i = 0; i < 12; ++i) {
        cf[i] = kColors[i] / 255.0f;
        cx[i] = kColors[i] == 255 ? 65536 : 0;
    }
    glVertexPointer(3, GL_FLOAT, 0, pf.data());
    glNormalPointer(GL_FLOAT, 0, nf.data());
    glColorPointer(4, GL_FLOAT, 0, cf.data());
    const std::vector<std::uint8_t> reference = draw_triangle();
    int lit = 0;
    for (std::size_t i = 0; i < reference.size(); i += 4) lit += reference[i] + reference[i + 1] + reference[i + 2] > 0;
    ASSERT_GT(lit, 20);

    glVertexPointer(3, GL_SHORT, 0, ps.data());
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, kColors);
    glNormalPointer(GL_BYTE, 0, nb.data());
    EXPECT_EQ(draw_triangle(), reference) << "short positions, byte normals, ubyte colors";
    // Short normals and 16.16 normals equal the byte normals in exact arithmetic
    // but not in float: the lit colors may differ by one step.
    auto expect_within_one = [&](const std::vector<std::uint8_t>& got, const char* what) {
        ASSERT_EQ(got.size(), reference.size());
        int off = 0;
        for (std::size_t i = 0; i < got.size(); ++i) off += std::abs(int(got[i]) - int(reference[i])) > 1;
        EXPECT_EQ(off, 0) << what;
    };
    glVertexPointer(3, GL_BYTE, 0, pb.data());
    glNormalPointer(GL_SHORT, 0, ns.data());
    expect_within_one(draw_triangle(), "byte positions, short normals");
    glVertexPointer(3, GL_FIXED, 0, px.data());
    glNormalPointer(GL_FIXED, 0, nx.data());
    glColorPointer(4, GL_FIXED, 0, cx.data());
    expect_within_one(draw_triangle(), "fixed positions, normals and colors");
    glVertexPointer(3, GL_FIXED, 0, px.data());
    glNormalPointer(GL_BYTE, 0, nb.data());
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, kColors);
    EXPECT_EQ(draw_triangle(), reference) << "fixed positions";
}

TEST_F(Gles1Drawing, BufferObjectsDrawAsClientArrays) {
    const GLfloat positions[] = {-1, -1, 0, 1, -1, 0, 0, 1, 0};
    const GLfloat normals[] = {0, 0, 1, 0, 0.7f, 0.7f, 0.7f, 0, 0.7f};
    glVertexPointer(3, GL_FLOAT, 0, positions);
    glNormalPointer(GL_FLOAT, 0, normals);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, kColors);
    const std::vector<std::uint8_t> reference = draw_triangle();

    GLuint buffers[2];
    glGenBuffers(2, buffers);
    EXPECT_EQ(glIsBuffer(buffers[0]), GL_TRUE);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    std::vector<std::uint8_t> packed(sizeof positions + sizeof normals + sizeof kColors);
    std::memcpy(packed.data(), positions, sizeof positions);
    std::memcpy(packed.data() + sizeof positions, normals, sizeof normals);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(packed.size()), nullptr, GL_DYNAMIC_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(packed.size() - sizeof kColors), packed.data());
    glBufferSubData(GL_ARRAY_BUFFER, sizeof positions + sizeof normals, sizeof kColors, kColors);
    GLint size = 0, usage = 0;
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &size);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_USAGE, &usage);
    EXPECT_EQ(size, GLint(packed.size()));
    EXPECT_EQ(usage, GL_DYNAMIC_DRAW);
    glVertexPointer(3, GL_FLOAT, 0, nullptr);
    glNormalPointer(GL_FLOAT, 0, reinterpret_cast<const void*>(sizeof positions));
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, reinterpret_cast<const void*>(sizeof positions + sizeof normals));
    glBindBuffer(GL_ARRAY_BUFFER, 0);  // the arrays keep their buffer
    GLint binding = -1;
    glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &binding);
    EXPECT_EQ(GLuint(binding), buffers[0]);
    EXPECT_EQ(draw_triangle(), reference) << "glDrawArrays from a buffer";

    const GLushort indices[] = {0, 1, 2};
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof indices, indices, GL_STATIC_DRAW);
    clear();
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, nullptr);
    glFinish();
    EXPECT_EQ(image(), reference) << "glDrawElements with indices from a buffer";
    glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 2, 8, indices);  // past the end
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glDeleteBuffers(2, buffers);
    EXPECT_EQ(glIsBuffer(buffers[0]), GL_FALSE);
    glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &binding);
    EXPECT_EQ(binding, 0);
}

TEST_F(Gles1Drawing, ViewportPlacesTheImageAndDepthRangeMapsDepth) {
    clear();
    glViewport(4, 2, 8, 6);
    glDepthRangef(0.5f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glColor4f(0, 1, 0, 1);
    draw_quad(0.0f);  // NDC z 0: window depth 0.75
    glFinish();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            const bool inside = x >= 4 && x < 12 && y >= 2 && y < 8;
            EXPECT_EQ(pixel(x, y)[1], inside ? 255 : 0) << x << "," << y;
            if (inside) {
                EXPECT_NEAR(depth(x, y), 0.75f, 1e-6f);
            }
        }
}

TEST_F(Gles1Drawing, ReadPixelsReturnsTheFramebufferRowsWithPackAlignment) {
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 3, 2);
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    std::vector<GLubyte> out(5 * 4 * 4, 7);
    glPixelStorei(GL_PACK_ALIGNMENT, 8);  // 5 pixels = 20 bytes, rows padded to 24
    glReadPixels(1, 1, 5, 3, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    EXPECT_EQ(out[2], 255);            // (1, 1): blue
    EXPECT_EQ(out[2 * 4 + 0], 255);    // (3, 1): red
    EXPECT_EQ(out[24 + 0], 255);       // (1, 2): red
    EXPECT_EQ(out[20], 7);             // padding untouched
}

TEST_F(Gles1Drawing, TextureSubImagesSixteenBitAndPalettedTexelsSample) {
    glEnable(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    const GLfloat st[] = {0, 0, 1, 0, 1, 1, 0, 1};
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, 0, st);
    auto sample = [&] {
        clear();
        draw_quad();
        glFinish();
        EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
        return std::array<std::array<std::uint8_t, 4>, 2>{pixel(2, 2), pixel(13, 13)};
    };
    // 2x2 565: red, green / blue, white (bottom row first).
    const GLushort t565[4] = {0xF800, 0x07E0, 0x001F, 0xFFFF};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 2, 0, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, t565);
    auto s = sample();
    EXPECT_EQ(s[0], (std::array<std::uint8_t, 4>{255, 0, 0, 255}));
    EXPECT_EQ(s[1], (std::array<std::uint8_t, 4>{255, 255, 255, 255}));
    const GLushort blue = 0x001F;
    glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 1, 1, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, &blue);
    s = sample();
    EXPECT_EQ(s[1], (std::array<std::uint8_t, 4>{0, 0, 255, 255}));

    // PALETTE4_RGBA8: 16 entries, then 4-bit indices (first texel high nibble).
    std::vector<GLubyte> pal(16 * 4 + 2, 0);
    const GLubyte yellow[4] = {255, 255, 0, 255}, cyan[4] = {0, 255, 255, 128};
    std::memcpy(&pal[3 * 4], yellow, 4);
    std::memcpy(&pal[9 * 4], cyan, 4);
    pal[64] = 0x39;  // row 0: 3, 9
    pal[65] = 0x93;  // row 1: 9, 3
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_PALETTE4_RGBA8_OES, 2, 2, 0, GLsizei(pal.size()), pal.data());
    s = sample();
    EXPECT_EQ(s[0], (std::array<std::uint8_t, 4>{255, 255, 0, 255}));
    EXPECT_EQ(s[1], (std::array<std::uint8_t, 4>{255, 255, 0, 255}));
    EXPECT_EQ(pixel(13, 2), (std::array<std::uint8_t, 4>{0, 255, 255, 128}));

    // glCopyTexSubImage2D: the framebuffer's red back into the texture.
    glDisable(GL_TEXTURE_2D);
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 2, 2);
    glEnable(GL_TEXTURE_2D);
    s = sample();
    EXPECT_EQ(s[1], (std::array<std::uint8_t, 4>{255, 0, 0, 255}));
}

TEST_F(Gles1Drawing, DrawTextureFillsTheWindowRectangle) {
    const GLubyte green[4] = {0, 255, 0, 255};
    glEnable(GL_TEXTURE_2D);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, green);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    const GLint crop[4] = {0, 0, 1, 1};
    glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_CROP_RECT_OES, crop);
    GLint back[4] = {};
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_CROP_RECT_OES, back);
    EXPECT_EQ(back[2], 1);
    glMatrixMode(GL_PROJECTION);
    glScalef(0.1f, 0.1f, 0.1f);  // ignored by glDrawTex
    clear();
    glDrawTexiOES(2, 3, 0, 5, 4);
    glFinish();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    EXPECT_EQ(pixel(2, 3)[1], 255);
    EXPECT_EQ(pixel(6, 6)[1], 255);
    EXPECT_EQ(pixel(7, 6)[1], 0);
    EXPECT_EQ(pixel(2, 7)[1], 0);
}

TEST_F(Gles1Drawing, PointSizeArrayGivesEachPointItsSize) {
    clear();
    const GLfloat points[] = {-0.5f, 0, 0, 0.5f, 0, 0};
    const GLfloat sizes[] = {1.0f, 5.0f};
    glColor4f(1, 1, 1, 1);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, points);
    glEnableClientState(GL_POINT_SIZE_ARRAY_OES);
    glPointSizePointerOES(GL_FLOAT, 0, sizes);
    glDrawArrays(GL_POINTS, 0, 2);
    glFinish();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    int small = 0, large = 0;
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x)
            if (pixel(x, y)[0]) (x < 8 ? small : large)++;
    EXPECT_EQ(small, 1);
    EXPECT_EQ(large, 25);
}

TEST(Gles1Native, ShareGroupsShareTexturesAndBuffersAndSurfacelessContextsDrawNothing) {
    tessera::Device device;
    tessera::Framebuffer fb(8, 8);
    tessera::gles1::Context* a = tessera::gles1::create_context(device, &fb, nullptr);
    tessera::gles1::Context* b = tessera::gles1::create_context(device, nullptr, a);
    tessera::gles1::Context* lone = tessera::gles1::create_context(device, nullptr, nullptr);
    ASSERT_TRUE(a && b && lone);
    tessera::gles1::make_current(a);
    GLuint tex = 0, buf = 0;
    glGenTextures(1, &tex);
    glGenBuffers(1, &buf);
    tessera::gles1::make_current(b);
    EXPECT_EQ(glIsTexture(tex), GL_TRUE);
    EXPECT_EQ(glIsBuffer(buf), GL_TRUE);
    GLint vp[4] = {1, 1, 1, 1};
    glGetIntegerv(GL_VIEWPORT, vp);
    EXPECT_EQ(vp[2], 0);  // no target yet
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    tessera::gles1::set_target(b, &fb);  // the first target sets the viewport
    glGetIntegerv(GL_VIEWPORT, vp);
    EXPECT_EQ(vp[2], 8);
    tessera::gles1::make_current(lone);
    EXPECT_EQ(glIsTexture(tex), GL_FALSE);
    tessera::gles1::make_current(nullptr);
    tessera::gles1::destroy_context(a);
    tessera::gles1::destroy_context(b);
    tessera::gles1::destroy_context(lone);
}

}  // namespace

namespace {

// Stencil through the GL calls on an 8-bit stencil buffer: a masked clear,
// a quad that marks the stencil, then a quad drawn only where it is marked.
TEST(Gles1Stencil, StencilFuncOpMaskAndClearDraw) {
    tessera::Device device;
    tessera::Framebuffer fb(16, 16, true, tessera::PixelFormat::RGBA8, true);
    tessera::gles1::Context* ctx = tessera::gles1::create_context(device, fb);
    tessera::gles1::make_current(ctx);
    GLint bits = 0;
    glGetIntegerv(GL_STENCIL_BITS, &bits);
    EXPECT_EQ(bits, 8);
    glClearStencil(0x1F3);  // masked to the buffer's 8 bits: 0xF3
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glFinish();
    EXPECT_EQ(fb.stencil()[0], 0xF3);
    glStencilMask(0x0F);  // a masked clear keeps the high bits
    glClearStencil(0);
    glClear(GL_STENCIL_BUFFER_BIT);
    glFinish();
    EXPECT_EQ(fb.stencil()[5], 0xF0);

    glEnable(GL_STENCIL_TEST);
    glStencilMask(0xFF);
    glStencilFunc(GL_ALWAYS, 7, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    const GLfloat left[] = {-1, -1, 0, -1, 0, 1, -1, 1};  // the left half
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, left);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilFunc(GL_EQUAL, 7, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    const GLfloat all[] = {-1, -1, 1, -1, 1, 1, -1, 1};
    glVertexPointer(2, GL_FLOAT, 0, all);
    glColor4f(0, 1, 0, 1);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
    glFinish();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    const auto at = [&](int x, int y) { return fb.color_row(y)[4 * x + 1]; };
    EXPECT_EQ(at(3, 8), 255);  // marked: drawn
    EXPECT_EQ(at(12, 8), 0);   // unmarked: the stencil test failed
    EXPECT_EQ(fb.stencil()[8 * 16 + 3], 8);      // 7, incremented by the pass
    EXPECT_EQ(fb.stencil()[8 * 16 + 12], 0xF0);  // kept
    tessera::gles1::make_current(nullptr);
    tessera::gles1::destroy_context(ctx);
}

}  // namespace

namespace {

class Gles1Clear : public gles1_test::GlContextTest {};

// glClear clears only the buffers named in its mask, through the write masks.
TEST_F(Gles1Clear, ClearsOnlyTheNamedBuffersThroughTheWriteMasks) {
    glClearColor(1, 0, 0, 1);
    glClearDepthf(0.25f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glClearColor(0, 1, 0, 1);
    glClearDepthf(0.75f);
    glClear(GL_DEPTH_BUFFER_BIT);  // the color stays red
    glFinish();
    EXPECT_EQ(pixel(5, 5), (std::array<std::uint8_t, 4>{255, 0, 0, 255}));
    EXPECT_EQ(depth(5, 5), 0.75f);
    glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE);
    glClearColor(0, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);  // only green and alpha written
    glFinish();
    EXPECT_EQ(pixel(5, 5), (std::array<std::uint8_t, 4>{255, 255, 0, 255}));
    EXPECT_EQ(depth(5, 5), 0.75f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_FALSE);
    glClear(GL_DEPTH_BUFFER_BIT);  // the depth mask applies to glClear
    glFinish();
    EXPECT_EQ(depth(5, 5), 0.75f);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

}  // namespace
