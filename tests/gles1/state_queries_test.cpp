// glGet* of the OpenGL ES 1.1 state tables: initial values (specification
// 6.2), round trips through every typed query, the fixed-point forms equal
// to the float forms, and errors that change nothing.
#include "gl_context_test.h"

#include <tessera/gles1.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

namespace {

using gles1_test::GlContextTest;
class Gles1State : public GlContextTest {};

GLint get_int(GLenum pname) {
    GLint v[16] = {};
    glGetIntegerv(pname, v);
    return v[0];
}
GLfloat get_float(GLenum pname) {
    GLfloat v[16] = {};
    glGetFloatv(pname, v);
    return v[0];
}
constexpr GLfixed fx(double v) { return GLfixed(v * 65536.0); }

TEST_F(Gles1State, InitialValuesAreTheSpecifications) {
    EXPECT_EQ(get_int(GL_MATRIX_MODE), GL_MODELVIEW);
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    EXPECT_EQ(vp[0], 0);
    EXPECT_EQ(vp[2], 16);
    EXPECT_EQ(vp[3], 16);
    GLfloat range[2];
    glGetFloatv(GL_DEPTH_RANGE, range);
    EXPECT_EQ(range[0], 0.0f);
    EXPECT_EQ(range[1], 1.0f);
    EXPECT_EQ(get_int(GL_SHADE_MODEL), GL_SMOOTH);
    EXPECT_EQ(get_int(GL_CULL_FACE_MODE), GL_BACK);
    EXPECT_EQ(get_int(GL_FRONT_FACE), GL_CCW);
    EXPECT_EQ(get_int(GL_DEPTH_FUNC), GL_LESS);
    EXPECT_EQ(get_int(GL_BLEND_SRC), GL_ONE);
    EXPECT_EQ(get_int(GL_BLEND_DST), GL_ZERO);
    EXPECT_EQ(get_int(GL_STENCIL_FUNC), GL_ALWAYS);
    EXPECT_EQ(get_int(GL_STENCIL_VALUE_MASK), -1);
    EXPECT_EQ(get_int(GL_STENCIL_FAIL), GL_KEEP);
    EXPECT_EQ(get_int(GL_LOGIC_OP_MODE), GL_COPY);
    EXPECT_EQ(get_int(GL_FOG_MODE), GL_EXP);
    EXPECT_EQ(get_int(GL_PERSPECTIVE_CORRECTION_HINT), GL_DONT_CARE);
    EXPECT_EQ(get_int(GL_UNPACK_ALIGNMENT), 4);
    EXPECT_EQ(get_int(GL_PACK_ALIGNMENT), 4);
    EXPECT_EQ(get_int(GL_MODELVIEW_STACK_DEPTH), 1);
    EXPECT_EQ(get_int(GL_ACTIVE_TEXTURE), GL_TEXTURE0);
    EXPECT_EQ(get_int(GL_MAX_TEXTURE_UNITS), 1);
    EXPECT_EQ(get_int(GL_MAX_LIGHTS), 8);
    EXPECT_EQ(get_int(GL_MAX_CLIP_PLANES), 6);
    EXPECT_EQ(get_int(GL_IMPLEMENTATION_COLOR_READ_FORMAT_OES), GL_RGBA);
    EXPECT_EQ(get_int(GL_IMPLEMENTATION_COLOR_READ_TYPE_OES), GL_UNSIGNED_BYTE);
    EXPECT_EQ(get_int(GL_NUM_COMPRESSED_TEXTURE_FORMATS), 10);
    EXPECT_EQ(get_int(GL_RED_BITS), 8);
    EXPECT_EQ(get_float(GL_POINT_SIZE), 1.0f);
    EXPECT_EQ(get_float(GL_SAMPLE_COVERAGE_VALUE), 1.0f);
    EXPECT_EQ(get_float(GL_POINT_FADE_THRESHOLD_SIZE), 1.0f);
    GLfloat color[4];
    glGetFloatv(GL_CURRENT_COLOR, color);
    EXPECT_EQ(color[0], 1.0f);
    glGetFloatv(GL_LIGHT_MODEL_AMBIENT, color);
    EXPECT_FLOAT_EQ(color[0], 0.2f);
    GLboolean mask[4];
    glGetBooleanv(GL_COLOR_WRITEMASK, mask);
    EXPECT_EQ(mask[0], GL_TRUE);
    EXPECT_EQ(glIsEnabled(GL_DITHER), GL_TRUE);
    EXPECT_EQ(glIsEnabled(GL_MULTISAMPLE), GL_TRUE);
    EXPECT_EQ(glIsEnabled(GL_STENCIL_TEST), GL_FALSE);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(Gles1State, SetStateReadsBackThroughEveryQuery) {
    glViewport(2, 3, 10, 11);
    glDepthRangef(0.25f, 0.75f);
    glStencilFunc(GL_GEQUAL, 5, 0x0F);
    glStencilOp(GL_REPLACE, GL_INCR, GL_INVERT);
    glStencilMask(0x3);
    glClearStencil(7);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    glLogicOp(GL_XOR);
    glPolygonOffset(1.5f, 2.0f);
    glSampleCoverage(0.5f, GL_TRUE);
    glHint(GL_FOG_HINT, GL_NICEST);
    glPointParameterf(GL_POINT_SIZE_MIN, 2.0f);
    const GLfloat att[3] = {1.0f, 0.5f, 0.25f};
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att);
    glLineWidth(3.0f);
    glEnable(GL_POLYGON_OFFSET_FILL);
    ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));

    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    EXPECT_EQ(vp[0], 2);
    EXPECT_EQ(vp[1], 3);
    EXPECT_EQ(vp[2], 10);
    EXPECT_EQ(vp[3], 11);
    GLfixed range[2];
    glGetFixedv(GL_DEPTH_RANGE, range);
    EXPECT_EQ(range[0], fx(0.25));
    EXPECT_EQ(range[1], fx(0.75));
    EXPECT_EQ(get_int(GL_STENCIL_FUNC), GL_GEQUAL);
    EXPECT_EQ(get_int(GL_STENCIL_REF), 5);
    EXPECT_EQ(get_int(GL_STENCIL_VALUE_MASK), 0x0F);
    EXPECT_EQ(get_int(GL_STENCIL_PASS_DEPTH_FAIL), GL_INCR);
    EXPECT_EQ(get_int(GL_STENCIL_PASS_DEPTH_PASS), GL_INVERT);
    EXPECT_EQ(get_int(GL_STENCIL_WRITEMASK), 3);
    EXPECT_EQ(get_int(GL_STENCIL_CLEAR_VALUE), 7);
    GLboolean mask[4];
    glGetBooleanv(GL_COLOR_WRITEMASK, mask);
    EXPECT_EQ(mask[1], GL_FALSE);
    EXPECT_EQ(mask[2], GL_TRUE);
    EXPECT_EQ(get_int(GL_LOGIC_OP_MODE), GL_XOR);
    EXPECT_EQ(get_float(GL_POLYGON_OFFSET_FACTOR), 1.5f);
    EXPECT_EQ(get_float(GL_POLYGON_OFFSET_UNITS), 2.0f);
    EXPECT_EQ(get_float(GL_SAMPLE_COVERAGE_VALUE), 0.5f);
    GLboolean invert = GL_FALSE;
    glGetBooleanv(GL_SAMPLE_COVERAGE_INVERT, &invert);
    EXPECT_EQ(invert, GL_TRUE);
    EXPECT_EQ(get_int(GL_FOG_HINT), GL_NICEST);
    EXPECT_EQ(get_float(GL_POINT_SIZE_MIN), 2.0f);
    GLfloat a[3];
    glGetFloatv(GL_POINT_DISTANCE_ATTENUATION, a);
    EXPECT_EQ(a[1], 0.5f);
    EXPECT_EQ(a[2], 0.25f);
    EXPECT_EQ(get_float(GL_LINE_WIDTH), 3.0f);
    EXPECT_EQ(glIsEnabled(GL_POLYGON_OFFSET_FILL), GL_TRUE);
    // Colors as integers span the whole range (6.1.2).
    glClearColor(1.0f, 0.0f, 0.5f, 1.0f);
    GLint ci[4];
    glGetIntegerv(GL_COLOR_CLEAR_VALUE, ci);
    EXPECT_EQ(ci[0], 2147483647);
    EXPECT_EQ(ci[1], 0);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(Gles1State, FixedPointFormsEqualFloatForms) {
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(1.5f, -2.0f, 0.25f);
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    glScalef(2.0f, 0.5f, 1.0f);
    GLfloat by_float[16];
    glGetFloatv(GL_MODELVIEW_MATRIX, by_float);
    glLoadIdentity();
    glTranslatex(fx(1.5), fx(-2.0), fx(0.25));
    glRotatex(fx(30.0), 0, 0, fx(1.0));
    glScalex(fx(2.0), fx(0.5), fx(1.0));
    GLfloat by_fixed[16];
    glGetFloatv(GL_MODELVIEW_MATRIX, by_fixed);
    for (int i = 0; i < 16; ++i) EXPECT_FLOAT_EQ(by_float[i], by_fixed[i]) << i;

    glMatrixMode(GL_PROJECTION);
    glFrustumf(-1, 1, -1, 1, 1, 10);
    GLfloat pf[16], px[16];
    glGetFloatv(GL_PROJECTION_MATRIX, pf);
    glLoadIdentity();
    glFrustumx(fx(-1), fx(1), fx(-1), fx(1), fx(1), fx(10));
    glGetFloatv(GL_PROJECTION_MATRIX, px);
    for (int i = 0; i < 16; ++i) EXPECT_FLOAT_EQ(pf[i], px[i]) << i;

    const GLfixed diffuse[4] = {fx(0.5), fx(0.25), fx(1.0), fx(1.0)};
    glLightxv(GL_LIGHT1, GL_DIFFUSE, diffuse);
    GLfloat d[4];
    glGetLightfv(GL_LIGHT1, GL_DIFFUSE, d);
    EXPECT_EQ(d[0], 0.5f);
    EXPECT_EQ(d[1], 0.25f);
    GLfixed dx[4];
    glGetLightxv(GL_LIGHT1, GL_DIFFUSE, dx);
    EXPECT_EQ(dx[1], fx(0.25));
    glMaterialx(GL_FRONT_AND_BACK, GL_SHININESS, fx(12.5));
    GLfloat shininess = 0;
    glGetMaterialfv(GL_BACK, GL_SHININESS, &shininess);
    EXPECT_EQ(shininess, 12.5f);
    glClearColorx(fx(0.5), 0, 0, fx(1.0));
    GLfloat cc[4];
    glGetFloatv(GL_COLOR_CLEAR_VALUE, cc);
    EXPECT_EQ(cc[0], 0.5f);
    glTexEnvx(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);  // an enum, not 16.16
    GLint mode = 0;
    glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &mode);
    EXPECT_EQ(mode, GL_REPLACE);
    glPointSizex(fx(4.0));
    EXPECT_EQ(get_float(GL_POINT_SIZE), 4.0f);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(Gles1State, MatrixGetAndQueryMatrixGiveTheBits) {
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0.1f, 3.0f, -7.0f);
    GLfloat f[16];
    GLint bits[16];
    glGetFloatv(GL_MODELVIEW_MATRIX, f);
    glGetIntegerv(GL_MODELVIEW_MATRIX_FLOAT_AS_INT_BITS_OES, bits);
    EXPECT_EQ(std::memcmp(f, bits, sizeof f), 0);
    glGetFloatv(GL_MODELVIEW_MATRIX_FLOAT_AS_INT_BITS_OES, f);  // glGetIntegerv only
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));

    GLfixed mantissa[16];
    GLint exponent[16];
    EXPECT_EQ(glQueryMatrixxOES(mantissa, exponent), 0u);
    glGetFloatv(GL_MODELVIEW_MATRIX, f);
    for (int i = 0; i < 16; ++i)
        EXPECT_EQ(std::ldexp(double(mantissa[i]) / 65536.0, exponent[i]), double(f[i])) << i;
}

TEST_F(Gles1State, StringsNameTheVersionAndTheExtensions) {
    const std::string version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    EXPECT_EQ(version.rfind("OpenGL ES-CM 1.1", 0), 0u);
    const std::string ext = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
    for (const char* e : {"GL_OES_fixed_point", "GL_OES_read_format", "GL_OES_compressed_paletted_texture",
                          "GL_OES_matrix_get", "GL_OES_query_matrix", "GL_OES_element_index_uint"})
        EXPECT_NE(ext.find(e), std::string::npos) << e;
    EXPECT_EQ(glGetString(0x1234), nullptr);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
}

TEST_F(Gles1State, ClipPlanesComeBackInEyeSpace) {
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0.0f, 0.0f, -2.0f);
    const GLfloat eq[4] = {0.0f, 0.0f, 1.0f, 0.0f};  // z >= 0 in object space: z >= -2 in eye space
    glClipPlanef(GL_CLIP_PLANE2, eq);
    GLfloat eye[4];
    glGetClipPlanef(GL_CLIP_PLANE2, eye);
    EXPECT_FLOAT_EQ(eye[2], 1.0f);
    EXPECT_FLOAT_EQ(eye[3], 2.0f);
    GLfixed eyex[4];
    glGetClipPlanex(GL_CLIP_PLANE2, eyex);
    EXPECT_EQ(eyex[3], fx(2.0));
}

// Each call below is invalid: it sets the named error and leaves the state
// as it was.
TEST_F(Gles1State, InvalidCallsSetTheErrorAndChangeNothing) {
    struct Case {
        const char* what;
        void (*call)();
        GLenum error;
    };
    const Case cases[] = {
        {"glStencilFunc bad func", [] { glStencilFunc(0x1234, 1, 1); }, GL_INVALID_ENUM},
        {"glStencilOp bad op", [] { glStencilOp(GL_KEEP, 0x1234, GL_KEEP); }, GL_INVALID_ENUM},
        {"glLogicOp bad op", [] { glLogicOp(GL_NEVER); }, GL_INVALID_ENUM},
        {"glHint bad target", [] { glHint(0x1234, GL_NICEST); }, GL_INVALID_ENUM},
        {"glHint bad mode", [] { glHint(GL_FOG_HINT, GL_NEVER); }, GL_INVALID_ENUM},
        {"glPointParameterf negative", [] { glPointParameterf(GL_POINT_SIZE_MIN, -1.0f); }, GL_INVALID_VALUE},
        {"glPointParameterf vector", [] { glPointParameterf(GL_POINT_DISTANCE_ATTENUATION, 1.0f); }, GL_INVALID_ENUM},
        {"glActiveTexture unit 1", [] { glActiveTexture(GL_TEXTURE1); }, GL_INVALID_ENUM},
        {"glClientActiveTexture unit 1", [] { glClientActiveTexture(GL_TEXTURE1); }, GL_INVALID_ENUM},
        {"glViewport negative", [] { glViewport(0, 0, -1, 4); }, GL_INVALID_VALUE},
        {"glVertexPointer size 1", [] { glVertexPointer(1, GL_FLOAT, 0, nullptr); }, GL_INVALID_VALUE},
        {"glVertexPointer ubyte", [] { glVertexPointer(3, GL_UNSIGNED_BYTE, 0, nullptr); }, GL_INVALID_ENUM},
        {"glNormalPointer ubyte", [] { glNormalPointer(GL_UNSIGNED_BYTE, 0, nullptr); }, GL_INVALID_ENUM},
        {"glColorPointer size 3", [] { glColorPointer(3, GL_FLOAT, 0, nullptr); }, GL_INVALID_VALUE},
        {"glColorPointer short", [] { glColorPointer(4, GL_SHORT, 0, nullptr); }, GL_INVALID_ENUM},
        {"glTexCoordPointer ubyte", [] { glTexCoordPointer(2, GL_UNSIGNED_BYTE, 0, nullptr); }, GL_INVALID_ENUM},
        {"glPointSizePointerOES byte", [] { glPointSizePointerOES(GL_BYTE, 0, nullptr); }, GL_INVALID_ENUM},
        {"glBindBuffer bad target", [] { glBindBuffer(GL_TEXTURE_2D, 1); }, GL_INVALID_ENUM},
        {"glBufferData buffer 0", [] { glBufferData(GL_ARRAY_BUFFER, 4, nullptr, GL_STATIC_DRAW); }, GL_INVALID_OPERATION},
        {"glBufferData bad usage", [] { glBufferData(GL_ARRAY_BUFFER, 4, nullptr, GL_TEXTURE_2D); }, GL_INVALID_ENUM},
        {"glGenBuffers negative", [] { glGenBuffers(-1, nullptr); }, GL_INVALID_VALUE},
        {"glGetIntegerv bad pname", [] { GLint v; glGetIntegerv(0x1234, &v); }, GL_INVALID_ENUM},
        {"glGetLightfv bad light", [] { GLfloat v[4]; glGetLightfv(GL_LIGHT0 + 8, GL_DIFFUSE, v); }, GL_INVALID_ENUM},
        {"glGetMaterialfv both faces", [] { GLfloat v[4]; glGetMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, v); }, GL_INVALID_ENUM},
        {"glGetTexParameteriv bad pname", [] { GLint v; glGetTexParameteriv(GL_TEXTURE_2D, 0x1234, &v); }, GL_INVALID_ENUM},
        {"glGetPointerv bad pname", [] { void* p; glGetPointerv(0x1234, &p); }, GL_INVALID_ENUM},
        {"glReadPixels RGB", [] { GLubyte b[16] = {}; glReadPixels(0, 0, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, b); }, GL_INVALID_OPERATION},
        {"glReadPixels bad format", [] { GLubyte b[16] = {}; glReadPixels(0, 0, 1, 1, 0x1234, GL_UNSIGNED_BYTE, b); }, GL_INVALID_ENUM},
        {"glReadPixels negative", [] { GLubyte b[16] = {}; glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, b); }, GL_INVALID_VALUE},
        {"glTexSubImage2D undefined level", [] { GLubyte b[4] = {}; glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, b); }, GL_INVALID_OPERATION},
        {"glTexImage2D 565 with RGBA", [] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, nullptr); }, GL_INVALID_OPERATION},
        {"glCompressedTexImage2D bad size", [] { GLubyte b[64] = {}; glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_PALETTE4_RGB8_OES, 2, 2, 0, 10, b); }, GL_INVALID_VALUE},
        {"glCompressedTexImage2D level 1", [] { GLubyte b[64] = {}; glCompressedTexImage2D(GL_TEXTURE_2D, 1, GL_PALETTE4_RGB8_OES, 2, 2, 0, 50, b); }, GL_INVALID_VALUE},
        {"glCompressedTexImage2D bad format", [] { GLubyte b[64] = {}; glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, 16, b); }, GL_INVALID_ENUM},
        {"glCompressedTexSubImage2D paletted", [] { GLubyte b[64] = {}; glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 2, 2, GL_PALETTE4_RGB8_OES, 50, b); }, GL_INVALID_OPERATION},
        {"glCopyTexImage2D border", [] { glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 2, 2, 1); }, GL_INVALID_VALUE},
        {"glCopyTexSubImage2D undefined", [] { glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 2, 2); }, GL_INVALID_OPERATION},
        {"glDrawTexfOES zero width", [] { glDrawTexfOES(0, 0, 0, 0, 4); }, GL_INVALID_VALUE},
        {"glMatrixMode bad", [] { glMatrixMode(GL_COLOR_ARRAY); }, GL_INVALID_ENUM},
        {"glBlendFunc SRC_COLOR as source", [] { glBlendFunc(GL_SRC_COLOR, GL_ZERO); }, GL_INVALID_ENUM},
        {"glPixelStorei 3", [] { glPixelStorei(GL_PACK_ALIGNMENT, 3); }, GL_INVALID_VALUE},
        {"glTexEnvf coord replace 2", [] { glTexEnvf(GL_POINT_SPRITE_OES, GL_COORD_REPLACE_OES, 2.0f); }, GL_INVALID_VALUE},
    };
    // Every state variable as floats, to compare before and after.
    const GLenum watched[] = {GL_VIEWPORT, GL_STENCIL_FUNC, GL_STENCIL_FAIL, GL_LOGIC_OP_MODE, GL_FOG_HINT,
                              GL_POINT_SIZE_MIN, GL_ACTIVE_TEXTURE, GL_VERTEX_ARRAY_SIZE, GL_VERTEX_ARRAY_TYPE,
                              GL_NORMAL_ARRAY_TYPE, GL_COLOR_ARRAY_SIZE, GL_TEXTURE_COORD_ARRAY_TYPE,
                              GL_POINT_SIZE_ARRAY_TYPE_OES, GL_ARRAY_BUFFER_BINDING, GL_MATRIX_MODE, GL_BLEND_SRC,
                              GL_PACK_ALIGNMENT, GL_TEXTURE_BINDING_2D};
    auto snapshot = [&] {
        std::vector<GLfloat> all;
        for (GLenum p : watched) {
            GLfloat v[16] = {};
            glGetFloatv(p, v);
            all.insert(all.end(), v, v + 4);
        }
        return all;
    };
    ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    const std::vector<GLfloat> before = snapshot();
    for (const Case& c : cases) {
        c.call();
        EXPECT_EQ(glGetError(), c.error) << c.what;
        EXPECT_EQ(snapshot(), before) << c.what;
        EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << c.what;
    }
}

TEST(Gles1NoContext, CallsWithoutAContextSetInvalidOperation) {
    tessera::gles1::make_current(nullptr);
    while (glGetError() != GL_NO_ERROR) {}
    GLint v = 42;
    glGetIntegerv(GL_VIEWPORT, &v);
    EXPECT_EQ(v, 42);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    EXPECT_EQ(glGetString(GL_VERSION), nullptr);
}

}  // namespace
