#include "context.h"

#include <tessera/error.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace tessera::gles1 {

namespace {

constexpr std::size_t kMaxModelviewDepth = 32;   // GL ES 1.1 requires at least 16
constexpr std::size_t kMaxProjectionDepth = 4;   // ... and at least 2
constexpr std::size_t kMaxTextureDepth = 4;      // ... and at least 2
constexpr GLsizei kMaxViewportSize = 16384;      // GL_MAX_VIEWPORT_DIMS: the largest framebuffer

glm::vec4 vec4_of(const GLfloat* p) { return {p[0], p[1], p[2], p[3]}; }

bool same_matrix(const glm::mat4& a, const glm::mat4& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool all_finite(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

bool compare_func(GLenum f, CompareFunc& out) {
    if (f < GL_NEVER || f > GL_ALWAYS) return false;
    out = static_cast<CompareFunc>(f - GL_NEVER);  // GL's enum order is tessera's
    return true;
}

// GL's default light state: GL_LIGHT0 is white, the others black.
std::array<Light, kMaxLights> default_lights() {
    std::array<Light, kMaxLights> l{};
    for (int i = 1; i < kMaxLights; ++i) l[i].diffuse = l[i].specular = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    return l;
}

}  // namespace

static_assert(int(CompareFunc::Always) == GL_ALWAYS - GL_NEVER);

Context::Context(Device& device, Framebuffer* target, std::shared_ptr<ShareGroup> share)
    : device_(device), target_(nullptr), share_(share ? std::move(share) : std::make_shared<ShareGroup>()) {
    const auto lights = default_lights();
    for (int i = 0; i < kMaxLights; ++i) lights_[i].light = lights[i];
    pending_ = std::make_unique<PendingFrame>();
    pending_->frame.clear = false;
    set_target(target);
}

void Context::set_target(Framebuffer* target) {
    finish();
    target_ = target;
    if (target && !had_target_) {
        had_target_ = true;
        scissor_ = Scissor{scissor_.enabled, 0, 0, target->width(), target->height()};  // GL: the window's size
        viewport_[2] = target->width();
        viewport_[3] = target->height();
    }
}

Context::~Context() {
    try {
        finish();
    } catch (...) {
        // A destructor must not throw; the frames are finished either way.
    }
}

void Context::viewport(GLint x, GLint y, GLsizei w, GLsizei h) {
    if (w < 0 || h < 0) return set_error(GL_INVALID_VALUE);
    // GL clamps the size to GL_MAX_VIEWPORT_DIMS.
    viewport_[0] = x;
    viewport_[1] = y;
    viewport_[2] = std::min(w, kMaxViewportSize);
    viewport_[3] = std::min(h, kMaxViewportSize);
}

void Context::matrix_mode(GLenum mode) {
    if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE) return set_error(GL_INVALID_ENUM);
    mode_ = mode;
}

void Context::load_matrix(const glm::mat4& m) { top() = m; }
// In double, rounded once: the same modelview bits as DrawState's V * M.
void Context::mult_matrix(const glm::mat4& m) { top() = glm::mat4(glm::dmat4(top()) * glm::dmat4(m)); }

void Context::push_matrix() {
    auto& s = stack();
    const std::size_t max = mode_ == GL_MODELVIEW    ? kMaxModelviewDepth
                            : mode_ == GL_PROJECTION ? kMaxProjectionDepth
                                                     : kMaxTextureDepth;
    if (s.size() >= max) return set_error(GL_STACK_OVERFLOW);
    s.push_back(s.back());
}

void Context::pop_matrix() {
    auto& s = stack();
    if (s.size() <= 1) return set_error(GL_STACK_UNDERFLOW);
    s.pop_back();
}

void Context::light(GLenum which, GLenum pname, const GLfloat* p, int count) {
    if (which < GL_LIGHT0 || which >= GL_LIGHT0 + kMaxLights) return set_error(GL_INVALID_ENUM);
    Light& l = lights_[which - GL_LIGHT0].light;
    const bool vector_param = pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR ||
                              pname == GL_POSITION || pname == GL_SPOT_DIRECTION;
    if (vector_param && count == 1) return set_error(GL_INVALID_ENUM);  // glLightf takes scalars only
    switch (pname) {
        case GL_AMBIENT: l.ambient = vec4_of(p); break;
        case GL_DIFFUSE: l.diffuse = vec4_of(p); break;
        case GL_SPECULAR: l.specular = vec4_of(p); break;
        // Positions and directions go to eye space by the modelview current now.
        // In double, rounded once (as the scene loader does).
        case GL_POSITION: l.position = glm::vec4(glm::dmat4(modelview_.back()) * glm::dvec4(vec4_of(p))); break;
        case GL_SPOT_DIRECTION:
            l.spot_direction = glm::vec3(glm::dmat3(glm::dmat4(modelview_.back())) * glm::dvec3(p[0], p[1], p[2]));
            break;
        case GL_SPOT_EXPONENT:
            if (!(p[0] >= 0.0f && p[0] <= 128.0f)) return set_error(GL_INVALID_VALUE);
            l.spot_exponent = p[0];
            break;
        case GL_SPOT_CUTOFF:
            if (!(p[0] == 180.0f || (p[0] >= 0.0f && p[0] <= 90.0f))) return set_error(GL_INVALID_VALUE);
            l.spot_cutoff = p[0];
            break;
        case GL_CONSTANT_ATTENUATION:
        case GL_LINEAR_ATTENUATION:
        case GL_QUADRATIC_ATTENUATION: {
            // (0,0,0) is allowed, as in GL (a program sets the three one by
            // one); the engine clamps the denominator to FLT_MIN (pipeline.md 2).
            if (!(p[0] >= 0.0f) || !std::isfinite(p[0])) return set_error(GL_INVALID_VALUE);
            l.attenuation[pname - GL_CONSTANT_ATTENUATION] = p[0];
            break;
        }
        default: return set_error(GL_INVALID_ENUM);
    }
}

void Context::material(GLenum face, GLenum pname, const GLfloat* p, int count) {
    if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) return set_error(GL_INVALID_ENUM);
    if (pname != GL_SHININESS && count == 1) return set_error(GL_INVALID_ENUM);
    if (pname == GL_SHININESS && !(p[0] >= 0.0f && p[0] <= 128.0f)) return set_error(GL_INVALID_VALUE);
    for (Material* m : {&front_, &back_}) {
        if ((m == &front_ && face == GL_BACK) || (m == &back_ && face == GL_FRONT)) continue;
        switch (pname) {
            case GL_AMBIENT: m->ambient = vec4_of(p); break;
            case GL_DIFFUSE: m->diffuse = vec4_of(p); break;
            case GL_AMBIENT_AND_DIFFUSE: m->ambient = m->diffuse = vec4_of(p); break;
            case GL_SPECULAR: m->specular = vec4_of(p); break;
            case GL_EMISSION: m->emission = vec4_of(p); break;
            case GL_SHININESS: m->shininess = p[0]; break;
            default: return set_error(GL_INVALID_ENUM);
        }
    }
}

void Context::light_model(GLenum pname, const GLfloat* p, int count) {
    switch (pname) {
        case GL_LIGHT_MODEL_AMBIENT:
            if (count == 1) return set_error(GL_INVALID_ENUM);
            light_model_.ambient = vec4_of(p);
            break;
        case GL_LIGHT_MODEL_TWO_SIDE: light_model_.two_sided = p[0] != 0.0f; break;
        case GL_LIGHT_MODEL_LOCAL_VIEWER: light_model_.local_viewer = p[0] != 0.0f; break;
        default: return set_error(GL_INVALID_ENUM);
    }
}

namespace {

// GL ES 1.1: a size <= 0 is GL_INVALID_VALUE; others are clamped to the
// supported range (the range DrawState accepts, tessera/state.h).
bool clamp_size(GLfloat size, float min, float max, float& out) {
    if (!(size > 0.0f)) return false;
    out = std::clamp(size, min, max);
    return true;
}

}  // namespace

void Context::point_size(GLfloat size) {
    if (!clamp_size(size, kMinPointSize, kMaxPointSize, point_size_)) return set_error(GL_INVALID_VALUE);
    requested_point_size_ = size;
}

void Context::line_width(GLfloat width) {
    if (!clamp_size(width, kMinLineWidth, kMaxLineWidth, line_width_)) return set_error(GL_INVALID_VALUE);
    requested_line_width_ = width;
}

void Context::shade_model(GLenum mode) {
    if (mode == GL_FLAT) shade_model_ = ShadeModel::Flat;
    else if (mode == GL_SMOOTH) shade_model_ = ShadeModel::Smooth;
    else set_error(GL_INVALID_ENUM);
}

void Context::set_capability(GLenum cap, bool on) {
    if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + kMaxLights) { lights_[cap - GL_LIGHT0].enabled = on; return; }
    if (cap >= GL_CLIP_PLANE0 && cap < GL_CLIP_PLANE0 + kMaxClipPlanes) {
        clip_planes_[cap - GL_CLIP_PLANE0].enabled = on;
        return;
    }
    switch (cap) {
        case GL_LIGHTING: lighting_ = on; break;
        case GL_CULL_FACE: cull_ = on; break;
        case GL_DEPTH_TEST: depth_test_ = on; break;
        case GL_BLEND: blend_ = on; break;
        case GL_NORMALIZE: normalize_ = on; break;
        case GL_RESCALE_NORMAL: rescale_ = on; break;
        case GL_COLOR_MATERIAL:
            color_material_ = on;
            if (on) color(current_color_);  // GL: the material tracks the current color at once
            break;
        case GL_DITHER: dither_ = on; break;
        case GL_STENCIL_TEST: stencil_test_ = on; break;
        case GL_COLOR_LOGIC_OP: color_logic_op_ = on; break;
        case GL_POLYGON_OFFSET_FILL: polygon_offset_fill_ = on; break;
        case GL_MULTISAMPLE: multisample_ = on; break;
        case GL_SAMPLE_ALPHA_TO_COVERAGE: sample_alpha_to_coverage_ = on; break;
        case GL_SAMPLE_ALPHA_TO_ONE: sample_alpha_to_one_ = on; break;
        case GL_SAMPLE_COVERAGE: sample_coverage_ = on; break;
        case GL_POINT_SMOOTH: point_smooth_ = on; break;
        case GL_LINE_SMOOTH: line_smooth_ = on; break;
        case GL_POINT_SPRITE_OES: point_sprite_ = on; break;
        case GL_TEXTURE_2D: texture_2d_ = on; break;
        case GL_FOG: fog_.enabled = on; break;
        case GL_ALPHA_TEST: alpha_test_.enabled = on; break;
        case GL_SCISSOR_TEST: scissor_.enabled = on; break;
        default: set_error(GL_INVALID_ENUM);
    }
}

GLboolean Context::is_enabled(GLenum cap) {
    if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + kMaxLights) return lights_[cap - GL_LIGHT0].enabled;
    if (cap >= GL_CLIP_PLANE0 && cap < GL_CLIP_PLANE0 + kMaxClipPlanes) return clip_planes_[cap - GL_CLIP_PLANE0].enabled;
    switch (cap) {
        case GL_LIGHTING: return lighting_;
        case GL_CULL_FACE: return cull_;
        case GL_DEPTH_TEST: return depth_test_;
        case GL_BLEND: return blend_;
        case GL_NORMALIZE: return normalize_;
        case GL_RESCALE_NORMAL: return rescale_;
        case GL_COLOR_MATERIAL: return color_material_;
        case GL_DITHER: return dither_;
        case GL_STENCIL_TEST: return stencil_test_;
        case GL_COLOR_LOGIC_OP: return color_logic_op_;
        case GL_POLYGON_OFFSET_FILL: return polygon_offset_fill_;
        case GL_MULTISAMPLE: return multisample_;
        case GL_SAMPLE_ALPHA_TO_COVERAGE: return sample_alpha_to_coverage_;
        case GL_SAMPLE_ALPHA_TO_ONE: return sample_alpha_to_one_;
        case GL_SAMPLE_COVERAGE: return sample_coverage_;
        case GL_POINT_SMOOTH: return point_smooth_;
        case GL_LINE_SMOOTH: return line_smooth_;
        case GL_POINT_SPRITE_OES: return point_sprite_;
        case GL_POINT_SIZE_ARRAY_OES: return point_size_array_.enabled;
        case GL_FOG: return fog_.enabled;
        case GL_ALPHA_TEST: return alpha_test_.enabled;
        case GL_SCISSOR_TEST: return scissor_.enabled;
        case GL_VERTEX_ARRAY: return vertex_array_.enabled;
        case GL_NORMAL_ARRAY: return normal_array_.enabled;
        case GL_COLOR_ARRAY: return color_array_.enabled;
        case GL_TEXTURE_2D: return texture_2d_;
        case GL_TEXTURE_COORD_ARRAY: return texcoord_array_.enabled;
        default: set_error(GL_INVALID_ENUM); return GL_FALSE;
    }
}

void Context::front_face(GLenum mode) {
    if (mode == GL_CCW) front_face_ = FrontFace::CCW;
    else if (mode == GL_CW) front_face_ = FrontFace::CW;
    else set_error(GL_INVALID_ENUM);
}

void Context::cull_face(GLenum mode) {
    if (mode == GL_BACK) cull_mode_ = CullFace::Back;
    else if (mode == GL_FRONT) cull_mode_ = CullFace::Front;
    else if (mode == GL_FRONT_AND_BACK) cull_mode_ = CullFace::FrontAndBack;
    else set_error(GL_INVALID_ENUM);
}

void Context::clip_plane(GLenum plane, const GLfloat* eq) {
    if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + kMaxClipPlanes) return set_error(GL_INVALID_ENUM);
    ClipPlaneState& c = clip_planes_[plane - GL_CLIP_PLANE0];
    c.object_plane = vec4_of(eq);
    c.modelview = modelview_.back();
}

void Context::depth_func(GLenum func) {
    if (!compare_func(func, depth_func_)) set_error(GL_INVALID_ENUM);
}

namespace {

bool is_blend_factor(GLenum f, bool source) {
    switch (f) {
        case GL_ZERO: case GL_ONE: case GL_SRC_ALPHA: case GL_ONE_MINUS_SRC_ALPHA: case GL_DST_ALPHA:
        case GL_ONE_MINUS_DST_ALPHA: return true;
        case GL_DST_COLOR: case GL_ONE_MINUS_DST_COLOR: case GL_SRC_ALPHA_SATURATE: return source;
        case GL_SRC_COLOR: case GL_ONE_MINUS_SRC_COLOR: return !source;
        default: return false;
    }
}

}  // namespace

BlendFactor blend_factor_of(GLenum f) {
    switch (f) {
        case GL_ZERO: return BlendFactor::Zero;
        case GL_SRC_COLOR: return BlendFactor::SrcColor;
        case GL_ONE_MINUS_SRC_COLOR: return BlendFactor::OneMinusSrcColor;
        case GL_DST_COLOR: return BlendFactor::DstColor;
        case GL_ONE_MINUS_DST_COLOR: return BlendFactor::OneMinusDstColor;
        case GL_SRC_ALPHA: return BlendFactor::SrcAlpha;
        case GL_ONE_MINUS_SRC_ALPHA: return BlendFactor::OneMinusSrcAlpha;
        case GL_DST_ALPHA: return BlendFactor::DstAlpha;
        case GL_ONE_MINUS_DST_ALPHA: return BlendFactor::OneMinusDstAlpha;
        case GL_SRC_ALPHA_SATURATE: return BlendFactor::SrcAlphaSaturate;
        default: return BlendFactor::One;
    }
}

StencilOp stencil_op_of(GLenum op) {
    switch (op) {
        case GL_ZERO: return StencilOp::Zero;
        case GL_REPLACE: return StencilOp::Replace;
        case GL_INCR: return StencilOp::Incr;
        case GL_DECR: return StencilOp::Decr;
        case GL_INVERT: return StencilOp::Invert;
        default: return StencilOp::Keep;
    }
}

void Context::blend_func(GLenum src, GLenum dst) {
    if (!is_blend_factor(src, true) || !is_blend_factor(dst, false)) return set_error(GL_INVALID_ENUM);
    blend_src_ = src;
    blend_dst_ = dst;
    // The engine's specialized modes for the common pairs, its generic one for the others.
    if (src == GL_SRC_ALPHA && dst == GL_ONE_MINUS_SRC_ALPHA) blend_mode_ = BlendMode::Alpha;
    else if (src == GL_ONE && dst == GL_ONE) blend_mode_ = BlendMode::Add;
    else if (src == GL_ONE && dst == GL_ZERO) blend_mode_ = BlendMode::None;
    else blend_mode_ = BlendMode::Factors;
}

void Context::clear(GLbitfield mask) {
    if (mask & ~GLbitfield(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT))
        return set_error(GL_INVALID_VALUE);
    if (!mask || !target_) return;
    const bool whole = !scissor_.enabled || (scissor_.x <= 0 && scissor_.y <= 0 &&
                       std::int64_t(scissor_.x) + scissor_.width >= target_->width() &&
                       std::int64_t(scissor_.y) + scissor_.height >= target_->height());
    // The engine's frame clear clears every buffer, unmasked: only when GL asks
    // for exactly that; any other clear is a masked quad.
    const bool all_color = (mask & GL_COLOR_BUFFER_BIT) && color_mask_ == std::array<bool, 4>{true, true, true, true};
    const bool all_depth = !target_->depth() || ((mask & GL_DEPTH_BUFFER_BIT) && depth_write_);
    const bool all_stencil = !target_->stencil() || ((mask & GL_STENCIL_BUFFER_BIT) && (stencil_write_mask_ & 0xFF) == 0xFF);
    if (!whole || !all_color || !all_depth || !all_stencil) return masked_clear(mask);
    if (!pending_->frame.draws.empty()) submit_pending();
    Frame& f = pending_->frame;
    f.clear = true;
    f.clear_color = clear_color_;
    f.clear_depth = clear_depth_;
    f.clear_stencil = std::uint8_t(clear_stencil_ & 0xFF);  // GL: masked to the buffer's bits
}

// GL clears only the scissor box, through the color, depth and stencil
// write masks: a quad over the framebuffer at the clear depth, drawn in the
// box with those masks.
void Context::masked_clear(GLbitfield mask) {
    auto storage = std::make_unique<DrawStorage>();
    const float z = 2.0f * clear_depth_ - 1.0f;  // window depth (z + 1) / 2: the clear depth
    storage->positions = {{-1, -1, z, 1}, {1, -1, z, 1}, {1, 1, z, 1}, {-1, 1, z, 1}};
    storage->indices = {0, 1, 2, 0, 2, 3};
    Draw d;
    d.mesh.positions = storage->positions.data();
    d.mesh.vertex_count = storage->positions.size();
    d.mesh.indices = storage->indices.data();
    d.mesh.index_count = storage->indices.size();
    d.state.lighting = false;
    const bool color = (mask & GL_COLOR_BUFFER_BIT) != 0;
    d.state.color = clear_color_;
    d.state.color_mask = color ? ColorMask{color_mask_[0], color_mask_[1], color_mask_[2], color_mask_[3]}
                               : ColorMask{false, false, false, false};
    d.state.depth_test = true;
    d.state.depth_func = CompareFunc::Always;
    d.state.depth_write = (mask & GL_DEPTH_BUFFER_BIT) != 0 && depth_write_;
    if (mask & GL_STENCIL_BUFFER_BIT)
        d.state.stencil = Stencil{true, CompareFunc::Always, clear_stencil_ & 0xFF, 0xFF,
                                  std::uint8_t(stencil_write_mask_ & 0xFF), StencilOp::Replace, StencilOp::Replace,
                                  StencilOp::Replace};
    d.state.scissor = scissor_;
    pending_->frame.draws.push_back(d);
    pending_->storage.push_back(std::move(storage));
}

void Context::color(const glm::vec4& c) {
    current_color_ = c;
    if (color_material_) front_.ambient = front_.diffuse = back_.ambient = back_.diffuse = c;
}

void Context::client_state(GLenum array, bool on) {
    switch (array) {
        case GL_VERTEX_ARRAY: vertex_array_.enabled = on; break;
        case GL_NORMAL_ARRAY: normal_array_.enabled = on; break;
        case GL_COLOR_ARRAY: color_array_.enabled = on; break;
        case GL_TEXTURE_COORD_ARRAY: texcoord_array_.enabled = on; break;
        case GL_POINT_SIZE_ARRAY_OES: point_size_array_.enabled = on; break;
        default: set_error(GL_INVALID_ENUM);
    }
}

void Context::fog(GLenum pname, const GLfloat* p, int count) {
    switch (pname) {
        case GL_FOG_MODE: {
            const float m = p[0];
            if (m == float(GL_LINEAR)) fog_.mode = FogMode::Linear;
            else if (m == float(GL_EXP)) fog_.mode = FogMode::Exp;
            else if (m == float(GL_EXP2)) fog_.mode = FogMode::Exp2;
            else set_error(GL_INVALID_ENUM);
            return;
        }
        case GL_FOG_DENSITY:
            if (!(p[0] >= 0.0f) || !std::isfinite(p[0])) return set_error(GL_INVALID_VALUE);
            fog_.density = p[0];
            return;
        case GL_FOG_START:
        case GL_FOG_END:
            // GL leaves infinities undefined; the engine needs finite values.
            if (!std::isfinite(p[0])) return set_error(GL_INVALID_VALUE);
            (pname == GL_FOG_START ? fog_.start : fog_.end) = p[0];
            return;
        case GL_FOG_COLOR:
            if (count == 1) return set_error(GL_INVALID_ENUM);  // glFogf takes scalars only
            for (int k = 0; k < 4; ++k)
                if (std::isnan(p[k])) return set_error(GL_INVALID_VALUE);
            fog_.color = glm::clamp(vec4_of(p), 0.0f, 1.0f);
            return;
        default: return set_error(GL_INVALID_ENUM);
    }
}

void Context::alpha_func(GLenum func, GLfloat ref) {
    CompareFunc f;
    if (!compare_func(func, f)) return set_error(GL_INVALID_ENUM);
    alpha_test_.func = f;
    alpha_test_.ref = std::isnan(ref) ? 0.0f : std::clamp(ref, 0.0f, 1.0f);  // GL clamps ref to [0, 1]
}

void Context::scissor(GLint x, GLint y, GLsizei w, GLsizei h) {
    if (w < 0 || h < 0) return set_error(GL_INVALID_VALUE);
    scissor_.x = x;
    scissor_.y = y;
    scissor_.width = w;
    scissor_.height = h;
}

DrawState Context::current_state() const {
    DrawState s;
    s.model = modelview_.back();  // view stays identity: V * M == M exactly
    s.projection = projection_.back();
    s.front_material = front_;
    s.back_material = back_;
    s.light_model = light_model_;
    for (const LightState& l : lights_)
        if (l.enabled) s.lights[s.light_count++] = l.light;
    s.lighting = lighting_;
    s.color_material = color_material_;
    s.color = current_color_;
    s.shade_model = shade_model_;
    s.normalize = normalize_ ? NormalizeMode::Normalize : rescale_ ? NormalizeMode::Rescale : NormalizeMode::None;
    s.cull_face = cull_ ? cull_mode_ : CullFace::None;
    s.front_face = front_face_;
    for (const ClipPlaneState& c : clip_planes_) {
        if (!c.enabled) continue;
        // GL fixes the plane in eye space when it is given; DrawState takes it in
        // the draw's object space. Unchanged modelview (the usual case): as given.
        glm::vec4 p = c.object_plane;
        if (!same_matrix(c.modelview, s.model)) {
            const glm::vec4 eye = glm::transpose(glm::inverse(c.modelview)) * c.object_plane;
            p = glm::transpose(s.model) * eye;
        }
        s.clip_planes[s.clip_plane_count++] = p;
    }
    s.depth_test = depth_test_;
    s.depth_func = depth_func_;
    s.depth_write = depth_write_;
    s.blend = blend_ ? blend_mode_ : BlendMode::None;
    s.blend_src = blend_factor_of(blend_src_);
    s.blend_dst = blend_factor_of(blend_dst_);
    s.fog = fog_;
    s.alpha_test = alpha_test_;
    s.scissor = scissor_;
    if (!target_ || viewport_[0] != 0 || viewport_[1] != 0 || viewport_[2] != target_->width() ||
        viewport_[3] != target_->height() || depth_range_[0] != 0.0f || depth_range_[1] != 1.0f)
        s.viewport = Viewport{viewport_[0], viewport_[1], viewport_[2], viewport_[3], depth_range_[0], depth_range_[1]};
    s.color_mask = ColorMask{color_mask_[0], color_mask_[1], color_mask_[2], color_mask_[3]};
    s.logic_op_enabled = color_logic_op_;
    s.logic_op = LogicOp(logic_op_ - GL_CLEAR);  // GL's order is tessera's
    // GL lists no error for non-finite offsets; the engine needs finite ones
    // (glGet still returns the values as given).
    const auto finite = [](float v) { return std::isnan(v) ? 0.0f : std::clamp(v, -FLT_MAX, FLT_MAX); };
    s.polygon_offset = PolygonOffset{polygon_offset_fill_, finite(polygon_offset_factor_), finite(polygon_offset_units_)};
    if (stencil_test_) {
        CompareFunc f = CompareFunc::Always;
        compare_func(stencil_func_, f);
        s.stencil = Stencil{true, f, stencil_ref_, std::uint8_t(stencil_value_mask_ & 0xFF),
                            std::uint8_t(stencil_write_mask_ & 0xFF), stencil_op_of(stencil_fail_),
                            stencil_op_of(stencil_zfail_), stencil_op_of(stencil_zpass_)};
    }
    s.point_size = point_size_;
    s.line_width = line_width_;
    return s;
}

bool Context::record(GLenum mode, std::unique_ptr<DrawStorage> storage) {
    Draw d;
    switch (mode) {
        case GL_TRIANGLES: d.mesh.primitive = Primitive::Triangles; break;
        case GL_TRIANGLE_STRIP: d.mesh.primitive = Primitive::TriangleStrip; break;
        case GL_TRIANGLE_FAN: d.mesh.primitive = Primitive::TriangleFan; break;
        case GL_POINTS: d.mesh.primitive = Primitive::Points; break;
        case GL_LINES: d.mesh.primitive = Primitive::Lines; break;
        case GL_LINE_STRIP: d.mesh.primitive = Primitive::LineStrip; break;
        case GL_LINE_LOOP: d.mesh.primitive = Primitive::LineLoop; break;
        default: set_error(GL_INVALID_ENUM); return false;
    }
    d.mesh.positions = storage->positions.data();
    d.mesh.vertex_count = storage->positions.size();
    d.mesh.normals = storage->normals.empty() ? nullptr : storage->normals.data();
    d.mesh.colors = storage->colors.empty() ? nullptr : storage->colors.data();
    if (!storage->indices.empty()) {
        d.mesh.indices = storage->indices.data();
        d.mesh.index_count = storage->indices.size();
    }
    d.state = current_state();
    // Non-finite matrices (glScalef(inf), a singular glFrustum's overflow...)
    // make GL's result undefined; the engine refuses them with the whole
    // frame, so tessera draws nothing for such a draw.
    if (!all_finite(d.state.model) || !all_finite(d.state.projection)) return false;
    if (draw_window_quad_) {
        d.state.model = d.state.projection = glm::mat4(1.0f);
        d.state.lighting = false;
        d.state.clip_plane_count = 0;
        d.state.cull_face = CullFace::None;
        d.state.viewport = Viewport{};  // window coordinates: the whole framebuffer
    }
    if (texture_2d_) {
        // An incomplete texture draws as if texturing were off (GL ES 1.1 3.8.10).
        TextureObject& tex = *bound_texture_;
        storage->texture = tex.complete_texture();
        if (storage->texture) {
            TextureUnit& u = d.state.texture_unit;
            u.texture = storage->texture.get();
            u.min_filter = tex.min_filter;
            u.mag_filter = tex.mag_filter;
            u.wrap_s = tex.wrap_s;
            u.wrap_t = tex.wrap_t;
            u.env = tex_env_;
            u.env_color = tex_env_color_;
            d.mesh.texcoords = storage->texcoords.data();
        }
    }
    // Storage first: if the second push_back throws (out of memory), no
    // recorded draw points into freed arrays.
    pending_->storage.push_back(std::move(storage));
    pending_->frame.draws.push_back(d);
    return true;
}

void Context::submit_pending() {
    if (pending_->frame.draws.empty() && !pending_->frame.clear) return;
    if (!target_) {  // no framebuffer: draws and clears have nowhere to go
        pending_ = std::make_unique<PendingFrame>();
        pending_->frame.clear = false;
        return;
    }
    try {
        pending_->fence = device_.submit(pending_->frame, *target_);
        in_flight_.push_back(std::move(pending_));
    } catch (const tessera::Error&) {
        set_error(GL_INVALID_OPERATION);
    }
    pending_ = std::make_unique<PendingFrame>();
    pending_->frame.clear = false;
    reclaim(false);
}

void Context::reclaim(bool wait_all) {
    while (!in_flight_.empty() && (wait_all || in_flight_.front()->fence.ready())) {
        // A frame fails only for want of memory (its arguments were checked
        // at submit); it is done either way, so it leaves the queue.
        try {
            in_flight_.front()->fence.wait();
        } catch (...) {
            set_error(GL_OUT_OF_MEMORY);
        }
        in_flight_.pop_front();
    }
}

void Context::flush() { submit_pending(); }

void Context::gen_textures(GLsizei n, GLuint* names) {
    if (n < 0) return set_error(GL_INVALID_VALUE);
    if (names) share_->textures.gen(n, names);
}

void Context::delete_textures(GLsizei n, const GLuint* names) {
    if (n < 0) return set_error(GL_INVALID_VALUE);
    if (!names) return;
    for (GLsizei i = 0; i < n; ++i) {
        if (names[i] == 0) continue;  // silently ignored, as GL does
        share_->textures.remove(names[i]);  // frames in flight keep their Texture (DrawStorage)
        if (bound_texture_name_ == names[i]) {  // GL: deleting a bound texture binds 0
            bound_texture_name_ = 0;
            bound_texture_ = default_texture_;
        }
    }
}

void Context::bind_texture(GLenum target, GLuint name) {
    if (target != GL_TEXTURE_2D) return set_error(GL_INVALID_ENUM);
    bound_texture_name_ = name;
    bound_texture_ = name == 0 ? default_texture_ : share_->textures.get_or_create(name);
}

void Context::pixel_store(GLenum pname, GLint param) {
    if (pname != GL_UNPACK_ALIGNMENT && pname != GL_PACK_ALIGNMENT) return set_error(GL_INVALID_ENUM);
    if (param != 1 && param != 2 && param != 4 && param != 8) return set_error(GL_INVALID_VALUE);
    (pname == GL_UNPACK_ALIGNMENT ? unpack_alignment_ : pack_alignment_) = param;
}

void Context::tex_image_2d(GLenum target, GLint level, GLint internalformat, GLsizei width, GLsizei height,
                           GLint border, GLenum format, GLenum type, const void* pixels) {
    if (target != GL_TEXTURE_2D) return set_error(GL_INVALID_ENUM);
    TextureFormat tf;
    if (!texture_format_of(format, tf)) return set_error(GL_INVALID_ENUM);
    if (type != GL_UNSIGNED_BYTE && type != GL_UNSIGNED_SHORT_5_6_5 && type != GL_UNSIGNED_SHORT_4_4_4_4 &&
        type != GL_UNSIGNED_SHORT_5_5_5_1)
        return set_error(GL_INVALID_ENUM);
    TextureFormat internal;
    if (!texture_format_of(GLenum(internalformat), internal)) return set_error(GL_INVALID_VALUE);
    if (level < 0 || level > kMaxTextureLevel || width < 0 || height < 0 || border != 0)
        return set_error(GL_INVALID_VALUE);
    if (width > Texture::kMaxSize || height > Texture::kMaxSize) return set_error(GL_INVALID_VALUE);
    if (GLenum(internalformat) != format || !texel_type_matches(format, type))
        return set_error(GL_INVALID_OPERATION);  // GL ES: internalformat == format
    define_level(level, width, height, tf, unpack_texels(format, type, width, height, unpack_alignment_, pixels));
}

void Context::define_level(GLint level, int width, int height, TextureFormat format, std::vector<std::uint8_t> rgba) {
    TextureObject& tex = *bound_texture_;
    if (tex.levels.size() <= std::size_t(level)) tex.levels.resize(std::size_t(level) + 1);
    TextureObject::Image& img = tex.levels[std::size_t(level)];
    img.defined = width > 0 && height > 0;
    img.width = width;
    img.height = height;
    img.format = format;
    img.rgba = std::move(rgba);
    tex.built_valid = false;
}

void Context::tex_parameter(GLenum target, GLenum pname, GLfloat param) {
    if (target != GL_TEXTURE_2D) return set_error(GL_INVALID_ENUM);
    TextureObject& tex = *bound_texture_;
    const GLenum v = GLenum(GLint(param));
    switch (pname) {
        case GL_TEXTURE_MIN_FILTER:
            switch (v) {
                case GL_NEAREST: tex.min_filter = TextureFilter::Nearest; break;
                case GL_LINEAR: tex.min_filter = TextureFilter::Linear; break;
                case GL_NEAREST_MIPMAP_NEAREST: tex.min_filter = TextureFilter::NearestMipmapNearest; break;
                case GL_LINEAR_MIPMAP_NEAREST: tex.min_filter = TextureFilter::LinearMipmapNearest; break;
                case GL_NEAREST_MIPMAP_LINEAR: tex.min_filter = TextureFilter::NearestMipmapLinear; break;
                case GL_LINEAR_MIPMAP_LINEAR: tex.min_filter = TextureFilter::LinearMipmapLinear; break;
                default: return set_error(GL_INVALID_ENUM);
            }
            break;
        case GL_TEXTURE_MAG_FILTER:
            if (v == GL_NEAREST) tex.mag_filter = TextureFilter::Nearest;
            else if (v == GL_LINEAR) tex.mag_filter = TextureFilter::Linear;
            else return set_error(GL_INVALID_ENUM);
            break;
        case GL_TEXTURE_WRAP_S:
        case GL_TEXTURE_WRAP_T: {
            TextureWrap w;
            if (v == GL_REPEAT) w = TextureWrap::Repeat;
            else if (v == GL_CLAMP_TO_EDGE) w = TextureWrap::ClampToEdge;
            else return set_error(GL_INVALID_ENUM);
            (pname == GL_TEXTURE_WRAP_S ? tex.wrap_s : tex.wrap_t) = w;
            break;
        }
        case GL_GENERATE_MIPMAP:
            if (v != GL_TRUE && v != GL_FALSE) return set_error(GL_INVALID_ENUM);
            tex.generate_mipmap = v == GL_TRUE;
            break;
        default: return set_error(GL_INVALID_ENUM);
    }
    tex.built_valid = false;  // completeness depends on the filter
}

void Context::tex_env(GLenum target, GLenum pname, const GLfloat* p, int count) {
    if (target == GL_POINT_SPRITE_OES) {  // stored: point sprites are not drawn yet (README)
        if (pname != GL_COORD_REPLACE_OES) return set_error(GL_INVALID_ENUM);
        if (p[0] != 0.0f && p[0] != 1.0f) return set_error(GL_INVALID_VALUE);
        coord_replace_ = p[0] != 0.0f;
        return;
    }
    if (target != GL_TEXTURE_ENV) return set_error(GL_INVALID_ENUM);
    if (pname == GL_TEXTURE_ENV_COLOR) {
        if (count != 4) return set_error(GL_INVALID_ENUM);  // a vector: glTexEnvfv only
        tex_env_color_ = glm::clamp(vec4_of(p), 0.0f, 1.0f);
        return;
    }
    if (pname != GL_TEXTURE_ENV_MODE) return set_error(GL_INVALID_ENUM);
    switch (GLenum(GLint(p[0]))) {
        case GL_MODULATE: tex_env_ = TextureEnv::Modulate; break;
        case GL_REPLACE: tex_env_ = TextureEnv::Replace; break;
        case GL_DECAL: tex_env_ = TextureEnv::Decal; break;
        case GL_ADD: tex_env_ = TextureEnv::Add; break;
        case GL_BLEND: tex_env_ = TextureEnv::Blend; break;
        default: return set_error(GL_INVALID_ENUM);
    }
}

void Context::finish() {
    submit_pending();
    reclaim(true);
}

}  // namespace tessera::gles1
