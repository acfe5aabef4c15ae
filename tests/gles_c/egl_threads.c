/* One context current per thread: a context current on another thread
 * cannot be made current here (EGL_BAD_ACCESS); each thread draws with its
 * own context into its own pbuffer; a thread's error is its own. */
#include "harness.h"

#include <pthread.h>

static EGLDisplay display;
static EGLConfig config;
static EGLContext shared_context;
static EGLSurface surfaces[2];
static pthread_barrier_t held, checked;

static void* hold_context(void* unused) {
    (void)unused;
    tc_check(eglMakeCurrent(display, surfaces[1], surfaces[1], shared_context), "worker: eglMakeCurrent");
    glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    /* A worker's error does not show on the main thread. */
    tc_check(!eglSwapBuffers(display, surfaces[0]), "worker: not its surface");
    pthread_barrier_wait(&held);
    pthread_barrier_wait(&checked);
    tc_check_egl_error(EGL_BAD_SURFACE);
    tc_check(eglReleaseThread(), "worker: eglReleaseThread");
    return NULL;
}

static void* draw_with_own_context(void* color) {
    const GLfloat* c = color;
    EGLContext own = eglCreateContext(display, config, EGL_NO_CONTEXT, NULL);
    const EGLint size[] = {EGL_WIDTH, 8, EGL_HEIGHT, 8, EGL_NONE};
    EGLSurface surface = eglCreatePbufferSurface(display, config, size);
    tc_check(eglMakeCurrent(display, surface, surface, own), "thread: eglMakeCurrent");
    for (int i = 0; i < 50; ++i) {
        glClearColor(c[0], c[1], c[2], 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        GLubyte pixel[4];
        glReadPixels(3, 3, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
        tc_check(pixel[0] == (GLubyte)(c[0] * 255) && pixel[2] == (GLubyte)(c[2] * 255), "thread: its own color");
    }
    tc_check(eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT), "thread: release");
    eglDestroySurface(display, surface);
    eglDestroyContext(display, own);
    return NULL;
}

int main(int argc, char** argv) {
    tc_begin(argc, argv);
    display = tc_display();
    config = tc_rgba8_config(display, 0);
    const EGLint size[] = {EGL_WIDTH, 8, EGL_HEIGHT, 8, EGL_NONE};
    surfaces[0] = eglCreatePbufferSurface(display, config, size);
    surfaces[1] = eglCreatePbufferSurface(display, config, size);
    shared_context = eglCreateContext(display, config, EGL_NO_CONTEXT, NULL);
    tc_check(shared_context != EGL_NO_CONTEXT, "eglCreateContext");

    pthread_barrier_init(&held, NULL, 2);
    pthread_barrier_init(&checked, NULL, 2);
    pthread_t worker;
    pthread_create(&worker, NULL, hold_context, NULL);
    pthread_barrier_wait(&held);
    tc_check(!eglMakeCurrent(display, surfaces[0], surfaces[0], shared_context), "current on another thread");
    tc_check_egl_error(EGL_BAD_ACCESS);
    tc_check(eglGetCurrentContext() == EGL_NO_CONTEXT, "the main thread has none");
    pthread_barrier_wait(&checked);
    pthread_join(worker, NULL);

    /* Released by the worker: now it can be current here, on its surface. */
    tc_check(eglMakeCurrent(display, surfaces[1], surfaces[1], shared_context), "after the worker released it");
    tc_frame("worker_cleared_blue", 8, 8);

    static const GLfloat red[] = {1, 0, 0}, green[] = {0, 1, 0};
    pthread_t a, b;
    pthread_create(&a, NULL, draw_with_own_context, (void*)red);
    pthread_create(&b, NULL, draw_with_own_context, (void*)green);
    pthread_join(a, NULL);
    pthread_join(b, NULL);
    tc_value("threads", "done");
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglTerminate(display);
    return tc_end();
}
