// glGet*: every state variable of the OpenGL ES 1.1 state tables (6.2) and
// of the extensions tessera lists, one switch that the typed queries share.
#include "context.h"
#include "saturate.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>

namespace tessera::gles1 {

namespace {

constexpr int kMaxTextureSize = Texture::kMaxSize;

// What glGetString(GL_EXTENSIONS) lists: what works (README's GL ES table).
constexpr const char* kExtensions =
    "GL_OES_byte_coordinates GL_OES_fixed_point GL_OES_single_precision GL_OES_read_format "
    "GL_OES_compressed_paletted_texture GL_OES_matrix_get GL_OES_query_matrix GL_OES_point_size_array "
    "GL_OES_draw_texture GL_OES_element_index_uint GL_OES_texture_npot GL_EXT_texture_format_BGRA8888";

// A state variable's values, and whether glGetIntegerv maps them as colors
// ([0, 1] to the whole integer range, OpenGL ES 1.1 6.1.2).
struct Values {
    double v[16];
    int count = 0;
    bool color = false;
    void put(std::initializer_list<double> values) {
        for (double d : values) v[count++] = d;
    }
    void put(const glm::vec4& c) { put({c.x, c.y, c.z, c.w}); }
    void put(const glm::mat4& m) {
        const float* p = glm::value_ptr(m);
        for (int i = 0; i < 16; ++i) v[count++] = p[i];
    }
};

const glm::mat4* matrix_as_bits(GLenum pname, const glm::mat4& mv, const glm::mat4& p, const glm::mat4& t) {
    switch (pname) {
        case GL_MODELVIEW_MATRIX_FLOAT_AS_INT_BITS_OES: return &mv;
        case GL_PROJECTION_MATRIX_FLOAT_AS_INT_BITS_OES: return &p;
        case GL_TEXTURE_MATRIX_FLOAT_AS_INT_BITS_OES: return &t;
        default: return nullptr;
    }
}

}  // namespace

void Context::get_floats(GLenum pname, GLfloat* out) {
    if (matrix_as_bits(pname, modelview_.back(), projection_.back(), texture_matrix_.back()))
        return set_error(GL_INVALID_ENUM);  // OES_matrix_get: glGetIntegerv only
    Values v;
    if (!query(pname, v.v, v.count, v.color)) return set_error(GL_INVALID_ENUM);
    for (int i = 0; out && i < v.count; ++i) out[i] = GLfloat(v.v[i]);
}

void Context::get_integers(GLenum pname, GLint* out) {
    if (const glm::mat4* m = matrix_as_bits(pname, modelview_.back(), projection_.back(), texture_matrix_.back())) {
        if (out) std::memcpy(out, glm::value_ptr(*m), 16 * sizeof(GLint));
        return;
    }
    Values v;
    if (!query(pname, v.v, v.count, v.color)) return set_error(GL_INVALID_ENUM);
    for (int i = 0; out && i < v.count; ++i) {
        const double d = v.v[i];
        if (v.color) out[i] = saturate_to_int32(std::round(d * 2147483647.0));
        else if (d > double(INT_MAX) && d <= 4294967295.0) out[i] = GLint(std::uint32_t(d));  // masks: their bits
        else out[i] = saturate_to_int32(std::round(d));
    }
}

void Context::get_booleans(GLenum pname, GLboolean* out) {
    if (matrix_as_bits(pname, modelview_.back(), projection_.back(), texture_matrix_.back()))
        return set_error(GL_INVALID_ENUM);
    Values v;
    if (!query(pname, v.v, v.count, v.color)) return set_error(GL_INVALID_ENUM);
    for (int i = 0; out && i < v.count; ++i) out[i] = v.v[i] != 0.0 ? GL_TRUE : GL_FALSE;
}

bool Context::query(GLenum pname, double* out, int& count, bool& color) const {
    Values v;
    auto b = [](bool x) { return x ? 1.0 : 0.0; };
    const auto compare_enum = [](CompareFunc f) { return double(GL_NEVER + int(f)); };
    switch (pname) {
        // Transformation
        case GL_MATRIX_MODE: v.put({double(mode_)}); break;
        case GL_MODELVIEW_MATRIX: v.put(modelview_.back()); break;
        case GL_PROJECTION_MATRIX: v.put(projection_.back()); break;
        case GL_TEXTURE_MATRIX: v.put(texture_matrix_.back()); break;
        case GL_MODELVIEW_STACK_DEPTH: v.put({double(modelview_.size())}); break;
        case GL_PROJECTION_STACK_DEPTH: v.put({double(projection_.size())}); break;
        case GL_TEXTURE_STACK_DEPTH: v.put({double(texture_matrix_.size())}); break;
        case GL_VIEWPORT: v.put({double(viewport_[0]), double(viewport_[1]), double(viewport_[2]), double(viewport_[3])}); break;
        case GL_DEPTH_RANGE: v.put({depth_range_[0], depth_range_[1]}); v.color = true; break;
        case GL_NORMALIZE: v.put({b(normalize_)}); break;
        case GL_RESCALE_NORMAL: v.put({b(rescale_)}); break;
        // Current values
        case GL_CURRENT_COLOR: v.put(current_color_); v.color = true; break;
        case GL_CURRENT_NORMAL: v.put({current_normal_.x, current_normal_.y, current_normal_.z}); v.color = true; break;
        case GL_CURRENT_TEXTURE_COORDS: v.put(current_texcoord_); break;
        // Lighting
        case GL_LIGHTING: v.put({b(lighting_)}); break;
        case GL_COLOR_MATERIAL: v.put({b(color_material_)}); break;
        case GL_SHADE_MODEL: v.put({double(shade_model_ == ShadeModel::Flat ? GL_FLAT : GL_SMOOTH)}); break;
        case GL_LIGHT_MODEL_AMBIENT: v.put(light_model_.ambient); v.color = true; break;
        case GL_LIGHT_MODEL_TWO_SIDE: v.put({b(light_model_.two_sided)}); break;
        // Rasterization
        case GL_POINT_SIZE: v.put({requested_point_size_}); break;
        case GL_POINT_SMOOTH: v.put({b(point_smooth_)}); break;
        case GL_POINT_SPRITE_OES: v.put({b(point_sprite_)}); break;
        case GL_POINT_SIZE_MIN: v.put({point_size_min_}); break;
        case GL_POINT_SIZE_MAX: v.put({point_size_max_}); break;
        case GL_POINT_FADE_THRESHOLD_SIZE: v.put({point_fade_threshold_}); break;
        case GL_POINT_DISTANCE_ATTENUATION:
            v.put({point_distance_attenuation_.x, point_distance_attenuation_.y, point_distance_attenuation_.z});
            break;
        case GL_LINE_WIDTH: v.put({requested_line_width_}); break;
        case GL_LINE_SMOOTH: v.put({b(line_smooth_)}); break;
        case GL_CULL_FACE: v.put({b(cull_)}); break;
        case GL_CULL_FACE_MODE:
            v.put({double(cull_mode_ == CullFace::Front ? GL_FRONT : cull_mode_ == CullFace::Back ? GL_BACK : GL_FRONT_AND_BACK)});
            break;
        case GL_FRONT_FACE: v.put({double(front_face_ == FrontFace::CCW ? GL_CCW : GL_CW)}); break;
        case GL_POLYGON_OFFSET_FACTOR: v.put({polygon_offset_factor_}); break;
        case GL_POLYGON_OFFSET_UNITS: v.put({polygon_offset_units_}); break;
        case GL_POLYGON_OFFSET_FILL: v.put({b(polygon_offset_fill_)}); break;
        // Multisampling
        case GL_MULTISAMPLE: v.put({b(multisample_)}); break;
        case GL_SAMPLE_ALPHA_TO_COVERAGE: v.put({b(sample_alpha_to_coverage_)}); break;
        case GL_SAMPLE_ALPHA_TO_ONE: v.put({b(sample_alpha_to_one_)}); break;
        case GL_SAMPLE_COVERAGE: v.put({b(sample_coverage_)}); break;
        case GL_SAMPLE_COVERAGE_VALUE: v.put({sample_coverage_value_}); v.color = true; break;
        case GL_SAMPLE_COVERAGE_INVERT: v.put({b(sample_coverage_invert_)}); break;
        // Texturing
        case GL_TEXTURE_2D: v.put({b(texture_2d_)}); break;
        case GL_TEXTURE_BINDING_2D: v.put({double(bound_texture_name_)}); break;
        case GL_ACTIVE_TEXTURE: case GL_CLIENT_ACTIVE_TEXTURE: v.put({double(GL_TEXTURE0)}); break;
        // Pixel operations
        case GL_SCISSOR_TEST: v.put({b(scissor_.enabled)}); break;
        case GL_SCISSOR_BOX:
            v.put({double(scissor_.x), double(scissor_.y), double(scissor_.width), double(scissor_.height)});
            break;
        case GL_ALPHA_TEST: v.put({b(alpha_test_.enabled)}); break;
        case GL_ALPHA_TEST_FUNC: v.put({compare_enum(alpha_test_.func)}); break;
        case GL_ALPHA_TEST_REF: v.put({alpha_test_.ref}); v.color = true; break;
        case GL_STENCIL_TEST: v.put({b(stencil_test_)}); break;
        case GL_STENCIL_FUNC: v.put({double(stencil_func_)}); break;
        case GL_STENCIL_VALUE_MASK: v.put({double(stencil_value_mask_)}); break;
        case GL_STENCIL_REF: v.put({double(stencil_ref_)}); break;
        case GL_STENCIL_FAIL: v.put({double(stencil_fail_)}); break;
        case GL_STENCIL_PASS_DEPTH_FAIL: v.put({double(stencil_zfail_)}); break;
        case GL_STENCIL_PASS_DEPTH_PASS: v.put({double(stencil_zpass_)}); break;
        case GL_DEPTH_TEST: v.put({b(depth_test_)}); break;
        case GL_DEPTH_FUNC: v.put({compare_enum(depth_func_)}); break;
        case GL_BLEND: v.put({b(blend_)}); break;
        case GL_BLEND_SRC: v.put({double(blend_src_)}); break;
        case GL_BLEND_DST: v.put({double(blend_dst_)}); break;
        case GL_DITHER: v.put({b(dither_)}); break;
        case GL_COLOR_LOGIC_OP: v.put({b(color_logic_op_)}); break;
        case GL_LOGIC_OP_MODE: v.put({double(logic_op_)}); break;
        // Framebuffer control
        case GL_COLOR_WRITEMASK:
            v.put({b(color_mask_[0]), b(color_mask_[1]), b(color_mask_[2]), b(color_mask_[3])});
            break;
        case GL_DEPTH_WRITEMASK: v.put({b(depth_write_)}); break;
        case GL_STENCIL_WRITEMASK: v.put({double(stencil_write_mask_)}); break;
        case GL_COLOR_CLEAR_VALUE: v.put(clear_color_); v.color = true; break;
        case GL_DEPTH_CLEAR_VALUE: v.put({clear_depth_}); v.color = true; break;
        case GL_STENCIL_CLEAR_VALUE: v.put({double(clear_stencil_)}); break;
        // Pixels
        case GL_UNPACK_ALIGNMENT: v.put({double(unpack_alignment_)}); break;
        case GL_PACK_ALIGNMENT: v.put({double(pack_alignment_)}); break;
        // Fog
        case GL_FOG: v.put({b(fog_.enabled)}); break;
        case GL_FOG_COLOR: v.put(fog_.color); v.color = true; break;
        case GL_FOG_DENSITY: v.put({fog_.density}); break;
        case GL_FOG_START: v.put({fog_.start}); break;
        case GL_FOG_END: v.put({fog_.end}); break;
        case GL_FOG_MODE:
            v.put({double(fog_.mode == FogMode::Linear ? GL_LINEAR : fog_.mode == FogMode::Exp ? GL_EXP : GL_EXP2)});
            break;
        // Hints
        case GL_PERSPECTIVE_CORRECTION_HINT: v.put({double(hint_perspective_)}); break;
        case GL_POINT_SMOOTH_HINT: v.put({double(hint_point_smooth_)}); break;
        case GL_LINE_SMOOTH_HINT: v.put({double(hint_line_smooth_)}); break;
        case GL_FOG_HINT: v.put({double(hint_fog_)}); break;
        case GL_GENERATE_MIPMAP_HINT: v.put({double(hint_generate_mipmap_)}); break;
        // Vertex arrays
        case GL_VERTEX_ARRAY: v.put({b(vertex_array_.enabled)}); break;
        case GL_VERTEX_ARRAY_SIZE: v.put({double(vertex_array_.size)}); break;
        case GL_VERTEX_ARRAY_TYPE: v.put({double(vertex_array_.type)}); break;
        case GL_VERTEX_ARRAY_STRIDE: v.put({double(vertex_array_.stride)}); break;
        case GL_VERTEX_ARRAY_BUFFER_BINDING: v.put({double(vertex_array_.buffer_name)}); break;
        case GL_NORMAL_ARRAY: v.put({b(normal_array_.enabled)}); break;
        case GL_NORMAL_ARRAY_TYPE: v.put({double(normal_array_.type)}); break;
        case GL_NORMAL_ARRAY_STRIDE: v.put({double(normal_array_.stride)}); break;
        case GL_NORMAL_ARRAY_BUFFER_BINDING: v.put({double(normal_array_.buffer_name)}); break;
        case GL_COLOR_ARRAY: v.put({b(color_array_.enabled)}); break;
        case GL_COLOR_ARRAY_SIZE: v.put({double(color_array_.size)}); break;
        case GL_COLOR_ARRAY_TYPE: v.put({double(color_array_.type)}); break;
        case GL_COLOR_ARRAY_STRIDE: v.put({double(color_array_.stride)}); break;
        case GL_COLOR_ARRAY_BUFFER_BINDING: v.put({double(color_array_.buffer_name)}); break;
        case GL_TEXTURE_COORD_ARRAY: v.put({b(texcoord_array_.enabled)}); break;
        case GL_TEXTURE_COORD_ARRAY_SIZE: v.put({double(texcoord_array_.size)}); break;
        case GL_TEXTURE_COORD_ARRAY_TYPE: v.put({double(texcoord_array_.type)}); break;
        case GL_TEXTURE_COORD_ARRAY_STRIDE: v.put({double(texcoord_array_.stride)}); break;
        case GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING: v.put({double(texcoord_array_.buffer_name)}); break;
        case GL_POINT_SIZE_ARRAY_OES: v.put({b(point_size_array_.enabled)}); break;
        case GL_POINT_SIZE_ARRAY_TYPE_OES: v.put({double(point_size_array_.type)}); break;
        case GL_POINT_SIZE_ARRAY_STRIDE_OES: v.put({double(point_size_array_.stride)}); break;
        case GL_POINT_SIZE_ARRAY_BUFFER_BINDING_OES: v.put({double(point_size_array_.buffer_name)}); break;
        case GL_ARRAY_BUFFER_BINDING: v.put({double(array_buffer_name_)}); break;
        case GL_ELEMENT_ARRAY_BUFFER_BINDING: v.put({double(element_array_buffer_name_)}); break;
        // Implementation-dependent values (documented in tessera/gles1.h)
        case GL_MAX_LIGHTS: v.put({double(kMaxLights)}); break;
        case GL_MAX_CLIP_PLANES: v.put({double(kMaxClipPlanes)}); break;
        case GL_MAX_MODELVIEW_STACK_DEPTH: v.put({32.0}); break;
        case GL_MAX_PROJECTION_STACK_DEPTH: case GL_MAX_TEXTURE_STACK_DEPTH: v.put({4.0}); break;
        case GL_SUBPIXEL_BITS: v.put({4.0}); break;
        case GL_MAX_TEXTURE_SIZE: v.put({double(kMaxTextureSize)}); break;
        case GL_MAX_VIEWPORT_DIMS: v.put({16384.0, 16384.0}); break;
        case GL_MAX_TEXTURE_UNITS: v.put({1.0}); break;
        case GL_ALIASED_POINT_SIZE_RANGE: case GL_SMOOTH_POINT_SIZE_RANGE:
        case GL_ALIASED_LINE_WIDTH_RANGE: case GL_SMOOTH_LINE_WIDTH_RANGE: v.put({1.0, 64.0}); break;
        case GL_NUM_COMPRESSED_TEXTURE_FORMATS: v.put({10.0}); break;
        case GL_COMPRESSED_TEXTURE_FORMATS:
            for (GLenum f = GL_PALETTE4_RGB8_OES; f <= GL_PALETTE8_RGB5_A1_OES; ++f) v.put({double(f)});
            break;
        case GL_IMPLEMENTATION_COLOR_READ_TYPE_OES: v.put({double(GL_UNSIGNED_BYTE)}); break;
        case GL_IMPLEMENTATION_COLOR_READ_FORMAT_OES: v.put({double(GL_RGBA)}); break;
        case GL_RED_BITS: case GL_GREEN_BITS: case GL_BLUE_BITS: case GL_ALPHA_BITS: v.put({target_ ? 8.0 : 0.0}); break;
        case GL_DEPTH_BITS: v.put({target_ && target_->depth() ? 24.0 : 0.0}); break;  // 32-bit float, >= 24 bits
        case GL_STENCIL_BITS: v.put({target_ && target_->stencil() ? 8.0 : 0.0}); break;
        case GL_SAMPLE_BUFFERS: case GL_SAMPLES: v.put({0.0}); break;
        default:
            if (pname >= GL_LIGHT0 && pname < GL_LIGHT0 + kMaxLights) { v.put({b(lights_[pname - GL_LIGHT0].enabled)}); break; }
            if (pname >= GL_CLIP_PLANE0 && pname < GL_CLIP_PLANE0 + kMaxClipPlanes) {
                v.put({b(clip_planes_[pname - GL_CLIP_PLANE0].enabled)});
                break;
            }
            return false;
    }
    std::copy(v.v, v.v + v.count, out);
    count = v.count;
    color = v.color;
    return true;
}

void Context::get_pointer(GLenum pname, void** out) {
    const ArrayPointer* a = nullptr;
    switch (pname) {
        case GL_VERTEX_ARRAY_POINTER: a = &vertex_array_; break;
        case GL_NORMAL_ARRAY_POINTER: a = &normal_array_; break;
        case GL_COLOR_ARRAY_POINTER: a = &color_array_; break;
        case GL_TEXTURE_COORD_ARRAY_POINTER: a = &texcoord_array_; break;
        case GL_POINT_SIZE_ARRAY_POINTER_OES: a = &point_size_array_; break;
        default: return set_error(GL_INVALID_ENUM);
    }
    if (out) *out = const_cast<void*>(a->pointer);
}

const GLubyte* Context::get_string(GLenum name) {
    const char* s = nullptr;
    switch (name) {
        case GL_VENDOR: s = "tessera"; break;
        case GL_RENDERER: s = "tessera software rasterizer"; break;
        case GL_VERSION: s = "OpenGL ES-CM 1.1 tessera"; break;
        case GL_EXTENSIONS: s = kExtensions; break;
        default: set_error(GL_INVALID_ENUM); return nullptr;
    }
    return reinterpret_cast<const GLubyte*>(s);
}

void Context::get_light(GLenum which, GLenum pname, GLfloat* out) {
    if (which < GL_LIGHT0 || which >= GL_LIGHT0 + kMaxLights) return set_error(GL_INVALID_ENUM);
    const Light& l = lights_[which - GL_LIGHT0].light;
    Values v;
    switch (pname) {
        case GL_AMBIENT: v.put(l.ambient); break;
        case GL_DIFFUSE: v.put(l.diffuse); break;
        case GL_SPECULAR: v.put(l.specular); break;
        case GL_POSITION: v.put(l.position); break;  // eye space, as GL returns it
        case GL_SPOT_DIRECTION: v.put({l.spot_direction.x, l.spot_direction.y, l.spot_direction.z}); break;
        case GL_SPOT_EXPONENT: v.put({l.spot_exponent}); break;
        case GL_SPOT_CUTOFF: v.put({l.spot_cutoff}); break;
        case GL_CONSTANT_ATTENUATION: v.put({l.attenuation.x}); break;
        case GL_LINEAR_ATTENUATION: v.put({l.attenuation.y}); break;
        case GL_QUADRATIC_ATTENUATION: v.put({l.attenuation.z}); break;
        default: return set_error(GL_INVALID_ENUM);
    }
    for (int i = 0; out && i < v.count; ++i) out[i] = GLfloat(v.v[i]);
}

void Context::get_material(GLenum face, GLenum pname, GLfloat* out) {
    if (face != GL_FRONT && face != GL_BACK) return set_error(GL_INVALID_ENUM);
    const Material& m = face == GL_FRONT ? front_ : back_;
    Values v;
    switch (pname) {
        case GL_AMBIENT: v.put(m.ambient); break;
        case GL_DIFFUSE: v.put(m.diffuse); break;
        case GL_SPECULAR: v.put(m.specular); break;
        case GL_EMISSION: v.put(m.emission); break;
        case GL_SHININESS: v.put({m.shininess}); break;
        default: return set_error(GL_INVALID_ENUM);
    }
    for (int i = 0; out && i < v.count; ++i) out[i] = GLfloat(v.v[i]);
}

void Context::get_clip_plane(GLenum plane, GLfloat* out) {
    if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + kMaxClipPlanes) return set_error(GL_INVALID_ENUM);
    // GL returns the plane in eye space: the plane times the inverse of the
    // modelview current when it was given.
    const ClipPlaneState& c = clip_planes_[plane - GL_CLIP_PLANE0];
    const glm::vec4 eye = glm::vec4(glm::transpose(glm::inverse(glm::dmat4(c.modelview))) * glm::dvec4(c.object_plane));
    for (int i = 0; out && i < 4; ++i) out[i] = eye[i];
}

bool Context::get_tex_env(GLenum target, GLenum pname, GLfloat* out) {
    if (target == GL_POINT_SPRITE_OES) {
        if (pname != GL_COORD_REPLACE_OES) return set_error(GL_INVALID_ENUM), false;
        if (out) out[0] = coord_replace_ ? 1.0f : 0.0f;
        return true;
    }
    if (target != GL_TEXTURE_ENV) return set_error(GL_INVALID_ENUM), false;
    if (pname == GL_TEXTURE_ENV_COLOR) {
        for (int i = 0; out && i < 4; ++i) out[i] = tex_env_color_[i];
        return true;
    }
    if (pname != GL_TEXTURE_ENV_MODE) return set_error(GL_INVALID_ENUM), false;
    GLenum mode = GL_MODULATE;
    switch (tex_env_) {
        case TextureEnv::Modulate: mode = GL_MODULATE; break;
        case TextureEnv::Replace: mode = GL_REPLACE; break;
        case TextureEnv::Decal: mode = GL_DECAL; break;
        case TextureEnv::Add: mode = GL_ADD; break;
        case TextureEnv::Blend: mode = GL_BLEND; break;
        default: break;
    }
    if (out) out[0] = GLfloat(mode);
    return true;
}

bool Context::get_tex_parameter(GLenum target, GLenum pname, GLint* out) {
    if (target != GL_TEXTURE_2D) return set_error(GL_INVALID_ENUM), false;
    const TextureObject& t = *bound_texture_;
    auto filter = [](TextureFilter f) {
        switch (f) {
            case TextureFilter::Nearest: return GL_NEAREST;
            case TextureFilter::Linear: return GL_LINEAR;
            case TextureFilter::NearestMipmapNearest: return GL_NEAREST_MIPMAP_NEAREST;
            case TextureFilter::LinearMipmapNearest: return GL_LINEAR_MIPMAP_NEAREST;
            case TextureFilter::NearestMipmapLinear: return GL_NEAREST_MIPMAP_LINEAR;
            default: return GL_LINEAR_MIPMAP_LINEAR;
        }
    };
    auto wrap = [](TextureWrap w) { return w == TextureWrap::Repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE; };
    GLint v[4] = {0, 0, 0, 0};
    int n = 1;
    switch (pname) {
        case GL_TEXTURE_MIN_FILTER: v[0] = filter(t.min_filter); break;
        case GL_TEXTURE_MAG_FILTER: v[0] = filter(t.mag_filter); break;
        case GL_TEXTURE_WRAP_S: v[0] = wrap(t.wrap_s); break;
        case GL_TEXTURE_WRAP_T: v[0] = wrap(t.wrap_t); break;
        case GL_GENERATE_MIPMAP: v[0] = t.generate_mipmap ? GL_TRUE : GL_FALSE; break;
        case GL_TEXTURE_CROP_RECT_OES: std::copy(t.crop, t.crop + 4, v); n = 4; break;
        default: return set_error(GL_INVALID_ENUM), false;
    }
    for (int i = 0; out && i < n; ++i) out[i] = v[i];
    return true;
}

// OES_query_matrix: the current matrix as mantissa (16.16) and exponent,
// value = mantissa * 2^exponent, exact for every finite float (a float's 24
// bits fit in the mantissa's 31). Bit i of the
// result is set when element i is not finite.
GLbitfield Context::query_matrix(GLfixed* mantissa, GLint* exponent) {
    const float* m = glm::value_ptr(top());
    GLbitfield invalid = 0;
    for (int i = 0; i < 16; ++i) {
        int e = 0;
        const float f = std::frexp(m[i], &e);  // m = f * 2^e, 0.5 <= |f| < 1
        if (!std::isfinite(m[i])) {
            invalid |= 1u << i;
            if (mantissa) mantissa[i] = 0;
            if (exponent) exponent[i] = 0;
            continue;
        }
        // m = (f * 2^30 / 2^16) * 2^(e - 14)
        if (mantissa) mantissa[i] = GLfixed(std::ldexp(f, 30));
        if (exponent) exponent[i] = f == 0.0f ? 0 : e - 14;
    }
    return invalid;
}

}  // namespace tessera::gles1
