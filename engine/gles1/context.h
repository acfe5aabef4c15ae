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

// GL enums to the engine's (GL_ONE and GL_KEEP for anything else).
BlendFactor blend_factor_of(GLenum factor);
StencilOp stencil_op_of(GLenum op);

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

    // State without an engine feature yet is stored (and queried) here;
    // README's GL ES table says which is effective (state.cpp).
    void depth_range(GLfloat n, GLfloat f);
    void clear_stencil(GLint s) { clear_stencil_ = s; }
    void stencil_func(GLenum func, GLint ref, GLuint mask);
    void stencil_op(GLenum fail, GLenum zfail, GLenum zpass);
    void stencil_mask(GLuint mask) { stencil_write_mask_ = mask; }
    void color_mask(bool r, bool g, bool b, bool a) { color_mask_ = {r, g, b, a}; }
    void logic_op(GLenum op);
    void polygon_offset(GLfloat factor, GLfloat units) { polygon_offset_factor_ = factor; polygon_offset_units_ = units; }
    void sample_coverage(GLfloat value, bool invert);
    void hint(GLenum target, GLenum mode);
    void point_parameter(GLenum pname, const GLfloat* params, int count);
    void active_texture(GLenum unit);
    void client_active_texture(GLenum unit);
    void multi_tex_coord(GLenum unit, const glm::vec4& st);
    void point_size_pointer(GLenum type, GLsizei stride, const void* p);

    // Buffer objects (arrays.cpp).
    void gen_buffers(GLsizei n, GLuint* names);
    void delete_buffers(GLsizei n, const GLuint* names);
    void bind_buffer(GLenum target, GLuint name);
    GLboolean is_buffer(GLuint name) const { return share_->buffers.contains(name); }
    void buffer_data(GLenum target, GLsizeiptr size, const void* data, GLenum usage);
    void buffer_sub_data(GLenum target, GLintptr offset, GLsizeiptr size, const void* data);
    void get_buffer_parameter(GLenum target, GLenum pname, GLint* params);

    // Queries (queries.cpp). Each get_* writes as many values as the state has.
    void get_floats(GLenum pname, GLfloat* out);   // glGetFloatv; integers and enums exact
    void get_integers(GLenum pname, GLint* out);   // glGetIntegerv (colors scaled as GL says)
    void get_booleans(GLenum pname, GLboolean* out);
    void get_pointer(GLenum pname, void** out);
    const GLubyte* get_string(GLenum name);
    void get_light(GLenum light, GLenum pname, GLfloat* out);
    void get_material(GLenum face, GLenum pname, GLfloat* out);
    void get_clip_plane(GLenum plane, GLfloat* out);
    // false: an error was set and nothing written
    bool get_tex_env(GLenum target, GLenum pname, GLfloat* out);
    bool get_tex_parameter(GLenum target, GLenum pname, GLint* out);
    GLbitfield query_matrix(GLfixed* mantissa, GLint* exponent);
    // The values of state variable `pname` (at most 16); false: not one.
    // color: glGetIntegerv maps them from [0, 1] to the integer range.
    bool query(GLenum pname, double* out, int& count, bool& color) const;

    // Pixels (pixels.cpp).
    void read_pixels(GLint x, GLint y, GLsizei w, GLsizei h, GLenum format, GLenum type, void* pixels);
    void tex_sub_image_2d(GLenum target, GLint level, GLint x, GLint y, GLsizei w, GLsizei h, GLenum format,
                          GLenum type, const void* pixels);
    void copy_tex_image_2d(GLenum target, GLint level, GLenum internalformat, GLint x, GLint y, GLsizei w,
                           GLsizei h, GLint border);
    void copy_tex_sub_image_2d(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x, GLint y,
                               GLsizei w, GLsizei h);
    void compressed_tex_image_2d(GLenum target, GLint level, GLenum internalformat, GLsizei w, GLsizei h,
                                 GLint border, GLsizei size, const void* data);
    void compressed_tex_sub_image_2d(GLenum target, GLint level, GLint x, GLint y, GLsizei w, GLsizei h,
                                     GLenum format, GLsizei size, const void* data);
    void draw_tex(GLfloat x, GLfloat y, GLfloat z, GLfloat w, GLfloat h);  // OES_draw_texture
    void tex_crop_rect(GLenum target, const GLint* rect);

private:
    struct ArrayPointer {
        bool enabled = false;
        GLint size = 4;
        GLenum type = GL_FLOAT;
        GLsizei stride = 0;
        const void* pointer = nullptr;           // an offset into `buffer` when it is set
        std::shared_ptr<BufferObject> buffer;    // GL_ARRAY_BUFFER bound at the gl*Pointer call
        GLuint buffer_name = 0;
    };
    // The first byte of `a`'s element 0 and the distance between elements, or
    // null if the array has no data (a buffer too small reads as no array).
    const std::uint8_t* array_base(const ArrayPointer& a, std::size_t& stride, std::size_t count) const;
    void set_array(ArrayPointer& a, GLint size, GLenum type, GLsizei stride, const void* p);
    std::shared_ptr<BufferObject>* buffer_binding(GLenum target);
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

    std::vector<glm::mat4>& stack() {
        return mode_ == GL_MODELVIEW ? modelview_ : mode_ == GL_PROJECTION ? projection_ : texture_matrix_;
    }
    glm::mat4& top() { return stack().back(); }
    void draw_points_with_sizes(std::unique_ptr<DrawStorage> storage, std::vector<float> sizes);
    std::vector<float> point_sizes(std::size_t first, std::size_t count);  // the point size array's
    // Level `level` of the bound texture becomes width x height RGBA8 texels.
    void define_level(GLint level, int width, int height, TextureFormat format, std::vector<std::uint8_t> rgba);
    // The framebuffer's w x h pixels at (x, y) as RGBA8 rows, bottom first
    // (outside the framebuffer: zeros); after finishing the frames.
    std::vector<std::uint8_t> read_framebuffer(GLint x, GLint y, GLsizei w, GLsizei h);
    static constexpr int kMaxTextureLevel = 14;  // log2(Texture::kMaxSize)
    bool record(GLenum mode, std::unique_ptr<DrawStorage> storage);
    bool copy_vertices(std::size_t first, std::size_t count, DrawStorage& out);
    DrawState current_state() const;
    void submit_pending();
    void masked_clear(GLbitfield mask);
    void reclaim(bool wait_all);

    Device& device_;
    Framebuffer* target_;
    bool had_target_ = false;  // the first target sets viewport and scissor
    GLenum error_ = GL_NO_ERROR;

    GLenum mode_ = GL_MODELVIEW;
    std::vector<glm::mat4> modelview_{glm::mat4(1.0f)};
    std::vector<glm::mat4> projection_{glm::mat4(1.0f)};
    std::vector<glm::mat4> texture_matrix_{glm::mat4(1.0f)};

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
    float point_size_ = 1.0f, line_width_ = 1.0f;  // already clamped to [kMin..., kMax...] (state.h)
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
    ArrayPointer texcoord_array_{false, 4, GL_FLOAT, 0, nullptr, nullptr, 0};
    TextureEnv tex_env_ = TextureEnv::Modulate;
    glm::vec4 tex_env_color_{0.0f};
    int unpack_alignment_ = 4;

    GLint viewport_[4] = {0, 0, 0, 0};  // set with the first target
    GLfloat depth_range_[2] = {0.0f, 1.0f};
    bool stencil_test_ = false;
    GLenum stencil_func_ = GL_ALWAYS;
    GLint stencil_ref_ = 0, clear_stencil_ = 0;
    GLuint stencil_value_mask_ = 0xFFFFFFFFu, stencil_write_mask_ = 0xFFFFFFFFu;
    GLenum stencil_fail_ = GL_KEEP, stencil_zfail_ = GL_KEEP, stencil_zpass_ = GL_KEEP;
    std::array<bool, 4> color_mask_{true, true, true, true};
    bool color_logic_op_ = false;
    GLenum logic_op_ = GL_COPY;
    bool polygon_offset_fill_ = false;
    GLfloat polygon_offset_factor_ = 0.0f, polygon_offset_units_ = 0.0f;
    bool multisample_ = true, sample_alpha_to_coverage_ = false, sample_alpha_to_one_ = false;
    bool sample_coverage_ = false, sample_coverage_invert_ = false;
    GLfloat sample_coverage_value_ = 1.0f;
    GLenum hint_perspective_ = GL_DONT_CARE, hint_point_smooth_ = GL_DONT_CARE, hint_line_smooth_ = GL_DONT_CARE;
    GLenum hint_fog_ = GL_DONT_CARE, hint_generate_mipmap_ = GL_DONT_CARE;
    bool point_smooth_ = false, line_smooth_ = false, point_sprite_ = false, coord_replace_ = false;
    GLfloat point_size_min_ = 0.0f, point_size_max_ = 64.0f, point_fade_threshold_ = 1.0f;
    glm::vec3 point_distance_attenuation_{1.0f, 0.0f, 0.0f};
    GLfloat requested_point_size_ = 1.0f, requested_line_width_ = 1.0f;  // as given (glGet returns them)
    GLenum blend_src_ = GL_ONE, blend_dst_ = GL_ZERO;
    glm::vec4 current_texcoord_{0.0f, 0.0f, 0.0f, 1.0f};
    int pack_alignment_ = 4;
    bool draw_window_quad_ = false;  // draw_tex's quad: window coordinates, unlit
    bool dither_ = true;  // stored: output is exact, never dithered (pipeline.md 6)
    std::shared_ptr<BufferObject> array_buffer_, element_array_buffer_;
    GLuint array_buffer_name_ = 0, element_array_buffer_name_ = 0;
    ArrayPointer point_size_array_{false, 1, GL_FLOAT, 0, nullptr, nullptr, 0};

    std::unique_ptr<PendingFrame> pending_;
    std::deque<std::unique_ptr<PendingFrame>> in_flight_;
};

}  // namespace tessera::gles1
