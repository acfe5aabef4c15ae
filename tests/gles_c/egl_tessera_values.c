/* tessera's own answers where EGL leaves the choice to the implementation
 * (README.md, "Drop-in OpenGL ES 1.1 and EGL 1.4"), and what it does not
 * offer: run on tessera only, not compared with Mesa. */
#include "harness.h"

#include <stdlib.h>
#include <string.h>

static EGLint attrib(EGLDisplay d, EGLConfig c, EGLint a) {
    EGLint v = -1;
    tc_check(eglGetConfigAttrib(d, c, a, &v), "attribute 0x%04x", (unsigned)a);
    return v;
}

int main(int argc, char** argv) {
    tc_begin(argc, argv);
    unsetenv("DISPLAY");  /* no window system */
    EGLDisplay d = tc_display();
    tc_check(strcmp(eglQueryString(d, EGL_VENDOR), "tessera") == 0, "vendor");

    /* The eight configs: RGBA8888 and RGB565, with and without 24-bit depth,
     * with and without an 8-bit stencil buffer. */
    EGLConfig all[16];
    EGLint n = 0;
    tc_check(eglGetConfigs(d, all, 16, &n) && n == 8, "%d configs", n);
    int seen565 = 0, seen8888 = 0;
    for (EGLint i = 0; i < n; ++i) {
        const EGLint r = attrib(d, all[i], EGL_RED_SIZE), g = attrib(d, all[i], EGL_GREEN_SIZE),
                     b = attrib(d, all[i], EGL_BLUE_SIZE), a = attrib(d, all[i], EGL_ALPHA_SIZE);
        const EGLint depth = attrib(d, all[i], EGL_DEPTH_SIZE);
        tc_check(depth == 0 || depth == 24, "depth %d", depth);
        const EGLint stencil = attrib(d, all[i], EGL_STENCIL_SIZE);
        tc_check(stencil == 0 || stencil == 8, "stencil %d", stencil);
        tc_check(attrib(d, all[i], EGL_SURFACE_TYPE) ==
                     (EGL_WINDOW_BIT | EGL_PBUFFER_BIT | EGL_SWAP_BEHAVIOR_PRESERVED_BIT), "surface types");
        tc_check(attrib(d, all[i], EGL_RENDERABLE_TYPE) == EGL_OPENGL_ES_BIT, "GL ES 1 only");
        tc_check(attrib(d, all[i], EGL_SAMPLES) == 0 && attrib(d, all[i], EGL_SAMPLE_BUFFERS) == 0, "no multisampling");
        tc_check(attrib(d, all[i], EGL_MAX_PBUFFER_WIDTH) == 16384, "max pbuffer width");
        tc_check(attrib(d, all[i], EGL_NATIVE_VISUAL_ID) == 0, "no X display: no visual");
        if (r == 5 && g == 6 && b == 5 && a == 0) {
            ++seen565;
            tc_check(attrib(d, all[i], EGL_BUFFER_SIZE) == 16, "RGB565 buffer size");
        } else if (r == 8 && g == 8 && b == 8 && a == 8) {
            ++seen8888;
            tc_check(attrib(d, all[i], EGL_BUFFER_SIZE) == 32, "RGBA8888 buffer size");
        } else {
            tc_check(0, "unexpected config %d%d%d%d", r, g, b, a);
        }
    }
    tc_check(seen565 == 4 && seen8888 == 4, "four of each");

    /* Sorting: RGB565 asked, RGBA8888 first (more of the asked color bits);
     * among equal colors the smaller depth first, then the smaller stencil. */
    const EGLint rgb565[] = {EGL_RED_SIZE, 5, EGL_GREEN_SIZE, 6, EGL_BLUE_SIZE, 5, EGL_NONE};
    EGLConfig sorted[8];
    tc_check(eglChooseConfig(d, rgb565, sorted, 8, &n) && n == 8, "eight match");
    static const EGLint expected[8][3] = {{8, 0, 0}, {8, 0, 8}, {8, 24, 0}, {8, 24, 8},
                                          {5, 0, 0}, {5, 0, 8}, {5, 24, 0}, {5, 24, 8}};
    for (int i = 0; i < 8; ++i)
        tc_check(attrib(d, sorted[i], EGL_RED_SIZE) == expected[i][0] &&
                     attrib(d, sorted[i], EGL_DEPTH_SIZE) == expected[i][1] &&
                     attrib(d, sorted[i], EGL_STENCIL_SIZE) == expected[i][2],
                 "config %d in the sort order", i);
    /* Nothing asked about color: the smallest buffer first. */
    const EGLint depth_only[] = {EGL_DEPTH_SIZE, 1, EGL_NONE};
    tc_check(eglChooseConfig(d, depth_only, sorted, 8, &n) && n == 4, "four with depth");
    tc_check(attrib(d, sorted[0], EGL_BUFFER_SIZE) == 16 && attrib(d, sorted[0], EGL_STENCIL_SIZE) == 0,
             "RGB565 without stencil first when no color size is asked");

    /* Not offered: other APIs, GL ES 2, pixmaps, texture binding, windows
     * without an X server. */
    tc_check(!eglBindAPI(EGL_OPENGL_API) && eglGetError() == EGL_BAD_PARAMETER, "no desktop OpenGL");
    tc_check(!eglBindAPI(EGL_OPENVG_API) && eglGetError() == EGL_BAD_PARAMETER, "no OpenVG");
    const EGLint es2[] = {EGL_CONTEXT_CLIENT_VERSION, 2, EGL_NONE};
    tc_check(eglCreateContext(d, all[0], EGL_NO_CONTEXT, es2) == EGL_NO_CONTEXT, "no GL ES 2");
    tc_check_egl_error(EGL_BAD_CONFIG);
    tc_check(eglCreatePixmapSurface(d, all[0], 0, NULL) == EGL_NO_SURFACE, "no pixmaps");
    tc_check_egl_error(EGL_BAD_MATCH);
    tc_check(eglCreateWindowSurface(d, all[0], 1, NULL) == EGL_NO_SURFACE, "no X server");
    tc_check_egl_error(EGL_BAD_NATIVE_WINDOW);
    const EGLint texture[] = {EGL_WIDTH, 4, EGL_HEIGHT, 4, EGL_TEXTURE_FORMAT, EGL_TEXTURE_RGBA,
                              EGL_TEXTURE_TARGET, EGL_TEXTURE_2D, EGL_NONE};
    tc_check(eglCreatePbufferSurface(d, all[0], texture) == EGL_NO_SURFACE, "no texture binding");
    tc_check_egl_error(EGL_BAD_MATCH);
    const EGLint huge[] = {EGL_WIDTH, 20000, EGL_HEIGHT, 4, EGL_NONE};
    tc_check(eglCreatePbufferSurface(d, all[0], huge) == EGL_NO_SURFACE, "over 16384");
    tc_check_egl_error(EGL_BAD_ALLOC);
    const EGLint largest[] = {EGL_WIDTH, 20000, EGL_HEIGHT, 4, EGL_LARGEST_PBUFFER, EGL_TRUE, EGL_NONE};
    EGLSurface clamped = eglCreatePbufferSurface(d, all[0], largest);
    EGLint w = 0;
    tc_check(clamped != EGL_NO_SURFACE && eglQuerySurface(d, clamped, EGL_WIDTH, &w) && w == 16384,
             "EGL_LARGEST_PBUFFER clamps to 16384 (%d)", w);
    tc_check(eglDestroySurface(d, clamped), "destroy");

    /* Swap interval: stored, clamped to [0, 1]. */
    tc_pbuffer_context(4, 4);
    tc_check(eglSwapInterval(d, 7), "eglSwapInterval");
    tc_check(eglGetProcAddress("glNoSuchFunction") == NULL, "unknown gl name");
    tc_check(eglGetProcAddress("eglNoSuchFunction") == NULL, "unknown egl name");
    tc_check(eglGetProcAddress("glDrawArrays") != NULL, "core GL function");
    tc_check(eglTerminate(d), "eglTerminate");
    return tc_end();
}
