// The extern "C" GL entry points: each forwards to the calling thread's
// current context (GL's model), or records GL_INVALID_OPERATION without one.
// No C++ exception leaves them (a C caller cannot catch it): with_context
// turns one into the context's error flag.
#include "context.h"
#include "saturate.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <glm/gtc/type_ptr.hpp>

#include <new>
#include <stdexcept>

namespace tessera::gles1 {

namespace {
thread_local Context* t_current = nullptr;
thread_local GLenum t_no_context_error = GL_NO_ERROR;

// The GL error for an exception thrown inside a call (gles1.h): memory that
// could not be had is GL_OUT_OF_MEMORY, as GL specifies; anything else is an
// operation the implementation could not carry out.
GLenum gl_error_of_current_exception() {
    try {
        throw;
    } catch (const std::bad_alloc&) {
        return GL_OUT_OF_MEMORY;
    } catch (const std::length_error&) {  // a std::vector asked for more than it can hold
        return GL_OUT_OF_MEMORY;
    } catch (...) {
        return GL_INVALID_OPERATION;
    }
}

// Every entry point runs through here (those returning a value capture it
// in `f`), so this is the one place an exception is caught.
template <class F>
void with_context(F&& f) noexcept {
    if (!t_current) {
        if (t_no_context_error == GL_NO_ERROR) t_no_context_error = GL_INVALID_OPERATION;
        return;
    }
    try {
        f(*t_current);
    } catch (...) {
        t_current->set_error(gl_error_of_current_exception());
    }
}
}  // namespace

Context* create_context(Device& device, Framebuffer& target) { return create_context(device, &target, nullptr); }

Context* create_context(Device& device, Framebuffer* target, Context* share) {
    if (share && &share->device() != &device) return nullptr;  // a share group lives on one device
    try {
        return new Context(device, target, share ? share->share_group() : nullptr);
    } catch (const std::exception&) {
        return nullptr;  // out of memory: no context
    }
}

void destroy_context(Context* context) {
    if (t_current == context) t_current = nullptr;
    delete context;
}

void make_current(Context* context) { t_current = context; }
Context* current_context() { return t_current; }

void set_target(Context* context, Framebuffer* target) {
    if (context) context->set_target(target);
}

void finish(Context* context) {
    if (context) context->finish();
}

}  // namespace tessera::gles1

using tessera::gles1::Context;
using tessera::gles1::with_context;

extern "C" {

void glViewport(GLint x, GLint y, GLsizei w, GLsizei h) { with_context([&](Context& c) { c.viewport(x, y, w, h); }); }
void glMatrixMode(GLenum mode) { with_context([&](Context& c) { c.matrix_mode(mode); }); }
void glLoadIdentity(void) { with_context([&](Context& c) { c.load_matrix(glm::mat4(1.0f)); }); }
void glLoadMatrixf(const GLfloat* m) { with_context([&](Context& c) { c.load_matrix(glm::make_mat4(m)); }); }
void glMultMatrixf(const GLfloat* m) { with_context([&](Context& c) { c.mult_matrix(glm::make_mat4(m)); }); }
void glPushMatrix(void) { with_context([&](Context& c) { c.push_matrix(); }); }
void glPopMatrix(void) { with_context([&](Context& c) { c.pop_matrix(); }); }
void glTranslatef(GLfloat x, GLfloat y, GLfloat z) {
    with_context([&](Context& c) { c.mult_matrix(glm::translate(glm::mat4(1.0f), glm::vec3(x, y, z))); });
}
void glRotatef(GLfloat angle, GLfloat x, GLfloat y, GLfloat z) {
    with_context([&](Context& c) {
        if (x == 0.0f && y == 0.0f && z == 0.0f) return;  // GL: a zero axis is a no-op rotation
        c.mult_matrix(glm::rotate(glm::mat4(1.0f), glm::radians(angle), glm::vec3(x, y, z)));
    });
}
void glScalef(GLfloat x, GLfloat y, GLfloat z) {
    with_context([&](Context& c) { c.mult_matrix(glm::scale(glm::mat4(1.0f), glm::vec3(x, y, z))); });
}
void glFrustumf(GLfloat l, GLfloat r, GLfloat b, GLfloat t, GLfloat n, GLfloat f) {
    with_context([&](Context& c) {
        if (n <= 0.0f || f <= 0.0f || l == r || b == t || n == f) return c.set_error(GL_INVALID_VALUE);
        c.mult_matrix(glm::frustum(l, r, b, t, n, f));
    });
}
void glOrthof(GLfloat l, GLfloat r, GLfloat b, GLfloat t, GLfloat n, GLfloat f) {
    with_context([&](Context& c) {
        if (l == r || b == t || n == f) return c.set_error(GL_INVALID_VALUE);
        c.mult_matrix(glm::ortho(l, r, b, t, n, f));
    });
}
void glLightf(GLenum light, GLenum pname, GLfloat param) {
    with_context([&](Context& c) { c.light(light, pname, &param, 1); });
}
void glLightfv(GLenum light, GLenum pname, const GLfloat* params) {
    with_context([&](Context& c) { c.light(light, pname, params, 4); });
}
void glMaterialf(GLenum face, GLenum pname, GLfloat param) {
    with_context([&](Context& c) { c.material(face, pname, &param, 1); });
}
void glMaterialfv(GLenum face, GLenum pname, const GLfloat* params) {
    with_context([&](Context& c) { c.material(face, pname, params, 4); });
}
void glLightModelf(GLenum pname, GLfloat param) {
    with_context([&](Context& c) { c.light_model(pname, &param, 1); });
}
void glLightModelfv(GLenum pname, const GLfloat* params) {
    with_context([&](Context& c) { c.light_model(pname, params, 4); });
}
void glShadeModel(GLenum mode) { with_context([&](Context& c) { c.shade_model(mode); }); }
void glEnable(GLenum cap) { with_context([&](Context& c) { c.set_capability(cap, true); }); }
void glDisable(GLenum cap) { with_context([&](Context& c) { c.set_capability(cap, false); }); }
GLboolean glIsEnabled(GLenum cap) {
    GLboolean r = GL_FALSE;
    with_context([&](Context& c) { r = c.is_enabled(cap); });
    return r;
}
void glFrontFace(GLenum mode) { with_context([&](Context& c) { c.front_face(mode); }); }
void glCullFace(GLenum mode) { with_context([&](Context& c) { c.cull_face(mode); }); }
void glClipPlanef(GLenum plane, const GLfloat* eq) { with_context([&](Context& c) { c.clip_plane(plane, eq); }); }
void glDepthFunc(GLenum func) { with_context([&](Context& c) { c.depth_func(func); }); }
void glDepthMask(GLboolean flag) { with_context([&](Context& c) { c.depth_mask(flag != GL_FALSE); }); }
void glBlendFunc(GLenum s, GLenum d) { with_context([&](Context& c) { c.blend_func(s, d); }); }
void glFogf(GLenum pname, GLfloat param) { with_context([&](Context& c) { c.fog(pname, &param, 1); }); }
void glFogfv(GLenum pname, const GLfloat* params) { with_context([&](Context& c) { c.fog(pname, params, 4); }); }
void glAlphaFunc(GLenum func, GLclampf ref) { with_context([&](Context& c) { c.alpha_func(func, ref); }); }
void glScissor(GLint x, GLint y, GLsizei w, GLsizei h) { with_context([&](Context& c) { c.scissor(x, y, w, h); }); }
void glClearColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a) {
    with_context([&](Context& c) { c.clear_color({r, g, b, a}); });
}
void glClearDepthf(GLclampf d) { with_context([&](Context& c) { c.clear_depth(d); }); }
void glClear(GLbitfield mask) { with_context([&](Context& c) { c.clear(mask); }); }
void glColor4f(GLfloat r, GLfloat g, GLfloat b, GLfloat a) { with_context([&](Context& c) { c.color({r, g, b, a}); }); }
void glNormal3f(GLfloat x, GLfloat y, GLfloat z) { with_context([&](Context& c) { c.normal({x, y, z}); }); }
void glEnableClientState(GLenum a) { with_context([&](Context& c) { c.client_state(a, true); }); }
void glDisableClientState(GLenum a) { with_context([&](Context& c) { c.client_state(a, false); }); }
void glVertexPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* p) {
    with_context([&](Context& c) { c.vertex_pointer(size, type, stride, p); });
}
void glNormalPointer(GLenum type, GLsizei stride, const GLvoid* p) {
    with_context([&](Context& c) { c.normal_pointer(type, stride, p); });
}
void glColorPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* p) {
    with_context([&](Context& c) { c.color_pointer(size, type, stride, p); });
}
void glPointSize(GLfloat size) { with_context([&](Context& c) { c.point_size(size); }); }
void glLineWidth(GLfloat width) { with_context([&](Context& c) { c.line_width(width); }); }
void glDrawArrays(GLenum mode, GLint first, GLsizei count) {
    with_context([&](Context& c) { c.draw_arrays(mode, first, count); });
}
void glDrawElements(GLenum mode, GLsizei count, GLenum type, const GLvoid* indices) {
    with_context([&](Context& c) { c.draw_elements(mode, count, type, indices); });
}
void glFlush(void) { with_context([&](Context& c) { c.flush(); }); }
void glFinish(void) { with_context([&](Context& c) { c.finish(); }); }
void glGenTextures(GLsizei n, GLuint* t) { with_context([&](Context& c) { c.gen_textures(n, t); }); }
void glDeleteTextures(GLsizei n, const GLuint* t) { with_context([&](Context& c) { c.delete_textures(n, t); }); }
void glBindTexture(GLenum target, GLuint t) { with_context([&](Context& c) { c.bind_texture(target, t); }); }
GLboolean glIsTexture(GLuint t) {
    GLboolean r = GL_FALSE;
    with_context([&](Context& c) { r = c.is_texture(t); });
    return r;
}
void glPixelStorei(GLenum pname, GLint param) { with_context([&](Context& c) { c.pixel_store(pname, param); }); }
void glTexImage2D(GLenum target, GLint level, GLint internalformat, GLsizei width, GLsizei height, GLint border,
                  GLenum format, GLenum type, const GLvoid* pixels) {
    with_context([&](Context& c) {
        c.tex_image_2d(target, level, internalformat, width, height, border, format, type, pixels);
    });
}
void glTexParameterf(GLenum target, GLenum pname, GLfloat param) {
    with_context([&](Context& c) { c.tex_parameter(target, pname, param); });
}
void glTexParameteri(GLenum target, GLenum pname, GLint param) {
    with_context([&](Context& c) { c.tex_parameter(target, pname, GLfloat(param)); });
}
void glTexEnvf(GLenum target, GLenum pname, GLfloat param) {
    with_context([&](Context& c) { c.tex_env(target, pname, &param, 1); });
}
void glTexEnvi(GLenum target, GLenum pname, GLint param) {
    const GLfloat f = GLfloat(param);
    with_context([&](Context& c) { c.tex_env(target, pname, &f, 1); });
}
void glTexEnvfv(GLenum target, GLenum pname, const GLfloat* params) {
    with_context([&](Context& c) { c.tex_env(target, pname, params, pname == GL_TEXTURE_ENV_COLOR ? 4 : 1); });
}
void glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* p) {
    with_context([&](Context& c) { c.texcoord_pointer(size, type, stride, p); });
}
GLenum glGetError(void) {
    if (!tessera::gles1::t_current) {
        const GLenum e = tessera::gles1::t_no_context_error;
        tessera::gles1::t_no_context_error = GL_NO_ERROR;
        return e;
    }
    return tessera::gles1::t_current->take_error();
}

}  // extern "C"

// The rest of the Common profile and the extensions tessera lists; the
// fixed-point forms are in fixed_point.cpp.
extern "C" {

void glActiveTexture(GLenum texture) { with_context([&](Context& c) { c.active_texture(texture); }); }
void glClientActiveTexture(GLenum texture) { with_context([&](Context& c) { c.client_active_texture(texture); }); }
void glMultiTexCoord4f(GLenum target, GLfloat s, GLfloat t, GLfloat r, GLfloat q) {
    with_context([&](Context& c) { c.multi_tex_coord(target, {s, t, r, q}); });
}
void glColor4ub(GLubyte r, GLubyte g, GLubyte b, GLubyte a) {
    with_context([&](Context& c) { c.color(glm::vec4(r, g, b, a) / 255.0f); });
}
void glDepthRangef(GLfloat n, GLfloat f) { with_context([&](Context& c) { c.depth_range(n, f); }); }
void glClearStencil(GLint s) { with_context([&](Context& c) { c.clear_stencil(s); }); }
void glStencilFunc(GLenum func, GLint ref, GLuint mask) {
    with_context([&](Context& c) { c.stencil_func(func, ref, mask); });
}
void glStencilOp(GLenum fail, GLenum zfail, GLenum zpass) {
    with_context([&](Context& c) { c.stencil_op(fail, zfail, zpass); });
}
void glStencilMask(GLuint mask) { with_context([&](Context& c) { c.stencil_mask(mask); }); }
void glColorMask(GLboolean r, GLboolean g, GLboolean b, GLboolean a) {
    with_context([&](Context& c) { c.color_mask(r != GL_FALSE, g != GL_FALSE, b != GL_FALSE, a != GL_FALSE); });
}
void glLogicOp(GLenum opcode) { with_context([&](Context& c) { c.logic_op(opcode); }); }
void glPolygonOffset(GLfloat factor, GLfloat units) { with_context([&](Context& c) { c.polygon_offset(factor, units); }); }
void glSampleCoverage(GLfloat value, GLboolean invert) {
    with_context([&](Context& c) { c.sample_coverage(value, invert != GL_FALSE); });
}
void glHint(GLenum target, GLenum mode) { with_context([&](Context& c) { c.hint(target, mode); }); }
void glPointParameterf(GLenum pname, GLfloat param) {
    with_context([&](Context& c) { c.point_parameter(pname, &param, 1); });
}
void glPointParameterfv(GLenum pname, const GLfloat* params) {
    with_context([&](Context& c) {
        if (params) c.point_parameter(pname, params, pname == GL_POINT_DISTANCE_ATTENUATION ? 3 : 1);
    });
}
void glPointSizePointerOES(GLenum type, GLsizei stride, const void* pointer) {
    with_context([&](Context& c) { c.point_size_pointer(type, stride, pointer); });
}
void glTexEnviv(GLenum target, GLenum pname, const GLint* params) {
    with_context([&](Context& c) {
        if (!params) return;
        // GL_TEXTURE_ENV_COLOR as integers: the whole integer range is [0, 1].
        GLfloat f[4] = {GLfloat(params[0]), 0, 0, 0};
        if (pname == GL_TEXTURE_ENV_COLOR)
            for (int i = 0; i < 4; ++i) f[i] = GLfloat(double(params[i]) / 2147483647.0);
        c.tex_env(target, pname, f, pname == GL_TEXTURE_ENV_COLOR ? 4 : 1);
    });
}
void glTexParameterfv(GLenum target, GLenum pname, const GLfloat* params) {
    with_context([&](Context& c) {
        if (!params) return;
        if (pname == GL_TEXTURE_CROP_RECT_OES) {
            const GLint crop[4] = {GLint(params[0]), GLint(params[1]), GLint(params[2]), GLint(params[3])};
            return c.tex_crop_rect(target, crop);
        }
        c.tex_parameter(target, pname, params[0]);
    });
}
void glTexParameteriv(GLenum target, GLenum pname, const GLint* params) {
    with_context([&](Context& c) {
        if (!params) return;
        if (pname == GL_TEXTURE_CROP_RECT_OES) return c.tex_crop_rect(target, params);
        c.tex_parameter(target, pname, GLfloat(params[0]));
    });
}

void glGenBuffers(GLsizei n, GLuint* buffers) { with_context([&](Context& c) { c.gen_buffers(n, buffers); }); }
void glDeleteBuffers(GLsizei n, const GLuint* buffers) {
    with_context([&](Context& c) { c.delete_buffers(n, buffers); });
}
void glBindBuffer(GLenum target, GLuint buffer) { with_context([&](Context& c) { c.bind_buffer(target, buffer); }); }
GLboolean glIsBuffer(GLuint buffer) {
    GLboolean r = GL_FALSE;
    with_context([&](Context& c) { r = c.is_buffer(buffer); });
    return r;
}
void glBufferData(GLenum target, GLsizeiptr size, const void* data, GLenum usage) {
    with_context([&](Context& c) { c.buffer_data(target, size, data, usage); });
}
void glBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, const void* data) {
    with_context([&](Context& c) { c.buffer_sub_data(target, offset, size, data); });
}
void glGetBufferParameteriv(GLenum target, GLenum pname, GLint* params) {
    with_context([&](Context& c) { c.get_buffer_parameter(target, pname, params); });
}

void glGetBooleanv(GLenum pname, GLboolean* data) { with_context([&](Context& c) { c.get_booleans(pname, data); }); }
void glGetFloatv(GLenum pname, GLfloat* data) { with_context([&](Context& c) { c.get_floats(pname, data); }); }
void glGetIntegerv(GLenum pname, GLint* data) { with_context([&](Context& c) { c.get_integers(pname, data); }); }
void glGetFixedv(GLenum pname, GLfixed* data) {
    with_context([&](Context& c) {
        double v[16];
        int count = 0;
        bool color = false;
        if (!c.query(pname, v, count, color)) return c.set_error(GL_INVALID_ENUM);
        for (int i = 0; data && i < count; ++i) data[i] = tessera::gles1::saturate_to_int32(v[i] * 65536.0);
    });
}
void glGetPointerv(GLenum pname, void** params) { with_context([&](Context& c) { c.get_pointer(pname, params); }); }
const GLubyte* glGetString(GLenum name) {
    const GLubyte* r = nullptr;
    with_context([&](Context& c) { r = c.get_string(name); });
    return r;
}
void glGetLightfv(GLenum light, GLenum pname, GLfloat* params) {
    with_context([&](Context& c) { c.get_light(light, pname, params); });
}
void glGetMaterialfv(GLenum face, GLenum pname, GLfloat* params) {
    with_context([&](Context& c) { c.get_material(face, pname, params); });
}
void glGetClipPlanef(GLenum plane, GLfloat* equation) {
    with_context([&](Context& c) { c.get_clip_plane(plane, equation); });
}
void glGetTexEnvfv(GLenum target, GLenum pname, GLfloat* params) {
    with_context([&](Context& c) { c.get_tex_env(target, pname, params); });
}
void glGetTexEnviv(GLenum target, GLenum pname, GLint* params) {
    with_context([&](Context& c) {
        GLfloat f[4] = {0, 0, 0, 0};
        if (!c.get_tex_env(target, pname, f) || !params) return;
        if (pname == GL_TEXTURE_ENV_COLOR)
            for (int i = 0; i < 4; ++i) params[i] = GLint(std::lround(double(f[i]) * 2147483647.0));
        else params[0] = GLint(f[0]);
    });
}
void glGetTexParameteriv(GLenum target, GLenum pname, GLint* params) {
    with_context([&](Context& c) { c.get_tex_parameter(target, pname, params); });
}
void glGetTexParameterfv(GLenum target, GLenum pname, GLfloat* params) {
    with_context([&](Context& c) {
        GLint v[4] = {0, 0, 0, 0};
        if (!c.get_tex_parameter(target, pname, v) || !params) return;
        for (int i = 0; i < (pname == GL_TEXTURE_CROP_RECT_OES ? 4 : 1); ++i) params[i] = GLfloat(v[i]);
    });
}
GLbitfield glQueryMatrixxOES(GLfixed* mantissa, GLint* exponent) {
    GLbitfield r = 0xFFFF;  // without a context: every element "invalid"
    with_context([&](Context& c) { r = c.query_matrix(mantissa, exponent); });
    return r;
}

void glReadPixels(GLint x, GLint y, GLsizei w, GLsizei h, GLenum format, GLenum type, void* pixels) {
    with_context([&](Context& c) { c.read_pixels(x, y, w, h, format, type, pixels); });
}
void glTexSubImage2D(GLenum target, GLint level, GLint x, GLint y, GLsizei w, GLsizei h, GLenum format, GLenum type,
                     const void* pixels) {
    with_context([&](Context& c) { c.tex_sub_image_2d(target, level, x, y, w, h, format, type, pixels); });
}
void glCopyTexImage2D(GLenum target, GLint level, GLenum internalformat, GLint x, GLint y, GLsizei w, GLsizei h,
                      GLint border) {
    with_context([&](Context& c) { c.copy_tex_image_2d(target, level, internalformat, x, y, w, h, border); });
}
void glCopyTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x, GLint y, GLsizei w,
                         GLsizei h) {
    with_context([&](Context& c) { c.copy_tex_sub_image_2d(target, level, xoffset, yoffset, x, y, w, h); });
}
void glCompressedTexImage2D(GLenum target, GLint level, GLenum internalformat, GLsizei w, GLsizei h, GLint border,
                            GLsizei size, const void* data) {
    with_context([&](Context& c) { c.compressed_tex_image_2d(target, level, internalformat, w, h, border, size, data); });
}
void glCompressedTexSubImage2D(GLenum target, GLint level, GLint x, GLint y, GLsizei w, GLsizei h, GLenum format,
                               GLsizei size, const void* data) {
    with_context([&](Context& c) { c.compressed_tex_sub_image_2d(target, level, x, y, w, h, format, size, data); });
}

// OES_draw_texture
void glDrawTexfOES(GLfloat x, GLfloat y, GLfloat z, GLfloat w, GLfloat h) {
    with_context([&](Context& c) { c.draw_tex(x, y, z, w, h); });
}
void glDrawTexfvOES(const GLfloat* v) { if (v) glDrawTexfOES(v[0], v[1], v[2], v[3], v[4]); }
void glDrawTexiOES(GLint x, GLint y, GLint z, GLint w, GLint h) {
    glDrawTexfOES(GLfloat(x), GLfloat(y), GLfloat(z), GLfloat(w), GLfloat(h));
}
void glDrawTexivOES(const GLint* v) { if (v) glDrawTexiOES(v[0], v[1], v[2], v[3], v[4]); }
void glDrawTexsOES(GLshort x, GLshort y, GLshort z, GLshort w, GLshort h) {
    glDrawTexfOES(GLfloat(x), GLfloat(y), GLfloat(z), GLfloat(w), GLfloat(h));
}
void glDrawTexsvOES(const GLshort* v) { if (v) glDrawTexsOES(v[0], v[1], v[2], v[3], v[4]); }
void glDrawTexxOES(GLfixed x, GLfixed y, GLfixed z, GLfixed w, GLfixed h) {
    constexpr GLfloat k = 1.0f / 65536.0f;
    glDrawTexfOES(GLfloat(x) * k, GLfloat(y) * k, GLfloat(z) * k, GLfloat(w) * k, GLfloat(h) * k);
}
void glDrawTexxvOES(const GLfixed* v) { if (v) glDrawTexxOES(v[0], v[1], v[2], v[3], v[4]); }

}  // extern "C"
