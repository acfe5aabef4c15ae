#include "gl_player.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace tessera::bench {

namespace {

using scene::Object;
using scene::PrimitiveKind;
using scene::Scene;

// Every entry point through OSMesaGetProcAddress: a by-name call could bind
// to a gl* symbol of tessera's own GL ES facade.
#define TESSERA_BENCH_GL_FUNCTIONS(X) \
    X(BindBuffer) X(BindFramebuffer) X(BindRenderbuffer) X(BlendFunc) X(BufferData) \
    X(CheckFramebufferStatus) X(Clear) X(ClearColor) X(ClearDepth) X(ClipPlane) X(Color4fv) X(ColorMask) \
    X(ColorMaterial) X(ColorPointer) X(CullFace) X(DeleteBuffers) X(DeleteFramebuffers) \
    X(DeleteRenderbuffers) X(DepthFunc) X(DepthMask) X(DepthRange) X(Disable) X(DisableClientState) \
    X(DrawArrays) X(DrawElements) X(Enable) X(EnableClientState) X(Finish) X(FramebufferRenderbuffer) \
    X(FrontFace) X(GenBuffers) X(GenFramebuffers) X(GenRenderbuffers) X(GetError) X(GetString) \
    X(LightModelfv) X(LightModeli) X(Lightf) X(Lightfv) X(LoadMatrixf) X(Materialf) X(Materialfv) \
    X(MatrixMode) X(Normal3f) X(NormalPointer) X(PixelStorei) X(ReadPixels) X(RenderbufferStorage) \
    X(ShadeModel) X(VertexPointer) X(Viewport)

struct GlApi {
#define TESSERA_BENCH_GL_MEMBER(name) decltype(&::gl##name) name = nullptr;
    TESSERA_BENCH_GL_FUNCTIONS(TESSERA_BENCH_GL_MEMBER)
#undef TESSERA_BENCH_GL_MEMBER
    void load() {
#define TESSERA_BENCH_GL_LOAD(name)                                                    \
    name = reinterpret_cast<decltype(name)>(OSMesaGetProcAddress("gl" #name));         \
    if (!name) throw GlPlayerError("OSMesaGetProcAddress(\"gl" #name "\") failed");
        TESSERA_BENCH_GL_FUNCTIONS(TESSERA_BENCH_GL_LOAD)
#undef TESSERA_BENCH_GL_LOAD
    }
};
GlApi gl;

void check_gl(const char* what) {
    const GLenum e = gl.GetError();
    if (e == GL_NO_ERROR) return;
    char code[16];
    std::snprintf(code, sizeof code, "0x%04x", e);
    throw GlPlayerError(std::string("GL error ") + code + " after " + what);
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
    default: break;
    }
    throw GlPlayerError("GlPlayer: points and lines are not replayed");
}

void set_enabled(GLenum cap, bool on) { on ? gl.Enable(cap) : gl.Disable(cap); }

void set_material(GLenum face, const Material& m) {
    gl.Materialfv(face, GL_AMBIENT, glm::value_ptr(m.ambient));
    gl.Materialfv(face, GL_DIFFUSE, glm::value_ptr(m.diffuse));
    gl.Materialfv(face, GL_SPECULAR, glm::value_ptr(m.specular));
    gl.Materialfv(face, GL_EMISSION, glm::value_ptr(m.emission));
    gl.Materialf(face, GL_SHININESS, std::min(m.shininess, 128.0f));  // GL's limit
}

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
}

void setup_object_state(const Object& obj) {
    const DrawState& s = obj.state;
    gl.MatrixMode(GL_PROJECTION);
    gl.LoadMatrixf(glm::value_ptr(s.projection));
    gl.MatrixMode(GL_MODELVIEW);
    const glm::mat4 modelview = s.view * s.model;
    gl.LoadMatrixf(glm::value_ptr(modelview));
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
        gl.CullFace(s.cull_face == CullFace::Back ? GL_BACK : s.cull_face == CullFace::Front ? GL_FRONT : GL_FRONT_AND_BACK);
    }
    gl.FrontFace(s.front_face == FrontFace::CW ? GL_CW : GL_CCW);
    set_enabled(GL_DEPTH_TEST, s.depth_test);
    gl.DepthFunc(gl_compare(s.depth_func));
    gl.DepthMask(s.depth_write ? GL_TRUE : GL_FALSE);
    switch (s.blend) {
    case BlendMode::None: gl.Disable(GL_BLEND); break;
    case BlendMode::Alpha: gl.Enable(GL_BLEND); gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA); break;
    case BlendMode::Add: gl.Enable(GL_BLEND); gl.BlendFunc(GL_ONE, GL_ONE); break;
    }
}

// One object's buffers: positions (vec4), optional normals and colors, optional indices.
struct Buffers {
    GLuint position = 0, normal = 0, color = 0, index = 0;
    GLenum mode = GL_TRIANGLES;
    GLsizei count = 0;
};

template <typename T>
GLuint upload(GLenum target, const std::vector<T>& data) {
    if (data.empty()) return 0;
    GLuint b = 0;
    gl.GenBuffers(1, &b);
    gl.BindBuffer(target, b);
    gl.BufferData(target, static_cast<GLsizeiptr>(data.size() * sizeof(T)), data.data(), GL_STATIC_DRAW);
    return b;
}

}  // namespace

struct GlPlayer::Impl {
    const Scene& scene;
    int width, height;  // the scene's, kept for the destructor
    OSMesaContext ctx = nullptr;
    std::vector<std::uint8_t> winsys;
    GLuint fbo = 0, color_rb = 0, depth_rb = 0;
    std::vector<Buffers> buffers;
    std::string renderer;

    explicit Impl(const Scene& s) : scene(s), width(s.width), height(s.height) {}

    void make_current() {
        if (OSMesaGetCurrentContext() == ctx) return;
        if (!OSMesaMakeCurrent(ctx, winsys.data(), GL_UNSIGNED_BYTE, width, height))
            throw GlPlayerError("OSMesaMakeCurrent failed");
    }

    void make_framebuffer() {
        const int w = scene.width, h = scene.height;
        gl.GenFramebuffers(1, &fbo);
        gl.GenRenderbuffers(1, &color_rb);
        gl.GenRenderbuffers(1, &depth_rb);
        gl.BindRenderbuffer(GL_RENDERBUFFER, color_rb);
        gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
        gl.BindRenderbuffer(GL_RENDERBUFFER, depth_rb);
        gl.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, w, h);
        gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
        gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_rb);
        gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb);
        if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw GlPlayerError("RGBA8 + DEPTH_COMPONENT32F framebuffer incomplete");
        check_gl("creating the framebuffer object");
    }

    void upload_meshes() {
        for (const Object& obj : scene.objects) {
            if (obj.texture || obj.fog || obj.alpha_test || obj.scissor)
                throw GlPlayerError("GlPlayer: textures, fog, alpha test and scissor are not replayed");
            const scene::MeshData& m = obj.mesh;
            Buffers b;
            b.mode = gl_primitive(m.primitive);
            b.position = upload(GL_ARRAY_BUFFER, m.positions);
            b.normal = upload(GL_ARRAY_BUFFER, m.normals);
            b.color = upload(GL_ARRAY_BUFFER, m.colors);
            b.index = upload(GL_ELEMENT_ARRAY_BUFFER, m.indices);
            b.count = static_cast<GLsizei>(m.indices.empty() ? m.positions.size() : m.indices.size());
            buffers.push_back(b);
        }
        gl.BindBuffer(GL_ARRAY_BUFFER, 0);
        gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
        check_gl("uploading the meshes");
    }

    void draw(const Buffers& b) {
        if (b.count == 0) return;
        gl.EnableClientState(GL_VERTEX_ARRAY);
        gl.BindBuffer(GL_ARRAY_BUFFER, b.position);
        gl.VertexPointer(4, GL_FLOAT, 0, nullptr);
        if (b.normal) {
            gl.EnableClientState(GL_NORMAL_ARRAY);
            gl.BindBuffer(GL_ARRAY_BUFFER, b.normal);
            gl.NormalPointer(GL_FLOAT, 0, nullptr);
        } else {
            gl.DisableClientState(GL_NORMAL_ARRAY);
        }
        if (b.color) {
            gl.EnableClientState(GL_COLOR_ARRAY);
            gl.BindBuffer(GL_ARRAY_BUFFER, b.color);
            gl.ColorPointer(4, GL_FLOAT, 0, nullptr);
        } else {
            gl.DisableClientState(GL_COLOR_ARRAY);
        }
        gl.BindBuffer(GL_ARRAY_BUFFER, 0);
        if (b.index) {
            gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, b.index);
            gl.DrawElements(b.mode, b.count, GL_UNSIGNED_INT, nullptr);
            gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
        } else {
            gl.DrawArrays(b.mode, 0, b.count);
        }
    }
};

GlPlayer::GlPlayer(const Scene& scene, int threads) : impl_(std::make_unique<Impl>(scene)) {
    const int w = scene.width, h = scene.height;
    if (w < 1 || h < 1 || w > 16384 || h > 16384) throw GlPlayerError("GlPlayer: bad image size");
    setenv("GALLIUM_DRIVER", "llvmpipe", 1);
    if (threads >= 0) setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 1);
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 0,
                           OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
    impl_->ctx = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!impl_->ctx) throw GlPlayerError("OSMesaCreateContextAttribs failed");
    impl_->winsys.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
    impl_->make_current();
    gl.load();
    const char* r = reinterpret_cast<const char*>(gl.GetString(GL_RENDERER));
    impl_->renderer = r ? r : "(null)";
    if (impl_->renderer.find("llvmpipe") == std::string::npos)
        throw GlPlayerError("GL_RENDERER is \"" + impl_->renderer + "\", not llvmpipe");
    impl_->make_framebuffer();
    impl_->upload_meshes();
    gl.Finish();
}

GlPlayer::~GlPlayer() {
    if (!impl_->ctx) return;
    try {
        impl_->make_current();
        for (Buffers& b : impl_->buffers)
            for (GLuint* id : {&b.position, &b.normal, &b.color, &b.index})
                if (*id) gl.DeleteBuffers(1, id);
        gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
        gl.DeleteRenderbuffers(1, &impl_->color_rb);
        gl.DeleteRenderbuffers(1, &impl_->depth_rb);
        gl.DeleteFramebuffers(1, &impl_->fbo);
    } catch (const GlPlayerError&) {
    }
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(impl_->ctx);
}

void GlPlayer::draw_frame() {
    Impl& p = *impl_;
    p.make_current();
    const Scene& scene = p.scene;
    gl.BindFramebuffer(GL_FRAMEBUFFER, p.fbo);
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
    setup_lights(scene);
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        setup_object_state(scene.objects[i]);
        p.draw(p.buffers[i]);
    }
    gl.Finish();
}

std::vector<std::uint8_t> GlPlayer::read_rgba8_top_down() {
    Impl& p = *impl_;
    p.make_current();
    const int w = p.scene.width, h = p.scene.height;
    const std::size_t row = static_cast<std::size_t>(w) * 4;
    std::vector<std::uint8_t> bottom_up(row * static_cast<std::size_t>(h)), out(bottom_up.size());
    gl.BindFramebuffer(GL_FRAMEBUFFER, p.fbo);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
    check_gl("reading pixels");
    for (int y = 0; y < h; ++y)
        std::copy_n(bottom_up.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(y) * row), row,
                    out.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(h - 1 - y) * row));
    return out;
}

const std::string& GlPlayer::renderer() const { return impl_->renderer; }

}  // namespace tessera::bench
