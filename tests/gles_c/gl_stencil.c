/* The stencil buffer of an EGL config with EGL_STENCIL_SIZE 8, against Mesa:
 * glClearStencil and the stencil write mask in glClear, every stencil
 * function against a reference and value mask, the fail / depth-fail /
 * depth-pass operations (incr and decr clamp, invert), and glStencilMask.
 * The stencil values are made visible as colors, one full-window pass per
 * value, so the frame shows the whole stencil buffer. */
#include "harness.h"

#define W 64
#define H 48

static void quad(GLfloat x0, GLfloat y0, GLfloat x1, GLfloat y1, GLfloat z) {
    const GLfloat v[] = {x0, y0, z, x1, y0, z, x0, y1, z, x1, y1, z};
    glVertexPointer(3, GL_FLOAT, 0, v);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
}

/* Paints every pixel whose stencil value is `value` with a color of its own,
 * leaving the stencil buffer as it is. */
static void show_stencil_values(void) {
    glDisable(GL_DEPTH_TEST);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    static const GLubyte values[] = {0, 1, 2, 3, 4, 5, 6, 7, 0x7F, 0xF0, 0xFE, 0xFF, 0x0F};
    for (unsigned i = 0; i < sizeof values; ++i) {
        glStencilFunc(GL_EQUAL, values[i], 0xFF);
        glColor4f((float)(i % 3) / 2.0f, (float)(i % 5) / 4.0f, (float)i / 12.0f, 1.0f);
        quad(-1, -1, 1, 1, 0);
    }
}

int main(int argc, char** argv) {
    tc_begin(argc, argv);
    EGLDisplay display = tc_display();
    tc_pbuffer_context_on(display, tc_rgba8_stencil_config(display, 16, 8), W, H);
    GLint bits = 0;
    glGetIntegerv(GL_STENCIL_BITS, &bits);
    tc_value("stencil bits", "%d", bits);

    glViewport(0, 0, W, H);
    glEnableClientState(GL_VERTEX_ARRAY);
    glClearColor(0, 0, 0, 1);
    glClearStencil(0x0F);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);

    /* Replace where a triangle covers; its depth fills the left half. */
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glStencilFunc(GL_ALWAYS, 3, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColor4f(0.2f, 0.2f, 0.2f, 1);
    quad(-1, -1, 0, 1, -0.5f);
    /* Depth fails on the left (zfail: incr), passes on the right (zpass: decr). */
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_INCR, GL_DECR);
    quad(-0.75f, -0.75f, 0.75f, 0.0f, 0.0f);
    /* Stencil fails where (stencil & 0x0C) != 0x04 (fail: invert); passes elsewhere: zero. */
    glStencilFunc(GL_EQUAL, 0x04, 0x0C);
    glStencilOp(GL_INVERT, GL_KEEP, GL_ZERO);
    glDepthFunc(GL_ALWAYS);
    quad(-0.5f, 0.1f, 0.9f, 0.9f, 0.0f);
    /* Clamping: decr at 0 stays 0, incr at 0xFF stays 0xFF; the write mask keeps the high bits. */
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_DECR);
    quad(-1, -1, -0.6f, -0.6f, 0.0f);
    quad(-1, -1, -0.6f, -0.6f, 0.0f);
    glStencilFunc(GL_ALWAYS, 0xFE, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    quad(0.6f, -1, 1, -0.6f, 0.0f);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    quad(0.6f, -1, 1, -0.6f, 0.0f);
    quad(0.6f, -1, 1, -0.6f, 0.0f);
    glStencilMask(0xF0);
    glStencilFunc(GL_ALWAYS, 0x7F, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    quad(0.3f, 0.3f, 0.6f, 0.6f, 0.0f);
    glStencilMask(0xFF);
    /* A masked stencil clear inside a scissor box: only the low bits become 0x05 & 0x0F. */
    glEnable(GL_SCISSOR_TEST);
    glScissor(4, 30, 12, 10);
    glStencilMask(0x0F);
    glClearStencil(0x05);
    glClear(GL_STENCIL_BUFFER_BIT);
    glStencilMask(0xFF);
    glDisable(GL_SCISSOR_TEST);

    tc_check_gl_error(GL_NO_ERROR);
    show_stencil_values();
    tc_check_gl_error(GL_NO_ERROR);
    tc_frame("stencil_ops_values", W, H);
    return tc_end();
}
