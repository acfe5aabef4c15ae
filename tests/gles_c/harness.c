#include "harness.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char* out_dir = NULL;
static FILE* values_file = NULL;

void tc_begin(int argc, char** argv) {
    if (argc < 2) {
        fprintf(stderr, "usage: %s OUTPUT_FOLDER\n", argv[0]);
        exit(2);
    }
    out_dir = argv[1];
    char path[4096];
    snprintf(path, sizeof path, "%s/values.txt", out_dir);
    values_file = fopen(path, "w");
    if (!values_file) {
        fprintf(stderr, "cannot write %s (does the folder exist?)\n", path);
        exit(2);
    }
}

const char* tc_output_dir(void) { return out_dir; }

int tc_end(void) {
    if (values_file) fclose(values_file);
    values_file = NULL;
    return 0;
}

void tc_check_at(int condition, const char* text, const char* file, int line, const char* format, ...) {
    if (condition) return;
    fprintf(stderr, "%s:%d: check failed: %s: ", file, line, text);
    va_list args;
    va_start(args, format);
    vfprintf(stderr, format, args);
    va_end(args);
    fputc('\n', stderr);
    exit(1);
}

void tc_check_egl_error_at(EGLint expected, const char* text, const char* file, int line) {
    const EGLint got = eglGetError();
    tc_check_at(got == expected, text, file, line, "eglGetError() returned 0x%04x, expected 0x%04x", (unsigned)got,
                (unsigned)expected);
}

void tc_check_gl_error_at(GLenum expected, const char* text, const char* file, int line) {
    const GLenum got = glGetError();
    tc_check_at(got == expected, text, file, line, "glGetError() returned 0x%04x, expected 0x%04x", got, expected);
}

static void write_value(const char* prefix, const char* name, const char* format, va_list args) {
    tc_check(values_file != NULL, "tc_begin was not called");
    fprintf(values_file, "%s%s:", prefix, name);
    if (format[0]) fputc(' ', values_file);
    vfprintf(values_file, format, args);
    fputc('\n', values_file);
    fflush(values_file);
}

void tc_value(const char* name, const char* format, ...) {
    va_list args;
    va_start(args, format);
    write_value("", name, format, args);
    va_end(args);
}

void tc_impl_value(const char* name, const char* format, ...) {
    va_list args;
    va_start(args, format);
    write_value("impl ", name, format, args);
    va_end(args);
}

void tc_value_floats(const char* name, const GLfloat* values, int n) {
    char line[4096] = "";
    size_t used = 0;
    for (int i = 0; i < n && used + 32 < sizeof line; ++i) {
        used += (size_t)snprintf(line + used, sizeof line - used, "%s%.7g", i ? " " : "", (double)values[i]);
    }
    tc_value(name, "%s", line);
}

void tc_value_ints(const char* name, const GLint* values, int n) {
    char line[4096] = "";
    size_t used = 0;
    for (int i = 0; i < n && used + 16 < sizeof line; ++i) {
        used += (size_t)snprintf(line + used, sizeof line - used, "%s%d", i ? " " : "", values[i]);
    }
    tc_value(name, "%s", line);
}

void tc_frame(const char* name, int width, int height) {
    unsigned char* pixels = malloc((size_t)width * (size_t)height * 4);
    tc_check(pixels != NULL, "out of memory");
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    tc_check_gl_error(GL_NO_ERROR);
    char path[4096];
    snprintf(path, sizeof path, "%s/%s.pam", out_dir, name);
    FILE* f = fopen(path, "wb");
    tc_check(f != NULL, "cannot write %s", path);
    fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n", width, height);
    for (int row = height - 1; row >= 0; --row) fwrite(pixels + (size_t)row * (size_t)width * 4, 4, (size_t)width, f);
    fclose(f);
    free(pixels);
}

EGLDisplay tc_display(void) {
    EGLDisplay display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    tc_check(display != EGL_NO_DISPLAY, "no default display");
    EGLint major = 0, minor = 0;
    tc_check(eglInitialize(display, &major, &minor), "eglInitialize: 0x%04x", (unsigned)eglGetError());
    tc_check(major == 1 && minor >= 4, "EGL %d.%d", major, minor);
    return display;
}

EGLConfig tc_rgba8_config(EGLDisplay display, EGLint min_depth) { return tc_rgba8_stencil_config(display, min_depth, 0); }

EGLConfig tc_rgba8_stencil_config(EGLDisplay display, EGLint min_depth, EGLint min_stencil) {
    const EGLint attributes[] = {EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
                                 EGL_DEPTH_SIZE, min_depth, EGL_STENCIL_SIZE, min_stencil,
                                 EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_ES_BIT, EGL_NONE};
    EGLConfig configs[256];
    EGLint count = 0;
    tc_check(eglChooseConfig(display, attributes, configs, 256, &count), "eglChooseConfig");
    for (EGLint i = 0; i < count; ++i) {
        EGLint r, g, b, a;
        eglGetConfigAttrib(display, configs[i], EGL_RED_SIZE, &r);
        eglGetConfigAttrib(display, configs[i], EGL_GREEN_SIZE, &g);
        eglGetConfigAttrib(display, configs[i], EGL_BLUE_SIZE, &b);
        eglGetConfigAttrib(display, configs[i], EGL_ALPHA_SIZE, &a);
        if (r == 8 && g == 8 && b == 8 && a == 8) return configs[i];
    }
    tc_check(0, "no RGBA8888 config with a depth buffer of %d bits and a stencil buffer of %d", min_depth, min_stencil);
    return NULL;
}

void tc_pbuffer_context(int width, int height) {
    EGLDisplay display = tc_display();
    tc_pbuffer_context_on(display, tc_rgba8_config(display, 16), width, height);
}

void tc_pbuffer_context_on(EGLDisplay display, EGLConfig config, int width, int height) {
    const EGLint size[] = {EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE};
    EGLSurface surface = eglCreatePbufferSurface(display, config, size);
    tc_check(surface != EGL_NO_SURFACE, "eglCreatePbufferSurface: 0x%04x", (unsigned)eglGetError());
    tc_check(eglBindAPI(EGL_OPENGL_ES_API), "eglBindAPI");
    const EGLint version[] = {EGL_CONTEXT_CLIENT_VERSION, 1, EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, version);
    tc_check(context != EGL_NO_CONTEXT, "eglCreateContext: 0x%04x", (unsigned)eglGetError());
    tc_check(eglMakeCurrent(display, surface, surface, context), "eglMakeCurrent: 0x%04x", (unsigned)eglGetError());
}
