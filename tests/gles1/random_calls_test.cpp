// Random GL call sequences with random arguments (valid and invalid enums,
// negative, huge, NaN and infinite values; pointers always to enough
// memory, as GL requires): no crash, no hang, and glGetError only ever
// returns one of GL's errors. Seeded: a failure reproduces.
#include "gl_context_test.h"

#include <tessera/gles1.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <vector>

namespace {

class Gles1RandomCalls : public gles1_test::GlContextTest {
protected:
    std::mt19937 rng{20261218};
    GLenum any_enum() {
        static const GLenum kEnums[] = {
            0, 1, GL_FLOAT, GL_FIXED, GL_BYTE, GL_SHORT, GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT,
            GL_TEXTURE_2D, GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE, GL_MODULATE, GL_REPLACE, GL_RGBA,
            GL_RGB, GL_ALPHA, GL_LUMINANCE, GL_BGRA_EXT, GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_SHORT_4_4_4_4,
            GL_PALETTE4_RGB8_OES, GL_PALETTE8_RGBA8_OES, GL_LIGHT0, GL_LIGHT0 + 7, GL_LIGHT0 + 8, GL_POSITION,
            GL_SPOT_CUTOFF, GL_DIFFUSE, GL_SHININESS, GL_FRONT, GL_BACK, GL_FRONT_AND_BACK, GL_MODELVIEW,
            GL_PROJECTION, GL_TEXTURE, GL_TRIANGLES, GL_POINTS, GL_LINE_LOOP, GL_TRIANGLE_FAN, GL_BLEND,
            GL_STENCIL_TEST, GL_DEPTH_TEST, GL_CULL_FACE, GL_LIGHTING, GL_FOG, GL_ALPHA_TEST, GL_SCISSOR_TEST,
            GL_COLOR_LOGIC_OP, GL_POLYGON_OFFSET_FILL, GL_POINT_SPRITE_OES, GL_CLIP_PLANE0, GL_CLIP_PLANE0 + 6,
            GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY, GL_POINT_SIZE_ARRAY_OES,
            GL_ARRAY_BUFFER, GL_ELEMENT_ARRAY_BUFFER, GL_STATIC_DRAW, GL_SRC_COLOR, GL_SRC_ALPHA_SATURATE,
            GL_DST_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_KEEP, GL_INCR, GL_INVERT, GL_XOR, GL_SET, GL_NEVER,
            GL_ALWAYS, GL_LEQUAL, GL_FOG_MODE, GL_FOG_COLOR, GL_LINEAR, GL_EXP2, GL_NICEST, GL_FOG_HINT,
            GL_POINT_SIZE_MIN, GL_POINT_DISTANCE_ATTENUATION, GL_TEXTURE_MIN_FILTER, GL_TEXTURE_CROP_RECT_OES,
            GL_GENERATE_MIPMAP, GL_LINEAR_MIPMAP_LINEAR, GL_REPEAT, GL_CLAMP_TO_EDGE, GL_VIEWPORT,
            GL_MODELVIEW_MATRIX, GL_COMPRESSED_TEXTURE_FORMATS, GL_TEXTURE0, GL_TEXTURE1, GL_COORD_REPLACE_OES,
            GL_UNPACK_ALIGNMENT, GL_PACK_ALIGNMENT, 0x1234, 0xFFFFFFFFu};
        return kEnums[std::uniform_int_distribution<std::size_t>(0, std::size(kEnums) - 1)(rng)];
    }
    GLint any_int() {
        static const GLint kInts[] = {-1, 0, 1, 2, 3, 4, 7, 8, 16, 17, 64, 255, 256, 1 << 20,
                                      std::numeric_limits<GLint>::min(), std::numeric_limits<GLint>::max()};
        if (rng() % 2) return std::uniform_int_distribution<GLint>(-3, 20)(rng);
        return kInts[rng() % std::size(kInts)];
    }
    GLsizei small_size() { return std::uniform_int_distribution<GLsizei>(-2, 9)(rng); }
    GLfloat any_float() {
        static const GLfloat kFloats[] = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, 90.0f, 128.0f, 180.0f, 1e30f, -1e30f,
                                          std::numeric_limits<float>::infinity(),
                                          std::numeric_limits<float>::quiet_NaN()};
        if (rng() % 2) return std::uniform_real_distribution<float>(-3.0f, 3.0f)(rng);
        return kFloats[rng() % std::size(kFloats)];
    }
};

TEST_F(Gles1RandomCalls, NeverCrashAndOnlyGlErrors) {
    // Client memory large enough for any call below: 16 vertices of 4
    // components of 4 bytes, texel uploads of up to 9x9 RGBA, 16 indices.
    std::vector<GLfloat> floats(4096, 0.25f);
    std::vector<GLubyte> indices(64, 0);
    for (std::size_t i = 0; i < indices.size(); ++i) indices[i] = GLubyte(i % 16);
    std::vector<GLubyte> bytes(4096, 7);
    const std::vector<std::function<void()>> calls = {
        [&] { glEnable(any_enum()); }, [&] { glDisable(any_enum()); }, [&] { glIsEnabled(any_enum()); },
        [&] { glEnableClientState(any_enum()); }, [&] { glDisableClientState(any_enum()); },
        [&] { glMatrixMode(any_enum()); }, [&] { glPushMatrix(); }, [&] { glPopMatrix(); },
        [&] { glLoadMatrixf(floats.data()); }, [&] { glRotatef(any_float(), any_float(), any_float(), any_float()); },
        [&] { glFrustumf(any_float(), any_float(), any_float(), any_float(), any_float(), any_float()); },
        [&] { glOrthox(any_int(), any_int(), any_int(), any_int(), any_int(), any_int()); },
        [&] { glViewport(any_int(), any_int(), any_int(), any_int()); },
        [&] { glScissor(any_int(), any_int(), any_int(), any_int()); },
        [&] { glDepthRangef(any_float(), any_float()); },
        [&] { glLightfv(any_enum(), any_enum(), floats.data()); },
        [&] { glLightx(any_enum(), any_enum(), any_int()); },
        [&] { glMaterialfv(any_enum(), any_enum(), floats.data()); },
        [&] { glFogfv(any_enum(), floats.data()); }, [&] { glFogx(any_enum(), any_int()); },
        [&] { glBlendFunc(any_enum(), any_enum()); }, [&] { glAlphaFunc(any_enum(), any_float()); },
        [&] { glStencilFunc(any_enum(), any_int(), GLuint(any_int())); },
        [&] { glStencilOp(any_enum(), any_enum(), any_enum()); }, [&] { glLogicOp(any_enum()); },
        [&] { glColorMask(GLboolean(rng() % 2), GLboolean(rng() % 2), GLboolean(rng() % 2), GLboolean(rng() % 2)); },
        [&] { glPolygonOffset(any_float(), any_float()); }, [&] { glHint(any_enum(), any_enum()); },
        [&] { glPointParameterfv(any_enum(), floats.data()); }, [&] { glPointSize(any_float()); },
        [&] { glLineWidthx(any_int()); }, [&] { glClear(GLbitfield(any_int()) & 0x4700); },
        [&] { glClearColor(any_float(), any_float(), any_float(), any_float()); },
        [&] { glColor4f(any_float(), any_float(), any_float(), any_float()); },
        [&] { glVertexPointer(any_int(), any_enum(), small_size(), floats.data()); },
        [&] { glNormalPointer(any_enum(), small_size(), floats.data()); },
        [&] { glColorPointer(any_int(), any_enum(), small_size(), floats.data()); },
        [&] { glTexCoordPointer(any_int(), any_enum(), small_size(), floats.data()); },
        [&] { glPointSizePointerOES(any_enum(), small_size(), floats.data()); },
        [&] { glDrawArrays(any_enum(), std::uniform_int_distribution<GLint>(-1, 8)(rng), small_size()); },
        [&] { glDrawElements(any_enum(), small_size(), GL_UNSIGNED_BYTE, indices.data()); },
        [&] {
            GLuint b = GLuint(rng() % 4);
            glBindBuffer(any_enum(), b);
        },
        [&] { glBufferData(any_enum(), small_size() * 64, bytes.data(), any_enum()); },
        [&] { glBufferSubData(any_enum(), any_int() % 512, small_size() * 16, bytes.data()); },
        [&] {
            GLuint b[2];
            glGenBuffers(2, b);
            if (rng() % 2) glDeleteBuffers(2, b);
        },
        [&] { glBindTexture(any_enum(), GLuint(rng() % 4)); },
        [&] {
            glTexImage2D(any_enum(), small_size(), GLint(any_enum()), small_size(), small_size(), any_int() % 2,
                         any_enum(), any_enum(), bytes.data());
        },
        [&] {
            glTexSubImage2D(any_enum(), small_size(), small_size(), small_size(), small_size(), small_size(),
                            any_enum(), any_enum(), bytes.data());
        },
        [&] {
            glCopyTexImage2D(any_enum(), small_size(), any_enum(), any_int() % 32, any_int() % 32, small_size(),
                             small_size(), any_int() % 2);
        },
        [&] {
            glCopyTexSubImage2D(any_enum(), small_size(), small_size(), small_size(), any_int() % 32,
                                any_int() % 32, small_size(), small_size());
        },
        [&] {
            glCompressedTexImage2D(any_enum(), -std::uniform_int_distribution<GLint>(0, 3)(rng), any_enum(),
                                   small_size(), small_size(), 0, GLsizei(rng() % 1200), bytes.data());
        },
        [&] { glTexParameteri(any_enum(), any_enum(), GLint(any_enum())); },
        [&] { glTexParameteriv(any_enum(), any_enum(), reinterpret_cast<const GLint*>(bytes.data())); },
        [&] { glTexEnvi(any_enum(), any_enum(), GLint(any_enum())); },
        [&] { glTexEnvxv(any_enum(), any_enum(), reinterpret_cast<const GLfixed*>(bytes.data())); },
        [&] { glPixelStorei(any_enum(), any_int()); },
        [&] {
            std::vector<GLubyte> out(std::size_t(10) * 10 * 4 + 8);
            glReadPixels(any_int() % 32, any_int() % 32, small_size(), small_size(), any_enum(), any_enum(),
                         out.data());
        },
        [&] { glGetFloatv(any_enum(), floats.data() + 64); }, [&] { glGetIntegerv(any_enum(), reinterpret_cast<GLint*>(floats.data() + 64)); },
        [&] { glGetFixedv(any_enum(), reinterpret_cast<GLfixed*>(floats.data() + 64)); },
        [&] { glGetBooleanv(any_enum(), bytes.data() + 2048); },
        [&] { glGetLightfv(any_enum(), any_enum(), floats.data() + 64); },
        [&] { glGetMaterialxv(any_enum(), any_enum(), reinterpret_cast<GLfixed*>(floats.data() + 64)); },
        [&] { glGetTexEnviv(any_enum(), any_enum(), reinterpret_cast<GLint*>(floats.data() + 64)); },
        [&] { glGetTexParameterfv(any_enum(), any_enum(), floats.data() + 64); },
        [&] { glGetClipPlanef(any_enum(), floats.data() + 64); },
        [&] { glGetString(any_enum()); }, [&] { glActiveTexture(any_enum()); },
        [&] { glMultiTexCoord4f(any_enum(), any_float(), any_float(), any_float(), any_float()); },
        [&] { glDrawTexfOES(any_float(), any_float(), any_float(), any_float(), any_float()); },
        [&] {
            GLfixed m[16];
            GLint e[16];
            glQueryMatrixxOES(m, e);
        },
        [&] { glFlush(); },
        [&] { glFinish(); },  // last: its frame must have been accepted (no error, checked below)
    };
    // Array contents stay in range: every draw reads at most 16 vertices.
    for (int i = 0; i < 20000; ++i) {
        const std::size_t which = rng() % calls.size();
        calls[which]();
        const GLenum e = glGetError();
        ASSERT_TRUE(e == GL_NO_ERROR || (e >= GL_INVALID_ENUM && e <= GL_OUT_OF_MEMORY)) << "call " << i << ": " << e;
        // A frame the engine refused (a state the GL layer let through) shows at glFinish.
        if (which == calls.size() - 1) {
            ASSERT_EQ(e, GLenum(GL_NO_ERROR)) << "call " << i;
        }
    }
    glFinish();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

}  // namespace
