#include "osmesa_oracle.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

namespace tessera::conformance {

namespace {

using tessera::scene::Object;
using tessera::scene::PrimitiveKind;
using tessera::scene::Scene;

void check_gl(const char* what) {
    const GLenum e = glGetError();
    if (e == GL_NO_ERROR) return;
    char code[16];
    std::snprintf(code, sizeof code, "0x%04x", e);
    throw OracleError(std::string("OSMesa oracle: GL error ") + code + " after " + what);
}

GLenum gl_compare(CompareFunc f) {
    switch (f) {
    case CompareFunc::Never: return GL_NEVER;
    case CompareFunc::Less: return GL_LESS;
    case CompareFunc::Equal: return GL_EQUAL;
    case CompareFunc::LEqual: return GL_LEQUAL;
    case CompareFunc::Greater: return GL_GREATER;
    case CompareFunc::NotEqual: return GL_NOTEQUAL;
    case CompareFunc::GEqual: return GL_GEQUAL;
    case CompareFunc::Always: return GL_ALWAYS;
    }
    return GL_ALWAYS;
}

GLenum gl_primitive(PrimitiveKind p) {
    switch (p) {
    case PrimitiveKind::Triangles: return GL_TRIANGLES;
    case PrimitiveKind::TriangleStrip: return GL_TRIANGLE_STRIP;
    case PrimitiveKind::TriangleFan: return GL_TRIANGLE_FAN;
    case PrimitiveKind::Points: return GL_POINTS;
    case PrimitiveKind::Lines: return GL_LINES;
    case PrimitiveKind::LineStrip: return GL_LINE_STRIP;
    case PrimitiveKind::LineLoop: return GL_LINE_LOOP;
    }
    return GL_TRIANGLES;
}

void set_enabled(GLenum cap, bool on) { on ? glEnable(cap) : glDisable(cap); }

// Light positions and spot directions go in with the view matrix on the
// modelview stack: GL transforms them to eye space (OpenGL 1.5, 2.14.1).
void setup_lights(const Scene& scene) {
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(glm::value_ptr(scene.view));
    const LightModel& lm = scene.light_model;
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, glm::value_ptr(lm.ambient));
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, lm.local_viewer ? GL_TRUE : GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, lm.two_sided ? GL_TRUE : GL_FALSE);
    for (int i = 0; i < kMaxLights; ++i) {
        const GLenum id = GL_LIGHT0 + static_cast<GLenum>(i);
        if (i >= static_cast<int>(scene.world_lights.size())) {
            glDisable(id);
            continue;
        }
        const Light& l = scene.world_lights[static_cast<std::size_t>(i)];
        glLightfv(id, GL_POSITION, glm::value_ptr(l.position));
        glLightfv(id, GL_AMBIENT, glm::value_ptr(l.ambient));
        glLightfv(id, GL_DIFFUSE, glm::value_ptr(l.diffuse));
        glLightfv(id, GL_SPECULAR, glm::value_ptr(l.specular));
        glLightfv(id, GL_SPOT_DIRECTION, glm::value_ptr(l.spot_direction));
        glLightf(id, GL_SPOT_EXPONENT, l.spot_exponent);
        glLightf(id, GL_SPOT_CUTOFF, l.spot_cutoff);
        glLightf(id, GL_CONSTANT_ATTENUATION, l.attenuation.x);
        glLightf(id, GL_LINEAR_ATTENUATION, l.attenuation.y);
        glLightf(id, GL_QUADRATIC_ATTENUATION, l.attenuation.z);
        glEnable(id);
    }
    check_gl("setting up lights");
}

void set_material(GLenum face, const Material& m) {
    glMaterialfv(face, GL_AMBIENT, glm::value_ptr(m.ambient));
    glMaterialfv(face, GL_DIFFUSE, glm::value_ptr(m.diffuse));
    glMaterialfv(face, GL_SPECULAR, glm::value_ptr(m.specular));
    glMaterialfv(face, GL_EMISSION, glm::value_ptr(m.emission));
    // OpenGL rejects shininess > 128 (and caps the exponent there anyway).
    glMaterialf(face, GL_SHININESS, std::min(m.shininess, 128.0f));
}

void setup_object_state(const Object& obj) {
    const DrawState& s = obj.state;
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(glm::value_ptr(s.projection));
    glMatrixMode(GL_MODELVIEW);
    const glm::mat4 modelview = s.view * s.model;
    glLoadMatrixf(glm::value_ptr(modelview));

    // Clip planes are given in object coordinates: GL transforms them by the
    // inverse of the modelview current at glClipPlane time.
    for (int i = 0; i < kMaxClipPlanes; ++i) {
        const GLenum id = GL_CLIP_PLANE0 + static_cast<GLenum>(i);
        if (i < s.clip_plane_count) {
            const glm::vec4& p = s.clip_planes[static_cast<std::size_t>(i)];
            const GLdouble eq[4] = {p.x, p.y, p.z, p.w};
            glClipPlane(id, eq);
            glEnable(id);
        } else {
            glDisable(id);
        }
    }

    set_enabled(GL_LIGHTING, s.lighting);
    // Color material off while the materials are set (it would override them).
    glDisable(GL_COLOR_MATERIAL);
    set_material(GL_FRONT, s.front_material);
    set_material(GL_BACK, s.light_model.two_sided ? s.back_material : s.front_material);
    if (s.color_material) {
        glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
        glEnable(GL_COLOR_MATERIAL);
    }
    glColor4fv(glm::value_ptr(s.color));
    glNormal3f(0.0f, 0.0f, 1.0f);

    glShadeModel(s.shade_model == ShadeModel::Flat ? GL_FLAT : GL_SMOOTH);
    set_enabled(GL_NORMALIZE, s.normalize == NormalizeMode::Normalize);
    set_enabled(GL_RESCALE_NORMAL, s.normalize == NormalizeMode::Rescale);

    if (s.cull_face == CullFace::None) {
        glDisable(GL_CULL_FACE);
    } else {
        glEnable(GL_CULL_FACE);
        glCullFace(s.cull_face == CullFace::Back    ? GL_BACK
                   : s.cull_face == CullFace::Front ? GL_FRONT
                                                    : GL_FRONT_AND_BACK);
    }
    glFrontFace(s.front_face == FrontFace::CW ? GL_CW : GL_CCW);

    set_enabled(GL_DEPTH_TEST, s.depth_test);
    glDepthFunc(gl_compare(s.depth_func));
    glDepthMask(s.depth_write ? GL_TRUE : GL_FALSE);

    switch (s.blend) {
    case BlendMode::None: glDisable(GL_BLEND); break;
    case BlendMode::Alpha:
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        break;
    case BlendMode::Add:
        glEnable(GL_BLEND);
        glBlendFunc(GL_ONE, GL_ONE);
        break;
    }
    check_gl("setting up object state");
}

// The keys of issue 6 that fixed-function GL replays directly.
void setup_object_extras(const Object& obj) {
    if (obj.texture) throw OracleError("OSMesa oracle: textured objects are not supported");
    glPointSize(obj.point_size);
    glLineWidth(obj.line_width);
    if (obj.alpha_test) {
        glEnable(GL_ALPHA_TEST);
        glAlphaFunc(gl_compare(obj.alpha_test->func), obj.alpha_test->ref);
    } else {
        glDisable(GL_ALPHA_TEST);
    }
    if (obj.fog) {
        const auto& f = *obj.fog;
        glEnable(GL_FOG);
        glFogi(GL_FOG_MODE, f.mode == scene::FogMode::Linear ? GL_LINEAR
                            : f.mode == scene::FogMode::Exp  ? GL_EXP
                                                             : GL_EXP2);
        glFogfv(GL_FOG_COLOR, glm::value_ptr(f.color));
        glFogf(GL_FOG_DENSITY, f.density);
        glFogf(GL_FOG_START, f.start);
        glFogf(GL_FOG_END, f.end);
    } else {
        glDisable(GL_FOG);
    }
    if (obj.scissor) {
        glEnable(GL_SCISSOR_TEST);
        glScissor(obj.scissor->x, obj.scissor->y, obj.scissor->z, obj.scissor->w);
    } else {
        glDisable(GL_SCISSOR_TEST);
    }
    check_gl("setting up points, lines, alpha test, fog, scissor");
}

void draw_mesh(const tessera::scene::MeshData& m) {
    if (m.positions.empty()) return;
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(4, GL_FLOAT, 0, m.positions.data());
    if (!m.normals.empty()) {
        glEnableClientState(GL_NORMAL_ARRAY);
        glNormalPointer(GL_FLOAT, 0, m.normals.data());
    } else {
        glDisableClientState(GL_NORMAL_ARRAY);
    }
    if (!m.colors.empty()) {
        glEnableClientState(GL_COLOR_ARRAY);
        glColorPointer(4, GL_FLOAT, 0, m.colors.data());
    } else {
        glDisableClientState(GL_COLOR_ARRAY);
    }
    const GLenum mode = gl_primitive(m.primitive);
    if (m.indices.empty())
        glDrawArrays(mode, 0, static_cast<GLsizei>(m.positions.size()));
    else
        glDrawElements(mode, static_cast<GLsizei>(m.indices.size()), GL_UNSIGNED_INT, m.indices.data());
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    check_gl("drawing a mesh");
}

struct ContextDeleter {
    void operator()(osmesa_context* c) const { OSMesaDestroyContext(c); }
};

// A framebuffer object with tessera's formats: RGBA8 color, float depth.
struct Fbo {
    GLuint fbo = 0, color = 0, depth = 0;
    Fbo(int w, int h) {
        glGenFramebuffers(1, &fbo);
        glGenRenderbuffers(1, &color);
        glGenRenderbuffers(1, &depth);
        glBindRenderbuffer(GL_RENDERBUFFER, color);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
        glBindRenderbuffer(GL_RENDERBUFFER, depth);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, w, h);
        glBindFramebuffer(GL_FRAMEBUFFER, fbo);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
        const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
        if (status != GL_FRAMEBUFFER_COMPLETE)
            throw OracleError("OSMesa oracle: RGBA8 + DEPTH_COMPONENT32F framebuffer incomplete");
        check_gl("creating the framebuffer object");
    }
    ~Fbo() {
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glDeleteRenderbuffers(1, &color);
        glDeleteRenderbuffers(1, &depth);
        glDeleteFramebuffers(1, &fbo);
    }
    Fbo(const Fbo&) = delete;
    Fbo& operator=(const Fbo&) = delete;
};

}  // namespace

std::vector<std::uint8_t> render_with_osmesa(const Scene& scene, const OsmesaOptions& options,
                                             OsmesaInfo* info) {
    const int w = scene.width, h = scene.height;
    if (w < 1 || h < 1 || w > 16384 || h > 16384) throw OracleError("OSMesa oracle: bad image size");

    // Read by Mesa once, when the first context creates the gallium screen.
    setenv("GALLIUM_DRIVER", options.driver.c_str(), 1);
    if (options.threads >= 0) setenv("LP_NUM_THREADS", std::to_string(options.threads).c_str(), 1);

    const int attribs[] = {OSMESA_FORMAT,       OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 0,
                           OSMESA_ACCUM_BITS,   0,           OSMESA_PROFILE,    OSMESA_COMPAT_PROFILE,
                           0};
    std::unique_ptr<osmesa_context, ContextDeleter> ctx(OSMesaCreateContextAttribs(attribs, nullptr));
    if (!ctx) throw OracleError("OSMesa oracle: OSMesaCreateContextAttribs failed");
    // The window-system buffer only makes the context current; drawing goes
    // to the framebuffer object.
    std::vector<std::uint8_t> winsys(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
    if (!OSMesaMakeCurrent(ctx.get(), winsys.data(), GL_UNSIGNED_BYTE, w, h))
        throw OracleError("OSMesa oracle: OSMesaMakeCurrent failed");

    const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    const std::string renderer_s = renderer ? renderer : "(null)";
    if (info) *info = {renderer_s, version ? version : "(null)"};
    if (renderer_s.find(options.driver) == std::string::npos)
        throw OracleError("OSMesa oracle: GL_RENDERER is \"" + renderer_s + "\", not " + options.driver +
                          " (Mesa reads GALLIUM_DRIVER once per process)");

    std::vector<std::uint8_t> pixels;
    {
        Fbo fbo(w, h);
        glViewport(0, 0, w, h);
        glDepthRange(0.0, 1.0);
        glDisable(GL_DITHER);
        glDisable(GL_SCISSOR_TEST);
        glDepthMask(GL_TRUE);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        const glm::vec4 cc = glm::clamp(scene.clear_color, 0.0f, 1.0f);
        glClearColor(cc.r, cc.g, cc.b, cc.a);
        glClearDepth(scene.clear_depth);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        check_gl("clearing");

        setup_lights(scene);
        for (const Object& obj : scene.objects) {
            setup_object_state(obj);
            setup_object_extras(obj);
            draw_mesh(obj.mesh);
        }
        glFinish();

        std::vector<std::uint8_t> bottom_up(winsys.size());
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
        check_gl("reading pixels");
        // GL rows are bottom row first; the result is top row first.
        const std::size_t row = static_cast<std::size_t>(w) * 4;
        pixels.resize(bottom_up.size());
        for (int y = 0; y < h; ++y)
            std::memcpy(pixels.data() + static_cast<std::size_t>(h - 1 - y) * row,
                        bottom_up.data() + static_cast<std::size_t>(y) * row, row);
    }
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    return pixels;
}

}  // namespace tessera::conformance
