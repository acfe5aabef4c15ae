// Fixed-function GL ES 1.1 code running on tessera: only the context
// creation is tessera's. Draws a lit, flat-shaded cube and checks glGetError.
// Usage: tessera-example-gles1 OUT.ppm
#include <tessera/gles1.h>

#include <cstdio>
#include <vector>

int main(int argc, char** argv) {
    const int w = 320, h = 240;
    tessera::Device device;
    tessera::Framebuffer fb(w, h);
    tessera::gles1::Context* ctx = tessera::gles1::create_context(device, fb);
    tessera::gles1::make_current(ctx);

    // A cube: per face its normal axis n (sign s) and tangents u x v = n.
    std::vector<GLfloat> pos, nrm;
    std::vector<GLushort> idx;
    const int faces[6][4] = {{0, 1, 1, 2}, {0, -1, 2, 1}, {1, 1, 2, 0}, {1, -1, 0, 2}, {2, 1, 0, 1}, {2, -1, 1, 0}};
    const float cu[4] = {-1, 1, 1, -1}, cv[4] = {-1, -1, 1, 1};
    for (const auto& f : faces) {
        const GLushort base = GLushort(pos.size() / 3);
        for (int c = 0; c < 4; ++c) {
            GLfloat p[3] = {0, 0, 0}, q[3] = {0, 0, 0};
            p[f[0]] = q[f[0]] = float(f[1]);
            p[f[2]] = cu[c];
            p[f[3]] = cv[c];
            pos.insert(pos.end(), p, p + 3);
            nrm.insert(nrm.end(), q, q + 3);
        }
        idx.insert(idx.end(), {base, GLushort(base + 1), GLushort(base + 2), base, GLushort(base + 2), GLushort(base + 3)});
    }

    glViewport(0, 0, w, h);
    glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glFrustumf(-0.4f, 0.4f, -0.3f, 0.3f, 1.0f, 20.0f);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0, 0, -6);
    const GLfloat light_pos[4] = {1, 2, 3, 0}, mat[4] = {0.9f, 0.5f, 0.2f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glShadeModel(GL_FLAT);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, mat);
    glRotatef(30, 1, 0, 0);
    glRotatef(40, 0, 1, 0);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, pos.data());
    glNormalPointer(GL_FLOAT, 0, nrm.data());
    glDrawElements(GL_TRIANGLES, GLsizei(idx.size()), GL_UNSIGNED_SHORT, idx.data());
    glFinish();
    const GLenum err = glGetError();
    tessera::gles1::destroy_context(ctx);
    if (err != GL_NO_ERROR) return std::fprintf(stderr, "GL error 0x%x\n", err), 1;

    const std::vector<std::uint8_t> rgba = fb.read_rgba8_top_down();
    FILE* out = std::fopen(argc > 1 ? argv[1] : "gles1.ppm", "wb");
    if (!out) return std::perror("open"), 1;
    std::fprintf(out, "P6\n%d %d\n255\n", w, h);
    for (std::size_t i = 0; i < rgba.size(); i += 4) std::fwrite(&rgba[i], 1, 3, out);
    return std::fclose(out) == 0 ? 0 : 1;
}
