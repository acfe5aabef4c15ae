/* LD_PRELOAD shim that records the frames an unmodified windowed EGL
 * program shows, the same way on any EGL implementation: after each
 * eglSwapBuffers it reads the window back from the X server (XGetImage), so
 * what is compared is what the window shows.
 *
 *   CAPTURE_DIR     folder for frame_<n>.pam (n from 1)
 *   CAPTURE_FRAMES  exit(0) after that many swaps (default 1)
 *
 * It also makes the program deterministic: gettimeofday() advances by
 * 1/60 s per swap from a fixed start (animations follow frames, not the
 * clock), and eglCreateWindowSurface of a mapped window waits for its
 * first Expose to be queued (eglut redraws on it before its idle frames). */
#define _GNU_SOURCE
#include <EGL/egl.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/time.h>

static Display* x_display;
static Window window;
static int swaps;

static void* next_symbol(const char* name) {
    void* f = dlsym(RTLD_NEXT, name);
    if (!f) {
        fprintf(stderr, "capture_shim: no %s after the shim\n", name);
        exit(3);
    }
    return f;
}

int gettimeofday(struct timeval* tv, void* tz) {
    (void)tz;
    const long long us = 1000000000LL + (long long)swaps * 16667LL;
    tv->tv_sec = (time_t)(us / 1000000);
    tv->tv_usec = (suseconds_t)(us % 1000000);
    return 0;
}

EGLDisplay eglGetDisplay(EGLNativeDisplayType native) {
    EGLDisplay (*real)(EGLNativeDisplayType) = (EGLDisplay (*)(EGLNativeDisplayType))next_symbol("eglGetDisplay");
    x_display = (Display*)native;
    return real(native);
}

static Bool is_expose(Display* d, XEvent* e, XPointer w) {
    (void)d;
    return e->type == Expose && e->xexpose.window == *(Window*)w;
}

EGLSurface eglCreateWindowSurface(EGLDisplay dpy, EGLConfig config, EGLNativeWindowType win, const EGLint* attribs) {
    EGLSurface (*real)(EGLDisplay, EGLConfig, EGLNativeWindowType, const EGLint*) =
        (EGLSurface (*)(EGLDisplay, EGLConfig, EGLNativeWindowType, const EGLint*))next_symbol("eglCreateWindowSurface");
    window = (Window)win;
    XWindowAttributes a;
    if (x_display && XGetWindowAttributes(x_display, window, &a) && a.map_state == IsViewable) {
        XEvent e;  /* mapped already: its Expose is on the way */
        XPeekIfEvent(x_display, &e, is_expose, (XPointer)&window);
    }
    return real(dpy, config, win, attribs);
}

static void write_window(const char* dir, int n) {
    XWindowAttributes a;
    XSync(x_display, False);
    XGetWindowAttributes(x_display, window, &a);
    XImage* image = XGetImage(x_display, window, 0, 0, (unsigned)a.width, (unsigned)a.height, AllPlanes, ZPixmap);
    if (!image) {
        fprintf(stderr, "capture_shim: XGetImage failed\n");
        exit(3);
    }
    char path[4096];
    snprintf(path, sizeof path, "%s/frame_%d.pam", dir, n);
    FILE* f = fopen(path, "wb");
    if (!f) {
        fprintf(stderr, "capture_shim: cannot write %s\n", path);
        exit(3);
    }
    fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n", a.width, a.height);
    for (int y = 0; y < a.height; ++y) {
        for (int x = 0; x < a.width; ++x) {
            const unsigned long p = XGetPixel(image, x, y);
            const unsigned char rgba[4] = {(unsigned char)((p & image->red_mask) >> 16),
                                           (unsigned char)((p & image->green_mask) >> 8),
                                           (unsigned char)(p & image->blue_mask), 255};
            fwrite(rgba, 1, 4, f);
        }
    }
    fclose(f);
    XDestroyImage(image);
}

EGLBoolean eglSwapBuffers(EGLDisplay dpy, EGLSurface surface) {
    EGLBoolean (*real)(EGLDisplay, EGLSurface) = (EGLBoolean (*)(EGLDisplay, EGLSurface))next_symbol("eglSwapBuffers");
    const EGLBoolean ok = real(dpy, surface);
    ++swaps;
    const char* dir = getenv("CAPTURE_DIR");
    if (dir && x_display && window) write_window(dir, swaps);
    const char* frames = getenv("CAPTURE_FRAMES");
    if (swaps >= (frames ? atoi(frames) : 1)) {
        fflush(stdout);
        exit(ok ? 0 : 4);
    }
    return ok;
}
