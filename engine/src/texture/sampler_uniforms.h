// What the tile kernels need to sample a draw's texture, made once per draw
// from its TextureUnit (texture_sampling.h does the sampling).
#pragma once

#include <tessera/texture.h>

#include <cstdint>

namespace tessera::detail {

inline constexpr int kMaxTextureLevels = 15;  // 16384 down to 1

// In-level filters of a draw: what the kernel must be able to do.
enum class TexelFilters : std::uint8_t { NearestOnly, LinearOnly, Mixed };

struct SamplerUniforms {
    // Levels as offsets into one array (all levels of a Texture are contiguous),
    // so that lanes at different levels gather from one base.
    const std::int32_t* texels = nullptr;  // level 0
    std::int32_t level_offset[16] = {};    // in texels from `texels`
    std::int32_t level_width[16] = {};
    std::int32_t level_height[16] = {};
    int max_level = 0;                     // level_count - 1
    float width = 1.0f, height = 1.0f;     // of level 0, for lambda

    TextureFilter min_filter = TextureFilter::NearestMipmapLinear;
    TextureFilter mag_filter = TextureFilter::Linear;
    TextureWrap wrap_s = TextureWrap::Repeat, wrap_t = TextureWrap::Repeat;
    TextureEnv env = TextureEnv::Modulate;
    float env_color[4] = {0, 0, 0, 0};  // clamped to [0,1]
    // Magnification when lambda <= lambda_switch (c of OpenGL ES 1.1 3.8.8).
    float lambda_switch = 0.0f;
    bool mipmapped = false;       // min_filter uses levels beyond 0
    bool mip_linear = false;      // *_MIPMAP_LINEAR
    bool min_texel_linear = false;  // the min filter's in-level filter is linear
    bool mag_texel_linear = true;
    TexelFilters filters = TexelFilters::LinearOnly;
    // Rows of the environment table by texture format: without alpha the
    // fragment keeps its alpha, without color its color.
    bool texture_has_color = true;
    bool texture_has_alpha = true;
};

inline bool is_mipmapped(TextureFilter f) { return f != TextureFilter::Nearest && f != TextureFilter::Linear; }

inline SamplerUniforms make_sampler_uniforms(const TextureUnit& unit) {
    SamplerUniforms u;
    const Texture& tex = *unit.texture;
    u.texels = reinterpret_cast<const std::int32_t*>(tex.level_texels(0));
    u.max_level = tex.level_count() - 1;
    for (int n = 0; n < 16; ++n) {
        const int l = n <= u.max_level ? n : u.max_level;  // clamped, so a gather with any lane's level is safe
        u.level_offset[n] = std::int32_t(tex.level_texels(l) - tex.level_texels(0));
        u.level_width[n] = tex.level_width(l);
        u.level_height[n] = tex.level_height(l);
    }
    u.width = float(tex.width());
    u.height = float(tex.height());
    u.min_filter = unit.min_filter;
    u.mag_filter = unit.mag_filter;
    u.wrap_s = unit.wrap_s;
    u.wrap_t = unit.wrap_t;
    u.env = unit.env;
    for (int k = 0; k < 4; ++k) {
        const float c = unit.env_color[k];
        u.env_color[k] = c > 0.0f ? (c < 1.0f ? c : 1.0f) : 0.0f;
    }
    using F = TextureFilter;
    u.lambda_switch = unit.mag_filter == F::Linear &&
                              (unit.min_filter == F::NearestMipmapNearest || unit.min_filter == F::NearestMipmapLinear)
                          ? 0.5f
                          : 0.0f;
    u.mipmapped = is_mipmapped(unit.min_filter);
    u.mip_linear = unit.min_filter == F::NearestMipmapLinear || unit.min_filter == F::LinearMipmapLinear;
    u.min_texel_linear =
        unit.min_filter == F::Linear || unit.min_filter == F::LinearMipmapNearest || unit.min_filter == F::LinearMipmapLinear;
    u.mag_texel_linear = unit.mag_filter == F::Linear;
    u.filters = u.min_texel_linear == u.mag_texel_linear
                    ? (u.mag_texel_linear ? TexelFilters::LinearOnly : TexelFilters::NearestOnly)
                    : TexelFilters::Mixed;
    const TextureFormat f = tex.format();
    u.texture_has_color = f != TextureFormat::Alpha;
    u.texture_has_alpha = f == TextureFormat::RGBA || f == TextureFormat::LuminanceAlpha || f == TextureFormat::Alpha;
    return u;
}

}  // namespace tessera::detail
