/* A C program on the installed libEGL.so.1 and libGLESv1_CM.so.1 (component
 * egl): a pbuffer, a clear, glReadPixels; writes the frame as a PPM and
 * exits non-zero unless every pixel is the clear color. */
#include <EGL/egl.h>
#include <GLES/gl.h>

#include <stdio.h>

#define SIZE 32

int main(int argc, char** argv) {
    if (argc != 2) return 2;
    EGLDisplay display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    const EGLint attributes[] = {EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8,
                                 EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE};
    const EGLint size[] = {EGL_WIDTH, SIZE, EGL_HEIGHT, SIZE, EGL_NONE};
    EGLConfig config;
    EGLint count = 0;
    if (!eglInitialize(display, NULL, NULL) || !eglChooseConfig(display, attributes, &config, 1, &count) || count < 1)
        return 3;
    EGLSurface surface = eglCreatePbufferSurface(display, config, size);
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, NULL);
    if (!eglMakeCurrent(display, surface, surface, context)) return 4;
    glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    static GLubyte rgba[SIZE * SIZE * 4];
    glReadPixels(0, 0, SIZE, SIZE, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    if (glGetError() != GL_NO_ERROR) return 5;
    FILE* out = fopen(argv[1], "wb");
    if (!out) return 6;
    fprintf(out, "P6\n%d %d\n255\n", SIZE, SIZE);
    int wrong = 0;
    for (int i = 0; i < SIZE * SIZE; ++i) {
        fwrite(rgba + 4 * i, 1, 3, out);
        wrong += rgba[4 * i] != 0 || rgba[4 * i + 1] != 255 || rgba[4 * i + 2] != 0;
    }
    fclose(out);
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglTerminate(display);
    return wrong == 0 ? 0 : 7;
}
