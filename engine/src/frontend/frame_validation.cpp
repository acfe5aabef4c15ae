#include "frontend/frame_validation.h"

#include "setup/raster_limits.h"

#include <tessera/error.h>

#include <cmath>
#include <string>

namespace tessera::detail {

namespace {

// GL_MAX_VIEWPORT_DIMS: the largest framebuffer (the guard band's bounds
// assume no larger viewport).
constexpr int kMaxViewportDimension = int(kMaxViewport);

[[noreturn]] void fail(std::size_t draw, const std::string& what) {
    throw Error("draws[" + std::to_string(draw) + "]: " + what);
}

bool finite(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

// Viewport, depth range, blending, logic op, stencil and polygon offset.
void validate_framebuffer_state(std::size_t i, const DrawState& s) {
    const Viewport& v = s.viewport;
    const bool whole = v.width == -1 && v.height == -1;
    if (!whole && !(v.width >= 0 && v.width <= kMaxViewportDimension && v.height >= 0 &&
                    v.height <= kMaxViewportDimension))
        fail(i, "state.viewport size " + std::to_string(v.width) + "x" + std::to_string(v.height) +
                    ": width and height must both be -1 (the whole framebuffer) or in 0.." +
                    std::to_string(kMaxViewportDimension));
    if (!(v.depth_near >= 0.0f && v.depth_near <= 1.0f && v.depth_far >= 0.0f && v.depth_far <= 1.0f))
        fail(i, "state.viewport.depth_near and depth_far must be in [0, 1]");
    if (unsigned(s.blend) > unsigned(BlendMode::Factors)) fail(i, "state.blend is not a BlendMode");
    if (unsigned(s.blend_src) > unsigned(BlendFactor::SrcAlphaSaturate))
        fail(i, "state.blend_src is not a BlendFactor");
    if (unsigned(s.blend_dst) > unsigned(BlendFactor::SrcAlphaSaturate))
        fail(i, "state.blend_dst is not a BlendFactor");
    if (unsigned(s.logic_op) > unsigned(LogicOp::Set)) fail(i, "state.logic_op is not a LogicOp");
    const Stencil& st = s.stencil;
    if (unsigned(st.func) > unsigned(CompareFunc::Always)) fail(i, "state.stencil.func is not a CompareFunc");
    for (const StencilOp op : {st.fail, st.depth_fail, st.pass})
        if (unsigned(op) > unsigned(StencilOp::Invert))
            fail(i, "state.stencil.fail, depth_fail and pass must be StencilOp values");
    if (unsigned(s.depth_func) > unsigned(CompareFunc::Always)) fail(i, "state.depth_func is not a CompareFunc");
    if (!std::isfinite(s.polygon_offset.factor) || !std::isfinite(s.polygon_offset.units))
        fail(i, "state.polygon_offset.factor and units must be finite");
}

}  // namespace

void validate_frame(const Frame& frame, const Framebuffer& target) {
    if (!(frame.clear_depth >= 0.0f && frame.clear_depth <= 1.0f))
        throw Error("frame.clear_depth: must be in [0, 1]");
    (void)target;  // its size was validated when it was made
    for (std::size_t i = 0; i < frame.draws.size(); ++i) {
        const Mesh& m = frame.draws[i].mesh;
        const DrawState& s = frame.draws[i].state;
        if (m.vertex_count > 0 && !m.positions) fail(i, "mesh.positions is null");
        if (m.vertex_count > 0xFFFFFFFFu) fail(i, "mesh.vertex_count exceeds 2^32 - 1");
        if (m.indices) {
            for (std::size_t k = 0; k < m.index_count; ++k)
                if (m.indices[k] >= m.vertex_count)
                    fail(i, "mesh.indices[" + std::to_string(k) + "] = " + std::to_string(m.indices[k]) +
                                " is out of range (vertex_count " + std::to_string(m.vertex_count) + ")");
        } else if (m.index_count != 0) {
            fail(i, "mesh.index_count is set but mesh.indices is null");
        }
        if (s.light_count < 0 || s.light_count > kMaxLights)
            fail(i, "state.light_count must be in 0.." + std::to_string(kMaxLights));
        if (s.clip_plane_count < 0 || s.clip_plane_count > kMaxClipPlanes)
            fail(i, "state.clip_plane_count must be in 0.." + std::to_string(kMaxClipPlanes));
        if (static_cast<int>(m.primitive) > static_cast<int>(Primitive::LineLoop))
            fail(i, "mesh.primitive is not a Primitive value");
        if (!(s.point_size >= 1.0f && s.point_size <= 64.0f))  // also rejects NaN
            fail(i, "state.point_size must be a finite number in [1, 64]");
        if (!(s.line_width >= 1.0f && s.line_width <= 64.0f))
            fail(i, "state.line_width must be a finite number in [1, 64]");
        if (!finite(s.model) || !finite(s.view) || !finite(s.projection))
            fail(i, "state matrices must be finite");
        for (int l = 0; l < s.light_count; ++l) {
            const Light& light = s.lights[l];
            if (!(light.spot_cutoff == 180.0f || (light.spot_cutoff >= 0.0f && light.spot_cutoff <= 90.0f)))
                fail(i, "state.lights[" + std::to_string(l) + "].spot_cutoff must be 180 or in [0, 90]");
            if (!(light.spot_exponent >= 0.0f && light.spot_exponent <= 128.0f))
                fail(i, "state.lights[" + std::to_string(l) + "].spot_exponent must be in [0, 128]");
            // (0,0,0) is accepted: the denominator is clamped to FLT_MIN
            // (pipeline.md 2). The scene format rejects it; GL does not.
            const glm::vec3 a = light.attenuation;
            if (!(a.x >= 0.0f && a.y >= 0.0f && a.z >= 0.0f) || !std::isfinite(a.x + a.y + a.z))
                fail(i, "state.lights[" + std::to_string(l) + "].attenuation must be finite and >= 0");
        }
        const TextureUnit& tu = s.texture_unit;
        if (tu.texture && !m.texcoords && m.vertex_count > 0)
            fail(i, "state.texture_unit.texture is set but mesh.texcoords is null (a textured draw needs texture coordinates)");
        if (tu.mag_filter != TextureFilter::Nearest && tu.mag_filter != TextureFilter::Linear)
            fail(i, "state.texture_unit.mag_filter must be Nearest or Linear");
        if (!std::isfinite(tu.env_color.r + tu.env_color.g + tu.env_color.b + tu.env_color.a))
            fail(i, "state.texture_unit.env_color must be finite");
        if (s.fog.enabled) {
            if (!(s.fog.density >= 0.0f) || !std::isfinite(s.fog.density))
                fail(i, "state.fog.density must be a finite number >= 0");
            if (!std::isfinite(s.fog.start) || !std::isfinite(s.fog.end))
                fail(i, "state.fog.start and state.fog.end must be finite");
            if (!std::isfinite(s.fog.color.r + s.fog.color.g + s.fog.color.b + s.fog.color.a))
                fail(i, "state.fog.color must be finite");
            if (unsigned(s.fog.mode) > unsigned(FogMode::Exp2)) fail(i, "state.fog.mode is not a FogMode");
        }
        if (s.alpha_test.enabled) {
            if (!(s.alpha_test.ref >= 0.0f && s.alpha_test.ref <= 1.0f))
                fail(i, "state.alpha_test.ref must be in [0, 1]");
            if (unsigned(s.alpha_test.func) > unsigned(CompareFunc::Always))
                fail(i, "state.alpha_test.func is not a CompareFunc");
        }
        if (s.scissor.enabled) {
            if (s.scissor.width < 0) fail(i, "state.scissor.width must be >= 0 (is " + std::to_string(s.scissor.width) + ")");
            if (s.scissor.height < 0)
                fail(i, "state.scissor.height must be >= 0 (is " + std::to_string(s.scissor.height) + ")");
        }
        validate_framebuffer_state(i, s);
        for (const Material* mat : {&s.front_material, &s.back_material})
            if (!(mat->shininess >= 0.0f) || !std::isfinite(mat->shininess))
                fail(i, "state material shininess must be a finite number >= 0");
    }
}

}  // namespace tessera::detail
