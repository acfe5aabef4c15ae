/* The Common profile's entry points against Mesa: initial and set state
 * through every typed glGet, the fixed-point forms, every vertex array type
 * and buffer objects, viewports and depth ranges, 16-bit and paletted
 * textures, sub-images and copies, glReadPixels, OES_draw_texture and point
 * size arrays. Frames and values are compared with Mesa's. */
#include "harness.h"

#include <stdio.h>
#include <string.h>

#define W 64
#define H 48
#define FX(v) ((GLfixed)((v) * 65536.0))

static void reset(void) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glViewport(0, 0, W, H);
    glDepthRangef(0.0f, 1.0f);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glEnableClientState(GL_VERTEX_ARRAY);
    glColor4f(1, 1, 1, 1);
}

static void values(void) {
    static const GLenum ints[] = {GL_MATRIX_MODE, GL_SHADE_MODEL, GL_CULL_FACE_MODE, GL_FRONT_FACE, GL_DEPTH_FUNC,
                                  GL_BLEND_SRC, GL_BLEND_DST, GL_STENCIL_FUNC, GL_STENCIL_FAIL, GL_LOGIC_OP_MODE,
                                  GL_FOG_MODE, GL_UNPACK_ALIGNMENT, GL_PACK_ALIGNMENT, GL_ACTIVE_TEXTURE,
                                  GL_ALPHA_TEST_FUNC, GL_PERSPECTIVE_CORRECTION_HINT, GL_MODELVIEW_STACK_DEPTH,
                                  GL_VERTEX_ARRAY_SIZE, GL_VERTEX_ARRAY_TYPE, GL_COLOR_ARRAY_SIZE,
                                  GL_TEXTURE_COORD_ARRAY_SIZE, GL_NORMAL_ARRAY_TYPE, GL_RED_BITS, GL_ALPHA_BITS,
                                  GL_MAX_LIGHTS};
    for (unsigned i = 0; i < sizeof ints / sizeof ints[0]; ++i) {
        GLint v = -12345;
        glGetIntegerv(ints[i], &v);
        char name[32];
        snprintf(name, sizeof name, "int 0x%04X", ints[i]);
        tc_value(name, "%d", v);
    }
    /* Left to the implementation (tessera's are in tessera/gles1.h). */
    static const GLenum impl_ints[] = {GL_MAX_CLIP_PLANES, GL_NUM_COMPRESSED_TEXTURE_FORMATS, GL_MAX_TEXTURE_UNITS,
                                       GL_MAX_TEXTURE_SIZE, GL_MAX_MODELVIEW_STACK_DEPTH, GL_SUBPIXEL_BITS,
                                       GL_IMPLEMENTATION_COLOR_READ_FORMAT_OES, GL_IMPLEMENTATION_COLOR_READ_TYPE_OES};
    for (unsigned i = 0; i < sizeof impl_ints / sizeof impl_ints[0]; ++i) {
        GLint v = -12345;
        glGetIntegerv(impl_ints[i], &v);
        char name[32];
        snprintf(name, sizeof name, "int 0x%04X", impl_ints[i]);
        tc_impl_value(name, "%d", v);
    }
    GLfloat f[16];
    glGetFloatv(GL_CURRENT_COLOR, f);
    tc_value_floats("current color", f, 4);
    glGetFloatv(GL_LIGHT_MODEL_AMBIENT, f);
    tc_value_floats("light model ambient", f, 4);
    glGetFloatv(GL_DEPTH_RANGE, f);
    tc_value_floats("depth range", f, 2);
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    tc_value_ints("viewport", vp, 4);
    glGetIntegerv(GL_SCISSOR_BOX, vp);
    tc_value_ints("scissor box", vp, 4);
    GLboolean b[4];
    glGetBooleanv(GL_COLOR_WRITEMASK, b);
    tc_value("color writemask", "%d %d %d %d", b[0], b[1], b[2], b[3]);
    tc_value("dither", "%d", glIsEnabled(GL_DITHER));
    tc_value("multisample", "%d", glIsEnabled(GL_MULTISAMPLE));
    glGetLightfv(GL_LIGHT1, GL_DIFFUSE, f);
    tc_value_floats("light1 diffuse", f, 4);
    glGetMaterialfv(GL_FRONT, GL_AMBIENT, f);
    tc_value_floats("material ambient", f, 4);

    /* Set, then read back through each typed query. */
    glViewport(3, 4, 20, 30);
    glDepthRangef(0.25f, 0.75f);
    glStencilFunc(GL_GEQUAL, 5, 0x0F);
    glStencilOp(GL_REPLACE, GL_INCR, GL_INVERT);
    glLogicOp(GL_XOR);
    glPolygonOffset(1.5f, 2.0f);
    glHint(GL_FOG_HINT, GL_NICEST);
    glClearColorx(FX(0.5), FX(0.25), 0, FX(1));
    glMatrixMode(GL_TEXTURE);
    glTranslatex(FX(0.5), FX(0.25), 0);
    glMatrixMode(GL_MODELVIEW);
    glRotatex(FX(30), 0, 0, FX(1));
    glScalef(2.0f, 0.5f, 1.0f);
    tc_check_gl_error(GL_NO_ERROR);
    glGetIntegerv(GL_VIEWPORT, vp);
    tc_value_ints("set viewport", vp, 4);
    GLfixed x[16];
    glGetFixedv(GL_DEPTH_RANGE, x);
    tc_value("set depth range fixed", "%d %d", x[0], x[1]);
    GLint i[4];
    glGetIntegerv(GL_STENCIL_PASS_DEPTH_FAIL, i);
    tc_value("stencil zfail", "%d", i[0]);
    glGetIntegerv(GL_LOGIC_OP_MODE, i);
    tc_value("logic op", "%d", i[0]);
    glGetFloatv(GL_POLYGON_OFFSET_UNITS, f);
    tc_value("polygon offset units", "%g", f[0]);
    glGetFloatv(GL_COLOR_CLEAR_VALUE, f);
    tc_value_floats("clear color from fixed", f, 4);
    glGetFloatv(GL_MODELVIEW_MATRIX, f);
    tc_value_floats("modelview", f, 16);
    glGetFloatv(GL_TEXTURE_MATRIX, f);
    tc_value_floats("texture matrix", f, 16);
    glGetFixedv(GL_MODELVIEW_MATRIX, x);
    for (int k = 0; k < 16; ++k) f[k] = (GLfloat)x[k] / 65536.0f;
    tc_value_floats("modelview fixed", f, 16);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);

    /* Errors. */
    glStencilOp(GL_KEEP, 0x1234, GL_KEEP);
    tc_check_gl_error(GL_INVALID_ENUM);
    glVertexPointer(3, GL_UNSIGNED_BYTE, 0, 0);
    tc_check_gl_error(GL_INVALID_ENUM);
    glColorPointer(3, GL_FLOAT, 0, 0);
    tc_check_gl_error(GL_INVALID_VALUE);
    glBufferData(GL_ARRAY_BUFFER, 4, 0, GL_STATIC_DRAW);
    tc_check_gl_error(GL_INVALID_OPERATION);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, 0);
    glGetError();
    glHint(GL_FOG_HINT, GL_NEVER);
    tc_check_gl_error(GL_INVALID_ENUM);
}

/* A lit, colored fan in each array type: each frame compared with Mesa's. */
static void array_types(void) {
    static const GLbyte pb[] = {-7, -6, 0, 7, -5, 0, 0, 7, 0, -6, 6, 0};
    static const GLshort ps[] = {-7, -6, 0, 7, -5, 0, 0, 7, 0, -6, 6, 0};
    static const GLbyte nb[] = {0, 0, 127, 0, 90, 90, 90, 0, 90, -60, 60, 80};
    /* At most 160: lit colors stay below 1 (where they saturate, Mesa's ES 1
     * and tessera differ: README's notes on the C harness). */
    static const GLubyte cb[] = {160, 0, 0, 255, 0, 160, 0, 255, 0, 0, 160, 255, 160, 160, 0, 255};
    GLfixed px[12], cx[16];
    GLfloat pf[12];
    for (int k = 0; k < 12; ++k) px[k] = ps[k] * 65536, pf[k] = ps[k];
    for (int k = 0; k < 16; ++k) cx[k] = cb[k] * 257;  /* c / 255 in 16.16 */
    const GLfloat light[] = {0.3f, 0.5f, 1.0f, 0.0f};
    for (int t = 0; t < 4; ++t) {
        reset();
        glMatrixMode(GL_PROJECTION);
        glOrthof(-8, 8, -8, 8, -1, 1);
        glMatrixMode(GL_MODELVIEW);
        glLightfv(GL_LIGHT0, GL_POSITION, light);
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glEnable(GL_COLOR_MATERIAL);
        glEnableClientState(GL_NORMAL_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glNormalPointer(GL_BYTE, 0, nb);
        switch (t) {
            case 0: glVertexPointer(3, GL_BYTE, 0, pb); glColorPointer(4, GL_UNSIGNED_BYTE, 0, cb); break;
            case 1: glVertexPointer(3, GL_SHORT, 0, ps); glColorPointer(4, GL_FIXED, 0, cx); break;
            case 2: glVertexPointer(3, GL_FIXED, 0, px); glColorPointer(4, GL_UNSIGNED_BYTE, 0, cb); break;
            default: {
                GLuint buf;
                glGenBuffers(1, &buf);
                glBindBuffer(GL_ARRAY_BUFFER, buf);
                glBufferData(GL_ARRAY_BUFFER, sizeof pf, pf, GL_STATIC_DRAW);
                glVertexPointer(3, GL_FLOAT, 0, 0);
                glBindBuffer(GL_ARRAY_BUFFER, 0);
                glColorPointer(4, GL_UNSIGNED_BYTE, 0, cb);
                break;
            }
        }
        glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
        glDisable(GL_LIGHTING);
        glDisable(GL_COLOR_MATERIAL);
        tc_check_gl_error(GL_NO_ERROR);
        static const char* names[] = {"array_byte", "array_short_fixed_colors", "array_fixed", "array_buffer"};
        tc_frame(names[t], W, H);
    }
}

static void viewport_depth_range(void) {
    reset();
    static const GLfloat tri[] = {-1, -1, -0.5f, 1, -1, 0.5f, 0, 1, 0};
    glEnable(GL_DEPTH_TEST);
    glViewport(10, 5, 30, 20);
    glDepthRangef(0.2f, 0.6f);
    glColor4f(0, 1, 0, 1);
    glVertexPointer(3, GL_FLOAT, 0, tri);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glViewport(0, 0, W, H);
    glDepthRangef(0, 1);
    glDepthFunc(GL_GREATER);  /* a full-screen quad at depth 0.4: only where the triangle is nearer */
    static const GLfloat quad[] = {-1, -1, -0.2f, 1, -1, -0.2f, -1, 1, -0.2f, 1, 1, -0.2f};
    glColor4f(1, 0, 0, 1);
    glVertexPointer(3, GL_FLOAT, 0, quad);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glDepthFunc(GL_LESS);
    glDisable(GL_DEPTH_TEST);
    tc_check_gl_error(GL_NO_ERROR);
    tc_frame("viewport_depth_range", W, H);
}

static void textures(void) {
    reset();
    static const GLfloat quad[] = {-1, -1, 0, -1, -1, 0, 0, 0};
    static const GLfloat uv[] = {0, 0, 1, 0, 0, 1, 1, 1};
    static const GLushort t565[16] = {0xF800, 0x07E0, 0x001F, 0xFFFF, 0x0000, 0xFFE0, 0x07FF, 0xF81F,
                                      0x8410, 0x4208, 0xC618, 0x2104, 0xF800, 0x07E0, 0x001F, 0xFFFF};
    static const GLushort t4444[4] = {0xF00F, 0x0F08, 0x00FF, 0xFFF0};
    GLubyte pal[16 * 3 + 8];
    for (int k = 0; k < 16; ++k) pal[3 * k] = (GLubyte)(k * 17), pal[3 * k + 1] = (GLubyte)(255 - k * 17), pal[3 * k + 2] = 128;
    for (int k = 0; k < 8; ++k) pal[48 + k] = (GLubyte)(k * 0x23);
    GLuint tex[3];
    glGenTextures(3, tex);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, 0, uv);
    glVertexPointer(2, GL_FLOAT, 0, quad);
    for (int t = 0; t < 3; ++t) {
        glBindTexture(GL_TEXTURE_2D, tex[t]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        if (t == 0) {
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, t565);
            glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 2, 2, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, t565 + 8);
        } else if (t == 1) {
            glEnable(GL_BLEND);
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, t4444);
        } else {
            glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_PALETTE4_RGB8_OES, 4, 4, 0, sizeof pal, pal);
        }
        glPushMatrix();
        glTranslatef(t == 1 ? 1.0f : 0.0f, t == 2 ? 1.0f : 0.0f, 0);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
        glPopMatrix();
        glDisable(GL_BLEND);
    }
    /* glCopyTexImage2D of the lower-left quarter, drawn at the top right. */
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, W / 2, H / 2, 0);
    glTranslatef(1, 1, 0);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glDisable(GL_TEXTURE_2D);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    tc_check_gl_error(GL_NO_ERROR);
    tc_frame("textures_565_4444_paletted_copy", W, H);
    glDeleteTextures(3, tex);
}

/* Every blend factor pair class, the color mask, logic op and polygon
 * offset, in one frame of strips. */
static void framebuffer_ops(void) {
    reset();
    static const GLenum src[] = {GL_ZERO, GL_DST_COLOR, GL_ONE_MINUS_DST_COLOR, GL_SRC_ALPHA_SATURATE, GL_DST_ALPHA,
                                 GL_ONE_MINUS_DST_ALPHA, GL_ONE, GL_SRC_ALPHA};
    static const GLenum dst[] = {GL_SRC_COLOR, GL_ZERO, GL_ONE_MINUS_SRC_COLOR, GL_ONE, GL_ONE_MINUS_SRC_ALPHA,
                                 GL_SRC_ALPHA, GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA};
    static const GLfloat background[] = {-1, -1, 1, -1, -1, 1, 1, 1};
    static const GLubyte ramp[] = {40, 90, 200, 120, 220, 60, 30, 250, 40, 90, 200, 120, 220, 60, 30, 250};
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, ramp);
    glVertexPointer(2, GL_FLOAT, 0, background);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glDisableClientState(GL_COLOR_ARRAY);
    glEnable(GL_BLEND);
    for (int k = 0; k < 8; ++k) {
        const GLfloat x0 = -1.0f + 0.25f * (float)k, x1 = x0 + 0.25f;
        const GLfloat bar[] = {x0, -1, x1, -1, x0, 0.3f, x1, 0.3f};
        glBlendFunc(src[k], dst[k]);
        glColor4f(0.9f, 0.5f * (float)(k % 3), 0.3f, 0.25f + 0.09f * (float)k);
        glVertexPointer(2, GL_FLOAT, 0, bar);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    }
    glDisable(GL_BLEND);
    static const GLfloat top[] = {-1, 0.4f, 0, 0.4f, -1, 1, 0, 1};
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    glColor4f(1, 1, 0, 0);
    glVertexPointer(2, GL_FLOAT, 0, top);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    static const GLfloat top_right[] = {0, 0.4f, 1, 0.4f, 0, 1, 1, 1};
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_XOR);
    glColor4f(1, 0.5f, 0, 1);
    glVertexPointer(2, GL_FLOAT, 0, top_right);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glDisable(GL_COLOR_LOGIC_OP);
    /* Polygon offset: a coplanar quad pushed behind loses the depth test. */
    glEnable(GL_DEPTH_TEST);
    glClear(GL_DEPTH_BUFFER_BIT);
    static const GLfloat mid[] = {-0.5f, -0.5f, 0.1f, 0.5f, -0.5f, 0.3f, -0.5f, 0.5f, 0.1f, 0.5f, 0.5f, 0.3f};
    glVertexPointer(3, GL_FLOAT, 0, mid);
    glColor4f(0, 0, 1, 1);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 4.0f);
    glColor4f(1, 1, 1, 1);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_DEPTH_TEST);
    tc_check_gl_error(GL_NO_ERROR);
    tc_frame("blend_factors_color_mask_logic_op_polygon_offset", W, H);
}

/* Point sizes per point from a size array (OES_point_size_array). */
static void points(void) {
    reset();
    static const GLfloat pts[] = {-0.75f, 0.5f, -0.25f, 0.5f, 0.25f, 0.5f, 0.75f, 0.5f,
                                  -0.75f, -0.5f, -0.25f, -0.5f, 0.25f, -0.5f, 0.75f, -0.5f};
    static const GLfixed sizes[] = {FX(1), FX(2), FX(3), FX(4), FX(5), FX(6), FX(8), FX(11)};  /* integers: README notes fractional sizes */
    glVertexPointer(2, GL_FLOAT, 0, pts);
    glEnableClientState(GL_POINT_SIZE_ARRAY_OES);
    glPointSizePointerOES(GL_FIXED, 0, sizes);
    glColor4f(0, 1, 1, 1);
    glDrawArrays(GL_POINTS, 0, 8);
    glDisableClientState(GL_POINT_SIZE_ARRAY_OES);
    tc_check_gl_error(GL_NO_ERROR);
    tc_frame("points_size_array", W, H);
}

static void read_pixels(void) {
    reset();
    glEnable(GL_SCISSOR_TEST);
    glScissor(2, 3, 5, 4);
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    GLubyte px[8 * 6 * 4];
    memset(px, 0, sizeof px);
    glReadPixels(1, 2, 8, 6, GL_RGBA, GL_UNSIGNED_BYTE, px);
    tc_check_gl_error(GL_NO_ERROR);
    GLint vals[8 * 6];
    for (int k = 0; k < 8 * 6; ++k) vals[k] = px[4 * k] | px[4 * k + 1] << 8 | px[4 * k + 2] << 16;
    tc_value_ints("read pixels", vals, 8 * 6);
}

int main(int argc, char** argv) {
    tc_begin(argc, argv);
    tc_pbuffer_context(W, H);
    values();
    array_types();
    viewport_depth_range();
    textures();
    framebuffer_ops();
    points();
    read_pixels();
    return tc_end();
}
