/// @file
/// tessera/gles1.h: an OpenGL ES 1.1-style immediate facade over tessera.
///
/// Existing fixed-function code moves onto tessera by changing its context
/// creation: create a context on a Device and a Framebuffer, make it current
/// on the thread, and the usual gl* calls record draws into frames that the
/// device renders. Semantics are OpenGL ES 1.1's, including the error model:
/// an invalid call sets the context's error flag (first error wins until
/// glGetError reads it) and has no other effect. No C++ exception leaves a
/// gl* function: a call that runs out of memory (a std::bad_alloc, also
/// while a frame it waits for is drawn) sets GL_OUT_OF_MEMORY, as GL
/// specifies, and any other internal failure GL_INVALID_OPERATION; the
/// context stays usable.
///
/// Subset: the common-profile calls below. GL_LIGHT_MODEL_LOCAL_VIEWER is
/// accepted as an extension (desktop GL's value); blending supports the pairs
/// (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA), (GL_ONE, GL_ONE) and (GL_ONE, GL_ZERO);
/// the viewport must cover the whole framebuffer (other viewports set
/// GL_INVALID_VALUE). Vertex arrays are read at the draw call, as in GL.
/// glPointSize and glLineWidth: sizes <= 0 (or NaN) set GL_INVALID_VALUE;
/// others are clamped to the implementation's range, 1 to 64 pixels.
///
/// Textures (one unit, GL_TEXTURE_2D): glGenTextures, glBindTexture,
/// glDeleteTextures, glIsTexture, glTexImage2D with GL_UNSIGNED_BYTE texels
/// of GL_RGBA, GL_RGB, GL_LUMINANCE, GL_LUMINANCE_ALPHA or GL_ALPHA
/// (internalformat must equal format, as in GL ES; glPixelStorei's
/// GL_UNPACK_ALIGNMENT applies; sizes need not be powers of two, as with
/// OES_texture_npot), glTexParameter[fi] (min/mag filter, wrap, and
/// GL_GENERATE_MIPMAP), glTexEnv[fi] and glTexEnvfv (GL_TEXTURE_ENV_MODE,
/// GL_TEXTURE_ENV_COLOR), glTexCoordPointer (GL_FLOAT, size 2 to 4: s and t
/// are used, r and q ignored), GL_TEXTURE_COORD_ARRAY and GL_TEXTURE_2D.
/// Mipmaps follow GL ES 1.1: a mipmapped min filter needs every level
/// uploaded (else the texture is incomplete and draws as if texturing were
/// off), unless GL_GENERATE_MIPMAP is on, which makes the levels from level
/// 0 with tessera's box filter (tessera/texture.h). Without a texture
/// coordinate array every vertex has texture coordinate (0, 0) (GL's
/// default current value). The texture matrix is not supported.
///
/// Threads: a context is current on at most one thread; each thread has its
/// own current context (the one piece of thread-local state in tessera, as
/// GL's model requires). Frames are submitted to the device at glClear after
/// draws, glFlush and glFinish; glFinish waits for them.
#pragma once

#include <tessera/device.h>
#include <tessera/export.h>
#include <tessera/framebuffer.h>

#include <cstdint>

typedef unsigned int GLenum;
typedef unsigned char GLboolean;
typedef unsigned int GLbitfield;
typedef void GLvoid;
typedef int GLint;
typedef int GLsizei;
typedef unsigned char GLubyte;
typedef unsigned short GLushort;
typedef unsigned int GLuint;
typedef float GLfloat;
typedef float GLclampf;
typedef int GLfixed;   ///< 16.16 fixed point
typedef int GLclampx;  ///< 16.16 fixed point, clamped to [0, 1]

#define GL_NO_ERROR 0
#define GL_INVALID_ENUM 0x0500
#define GL_INVALID_VALUE 0x0501
#define GL_INVALID_OPERATION 0x0502
#define GL_STACK_OVERFLOW 0x0503
#define GL_STACK_UNDERFLOW 0x0504
#define GL_OUT_OF_MEMORY 0x0505
#define GL_FALSE 0
#define GL_TRUE 1
#define GL_POINTS 0x0000
#define GL_LINES 0x0001
#define GL_LINE_LOOP 0x0002
#define GL_LINE_STRIP 0x0003
#define GL_TRIANGLES 0x0004
#define GL_TRIANGLE_STRIP 0x0005
#define GL_TRIANGLE_FAN 0x0006
#define GL_UNSIGNED_BYTE 0x1401
#define GL_UNSIGNED_SHORT 0x1403
#define GL_UNSIGNED_INT 0x1405
#define GL_FLOAT 0x1406
#define GL_MODELVIEW 0x1700
#define GL_PROJECTION 0x1701
#define GL_LIGHTING 0x0B50
#define GL_LIGHT0 0x4000
#define GL_LIGHT1 0x4001
#define GL_LIGHT2 0x4002
#define GL_LIGHT3 0x4003
#define GL_LIGHT4 0x4004
#define GL_LIGHT5 0x4005
#define GL_LIGHT6 0x4006
#define GL_LIGHT7 0x4007
#define GL_CULL_FACE 0x0B44
#define GL_DEPTH_TEST 0x0B71
#define GL_BLEND 0x0BE2
#define GL_NORMALIZE 0x0BA1
#define GL_RESCALE_NORMAL 0x803A
#define GL_COLOR_MATERIAL 0x0B57
#define GL_CLIP_PLANE0 0x3000
#define GL_CLIP_PLANE1 0x3001
#define GL_CLIP_PLANE2 0x3002
#define GL_CLIP_PLANE3 0x3003
#define GL_CLIP_PLANE4 0x3004
#define GL_CLIP_PLANE5 0x3005
#define GL_DITHER 0x0BD0
#define GL_VERTEX_ARRAY 0x8074
#define GL_NORMAL_ARRAY 0x8075
#define GL_COLOR_ARRAY 0x8076
#define GL_AMBIENT 0x1200
#define GL_DIFFUSE 0x1201
#define GL_SPECULAR 0x1202
#define GL_POSITION 0x1203
#define GL_SPOT_DIRECTION 0x1204
#define GL_SPOT_EXPONENT 0x1205
#define GL_SPOT_CUTOFF 0x1206
#define GL_CONSTANT_ATTENUATION 0x1207
#define GL_LINEAR_ATTENUATION 0x1208
#define GL_QUADRATIC_ATTENUATION 0x1209
#define GL_EMISSION 0x1600
#define GL_SHININESS 0x1601
#define GL_AMBIENT_AND_DIFFUSE 0x1602
#define GL_FRONT 0x0404
#define GL_BACK 0x0405
#define GL_FRONT_AND_BACK 0x0408
#define GL_LIGHT_MODEL_LOCAL_VIEWER 0x0B51
#define GL_LIGHT_MODEL_TWO_SIDE 0x0B52
#define GL_LIGHT_MODEL_AMBIENT 0x0B53
#define GL_FLAT 0x1D00
#define GL_SMOOTH 0x1D01
#define GL_CW 0x0900
#define GL_CCW 0x0901
#define GL_NEVER 0x0200
#define GL_LESS 0x0201
#define GL_EQUAL 0x0202
#define GL_LEQUAL 0x0203
#define GL_GREATER 0x0204
#define GL_NOTEQUAL 0x0205
#define GL_GEQUAL 0x0206
#define GL_ALWAYS 0x0207
#define GL_ZERO 0
#define GL_ONE 1
#define GL_SRC_ALPHA 0x0302
#define GL_ONE_MINUS_SRC_ALPHA 0x0303
#define GL_DEPTH_BUFFER_BIT 0x00000100
#define GL_COLOR_BUFFER_BIT 0x00004000
/* Textures */
#define GL_TEXTURE_2D 0x0DE1
#define GL_TEXTURE_COORD_ARRAY 0x8078
#define GL_ALPHA 0x1906
#define GL_RGB 0x1907
#define GL_RGBA 0x1908
#define GL_LUMINANCE 0x1909
#define GL_LUMINANCE_ALPHA 0x190A
#define GL_UNPACK_ALIGNMENT 0x0CF5
#define GL_NEAREST 0x2600
#define GL_LINEAR 0x2601
#define GL_NEAREST_MIPMAP_NEAREST 0x2700
#define GL_LINEAR_MIPMAP_NEAREST 0x2701
#define GL_NEAREST_MIPMAP_LINEAR 0x2702
#define GL_LINEAR_MIPMAP_LINEAR 0x2703
#define GL_TEXTURE_MAG_FILTER 0x2800
#define GL_TEXTURE_MIN_FILTER 0x2801
#define GL_TEXTURE_WRAP_S 0x2802
#define GL_TEXTURE_WRAP_T 0x2803
#define GL_REPEAT 0x2901
#define GL_CLAMP_TO_EDGE 0x812F
#define GL_GENERATE_MIPMAP 0x8191
#define GL_TEXTURE_ENV 0x2300
#define GL_TEXTURE_ENV_MODE 0x2200
#define GL_TEXTURE_ENV_COLOR 0x2201
#define GL_MODULATE 0x2100
#define GL_DECAL 0x2101
#define GL_ADD 0x0104
#define GL_REPLACE 0x1E01
#define GL_FOG 0x0B60
#define GL_FOG_DENSITY 0x0B62
#define GL_FOG_START 0x0B63
#define GL_FOG_END 0x0B64
#define GL_FOG_MODE 0x0B65
#define GL_FOG_COLOR 0x0B66
#define GL_EXP 0x0800
#define GL_EXP2 0x0801
#define GL_ALPHA_TEST 0x0BC0
#define GL_SCISSOR_TEST 0x0C11

namespace tessera::gles1 {

/// A GL ES 1.1 context drawing into `target` through `device`; both must
/// outlive it. Destroying a context finishes its frames.
class Context;

TESSERA_API Context* create_context(Device& device, Framebuffer& target);
TESSERA_API void destroy_context(Context* context);
/// Makes `context` current on the calling thread (null: none).
TESSERA_API void make_current(Context* context);
TESSERA_API Context* current_context();

}  // namespace tessera::gles1

/// The GL calls act on the calling thread's current context; without one they
/// do nothing (glGetError returns GL_INVALID_OPERATION).
extern "C" {
TESSERA_API void glViewport(GLint x, GLint y, GLsizei width, GLsizei height);
TESSERA_API void glMatrixMode(GLenum mode);
TESSERA_API void glLoadIdentity(void);
TESSERA_API void glLoadMatrixf(const GLfloat* m);
TESSERA_API void glMultMatrixf(const GLfloat* m);
TESSERA_API void glPushMatrix(void);
TESSERA_API void glPopMatrix(void);
TESSERA_API void glTranslatef(GLfloat x, GLfloat y, GLfloat z);
TESSERA_API void glRotatef(GLfloat angle, GLfloat x, GLfloat y, GLfloat z);
TESSERA_API void glScalef(GLfloat x, GLfloat y, GLfloat z);
TESSERA_API void glFrustumf(GLfloat left, GLfloat right, GLfloat bottom, GLfloat top, GLfloat zNear, GLfloat zFar);
TESSERA_API void glOrthof(GLfloat left, GLfloat right, GLfloat bottom, GLfloat top, GLfloat zNear, GLfloat zFar);
TESSERA_API void glLightf(GLenum light, GLenum pname, GLfloat param);
TESSERA_API void glLightfv(GLenum light, GLenum pname, const GLfloat* params);
TESSERA_API void glMaterialf(GLenum face, GLenum pname, GLfloat param);
TESSERA_API void glMaterialfv(GLenum face, GLenum pname, const GLfloat* params);
TESSERA_API void glLightModelf(GLenum pname, GLfloat param);
TESSERA_API void glLightModelfv(GLenum pname, const GLfloat* params);
TESSERA_API void glShadeModel(GLenum mode);
TESSERA_API void glEnable(GLenum cap);
TESSERA_API void glDisable(GLenum cap);
TESSERA_API GLboolean glIsEnabled(GLenum cap);
TESSERA_API void glFrontFace(GLenum mode);
TESSERA_API void glCullFace(GLenum mode);
TESSERA_API void glClipPlanef(GLenum plane, const GLfloat* equation);
TESSERA_API void glDepthFunc(GLenum func);
TESSERA_API void glDepthMask(GLboolean flag);
TESSERA_API void glBlendFunc(GLenum sfactor, GLenum dfactor);
/// GL_FOG_MODE (GL_LINEAR, GL_EXP, GL_EXP2), GL_FOG_DENSITY (>= 0),
/// GL_FOG_START, GL_FOG_END; the v forms also GL_FOG_COLOR (clamped to
/// [0, 1]). Non-finite values set GL_INVALID_VALUE. The x forms take 16.16
/// fixed point (GL_FOG_MODE: the enum itself).
TESSERA_API void glFogf(GLenum pname, GLfloat param);
TESSERA_API void glFogfv(GLenum pname, const GLfloat* params);
TESSERA_API void glFogx(GLenum pname, GLfixed param);
TESSERA_API void glFogxv(GLenum pname, const GLfixed* params);
/// ref is clamped to [0, 1]; alpha and ref compare as stored 8-bit values.
TESSERA_API void glAlphaFunc(GLenum func, GLclampf ref);
TESSERA_API void glAlphaFuncx(GLenum func, GLclampx ref);
/// Window pixels, origin at the bottom left; the initial box is the whole
/// framebuffer. glClear honours an enabled scissor.
TESSERA_API void glScissor(GLint x, GLint y, GLsizei width, GLsizei height);
TESSERA_API void glClearColor(GLclampf red, GLclampf green, GLclampf blue, GLclampf alpha);
TESSERA_API void glClearDepthf(GLclampf depth);
TESSERA_API void glClear(GLbitfield mask);
TESSERA_API void glColor4f(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha);
TESSERA_API void glNormal3f(GLfloat nx, GLfloat ny, GLfloat nz);
TESSERA_API void glEnableClientState(GLenum array);
TESSERA_API void glDisableClientState(GLenum array);
TESSERA_API void glVertexPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* pointer);
TESSERA_API void glNormalPointer(GLenum type, GLsizei stride, const GLvoid* pointer);
TESSERA_API void glColorPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* pointer);
TESSERA_API void glPointSize(GLfloat size);
TESSERA_API void glLineWidth(GLfloat width);
TESSERA_API void glDrawArrays(GLenum mode, GLint first, GLsizei count);
TESSERA_API void glDrawElements(GLenum mode, GLsizei count, GLenum type, const GLvoid* indices);
TESSERA_API void glFlush(void);
TESSERA_API void glFinish(void);
TESSERA_API GLenum glGetError(void);
TESSERA_API void glGenTextures(GLsizei n, GLuint* textures);
TESSERA_API void glDeleteTextures(GLsizei n, const GLuint* textures);
TESSERA_API void glBindTexture(GLenum target, GLuint texture);
TESSERA_API GLboolean glIsTexture(GLuint texture);
TESSERA_API void glPixelStorei(GLenum pname, GLint param);
TESSERA_API void glTexImage2D(GLenum target, GLint level, GLint internalformat, GLsizei width, GLsizei height,
                              GLint border, GLenum format, GLenum type, const GLvoid* pixels);
TESSERA_API void glTexParameterf(GLenum target, GLenum pname, GLfloat param);
TESSERA_API void glTexParameteri(GLenum target, GLenum pname, GLint param);
TESSERA_API void glTexEnvf(GLenum target, GLenum pname, GLfloat param);
TESSERA_API void glTexEnvi(GLenum target, GLenum pname, GLint param);
TESSERA_API void glTexEnvfv(GLenum target, GLenum pname, const GLfloat* params);
TESSERA_API void glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* pointer);
}
