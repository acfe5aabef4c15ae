// Texture sampling and the texture environment (OpenGL ES 1.1 3.8 and
// 3.9.2), written once over the float lane type V of simd/ (vfloat1/4/8):
// the tile kernels instantiate it with their lanes, the unit tests with
// vfloat1 against a double reference.
//
// Per fragment: lambda (the level of detail) from the derivatives of
// (s * width, t * height), computed by the caller once per 2x2 pixel quad
// (quad_lambda); magnification where lambda <= c (SamplerUniforms::
// lambda_switch), else the min filter: nearest or bilinear in level 0, or in
// the mip level(s) lambda selects, two levels blended by lambda's fraction
// for *_MIPMAP_LINEAR. Weights are exact floats (no 8-bit weights); wrap is
// repeat or clamp-to-edge per direction. Every step is one IEEE float
// operation per lane in a fixed order (no FMA), so all SIMD widths give the
// same bits.
#pragma once

#include "texture/sampler_uniforms.h"

#include <tessera/simd/math.h>

#include <cstdint>

namespace tessera::detail {

// log2(x) for a level of detail: simd::log2 with unfused multiply-adds (the
// same bits at every SIMD width, so every level draws the same pixels), x
// first clamped to the positive normal floats (0, subnormals and NaN on x86
// operand order give about -126, +inf about 128), so lambda stays finite.
template <class V>
V texture_log2(V x) {
    x = max(x, V(1.17549435e-38f));
    x = min(x, V(3.40282347e+38f));
    return simd::log2<V, simd::UnfusedMulAdd>(x);
}

// Lambda of the quad whose pixels (x0, y0), (x0 + 1, y0), (x0, y0 + 1) have
// texture coordinates (s00, t00), (s10, t10), (s01, t01): log2 of rho, the
// larger length of the texel-space derivative along x and along y
// (OpenGL ES 1.1 3.8.7, the exact form, with differences over the quad).
template <class V>
V quad_lambda(const SamplerUniforms& u, V s00, V t00, V s10, V t10, V s01, V t01) {
    const V w(u.width), h(u.height);
    const V dudx = (s10 - s00) * w, dvdx = (t10 - t00) * h;
    const V dudy = (s01 - s00) * w, dvdy = (t01 - t00) * h;
    const V rho2 = max(dudx * dudx + dvdx * dvdx, dudy * dudy + dvdy * dvdy);
    return V(0.5f) * texture_log2(rho2);
}

// Whether the result depends on lambda at all (else callers may pass 0).
inline bool needs_lambda(const SamplerUniforms& u) { return u.mipmapped || u.filters == TexelFilters::Mixed; }

namespace texture_impl {

template <class V>
[[gnu::always_inline]] inline void unpack(typename V::int_type texel, V out[4]) {
    using I = typename V::int_type;
    out[0] = to_float(texel & I(255));
    out[1] = to_float(shr_logical(texel, 8) & I(255));
    out[2] = to_float(shr_logical(texel, 16) & I(255));
    out[3] = to_float(shr_logical(texel, 24));
}

// Texel index of a nearest sample along one direction of a level of size n.
template <class V>
[[gnu::always_inline]] inline typename V::int_type nearest_index(V s, V fn, typename V::int_type n, TextureWrap wrap) {
    using I = typename V::int_type;
    I i;
    if (wrap == TextureWrap::Repeat) {
        i = trunc_to_int(floor((s - floor(s)) * fn));  // in [0, n]: s just below an integer rounds up to n
        i = select(cmp_ge(i, n), i - n, i);
    } else {
        i = trunc_to_int(floor(min(max(s * fn, V(-1.0f)), fn)));
    }
    return min(max(i, I(0)), n - I(1));  // also catches NaN coordinates
}

// The two texel indices and the weight of the second along one direction of
// a linear sample; `offset` is 0.5 for linear lanes, 0 for nearest lanes of
// a mixed sample (whose weight the caller zeroes: then i0 is the nearest texel).
template <class V>
[[gnu::always_inline]] inline void linear_indices(V s, V fn, typename V::int_type n, TextureWrap wrap, V offset, typename V::int_type& i0,
                    typename V::int_type& i1, V& weight) {
    using I = typename V::int_type;
    V x;
    if (wrap == TextureWrap::Repeat) x = (s - floor(s)) * fn - offset;
    else x = min(max(s * fn - offset, V(-1.0f)), fn);
    const V xf = floor(x);
    weight = x - xf;
    i0 = trunc_to_int(xf);
    i1 = i0 + I(1);
    if (wrap == TextureWrap::Repeat) {
        i0 = select(cmp_lt(i0, I(0)), i0 + n, select(cmp_ge(i0, n), i0 - n, i0));
        i1 = select(cmp_ge(i1, n), i1 - n, i1);
    }
    const I last = n - I(1);
    i0 = min(max(i0, I(0)), last);
    i1 = min(max(i1, I(0)), last);
}

template <class V>
[[gnu::always_inline]] inline V lerp(V a, V b, V w) {
    return a + w * (b - a);
}

// Samples level `level` (per lane) at (s, t): out in 0..255 per channel.
// `linear` (per lane) chooses bilinear over nearest when filters is Mixed.
// Level0: every lane samples level 0 (no mipmaps, or all magnified), so
// the level's size and offset are constants instead of three gathers.
template <TexelFilters Filters, bool Level0 = false, class V>
[[gnu::always_inline]] inline void sample_level(const SamplerUniforms& u, typename V::int_type level, V s, V t,
                                                typename V::mask_type linear, V out[4]) {
    using I = typename V::int_type;
    I w, h, base;
    if constexpr (Level0) {
        (void)level;
        w = I(u.level_width[0]);
        h = I(u.level_height[0]);
        base = I(0);
    } else {
        w = gather(u.level_width, level);
        h = gather(u.level_height, level);
        base = gather(u.level_offset, level);
    }
    const V fw = to_float(w), fh = to_float(h);
    if constexpr (Filters == TexelFilters::NearestOnly) {
        (void)linear;
        const I x = nearest_index(s, fw, w, u.wrap_s), y = nearest_index(t, fh, h, u.wrap_t);
        unpack(gather(u.texels, base + y * w + x), out);
    } else {
        V offset(0.5f);
        if constexpr (Filters == TexelFilters::Mixed) offset = select(linear, V(0.5f), V(0.0f));
        I x0, x1, y0, y1;
        V a, b;
        linear_indices(s, fw, w, u.wrap_s, offset, x0, x1, a);
        linear_indices(t, fh, h, u.wrap_t, offset, y0, y1, b);
        if constexpr (Filters == TexelFilters::Mixed) {
            a = select(linear, a, V(0.0f));
            b = select(linear, b, V(0.0f));
        }
        const I row0 = base + y0 * w, row1 = base + y1 * w;
        V t00[4], t10[4], t01[4], t11[4];
        unpack(gather(u.texels, row0 + x0), t00);
        unpack(gather(u.texels, row0 + x1), t10);
        unpack(gather(u.texels, row1 + x0), t01);
        unpack(gather(u.texels, row1 + x1), t11);
        for (int k = 0; k < 4; ++k) out[k] = lerp(lerp(t00[k], t10[k], a), lerp(t01[k], t11[k], a), b);
    }
}

template <TexelFilters Filters, class V>
[[gnu::always_inline]] inline void sample(const SamplerUniforms& u, V s, V t, V lambda, V rgba[4]) {
    using I = typename V::int_type;
    using M = typename V::mask_type;
    const M minified = cmp_gt(lambda, V(u.lambda_switch));  // NaN: magnified
    const M linear = u.min_texel_linear == u.mag_texel_linear ? M(u.mag_texel_linear)
                     : u.min_texel_linear                      ? minified
                                                               : ~minified;
    if (!u.mipmapped || none(minified)) {
        sample_level<Filters, true>(u, I(0), s, t, linear, rgba);
    } else {
        const V lc = min(max(lambda, V(0.0f)), V(float(u.max_level)));
        I level;
        V frac(0.0f);
        if (u.mip_linear) {
            const V lf = floor(lc);
            level = trunc_to_int(lf);
            frac = select(minified, lc - lf, V(0.0f));  // 0 at and beyond the last level
        } else {
            // d = 0 for lambda <= 1/2, else ceil(lambda + 1/2) - 1 (3.8.8).
            const V d = max(V(0.0f) - floor(V(-0.5f) - lc) - V(1.0f), V(0.0f));
            level = trunc_to_int(min(d, V(float(u.max_level))));
        }
        level = select(minified, level, I(0));
        sample_level<Filters>(u, level, s, t, linear, rgba);
        const M blend = cmp_gt(frac, V(0.0f));
        if (any(blend)) {
            V upper[4];
            sample_level<Filters>(u, min(level + I(1), I(u.max_level)), s, t, linear, upper);
            for (int k = 0; k < 4; ++k) rgba[k] = lerp(rgba[k], upper[k], frac);
        }
    }
    const V scale(1.0f / 255.0f);
    for (int k = 0; k < 4; ++k) rgba[k] = rgba[k] * scale;
}

}  // namespace texture_impl

// The filtered texture color (RGBA in [0,1]) at (s, t) with level of
// detail `lambda` (from quad_lambda; ignored unless needs_lambda(u)).
template <class V>
[[gnu::always_inline]] inline void sample_texture(const SamplerUniforms& u, V s, V t, V lambda, V rgba[4]) {
    switch (u.filters) {
        case TexelFilters::NearestOnly: texture_impl::sample<TexelFilters::NearestOnly>(u, s, t, lambda, rgba); break;
        case TexelFilters::LinearOnly: texture_impl::sample<TexelFilters::LinearOnly>(u, s, t, lambda, rgba); break;
        case TexelFilters::Mixed: texture_impl::sample<TexelFilters::Mixed>(u, s, t, lambda, rgba); break;
    }
}

// The texture environment (OpenGL ES 1.1 table 3.15, RGBA rows; without
// texture alpha the fragment keeps its alpha, without texture color its
// color): `color` (the lit or unlit fragment color in [0,1]) is replaced
// by the result. Mixes are written as lerps, as Mesa's fixed-function
// shaders write them.
template <class V>
[[gnu::always_inline]] inline void apply_texture_env(const SamplerUniforms& u, const V tex[4], V color[4]) {
    V out[4];
    switch (u.env) {
        case TextureEnv::Modulate:
            for (int k = 0; k < 4; ++k) out[k] = color[k] * tex[k];
            break;
        case TextureEnv::Replace:
            for (int k = 0; k < 4; ++k) out[k] = tex[k];
            break;
        case TextureEnv::Decal:
            for (int k = 0; k < 3; ++k) out[k] = texture_impl::lerp(color[k], tex[k], tex[3]);
            out[3] = color[3];
            break;
        case TextureEnv::Add:
            for (int k = 0; k < 3; ++k) out[k] = min(color[k] + tex[k], V(1.0f));
            out[3] = color[3] * tex[3];
            break;
        case TextureEnv::Blend:
            for (int k = 0; k < 3; ++k) out[k] = texture_impl::lerp(color[k], V(u.env_color[k]), tex[k]);
            out[3] = color[3] * tex[3];
            break;
    }
    if (u.texture_has_color)
        for (int k = 0; k < 3; ++k) color[k] = out[k];
    if (u.texture_has_alpha) color[3] = out[3];
}

}  // namespace tessera::detail
