/* EGL surfaces and contexts: pbuffers, eglMakeCurrent (with and without
 * surfaces), queries, eglSwapBuffers, eglGetProcAddress, shared textures,
 * and the errors EGL 1.4 lists for each. */
#include "harness.h"

#include <string.h>

static EGLint surface_attrib(EGLDisplay d, EGLSurface s, EGLint a) {
    EGLint v = -12345;
    tc_check(eglQuerySurface(d, s, a, &v), "eglQuerySurface(0x%04x): 0x%04x", (unsigned)a, (unsigned)eglGetError());
    return v;
}

static void clear_to(float r, float g, float b) {
    glClearColor(r, g, b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
}

int main(int argc, char** argv) {
    tc_begin(argc, argv);
    EGLDisplay d = tc_display();
    EGLConfig config = tc_rgba8_config(d, 16);
    EGLint config_id = 0;
    eglGetConfigAttrib(d, config, EGL_CONFIG_ID, &config_id);

    /* Pbuffers. */
    const EGLint size[] = {EGL_WIDTH, 40, EGL_HEIGHT, 24, EGL_NONE};
    EGLSurface pbuffer = eglCreatePbufferSurface(d, config, size);
    tc_check(pbuffer != EGL_NO_SURFACE, "eglCreatePbufferSurface");
    tc_check_egl_error(EGL_SUCCESS);
    tc_check(surface_attrib(d, pbuffer, EGL_WIDTH) == 40, "EGL_WIDTH");
    tc_check(surface_attrib(d, pbuffer, EGL_HEIGHT) == 24, "EGL_HEIGHT");
    tc_check(surface_attrib(d, pbuffer, EGL_CONFIG_ID) == config_id, "EGL_CONFIG_ID");
    tc_check(surface_attrib(d, pbuffer, EGL_LARGEST_PBUFFER) == EGL_FALSE, "EGL_LARGEST_PBUFFER");
    tc_check(surface_attrib(d, pbuffer, EGL_TEXTURE_FORMAT) == EGL_NO_TEXTURE, "EGL_TEXTURE_FORMAT");
    tc_check(surface_attrib(d, pbuffer, EGL_RENDER_BUFFER) == EGL_BACK_BUFFER, "EGL_RENDER_BUFFER");
    tc_impl_value("pbuffer EGL_SWAP_BEHAVIOR", "0x%04x", surface_attrib(d, pbuffer, EGL_SWAP_BEHAVIOR));
    EGLint v;
    tc_check(!eglQuerySurface(d, pbuffer, 0x1234, &v), "eglQuerySurface(bad attribute)");
    tc_check_egl_error(EGL_BAD_ATTRIBUTE);
    tc_check(!eglQuerySurface(d, (EGLSurface)&v, EGL_WIDTH, &v), "eglQuerySurface(bad surface)");
    tc_check_egl_error(EGL_BAD_SURFACE);

    const EGLint negative[] = {EGL_WIDTH, -1, EGL_HEIGHT, 4, EGL_NONE};
    tc_check(eglCreatePbufferSurface(d, config, negative) == EGL_NO_SURFACE, "negative width");
    tc_check_egl_error(EGL_BAD_PARAMETER);
    const EGLint unknown[] = {0x1234, 4, EGL_NONE};
    tc_check(eglCreatePbufferSurface(d, config, unknown) == EGL_NO_SURFACE, "unknown attribute");
    tc_check_egl_error(EGL_BAD_ATTRIBUTE);
    tc_check(eglCreatePbufferSurface(d, (EGLConfig)&v, size) == EGL_NO_SURFACE, "bad config");
    tc_check_egl_error(EGL_BAD_CONFIG);
    EGLSurface empty = eglCreatePbufferSurface(d, config, NULL);
    tc_check(empty != EGL_NO_SURFACE, "a 0 x 0 pbuffer (the default size)");
    tc_check(surface_attrib(d, empty, EGL_WIDTH) == 0 && surface_attrib(d, empty, EGL_HEIGHT) == 0, "0 x 0");
    tc_check(eglDestroySurface(d, empty), "eglDestroySurface");
    tc_check(!eglDestroySurface(d, empty), "eglDestroySurface twice");
    tc_check_egl_error(EGL_BAD_SURFACE);

    /* Contexts. */
    tc_check(eglQueryAPI() == EGL_OPENGL_ES_API, "the initial API is OpenGL ES");
    tc_check(!eglBindAPI(0x1234), "eglBindAPI(bad api)");
    tc_check_egl_error(EGL_BAD_PARAMETER);
    tc_check(eglBindAPI(EGL_OPENGL_ES_API), "eglBindAPI(EGL_OPENGL_ES_API)");
    const EGLint version1[] = {EGL_CONTEXT_CLIENT_VERSION, 1, EGL_NONE};
    EGLContext context = eglCreateContext(d, config, EGL_NO_CONTEXT, version1);
    tc_check(context != EGL_NO_CONTEXT, "eglCreateContext");
    tc_check(eglCreateContext(d, (EGLConfig)&v, EGL_NO_CONTEXT, version1) == EGL_NO_CONTEXT, "bad config");
    tc_check_egl_error(EGL_BAD_CONFIG);
    tc_check(eglCreateContext(d, config, (EGLContext)&v, version1) == EGL_NO_CONTEXT, "bad share context");
    tc_check_egl_error(EGL_BAD_CONTEXT);
    const EGLint bad_attribute[] = {0x1234, 1, EGL_NONE};
    tc_check(eglCreateContext(d, config, EGL_NO_CONTEXT, bad_attribute) == EGL_NO_CONTEXT, "bad attribute");
    tc_check_egl_error(EGL_BAD_ATTRIBUTE);
    tc_check(eglQueryContext(d, context, EGL_CONTEXT_CLIENT_TYPE, &v) && v == EGL_OPENGL_ES_API, "client type");
    tc_check(eglQueryContext(d, context, EGL_CONTEXT_CLIENT_VERSION, &v) && v == 1, "client version");
    tc_check(eglQueryContext(d, context, EGL_CONFIG_ID, &v) && v == config_id, "context config");
    tc_check(!eglQueryContext(d, context, 0x1234, &v), "eglQueryContext(bad attribute)");
    tc_check_egl_error(EGL_BAD_ATTRIBUTE);
    tc_check(!eglQueryContext(d, (EGLContext)&v, EGL_CONFIG_ID, &v), "eglQueryContext(bad context)");
    tc_check_egl_error(EGL_BAD_CONTEXT);

    /* eglMakeCurrent errors. */
    tc_check(eglGetCurrentContext() == EGL_NO_CONTEXT, "nothing current yet");
    tc_check(!eglMakeCurrent(d, pbuffer, pbuffer, EGL_NO_CONTEXT), "surfaces without a context");
    tc_check_egl_error(EGL_BAD_MATCH);
    tc_check(!eglMakeCurrent(d, pbuffer, EGL_NO_SURFACE, context), "a draw surface without a read surface");
    tc_check_egl_error(EGL_BAD_MATCH);
    tc_check(!eglMakeCurrent(d, pbuffer, pbuffer, (EGLContext)&v), "bad context");
    tc_check_egl_error(EGL_BAD_CONTEXT);
    tc_check(!eglMakeCurrent(d, (EGLSurface)&v, (EGLSurface)&v, context), "bad surface");
    tc_check_egl_error(EGL_BAD_SURFACE);
    tc_check(!eglMakeCurrent(EGL_NO_DISPLAY, pbuffer, pbuffer, context), "no display");
    tc_check_egl_error(EGL_BAD_DISPLAY);

    /* Current on a pbuffer: the viewport starts as the surface. */
    tc_check(eglMakeCurrent(d, pbuffer, pbuffer, context), "eglMakeCurrent: 0x%04x", (unsigned)eglGetError());
    tc_check(eglGetCurrentContext() == context, "eglGetCurrentContext");
    tc_check(eglGetCurrentSurface(EGL_DRAW) == pbuffer && eglGetCurrentSurface(EGL_READ) == pbuffer, "current surfaces");
    tc_check(eglGetCurrentDisplay() == d, "eglGetCurrentDisplay");
    tc_check(eglGetCurrentSurface(0x1234) == EGL_NO_SURFACE, "eglGetCurrentSurface(bad)");
    tc_check_egl_error(EGL_BAD_PARAMETER);
    tc_check(eglQueryContext(d, context, EGL_RENDER_BUFFER, &v) && v == EGL_BACK_BUFFER, "render buffer");
    GLint viewport[4] = {0};
    glGetIntegerv(GL_VIEWPORT, viewport);
    tc_value_ints("initial viewport", viewport, 4);
    tc_check(viewport[2] == 40 && viewport[3] == 24, "viewport %d x %d", viewport[2], viewport[3]);
    clear_to(1.0f, 0.5f, 0.25f);
    tc_check(eglSwapBuffers(d, pbuffer), "eglSwapBuffers on a pbuffer");
    tc_frame("pbuffer_clear", 40, 24);

    /* eglGetProcAddress returns working gl* functions. */
    typedef void (*ClearColorFunction)(GLfloat, GLfloat, GLfloat, GLfloat);
    ClearColorFunction clear_color = (ClearColorFunction)eglGetProcAddress("glClearColor");
    tc_check(clear_color != NULL, "eglGetProcAddress(glClearColor)");
    tc_check(eglGetProcAddress("eglSwapBuffers") != NULL, "eglGetProcAddress(eglSwapBuffers)");
    clear_color(0.0f, 1.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    tc_frame("proc_address_clear", 40, 24);

    /* A second pbuffer on the same context; eglSwapBuffers on a surface
     * that is not current. */
    const EGLint size2[] = {EGL_WIDTH, 16, EGL_HEIGHT, 16, EGL_NONE};
    EGLSurface second = eglCreatePbufferSurface(d, config, size2);
    tc_check(second != EGL_NO_SURFACE, "a second pbuffer");
    tc_check(!eglSwapBuffers(d, second), "eglSwapBuffers on a surface not current");
    tc_check_egl_error(EGL_BAD_SURFACE);
    tc_check(eglMakeCurrent(d, second, second, context), "rebind");
    glGetIntegerv(GL_VIEWPORT, viewport);
    tc_value_ints("viewport after rebinding", viewport, 4);  /* GL keeps the viewport the context had */
    clear_to(0.0f, 0.0f, 1.0f);
    tc_frame("second_pbuffer", 16, 16);
    tc_check(eglMakeCurrent(d, pbuffer, pbuffer, context), "back to the first");
    tc_frame("first_pbuffer_kept", 40, 24);

    /* Surfaceless (EGL_KHR_surfaceless_context). */
    EGLContext surfaceless = eglCreateContext(d, config, EGL_NO_CONTEXT, version1);
    tc_check(eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, surfaceless), "surfaceless: 0x%04x",
             (unsigned)eglGetError());
    tc_check(eglGetCurrentSurface(EGL_DRAW) == EGL_NO_SURFACE, "no draw surface");
    tc_check(glGetString(GL_VERSION) != NULL, "a surfaceless context answers glGetString");
    tc_value("surfaceless version prefix", "%.12s", (const char*)glGetString(GL_VERSION));
    tc_check(eglQueryContext(d, surfaceless, EGL_RENDER_BUFFER, &v) && v == EGL_NONE, "no render buffer");

    /* Shared textures: made in one context, drawn by a context sharing it. */
    tc_check(eglMakeCurrent(d, pbuffer, pbuffer, context), "context");
    GLuint texture = 0;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    const GLubyte texels[] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glFinish();
    EGLContext sharing = eglCreateContext(d, config, context, version1);
    tc_check(sharing != EGL_NO_CONTEXT, "a sharing context");
    EGLContext not_sharing = eglCreateContext(d, config, EGL_NO_CONTEXT, version1);
    tc_check(eglMakeCurrent(d, pbuffer, pbuffer, not_sharing), "not sharing");
    tc_value("texture name in another share group", "%d", glIsTexture(texture));
    tc_check(eglMakeCurrent(d, pbuffer, pbuffer, sharing), "sharing");
    tc_check(glIsTexture(texture) == GL_TRUE, "the shared texture is a texture in the sharing context");
    static const GLfloat quad[] = {-1, -1, 1, -1, -1, 1, 1, 1};
    static const GLfloat uv[] = {0, 0, 1, 0, 0, 1, 1, 1};
    glViewport(0, 0, 40, 24);
    clear_to(0, 0, 0);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, texture);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, quad);
    glTexCoordPointer(2, GL_FLOAT, 0, uv);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    tc_check_gl_error(GL_NO_ERROR);
    tc_frame("shared_texture", 40, 24);

    /* Destroying what is current: both live on until released. */
    tc_check(eglDestroySurface(d, pbuffer), "destroy the current surface");
    tc_check(eglDestroyContext(d, sharing), "destroy the current context");
    tc_check(eglGetCurrentContext() == sharing, "still current");
    clear_to(1, 1, 0);
    tc_frame("destroyed_but_current", 40, 24);
    tc_check(!eglDestroyContext(d, sharing), "a destroyed context is no longer a handle");
    tc_check_egl_error(EGL_BAD_CONTEXT);

    /* Release, then the thread-level calls. */
    tc_check(eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT), "release");
    tc_check(eglGetCurrentContext() == EGL_NO_CONTEXT && eglGetCurrentDisplay() == EGL_NO_DISPLAY, "released");
    tc_check(eglWaitGL() && eglWaitClient(), "eglWaitGL and eglWaitClient without a context");
    tc_check(eglWaitNative(EGL_CORE_NATIVE_ENGINE), "eglWaitNative");
    tc_check(!eglSwapInterval(d, 1), "eglSwapInterval without a context");
    tc_check_egl_error(EGL_BAD_CONTEXT);
    tc_check(eglDestroyContext(d, context) && eglDestroyContext(d, surfaceless) && eglDestroyContext(d, not_sharing),
             "eglDestroyContext");
    tc_check(eglDestroySurface(d, second), "eglDestroySurface");
    tc_check(eglTerminate(d), "eglTerminate");
    tc_check(eglReleaseThread(), "eglReleaseThread");
    tc_check_egl_error(EGL_SUCCESS);
    return tc_end();
}
