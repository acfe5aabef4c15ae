#include "gl_player.h"

#include "gl_replay.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <optional>

namespace tessera::bench {

namespace {

using namespace glreplay;  // the GL table and the state replay, shared with the oracle
using scene::Object;
using scene::PrimitiveKind;
using scene::Scene;

GLenum player_primitive(PrimitiveKind p) {
    if (p != PrimitiveKind::Triangles && p != PrimitiveKind::TriangleStrip && p != PrimitiveKind::TriangleFan)
        throw GlPlayerError("GlPlayer: points and lines are not replayed");
    return gl_primitive(p);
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
    std::optional<Fbo> fbo;
    std::vector<Buffers> buffers;
    std::string renderer;

    explicit Impl(const Scene& s) : scene(s), width(s.width), height(s.height) {}

    void make_current() {
        if (OSMesaGetCurrentContext() == ctx) return;
        if (!OSMesaMakeCurrent(ctx, winsys.data(), GL_UNSIGNED_BYTE, width, height))
            throw GlPlayerError("OSMesaMakeCurrent failed");
    }

    void upload_meshes() {
        for (const Object& obj : scene.objects) {
            if (obj.texture || obj.fog || obj.alpha_test || obj.scissor)
                throw GlPlayerError("GlPlayer: textures, fog, alpha test and scissor are not replayed");
            const scene::MeshData& m = obj.mesh;
            Buffers b;
            b.mode = player_primitive(m.primitive);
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
    impl_->fbo.emplace(w, h);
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
        impl_->fbo.reset();
    } catch (const GlPlayerError&) {
    }
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(impl_->ctx);
}

void GlPlayer::draw_frame() {
    Impl& p = *impl_;
    p.make_current();
    const Scene& scene = p.scene;
    gl.BindFramebuffer(GL_FRAMEBUFFER, p.fbo->fbo);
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
    std::vector<std::uint8_t> bottom_up(row * static_cast<std::size_t>(h));
    gl.BindFramebuffer(GL_FRAMEBUFFER, p.fbo->fbo);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
    check_gl("reading pixels");
    return flip_rows(bottom_up, h);
}

const std::string& GlPlayer::renderer() const { return impl_->renderer; }

}  // namespace tessera::bench
