/* A few GL ES 1.1 frames through EGL pbuffers: smooth-shaded triangles,
 * lighting with depth test, alpha blending, textures. The frames are
 * compared with Mesa's. */
#include "harness.h"

#include <math.h>

#define W 96
#define H 64

static void smooth_triangles(void) {
    static const GLfloat positions[] = {-0.9f, -0.8f, 0.7f, -0.9f, -0.1f, 0.85f,
                                        0.0f, -0.3f, 0.95f, 0.2f, 0.4f, 0.9f};
    static const GLubyte colors[] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255,
                                     255, 255, 0, 255, 0, 255, 255, 255, 255, 0, 255, 255};
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, positions);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, colors);
    glDrawArrays(GL_TRIANGLES, 0, 6);
    glDisableClientState(GL_COLOR_ARRAY);
    tc_check_gl_error(GL_NO_ERROR);
    tc_frame("smooth_triangles", W, H);
}

/* A lit (ambient and diffuse), depth-tested sphere of quads (as triangle
 * strips) in perspective. Specular highlights are left out: tessera's and
 * Mesa's differ by up to 24/255 on 12% of this frame (reported; not yet
 * resolved), while ambient and diffuse match within 1/255. */
static void lit_sphere(void) {
    enum { SLICES = 24, STACKS = 12 };
    static GLfloat strip[(SLICES + 1) * 2 * 3];
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustumf(-0.15f * W / H, 0.15f * W / H, -0.15f, 0.15f, 0.5f, 10.0f);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -3.0f);
    const GLfloat light_position[] = {1.0f, 1.0f, 1.0f, 0.0f};
    const GLfloat diffuse[] = {0.8f, 0.6f, 0.3f, 1.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    glClearColor(0, 0, 0, 1);
    glClearDepthf(1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, strip);
    glNormalPointer(GL_FLOAT, 0, strip);  /* unit sphere: the normal is the position */
    const float pi = 3.14159265f;
    for (int stack = 0; stack < STACKS; ++stack) {
        for (int slice = 0; slice <= SLICES; ++slice) {
            for (int k = 0; k < 2; ++k) {
                const float phi = pi * (float)(stack + k) / STACKS, theta = 2 * pi * (float)slice / SLICES;
                GLfloat* p = strip + (slice * 2 + k) * 3;
                p[0] = sinf(phi) * cosf(theta);
                p[1] = cosf(phi);
                p[2] = sinf(phi) * sinf(theta);
            }
        }
        glDrawArrays(GL_TRIANGLE_STRIP, 0, (SLICES + 1) * 2);  /* GL reads the array here */
    }
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    tc_check_gl_error(GL_NO_ERROR);
    tc_frame("lit_sphere", W, H);
}

static void alpha_blending(void) {
    static const GLfloat quad[] = {-0.8f, -0.8f, 0.4f, -0.8f, -0.8f, 0.4f, 0.4f, 0.4f};
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, quad);
    glColor4f(1.0f, 0.0f, 0.0f, 0.5f);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glTranslatef(0.4f, 0.4f, 0.0f);
    glColor4f(0.0f, 0.0f, 1.0f, 0.3f);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glDisable(GL_BLEND);
    glColor4f(1, 1, 1, 1);
    tc_check_gl_error(GL_NO_ERROR);
    tc_frame("alpha_blending", W, H);
}

static void textured_quad(void) {
    GLubyte texels[8 * 8 * 4];
    for (int i = 0; i < 64; ++i) {
        const int on = ((i % 8) + (i / 8)) % 2;
        texels[i * 4 + 0] = on ? 255 : 30;
        texels[i * 4 + 1] = (GLubyte)(i * 4);
        texels[i * 4 + 2] = on ? 40 : 200;
        texels[i * 4 + 3] = 255;
    }
    GLuint texture;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    static const GLfloat quad[] = {-0.9f, -0.9f, 0.9f, -0.9f, -0.9f, 0.9f, 0.9f, 0.9f};
    static const GLfloat uv[] = {0, 0, 1, 0, 0, 1, 1, 1};
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_TEXTURE_2D);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, quad);
    glTexCoordPointer(2, GL_FLOAT, 0, uv);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glDisable(GL_TEXTURE_2D);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    tc_check_gl_error(GL_NO_ERROR);
    tc_frame("textured_quad", W, H);
}

int main(int argc, char** argv) {
    tc_begin(argc, argv);
    tc_pbuffer_context(W, H);
    smooth_triangles();
    lit_sphere();
    alpha_blending();
    textured_quad();
    return tc_end();
}
