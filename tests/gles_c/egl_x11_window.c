/* X11 window surfaces (run under Xvfb): a window made with the config's
 * visual, drawn and shown with eglSwapBuffers, read back from the X server;
 * then resized: the surface follows the window. */
#include "harness.h"

#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include <stdio.h>

static Display* x;
static Window window;

/* The window as the X server shows it, as name.pam. */
static void window_frame(const char* name, int width, int height) {
    XSync(x, False);
    XImage* image = XGetImage(x, window, 0, 0, (unsigned)width, (unsigned)height, AllPlanes, ZPixmap);
    tc_check(image != NULL, "XGetImage");
    char path[4096];
    snprintf(path, sizeof path, "%s/%s.pam", tc_output_dir(), name);
    FILE* f = fopen(path, "wb");
    tc_check(f != NULL, "cannot write %s", path);
    fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n", width, height);
    for (int row = 0; row < height; ++row) {
        for (int col = 0; col < width; ++col) {
            const unsigned long p = XGetPixel(image, col, row);
            const unsigned char rgba[4] = {(unsigned char)(p >> 16), (unsigned char)(p >> 8), (unsigned char)p, 255};
            fwrite(rgba, 1, 4, f);
        }
    }
    fclose(f);
    XDestroyImage(image);
}

static void draw(float r, float g, float b) {
    static const GLfloat triangle[] = {-0.8f, -0.8f, 0.8f, -0.6f, 0.0f, 0.8f};
    glClearColor(r, g, b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, triangle);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

int main(int argc, char** argv) {
    tc_begin(argc, argv);
    x = XOpenDisplay(NULL);
    tc_check(x != NULL, "no X server (run under xvfb-run)");
    EGLDisplay d = eglGetDisplay((EGLNativeDisplayType)x);
    tc_check(eglInitialize(d, NULL, NULL), "eglInitialize");

    const EGLint wanted[] = {EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_SURFACE_TYPE, EGL_WINDOW_BIT,
                             EGL_RENDERABLE_TYPE, EGL_OPENGL_ES_BIT, EGL_NONE};
    EGLConfig configs[64];
    EGLint n = 0;
    tc_check(eglChooseConfig(d, wanted, configs, 64, &n) && n > 0, "window configs");
    EGLConfig config = NULL;
    XVisualInfo* visual = NULL;
    for (EGLint i = 0; i < n && !visual; ++i) {
        EGLint id = 0, red = 0;
        eglGetConfigAttrib(d, configs[i], EGL_NATIVE_VISUAL_ID, &id);
        eglGetConfigAttrib(d, configs[i], EGL_RED_SIZE, &red);
        XVisualInfo template;
        template.visualid = (VisualID)id;
        int count = 0;
        XVisualInfo* v = XGetVisualInfo(x, VisualIDMask, &template, &count);
        if (v && v->depth == 24 && red == 8) {
            visual = v;
            config = configs[i];
        } else if (v) {
            XFree(v);
        }
    }
    tc_check(visual != NULL, "a config with a 24-bit visual");

    XSetWindowAttributes attributes = {0};
    attributes.colormap = XCreateColormap(x, RootWindow(x, DefaultScreen(x)), visual->visual, AllocNone);
    window = XCreateWindow(x, RootWindow(x, DefaultScreen(x)), 0, 0, 64, 48, 0, visual->depth, InputOutput,
                           visual->visual, CWColormap, &attributes);
    XMapWindow(x, window);
    XSync(x, False);

    EGLSurface surface = eglCreateWindowSurface(d, config, (EGLNativeWindowType)window, NULL);
    tc_check(surface != EGL_NO_SURFACE, "eglCreateWindowSurface: 0x%04x", (unsigned)eglGetError());
    EGLint w = 0, h = 0;
    tc_check(eglQuerySurface(d, surface, EGL_WIDTH, &w) && eglQuerySurface(d, surface, EGL_HEIGHT, &h), "size");
    tc_check(w == 64 && h == 48, "window surface %d x %d", w, h);
    EGLint render_buffer = 0;
    tc_check(eglQuerySurface(d, surface, EGL_RENDER_BUFFER, &render_buffer) && render_buffer == EGL_BACK_BUFFER,
             "a window surface is double-buffered");

    EGLContext context = eglCreateContext(d, config, EGL_NO_CONTEXT, NULL);
    tc_check(eglMakeCurrent(d, surface, surface, context), "eglMakeCurrent");
    draw(1.0f, 0.0f, 0.0f);
    tc_check(eglSwapBuffers(d, surface), "eglSwapBuffers");
    window_frame("window_first_frame", 64, 48);

    /* Resized: after the next swaps the surface has the window's size (the
     * viewport stays the application's to set, as in GL). */
    XResizeWindow(x, window, 80, 40);
    XSync(x, False);
    glViewport(0, 0, 80, 40);
    draw(0.0f, 0.5f, 0.0f);
    tc_check(eglSwapBuffers(d, surface), "swap after resizing");
    glViewport(0, 0, 80, 40);
    draw(0.0f, 0.0f, 0.5f);
    tc_check(eglSwapBuffers(d, surface), "second swap after resizing");
    tc_check(eglQuerySurface(d, surface, EGL_WIDTH, &w) && eglQuerySurface(d, surface, EGL_HEIGHT, &h), "size");
    tc_value("surface size after resizing and two swaps", "%d %d", w, h);
    window_frame("window_resized", 80, 40);

    eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    tc_check(eglDestroySurface(d, surface) && eglDestroyContext(d, context), "destroy");
    eglTerminate(d);
    XDestroyWindow(x, window);
    XFree(visual);
    XCloseDisplay(x);
    return tc_end();
}
