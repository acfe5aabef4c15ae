#include "gl_replay.h"

#include <glm/gtc/type_ptr.hpp>

#include <cstdio>
#include <string>
#include <utility>

namespace tessera::glreplay {

using scene::Object;
using scene::PrimitiveKind;
using scene::Scene;

GlApi gl;

void GlApi::load() {
#define TESSERA_GL_REPLAY_LOAD(name)                                                     \
    name = reinterpret_cast<decltype(name)>(OSMesaGetProcAddress("gl" #name));           \
    if (!name) throw GlReplayError("OSMesaGetProcAddress(\"gl" #name "\") failed");
    TESSERA_GL_REPLAY_FUNCTIONS(TESSERA_GL_REPLAY_LOAD)
#undef TESSERA_GL_REPLAY_LOAD
}

namespace {
void set_material(GLenum face, const Material& m) {
    gl.Materialfv(face, GL_AMBIENT, glm::value_ptr(m.ambient));
    gl.Materialfv(face, GL_DIFFUSE, glm::value_ptr(m.diffuse));
    gl.Materialfv(face, GL_SPECULAR, glm::value_ptr(m.specular));
    gl.Materialfv(face, GL_EMISSION, glm::value_ptr(m.emission));
    // OpenGL rejects shininess > 128 (and caps the exponent there anyway).
    gl.Materialf(face, GL_SHININESS, std::min(m.shininess, 128.0f));
}

}  // namespace

void check_gl(const char* what) {
    const GLenum e = gl.GetError();
    if (e == GL_NO_ERROR) return;
    char code[16];
    std::snprintf(code, sizeof code, "0x%04x", e);
    throw GlReplayError(std::string("OSMesa: GL error ") + code + " after " + what);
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

void set_enabled(GLenum cap, bool on) { on ? gl.Enable(cap) : gl.Disable(cap); }

// Light positions and spot directions go in with the view matrix on the
// modelview stack: GL transforms them to eye space (OpenGL 1.5, 2.14.1).
void setup_lights(const Scene& scene) {
    gl.MatrixMode(GL_MODELVIEW);
    gl.LoadMatrixf(glm::value_ptr(scene.view));
    const LightModel& lm = scene.light_model;
    gl.LightModelfv(GL_LIGHT_MODEL_AMBIENT, glm::value_ptr(lm.ambient));
    gl.LightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, lm.local_viewer ? GL_TRUE : GL_FALSE);
    gl.LightModeli(GL_LIGHT_MODEL_TWO_SIDE, lm.two_sided ? GL_TRUE : GL_FALSE);
    for (int i = 0; i < kMaxLights; ++i) {
        const GLenum id = GL_LIGHT0 + static_cast<GLenum>(i);
        if (i >= static_cast<int>(scene.world_lights.size())) {
            gl.Disable(id);
            continue;
        }
        const Light& l = scene.world_lights[static_cast<std::size_t>(i)];
        gl.Lightfv(id, GL_POSITION, glm::value_ptr(l.position));
        gl.Lightfv(id, GL_AMBIENT, glm::value_ptr(l.ambient));
        gl.Lightfv(id, GL_DIFFUSE, glm::value_ptr(l.diffuse));
        gl.Lightfv(id, GL_SPECULAR, glm::value_ptr(l.specular));
        gl.Lightfv(id, GL_SPOT_DIRECTION, glm::value_ptr(l.spot_direction));
        gl.Lightf(id, GL_SPOT_EXPONENT, l.spot_exponent);
        gl.Lightf(id, GL_SPOT_CUTOFF, l.spot_cutoff);
        gl.Lightf(id, GL_CONSTANT_ATTENUATION, l.attenuation.x);
        gl.Lightf(id, GL_LINEAR_ATTENUATION, l.attenuation.y);
        gl.Lightf(id, GL_QUADRATIC_ATTENUATION, l.attenuation.z);
        gl.Enable(id);
    }
    check_gl("setting up lights");
}

void setup_object_state(const Object& obj) {
    const DrawState& s = obj.state;
    gl.MatrixMode(GL_PROJECTION);
    gl.LoadMatrixf(glm::value_ptr(s.projection));
    gl.MatrixMode(GL_MODELVIEW);
    const glm::mat4 modelview = s.view * s.model;
    gl.LoadMatrixf(glm::value_ptr(modelview));

    // Clip planes are given in object coordinates: GL transforms them by the
    // inverse of the modelview current at glClipPlane time.
    for (int i = 0; i < kMaxClipPlanes; ++i) {
        const GLenum id = GL_CLIP_PLANE0 + static_cast<GLenum>(i);
        if (i < s.clip_plane_count) {
            const glm::vec4& p = s.clip_planes[static_cast<std::size_t>(i)];
            const GLdouble eq[4] = {p.x, p.y, p.z, p.w};
            gl.ClipPlane(id, eq);
            gl.Enable(id);
        } else {
            gl.Disable(id);
        }
    }

    set_enabled(GL_LIGHTING, s.lighting);
    // Color material off while the materials are set (it would override them).
    gl.Disable(GL_COLOR_MATERIAL);
    set_material(GL_FRONT, s.front_material);
    set_material(GL_BACK, s.light_model.two_sided ? s.back_material : s.front_material);
    if (s.color_material) {
        gl.ColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
        gl.Enable(GL_COLOR_MATERIAL);
    }
    gl.Color4fv(glm::value_ptr(s.color));
    gl.Normal3f(0.0f, 0.0f, 1.0f);

    gl.ShadeModel(s.shade_model == ShadeModel::Flat ? GL_FLAT : GL_SMOOTH);
    set_enabled(GL_NORMALIZE, s.normalize == NormalizeMode::Normalize);
    set_enabled(GL_RESCALE_NORMAL, s.normalize == NormalizeMode::Rescale);

    if (s.cull_face == CullFace::None) {
        gl.Disable(GL_CULL_FACE);
    } else {
        gl.Enable(GL_CULL_FACE);
        gl.CullFace(s.cull_face == CullFace::Back    ? GL_BACK
                   : s.cull_face == CullFace::Front ? GL_FRONT
                                                    : GL_FRONT_AND_BACK);
    }
    gl.FrontFace(s.front_face == FrontFace::CW ? GL_CW : GL_CCW);

    set_enabled(GL_DEPTH_TEST, s.depth_test);
    gl.DepthFunc(gl_compare(s.depth_func));
    gl.DepthMask(s.depth_write ? GL_TRUE : GL_FALSE);

    switch (s.blend) {
    case BlendMode::None: gl.Disable(GL_BLEND); break;
    case BlendMode::Alpha:
        gl.Enable(GL_BLEND);
        gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        break;
    case BlendMode::Add:
        gl.Enable(GL_BLEND);
        gl.BlendFunc(GL_ONE, GL_ONE);
        break;
    case BlendMode::Factors: {
        // GL's factor enums in BlendFactor's order.
        static constexpr GLenum kFactors[] = {GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_DST_COLOR,
                                              GL_ONE_MINUS_DST_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA,
                                              GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA, GL_SRC_ALPHA_SATURATE};
        gl.Enable(GL_BLEND);
        gl.BlendFunc(kFactors[int(s.blend_src)], kFactors[int(s.blend_dst)]);
        break;
    }
    }
    check_gl("setting up object state");
}

MesaContext::MesaContext(int width, int height, std::string who)
    : width_(width), height_(height), who_(std::move(who)) {
    const int attribs[] = {OSMESA_FORMAT,     OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 0,
                           OSMESA_ACCUM_BITS, 0,           OSMESA_PROFILE,    OSMESA_COMPAT_PROFILE,
                           0};
    ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx_) throw GlReplayError(who_ + ": OSMesaCreateContextAttribs failed");
    winsys_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
    try {
        make_current();
        gl.load();
    } catch (...) {
        OSMesaDestroyContext(ctx_);
        throw;
    }
    const char* renderer = reinterpret_cast<const char*>(gl.GetString(GL_RENDERER));
    const char* version = reinterpret_cast<const char*>(gl.GetString(GL_VERSION));
    renderer_ = renderer ? renderer : "(null)";
    version_ = version ? version : "(null)";
}

MesaContext::~MesaContext() {
    if (OSMesaGetCurrentContext() == ctx_) OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx_);
}

void MesaContext::make_current() {
    if (OSMesaGetCurrentContext() == ctx_) return;
    if (!OSMesaMakeCurrent(ctx_, winsys_.data(), GL_UNSIGNED_BYTE, width_, height_))
        throw GlReplayError(who_ + ": OSMesaMakeCurrent failed");
}

void MesaContext::require_driver(const std::string& driver) const {
    if (renderer_.find(driver) == std::string::npos)
        throw GlReplayError(who_ + ": GL_RENDERER is \"" + renderer_ + "\", not " + driver +
                            " (Mesa reads GALLIUM_DRIVER once per process)");
}

void clear_frame(const Scene& scene) {
    gl.Viewport(0, 0, scene.width, scene.height);
    gl.DepthRange(0.0, 1.0);
    gl.Disable(GL_DITHER);
    gl.Disable(GL_SCISSOR_TEST);
    gl.DepthMask(GL_TRUE);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    const glm::vec4 cc = glm::clamp(scene.clear_color, 0.0f, 1.0f);
    gl.ClearColor(cc.r, cc.g, cc.b, cc.a);
    gl.ClearDepth(scene.clear_depth);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

std::vector<std::uint8_t> read_rgba8_top_down(int width, int height) {
    std::vector<std::uint8_t> bottom_up(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
    check_gl("reading pixels");
    return flip_rows(bottom_up, height);
}

Fbo::Fbo(int w, int h) {
    gl.GenFramebuffers(1, &fbo);
    gl.GenRenderbuffers(1, &color);
    gl.GenRenderbuffers(1, &depth);
    gl.BindRenderbuffer(GL_RENDERBUFFER, color);
    gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    gl.BindRenderbuffer(GL_RENDERBUFFER, depth);
    gl.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, w, h);
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw GlReplayError("OSMesa: RGBA8 + DEPTH_COMPONENT32F framebuffer incomplete");
    check_gl("creating the framebuffer object");
}

Fbo::~Fbo() {
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl.DeleteRenderbuffers(1, &color);
    gl.DeleteRenderbuffers(1, &depth);
    gl.DeleteFramebuffers(1, &fbo);
}

}  // namespace tessera::glreplay
