#include "gl_player.h"

#include "gl_replay.h"

#include <cstdlib>
#include <optional>
#include <string>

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
    std::optional<MesaContext> context;  // before the GL objects: destroyed after them
    std::optional<Fbo> fbo;
    std::vector<Buffers> buffers;

    explicit Impl(const Scene& s) : scene(s) {}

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
    impl_->context.emplace(w, h, "GlPlayer");
    impl_->context->require_driver("llvmpipe");
    impl_->fbo.emplace(w, h);
    impl_->upload_meshes();
    gl.Finish();
}

GlPlayer::~GlPlayer() {
    if (!impl_->context) return;
    try {
        impl_->context->make_current();
        for (Buffers& b : impl_->buffers)
            for (GLuint* id : {&b.position, &b.normal, &b.color, &b.index})
                if (*id) gl.DeleteBuffers(1, id);
        impl_->fbo.reset();
    } catch (const GlPlayerError&) {
    }
}

void GlPlayer::draw_frame() {
    Impl& p = *impl_;
    p.context->make_current();
    const Scene& scene = p.scene;
    gl.BindFramebuffer(GL_FRAMEBUFFER, p.fbo->fbo);
    clear_frame(scene);
    setup_lights(scene);
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        setup_object_state(scene.objects[i]);
        p.draw(p.buffers[i]);
    }
    gl.Finish();
}

std::vector<std::uint8_t> GlPlayer::read_rgba8_top_down() {
    Impl& p = *impl_;
    p.context->make_current();
    gl.BindFramebuffer(GL_FRAMEBUFFER, p.fbo->fbo);
    return glreplay::read_rgba8_top_down(p.scene.width, p.scene.height);
}

const std::string& GlPlayer::renderer() const { return impl_->context->renderer(); }

}  // namespace tessera::bench
