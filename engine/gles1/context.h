// The state machine behind tessera/gles1.h: GL ES 1.1 state, turned into a
// tessera::Draw at every draw call and into frames submitted to the device.
#pragma once

#include <tessera/device.h>
#include <tessera/gles1.h>

#include "texture_objects.h"

#include <glm/glm.hpp>

#include <array>
#include <deque>
#include <memory>
#include <vector>

namespace tessera::gles1 {

class Context {
public:
    // target null: no default framebuffer; share: the group of the share context
    // (null: a new group).
    Context(Device& device, Framebuffer* target, std::shared_ptr<ShareGroup> share);
    ~Context();

    Device& device() const { return device_; }
    const std::shared_ptr<ShareGroup>& share_group() const { return share_; }
    // Finishes the frames, then draws into `target` (see tessera/gles1.h).
    void set_target(Framebuffer* target);

    void set_error(GLenum e) { if (error_ == GL_NO_ERROR) error_ = e; }
    GLenum take_error() { const GLenum e = error_; error_ = GL_NO_ERROR; return e; }

    void viewport(GLint x, GLint y, GLsizei w, GLsizei h);
    void matrix_mode(GLenum mode);
    void load_matrix(const glm::mat4& m);
    void mult_matrix(const glm::mat4& m);
    void push_matrix();
    void pop_matrix();
    void light(GLenum light, GLenum pname, const GLfloat* params, int count);
    void material(GLenum face, GLenum pname, const GLfloat* params, int count);
    void light_model(GLenum pname, const GLfloat* params, int count);
    void shade_model(GLenum mode);
    void point_size(GLfloat size);
    void line_width(GLfloat width);
    void set_capability(GLenum cap, bool on);
    GLboolean is_enabled(GLenum cap);
    void front_face(GLenum mode);
    void cull_face(GLenum mode);
    void clip_plane(GLenum plane, const GLfloat* equation);
    void depth_func(GLenum func);
    void depth_mask(bool flag) { depth_write_ = flag; }
    void blend_func(GLenum src, GLenum dst);
    // pname GL_FOG_*; count 1 (glFogf) or 4 (glFogfv). For glFogx the mode
    // arrives as the enum converted to float (exact).
    void fog(GLenum pname, const GLfloat* params, int count);
    void alpha_func(GLenum func, GLfloat ref);
    void scissor(GLint x, GLint y, GLsizei w, GLsizei h);
    void clear_color(const glm::vec4& c) { clear_color_ = glm::clamp(c, 0.0f, 1.0f); }
    void clear_depth(float d) { clear_depth_ = glm::clamp(d, 0.0f, 1.0f); }
    void clear(GLbitfield mask);
    void color(const glm::vec4& c);
    void normal(const glm::vec3& n) { current_normal_ = n; }
    void client_state(GLenum array, bool on);
    void vertex_pointer(GLint size, GLenum type, GLsizei stride, const void* p);
    void normal_pointer(GLenum type, GLsizei stride, const void* p);
    void color_pointer(GLint size, GLenum type, GLsizei stride, const void* p);
    void draw_arrays(GLenum mode, GLint first, GLsizei count);
    void draw_elements(GLenum mode, GLsizei count, GLenum type, const void* indices);
    void flush();
    void finish();

    // Textures (texture_objects.h).
    void gen_textures(GLsizei n, GLuint* names);
    void delete_textures(GLsizei n, const GLuint* names);
    void bind_texture(GLenum target, GLuint name);
    GLboolean is_texture(GLuint name) const { return share_->textures.contains(name); }
    void pixel_store(GLenum pname, GLint param);
    void tex_image_2d(GLenum target, GLint level, GLint internalformat, GLsizei width, GLsizei height, GLint border,
                      GLenum format, GLenum type, const void* pixels);
    void tex_parameter(GLenum target, GLenum pname, GLfloat param);
    void tex_env(GLenum target, GLenum pname, const GLfloat* params, int count);
    void texcoord_pointer(GLint size, GLenum type, GLsizei stride, const void* p);

private:
    struct ArrayPointer {
        bool enabled = false;
        GLint size = 4;
        GLenum type = GL_FLOAT;
        GLsizei stride = 0;
        const void* pointer = nullptr;
    };
    struct LightState {
        bool enabled = false;
        Light light;
    };
    struct ClipPlaneState {
        bool enabled = false;
        glm::vec4 object_plane{0.0f};  // as given
        glm::mat4 modelview{1.0f};     // current when it was given
    };
    // Vertex data copied at the draw call (GL reads arrays at the call).
    struct DrawStorage {
        std::vector<glm::vec4> positions, colors;
        std::vector<glm::vec3> normals;
        std::vector<std::uint32_t> indices;
        std::vector<glm::vec2> texcoords;
        std::shared_ptr<const Texture> texture;  // alive until the frame is done
    };
    struct PendingFrame {
        Frame frame;
        std::vector<std::unique_ptr<DrawStorage>> storage;
        Fence fence;
    };

    glm::mat4& top() { return mode_ == GL_MODELVIEW ? modelview_.back() : projection_.back(); }
    bool record(GLenum mode, std::unique_ptr<DrawStorage> storage);
    bool copy_vertices(std::size_t first, std::size_t count, DrawStorage& out);
    DrawState current_state() const;
    void submit_pending();
    void scissored_clear(GLbitfield mask);
    void reclaim(bool wait_all);

    Device& device_;
    Framebuffer* target_;
    bool had_target_ = false;  // the first target sets viewport and scissor
    GLenum error_ = GL_NO_ERROR;

    GLenum mode_ = GL_MODELVIEW;
    std::vector<glm::mat4> modelview_{glm::mat4(1.0f)};
    std::vector<glm::mat4> projection_{glm::mat4(1.0f)};

    std::array<LightState, kMaxLights> lights_{};
    Material front_{}, back_{};
    LightModel light_model_{};
    std::array<ClipPlaneState, kMaxClipPlanes> clip_planes_{};
    bool lighting_ = false, cull_ = false, depth_test_ = false, blend_ = false;
    bool normalize_ = false, rescale_ = false, color_material_ = false;
    FrontFace front_face_ = FrontFace::CCW;
    CullFace cull_mode_ = CullFace::Back;
    ShadeModel shade_model_ = ShadeModel::Smooth;
    CompareFunc depth_func_ = CompareFunc::Less;
    bool depth_write_ = true;
    Fog fog_{};              // fog_.enabled is GL_FOG
    AlphaTest alpha_test_{};  // alpha_test_.enabled is GL_ALPHA_TEST
    Scissor scissor_{};       // scissor_.enabled is GL_SCISSOR_TEST; box set in the constructor
    float point_size_ = 1.0f, line_width_ = 1.0f;  // already clamped to [1, 64]
    BlendMode blend_mode_ = BlendMode::None;  // what glBlendFunc chose; applies when GL_BLEND is on
    glm::vec4 clear_color_{0.0f};
    float clear_depth_ = 1.0f;
    glm::vec4 current_color_{1.0f};
    glm::vec3 current_normal_{0.0f, 0.0f, 1.0f};
    ArrayPointer vertex_array_{}, normal_array_{}, color_array_{};

    std::shared_ptr<ShareGroup> share_;
    std::shared_ptr<TextureObject> default_texture_ = std::make_shared<TextureObject>();  // name 0, per context
    std::shared_ptr<TextureObject> bound_texture_ = default_texture_;
    GLuint bound_texture_name_ = 0;
    bool texture_2d_ = false;  // glEnable(GL_TEXTURE_2D)
    ArrayPointer texcoord_array_{false, 4, GL_FLOAT, 0, nullptr};
    TextureEnv tex_env_ = TextureEnv::Modulate;
    glm::vec4 tex_env_color_{0.0f};
    int unpack_alignment_ = 4;

    std::unique_ptr<PendingFrame> pending_;
    std::deque<std::unique_ptr<PendingFrame>> in_flight_;
};

}  // namespace tessera::gles1
