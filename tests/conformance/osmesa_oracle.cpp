#include "osmesa_oracle.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>

namespace tessera::conformance {

namespace {

using tessera::scene::Object;
using tessera::scene::PrimitiveKind;
using tessera::scene::Scene;

// Every GL entry point the oracle calls, taken from OSMesaGetProcAddress
// rather than linked by name: libtessera exports GL ES entry points of its
// own (the gles1 facade), and a by-name call could bind to those, making the
// oracle render with tessera. With this table the oracle always talks to
// Mesa, whatever the link order.
#define TESSERA_ORACLE_GL_FUNCTIONS(X) \
    X(AlphaFunc) X(BindFramebuffer) X(BindRenderbuffer) X(BlendFunc) X(CheckFramebufferStatus) \
    X(Clear) X(ClearColor) X(ClearDepth) X(ClipPlane) X(Color4fv) X(ColorMask) X(ColorMaterial) \
    X(ColorPointer) X(CullFace) X(DeleteFramebuffers) X(DeleteRenderbuffers) X(DepthFunc) \
    X(DepthMask) X(DepthRange) X(Disable) X(DisableClientState) X(DrawArrays) X(DrawElements) \
    X(Enable) X(EnableClientState) X(Finish) X(Fogf) X(Fogfv) X(Fogi) X(FramebufferRenderbuffer) \
    X(FrontFace) X(GenFramebuffers) X(GenRenderbuffers) X(GetError) X(GetString) X(LightModelfv) \
    X(LightModeli) X(Lightf) X(Lightfv) X(LineWidth) X(LoadMatrixf) X(Materialf) X(Materialfv) \
    X(MatrixMode) X(Normal3f) X(NormalPointer) X(PixelStorei) X(PointSize) X(ReadPixels) \
    X(RenderbufferStorage) X(Scissor) X(ShadeModel) X(VertexPointer) X(Viewport)

struct GlApi {
#define TESSERA_ORACLE_GL_MEMBER(name) decltype(&::gl##name) name = nullptr;
    TESSERA_ORACLE_GL_FUNCTIONS(TESSERA_ORACLE_GL_MEMBER)
#undef TESSERA_ORACLE_GL_MEMBER
    void load() {
#define TESSERA_ORACLE_GL_LOAD(name)                                                            \
    name = reinterpret_cast<decltype(name)>(OSMesaGetProcAddress("gl" #name));                  \
    if (!name) throw OracleError("OSMesa oracle: OSMesaGetProcAddress(\"gl" #name "\") failed");
        TESSERA_ORACLE_GL_FUNCTIONS(TESSERA_ORACLE_GL_LOAD)
#undef TESSERA_ORACLE_GL_LOAD
    }
};
GlApi gl;  // loaded by render_with_osmesa, before any call

void check_gl(const char* what) {
    const GLenum e = gl.GetError();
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

void set_material(GLenum face, const Material& m) {
    gl.Materialfv(face, GL_AMBIENT, glm::value_ptr(m.ambient));
    gl.Materialfv(face, GL_DIFFUSE, glm::value_ptr(m.diffuse));
    gl.Materialfv(face, GL_SPECULAR, glm::value_ptr(m.specular));
    gl.Materialfv(face, GL_EMISSION, glm::value_ptr(m.emission));
    // OpenGL rejects shininess > 128 (and caps the exponent there anyway).
    gl.Materialf(face, GL_SHININESS, std::min(m.shininess, 128.0f));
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
    }
    check_gl("setting up object state");
}

// The keys of issue 6 that fixed-function GL replays directly.
void setup_object_extras(const Object& obj) {
    if (obj.texture) throw OracleError("OSMesa oracle: textured objects are not supported");
    gl.PointSize(obj.point_size);
    gl.LineWidth(obj.line_width);
    if (obj.alpha_test) {
        gl.Enable(GL_ALPHA_TEST);
        gl.AlphaFunc(gl_compare(obj.alpha_test->func), obj.alpha_test->ref);
    } else {
        gl.Disable(GL_ALPHA_TEST);
    }
    if (obj.fog) {
        const auto& f = *obj.fog;
        gl.Enable(GL_FOG);
        gl.Fogi(GL_FOG_MODE, f.mode == scene::FogMode::Linear ? GL_LINEAR
                            : f.mode == scene::FogMode::Exp  ? GL_EXP
                                                             : GL_EXP2);
        gl.Fogfv(GL_FOG_COLOR, glm::value_ptr(f.color));
        gl.Fogf(GL_FOG_DENSITY, f.density);
        gl.Fogf(GL_FOG_START, f.start);
        gl.Fogf(GL_FOG_END, f.end);
    } else {
        gl.Disable(GL_FOG);
    }
    if (obj.scissor) {
        gl.Enable(GL_SCISSOR_TEST);
        gl.Scissor(obj.scissor->x, obj.scissor->y, obj.scissor->z, obj.scissor->w);
    } else {
        gl.Disable(GL_SCISSOR_TEST);
    }
    check_gl("setting up points, lines, alpha test, fog, scissor");
}

// Mesa quirk: its fixed-function vertex program lights with the eye
// position V*M*v as it is, without dividing by w (OpenGL 1.5, 2.14.1, and
// pipeline.md section 2 use P/w). Only positional lights see the
// difference (the direction of -P, for local_viewer, does not change). For
// such objects the oracle hands GL the positions divided by w: the same
// points, clipping, window coordinates and depth (for w > 0), but a
// different clip w, i.e. different perspective-correct interpolation, so
// this is exact only for flat shading. Smooth shading of such an object
// cannot be replayed and is refused.
std::vector<glm::vec4> positions_for_gl(const Object& obj, const Scene& scene) {
    const auto& pos = obj.mesh.positions;
    const bool any_w = std::any_of(pos.begin(), pos.end(), [](const glm::vec4& p) { return p.w != 1.0f; });
    const bool positional = std::any_of(scene.world_lights.begin(), scene.world_lights.end(),
                                        [](const Light& l) { return l.position.w != 0.0f; });
    if (!any_w || !obj.state.lighting || !positional) return {};
    if (obj.state.shade_model != ShadeModel::Flat)
        throw OracleError("OSMesa oracle: a smooth-shaded lit object with w != 1 positions under a positional "
                          "light cannot be replayed (Mesa lights with the undivided eye position)");
    std::vector<glm::vec4> out(pos.size());
    for (std::size_t i = 0; i < pos.size(); ++i) {
        if (!(pos[i].w > 0.0f))
            throw OracleError("OSMesa oracle: w <= 0 positions on a lit object under a positional light");
        out[i] = glm::vec4(glm::vec3(pos[i]) / pos[i].w, 1.0f);
    }
    return out;
}

void draw_mesh(const tessera::scene::MeshData& m, const std::vector<glm::vec4>& divided) {
    if (m.positions.empty()) return;
    gl.EnableClientState(GL_VERTEX_ARRAY);
    gl.VertexPointer(4, GL_FLOAT, 0, divided.empty() ? m.positions.data() : divided.data());
    if (!m.normals.empty()) {
        gl.EnableClientState(GL_NORMAL_ARRAY);
        gl.NormalPointer(GL_FLOAT, 0, m.normals.data());
    } else {
        gl.DisableClientState(GL_NORMAL_ARRAY);
    }
    if (!m.colors.empty()) {
        gl.EnableClientState(GL_COLOR_ARRAY);
        gl.ColorPointer(4, GL_FLOAT, 0, m.colors.data());
    } else {
        gl.DisableClientState(GL_COLOR_ARRAY);
    }
    const GLenum mode = gl_primitive(m.primitive);
    if (m.indices.empty())
        gl.DrawArrays(mode, 0, static_cast<GLsizei>(m.positions.size()));
    else
        gl.DrawElements(mode, static_cast<GLsizei>(m.indices.size()), GL_UNSIGNED_INT, m.indices.data());
    gl.DisableClientState(GL_VERTEX_ARRAY);
    gl.DisableClientState(GL_NORMAL_ARRAY);
    gl.DisableClientState(GL_COLOR_ARRAY);
    check_gl("drawing a mesh");
}

template <typename T>
std::vector<T> flip_rows(const std::vector<T>& in, int h) {
    const std::size_t row = in.size() / static_cast<std::size_t>(h);
    std::vector<T> out(in.size());
    for (int y = 0; y < h; ++y)
        std::copy_n(in.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(y) * row), row,
                    out.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(h - 1 - y) * row));
    return out;
}

struct ContextDeleter {
    void operator()(osmesa_context* c) const { OSMesaDestroyContext(c); }
};

// A framebuffer object with tessera's formats: RGBA8 color, float depth.
struct Fbo {
    GLuint fbo = 0, color = 0, depth = 0;
    Fbo(int w, int h) {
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
        const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
        if (status != GL_FRAMEBUFFER_COMPLETE)
            throw OracleError("OSMesa oracle: RGBA8 + DEPTH_COMPONENT32F framebuffer incomplete");
        check_gl("creating the framebuffer object");
    }
    ~Fbo() {
        gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
        gl.DeleteRenderbuffers(1, &color);
        gl.DeleteRenderbuffers(1, &depth);
        gl.DeleteFramebuffers(1, &fbo);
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
    gl.load();

    const char* renderer = reinterpret_cast<const char*>(gl.GetString(GL_RENDERER));
    const char* version = reinterpret_cast<const char*>(gl.GetString(GL_VERSION));
    const std::string renderer_s = renderer ? renderer : "(null)";
    if (info) *info = {renderer_s, version ? version : "(null)", {}};
    if (renderer_s.find(options.driver) == std::string::npos)
        throw OracleError("OSMesa oracle: GL_RENDERER is \"" + renderer_s + "\", not " + options.driver +
                          " (Mesa reads GALLIUM_DRIVER once per process)");

    std::vector<std::uint8_t> pixels;
    {
        Fbo fbo(w, h);
        gl.Viewport(0, 0, w, h);
        gl.DepthRange(0.0, 1.0);
        gl.Disable(GL_DITHER);
        gl.Disable(GL_SCISSOR_TEST);
        gl.DepthMask(GL_TRUE);
        gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        const glm::vec4 cc = glm::clamp(scene.clear_color, 0.0f, 1.0f);
        gl.ClearColor(cc.r, cc.g, cc.b, cc.a);
        gl.ClearDepth(scene.clear_depth);
        gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        check_gl("clearing");

        setup_lights(scene);
        for (const Object& obj : scene.objects) {
            setup_object_state(obj);
            setup_object_extras(obj);
            draw_mesh(obj.mesh, positions_for_gl(obj, scene));
        }
        gl.Finish();

        std::vector<std::uint8_t> bottom_up(winsys.size());
        gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
        gl.ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
        check_gl("reading pixels");
        // GL rows are bottom row first; the result is top row first.
        pixels = flip_rows(bottom_up, h);
        if (options.read_depth && info) {
            std::vector<float> depth(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
            gl.ReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
            check_gl("reading depth");
            info->depth = flip_rows(depth, h);
        }
    }
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    return pixels;
}

}  // namespace tessera::conformance
