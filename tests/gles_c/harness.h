/* The C test harness run against Mesa and against tessera (README.md).
 *
 * A test is one C program using only the Khronos headers. It is built twice,
 * against the system's libEGL/libGLESv1_CM (Mesa) and against tessera's, and
 * run three times: Mesa, tessera, and the Mesa-linked binary with
 * LD_LIBRARY_PATH on tessera's library folder (the drop-in case). Each run
 * writes what it observed into the folder given as argv[1]:
 *   - frames: tc_frame("name") reads the current surface back with
 *     glReadPixels into name.pam;
 *   - values: tc_value("name", ...) appends a line to values.txt; the runs
 *     must agree on every value (tc_impl_value: implementation-dependent,
 *     written with an "impl" prefix and not compared);
 *   - checks: tc_check(condition, ...) fails the run at once, for what the
 *     specification prescribes (an error code, a size).
 * tests/gles_c/compare.cpp compares the folders of two runs. */
#ifndef TESSERA_TESTS_GLES_C_HARNESS_H
#define TESSERA_TESTS_GLES_C_HARNESS_H

#include <EGL/egl.h>
#include <GLES/gl.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Checked once by tc_begin: the output folder. */
void tc_begin(int argc, char** argv);
/* The output folder (argv[1]). */
const char* tc_output_dir(void);
/* 0 on success: every tc_check passed. */
int tc_end(void);

/* Stops the program with a message when `condition` is false. */
#define tc_check(condition, ...) tc_check_at((condition), #condition, __FILE__, __LINE__, __VA_ARGS__)
void tc_check_at(int condition, const char* text, const char* file, int line, const char* format, ...)
    __attribute__((format(printf, 5, 6)));
/* Checks that eglGetError() returns `expected` (names both on failure). */
#define tc_check_egl_error(expected) tc_check_egl_error_at((expected), #expected, __FILE__, __LINE__)
void tc_check_egl_error_at(EGLint expected, const char* text, const char* file, int line);
#define tc_check_gl_error(expected) tc_check_gl_error_at((expected), #expected, __FILE__, __LINE__)
void tc_check_gl_error_at(GLenum expected, const char* text, const char* file, int line);

void tc_value(const char* name, const char* format, ...) __attribute__((format(printf, 2, 3)));
void tc_impl_value(const char* name, const char* format, ...) __attribute__((format(printf, 2, 3)));
/* n floats / ints, as one value line. */
void tc_value_floats(const char* name, const GLfloat* values, int n);
void tc_value_ints(const char* name, const GLint* values, int n);

/* Writes the current read surface (width x height from the origin) as
 * name.pam, RGBA, top row first. */
void tc_frame(const char* name, int width, int height);

/* The common setup: the default display, initialized, and the first config
 * with exactly 8 bits per channel, a depth buffer of at least 16 bits, the
 * pbuffer bit and the OpenGL ES bit (the same pixels on both
 * implementations: Mesa lists its 10-bit configs first). */
EGLDisplay tc_display(void);
EGLConfig tc_rgba8_config(EGLDisplay display, EGLint min_depth);
/* The same with a stencil buffer of at least min_stencil bits. */
EGLConfig tc_rgba8_stencil_config(EGLDisplay display, EGLint min_depth, EGLint min_stencil);
/* A width x height pbuffer with a GL ES 1 context current on it: of the
 * common config, or of `config`. */
void tc_pbuffer_context(int width, int height);
void tc_pbuffer_context_on(EGLDisplay display, EGLConfig config, int width, int height);

#ifdef __cplusplus
}
#endif

#endif
