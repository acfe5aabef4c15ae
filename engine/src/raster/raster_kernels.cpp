#include "raster/raster_kernels.h"

#include "framebuffer/pixel_formats.h"

namespace tessera::detail {

PixelState pixel_state_of(const DrawSetup& d, bool has_depth_buffer, bool has_stencil_buffer) {
    PixelState ps;
    ps.smooth = d.shade_model != ShadeModel::Flat;  // Phong interpolates the unlit colors
    ps.perspective = !d.affine;
    ps.depth_test = d.depth_test && has_depth_buffer;  // no depth buffer: the test always passes, nothing is written
    ps.depth_write = d.depth_write;
    ps.depth_func = d.depth_func;
    ps.blend = d.blend;
    if (d.blend == BlendMode::Factors) {
        ps.blend_src = d.blend_src;
        ps.blend_dst = d.blend_dst;
    }
    const ColorMask& cm = d.color_mask;
    ps.color_write_mask = (cm.r ? 0xFFu : 0u) | (cm.g ? 0xFF00u : 0u) | (cm.b ? 0xFF0000u : 0u) | (cm.a ? 0xFF000000u : 0u);
    ps.logic_op = d.logic_op_enabled;
    ps.logic_op_mode = d.logic_op;
    if (d.stencil.enabled && has_stencil_buffer) {
        ps.stencil.enabled = true;
        ps.stencil.func = d.stencil.func;
        ps.stencil.ref = d.stencil.ref;
        ps.stencil.value_mask = d.stencil.value_mask;
        ps.stencil.write_mask = d.stencil.write_mask;
        ps.stencil.fail = d.stencil.fail;
        ps.stencil.depth_fail = d.stencil.depth_fail;
        ps.stencil.pass = d.stencil.pass;
    }
    ps.varying_count = d.varyings.count;
    if (d.fog.enabled) {
        ps.fog.enabled = true;
        ps.fog.mode = d.fog.mode;
        for (int k = 0; k < 4; ++k) ps.fog.color[k] = d.fog.color[k];
        ps.fog.density = d.fog.density;
        ps.fog.start = d.fog.start;
        ps.fog.end = d.fog.end;
        ps.fog.slot = d.varyings.slot[kVaryingFogDepth];
    }
    if (d.sampler) {
        ps.texture.sampler = d.sampler;
        ps.texture.slot_s = d.varyings.slot[kVaryingTexS];
        ps.texture.slot_t = d.varyings.slot[kVaryingTexT];
    }
    if (d.alpha_test.enabled) {
        ps.alpha_test.enabled = true;
        ps.alpha_test.func = d.alpha_test.func;
        ps.alpha_test.ref = float_to_unorm8(d.alpha_test.ref);
    }
    if (d.phong) {
        ps.phong.uniforms = d.phong;
        ps.phong.slot = d.varyings.slot[kVaryingNormalX];  // the six kinds are consecutive (shaded_vertices.h)
    }
    return ps;
}

KernelVariant kernel_variant(const PixelState& ps, bool generic) {
    KernelVariant v;
    if (generic || ps.needs_generic()) {
        v.generic = true;
        return v;
    }
    v.smooth = ps.smooth;
    v.perspective = ps.smooth && ps.perspective;
    v.blend = ps.blend;
    v.fog = ps.fog.enabled;
    v.alpha_test = ps.alpha_test.enabled;
    if (ps.phong.uniforms) {
        v.phong = true;
        v.perspective = true;  // varyings divide by q anyway (q = 1 with affine interpolation)
        v.fog = v.alpha_test = false;  // read at run time, and texturing too
        v.depth = DepthVariant::Runtime;
        return v;
    }
    v.texture = ps.texture.sampler != nullptr;
    if (v.fog || v.alpha_test || v.texture) v.depth = DepthVariant::Runtime;
    else if (!ps.depth_test) v.depth = DepthVariant::Off;
    else if (ps.depth_write && ps.depth_func == CompareFunc::Less) v.depth = DepthVariant::LessWrite;
    else if (ps.depth_write && ps.depth_func == CompareFunc::LEqual) v.depth = DepthVariant::LEqualWrite;
    else v.depth = DepthVariant::Runtime;
    return v;
}

std::string raster_kernel_name(const PixelState& ps, bool generic) {
    const KernelVariant v = kernel_variant(ps, generic);
    if (v.generic) {
        // The stages that chose the generic kernel, for --stats.
        std::string s = "raster=generic";
        if (!generic) {
            if (ps.blend == BlendMode::Factors) s += "/blend_factors";
            if (ps.color_write_mask != 0xFFFFFFFFu) s += "/color_mask";
            if (ps.logic_op) s += "/logic_op";
            if (ps.stencil.enabled) s += "/stencil";
        }
        return s;
    }
    std::string s = v.phong         ? "raster=phong"
                    : !v.smooth     ? "raster=flat"
                    : v.perspective ? "raster=smooth"
                                    : "raster=smooth_affine";
    switch (v.depth) {
        case DepthVariant::Off: s += "/depth_off"; break;
        case DepthVariant::LessWrite: s += "/depth_less_write"; break;
        case DepthVariant::LEqualWrite: s += "/depth_lequal_write"; break;
        case DepthVariant::Runtime: s += "/depth_runtime"; break;
    }
    switch (v.blend) {
        case BlendMode::None: s += "/blend_none"; break;
        case BlendMode::Alpha: s += "/blend_alpha"; break;
        case BlendMode::Add: s += "/blend_add"; break;
        case BlendMode::Factors: s += "/blend_factors"; break;
    }
    if (v.texture || (v.phong && ps.texture.sampler)) s += "/texture";
    if (v.fog || (v.phong && ps.fog.enabled)) {
        switch (ps.fog.mode) {
            case FogMode::Linear: s += "/fog_linear"; break;
            case FogMode::Exp: s += "/fog_exp"; break;
            case FogMode::Exp2: s += "/fog_exp2"; break;
        }
    }
    if (v.alpha_test || (v.phong && ps.alpha_test.enabled)) s += "/alpha_test";
    return s;
}

DrawTrianglesFn select_draw_triangles(SimdLevel level, const PixelState& ps, bool generic) {
    const KernelVariant v = kernel_variant(ps, generic);
    if (level == SimdLevel::Auto) level = detect_simd_level();
    switch (level) {
        case SimdLevel::AVX512: return isa_avx512::select_draw_triangles(v);
        case SimdLevel::AVX2: return isa_avx2::select_draw_triangles(v);
        case SimdLevel::SSE4: return isa_sse4::select_draw_triangles(v);
        case SimdLevel::Scalar:
        case SimdLevel::Auto: break;
    }
    return isa_scalar::select_draw_triangles(v);
}

}  // namespace tessera::detail
