// THE lighting equation of pipeline.md section 2, written once over the lane
// type (vfloat1/4/8, and vdouble1 for a precise reference), structure of
// arrays: one call lights V::width vertices.
//
//   I = e + a*I_a + sum_i att_i * spot_i * ( a*I_ai + d*I_di * max(n.l_i, 0)
//                                            + f_i * s*I_si * max(n.h_i, 0)^shininess )
//
// F is a set of VertexFeature bits (vertex_uniforms.h): code for a feature
// that is not in F compiles away (`if constexpr` through `enabled`); a
// feature in F is still decided at run time from the uniforms, so
// kFeaturesGeneric runs every draw.
//
// M is the math policy (LightingMath): how 1/sqrt and pow are computed.
// ExactMath is the spec's; the fast ones are DeviceOptions' speed knobs.
//
// Never NaN or inf for finite inputs: zero and tiny vectors normalize to
// zero, attenuation denominators are clamped to >= FLT_MIN, pow results
// above FLT_MAX saturate (so 0 * pow stays 0) and below 2^-64 are 0
// (lighting_pow), and each step of a light's contribution is clamped to
// +-FLT_MAX (so sums never meet inf - inf).
// Non-finite inputs propagate (or give 0); nothing traps.
#pragma once

#include "vertex/lane_vec.h"
#include "vertex/vertex_uniforms.h"

#include <cfloat>

namespace tessera::detail {
inline namespace TESSERA_SIMD_ISA_NS {

constexpr bool compiled(unsigned features, unsigned bit) { return (features & bit) != 0; }

template <class V>
inline V lighting_pow(V x, V y);
template <class V>
inline V lighting_pow_fast(V x, V y);

// The math policy. Exact: correctly rounded sqrt and division, math.h's pow.
// Fast (DeviceOptions::fast_rsqrt, fast_pow): the rsqrt instruction, with or
// without one Newton-Raphson step y (3/2 - x/2 y^2) (unfused, so the levels
// that share the instruction agree bit for bit), and math.h's short pow.
template <FastRsqrt R = FastRsqrt::Off, bool FastPow = false>
struct LightingMath {
    static constexpr FastRsqrt rsqrt_mode = R;
    template <class V>
    static V inv_sqrt(V x) {
        if constexpr (R == FastRsqrt::Off) {
            return rsqrt(x);
        } else {
            const V y = rsqrt_approx(x);
            if constexpr (R == FastRsqrt::Raw) return y;
            else return y * (V(1.5f) - (V(0.5f) * x) * (y * y));
        }
    }
    template <class V>
    static V power(V x, V y) {
        if constexpr (FastPow) return lighting_pow_fast(x, y);
        else return lighting_pow(x, y);
    }
};
using ExactMath = LightingMath<>;

// v / |v| or zero, as normalize_or_zero (lane_vec.h), 1/sqrt from M (for
// ExactMath the very same operations).
template <class M, class V>
inline Vec3<V> normalize_with(const Vec3<V>& v) {
    const V len2 = dot(v, v);
    const V s = select(cmp_ge(len2, V(FLT_MIN)) & is_finite(len2), M::inv_sqrt(len2), V(0.0f));
    return v * s;
}

// Eye-space normal: the normal matrix, then the normalize mode of section 1.
template <unsigned F, class M = ExactMath, class V>
inline Vec3<V> eye_normal(const VertexUniforms& u, const Vec3<V>& n_object) {
    const Vec3<V> n = transform3(floats(u.normal_matrix), n_object);
    switch (u.normalize) {
        case NormalizeMode::None: return n;
        case NormalizeMode::Rescale: return n * V(u.rescale);
        case NormalizeMode::Normalize: return normalize_with<M>(n);
    }
    return n;
}

template <class V>
inline V clamp_finite(V x) {
    using T = typename V::value_type;
    constexpr T kMax = sizeof(T) == sizeof(float) ? T(FLT_MAX) : T(DBL_MAX);
    return clamp(x, V(-kMax), V(kMax));
}

template <class V>
inline V clamp01(V x) {
    return clamp(x, V(0.0f), V(1.0f));
}

// The colors of lighting off: the vertex color, clamped (section 2).
template <class V>
inline Vec4<V> unlit_color(const Vec4<V>& color) {
    return {clamp01(color.x), clamp01(color.y), clamp01(color.z), clamp01(color.w)};
}

// x^y (x >= 0, y >= 0) for the specular and spot factors: math.h's pow,
// except that results below 2^-64 are 0. Such factors are invisible (colors
// are in [0,1], in steps of 1/255) but would make exp2 and every product
// after it work on subnormal floats, which x86 cores handle with a slow
// assist per operation (3 point lights with specular ran at half speed:
// most n.h are near 0 or negative). NaN still propagates (max returns its
// second operand for NaN).
template <class V>
inline V lighting_pow(V x, V y) {
    constexpr float kLog2Min = -64.0f;
    const V t = y * log2(x);  // x = 0: -inf (or NaN for y = 0, replaced below)
    const V r = select(cmp_lt(t, V(kLog2Min)), V(0.0f), exp2(max(V(kLog2Min), t)));
    return select(cmp_eq(y, V(0.0f)), V(1.0f), r);  // 0^0 = 1
}

// The same with math.h's short log2 and exp2 (fast_pow): x <= 0 gives 0
// (log2_fast has no -inf), and 0^0 = 1.
template <class V>
inline V lighting_pow_fast(V x, V y) {
    constexpr float kLog2Min = -64.0f;
    const V t = y * log2_fast(x);
    const V r = select(cmp_lt(t, V(kLog2Min)) | cmp_le(x, V(0.0f)), V(0.0f), exp2_fast(max(V(kLog2Min), t)));
    return select(cmp_eq(y, V(0.0f)), V(1.0f), r);
}

// Whether variant F reads the eye position P (otherwise the caller may skip it).
constexpr bool needs_eye_position(unsigned features) {
    return compiled(features, kFeaturePointLights) || compiled(features, kFeatureLocalViewer);
}

// Lights V::width vertices: P their eye positions (divided by w; unused
// unless needs_eye_position(F)), n their eye normals (from eye_normal),
// color their vertex colors (or the current color; used by color_material).
// Writes front, and back when two-sided (u.two_sided and F has
// kFeatureTwoSided); clamped to [0,1]. MaxLights bounds u.light_count at
// compile time (a variant for one light has no loop).
template <unsigned F, int MaxLights = kMaxLights, class M = ExactMath, class V>
inline void light_vertices(const VertexUniforms& u, const Vec3<V>& P, const Vec3<V>& n, const Vec4<V>& color,
                           Vec4<V>& front, Vec4<V>& back) {
    const bool color_material = compiled(F, kFeatureColorMaterial) && u.color_material;
    const bool two_sided = compiled(F, kFeatureTwoSided) && u.two_sided;
    const bool local_viewer = compiled(F, kFeatureLocalViewer) && u.local_viewer;
    const V zero(0.0f);
    const Vec3<V> rgb_color{color.x, color.y, color.z};

    // e + a*I_a; with color_material a is the vertex color.
    Vec3<V> acc_front, acc_back;
    if (color_material) {
        const Vec3<V> ia{V(u.global_ambient.x), V(u.global_ambient.y), V(u.global_ambient.z)};
        auto scene = [&](const glm::vec4& e) {
            return Vec3<V>{fma(rgb_color.x, ia.x, V(e.x)), fma(rgb_color.y, ia.y, V(e.y)), fma(rgb_color.z, ia.z, V(e.z))};
        };
        acc_front = scene(u.front.emission);
        if (two_sided) acc_back = scene(u.back.emission);
    } else {
        acc_front = {V(u.front_scene_color.x), V(u.front_scene_color.y), V(u.front_scene_color.z)};
        if (two_sided) acc_back = {V(u.back_scene_color.x), V(u.back_scene_color.y), V(u.back_scene_color.z)};
    }

    Vec3<V> view{zero, zero, V(1.0f)};
    if (local_viewer) view = normalize_with<M>(-P);

    const int light_count = u.light_count < MaxLights ? u.light_count : MaxLights;
    for (int i = 0; i < light_count; ++i) {
        const LightUniforms& L = u.lights[i];
        const bool positional = compiled(F, kFeaturePointLights) && !L.directional;
        const bool spot = compiled(F, kFeatureSpot) && L.spot;
        const bool specular = compiled(F, kFeatureSpecular) && L.has_specular;

        // l, and att * spot (`scaled` says whether it is not simply 1).
        Vec3<V> l;
        V att_spot(1.0f);
        bool scaled = false;
        if (positional) {
            const Vec3<V> d = Vec3<V>{V(L.point.x), V(L.point.y), V(L.point.z)} - P;
            const V dist2 = dot(d, d);
            const auto resolvable = cmp_ge(dist2, V(FLT_MIN)) & is_finite(dist2);
            V dist;
            if constexpr (M::rsqrt_mode == FastRsqrt::Off) {
                dist = sqrt(dist2);
                l = d * select(resolvable, rcp(dist), zero);
            } else {
                // One approximate 1/sqrt for both; dist keeps sqrt's 0 and inf.
                const V inv = select(resolvable, M::inv_sqrt(dist2), zero);
                l = d * inv;
                dist = select(resolvable, dist2 * inv, select(cmp_lt(dist2, V(FLT_MIN)), zero, dist2));
            }
            if (L.attenuated) {
                const V denom = fma(V(L.attenuation.z), dist2, fma(V(L.attenuation.y), dist, V(L.attenuation.x)));
                att_spot = rcp(max(denom, V(FLT_MIN)));  // FLT_MIN: a light on the vertex with k_c = 0 stays finite
                scaled = true;
            }
        } else {
            l = {V(L.direction.x), V(L.direction.y), V(L.direction.z)};
        }
        if (spot) {
            const V cos_angle = -dot(l, Vec3<V>{V(L.spot_direction.x), V(L.spot_direction.y), V(L.spot_direction.z)});
            const V s = select(cmp_ge(cos_angle, V(L.spot_cos_cutoff)), M::power(max(cos_angle, zero), V(L.spot_exponent)), zero);
            att_spot = scaled ? att_spot * s : s;
            scaled = true;
        }

        const V n_dot_l = dot(n, l);
        V spec_front = zero, spec_back = zero;  // f_i * max(n.h, 0)^shininess
        if (specular) {
            Vec3<V> h;
            if (local_viewer || positional) h = normalize_with<M>(l + view);
            else h = {V(L.half_vector.x), V(L.half_vector.y), V(L.half_vector.z)};
            const V n_dot_h = dot(n, h);
            constexpr float kMax = FLT_MAX;
            spec_front = select(cmp_gt(n_dot_l, zero), min(V(kMax), M::power(max(n_dot_h, zero), V(u.front.shininess))), zero);
            if (two_sided)
                spec_back = select(cmp_lt(n_dot_l, zero), min(V(kMax), M::power(max(-n_dot_h, zero), V(u.back.shininess))), zero);
        }

        // One side: acc += att*spot * (ambient + diffuse * max(+-n.l, 0) + specular * f * pow).
        auto add_side = [&](Vec3<V>& acc, V diffuse_factor, V spec_factor, const glm::vec4& amb_product,
                            const glm::vec4& dif_product, const glm::vec4& spec_product) {
            const float* ap = floats(amb_product);
            const float* dp = floats(dif_product);
            const float* sp = floats(spec_product);
            const float* la = floats(L.ambient);
            const float* ld = floats(L.diffuse);
            V* out[3] = {&acc.x, &acc.y, &acc.z};
            const V* vc[3] = {&rgb_color.x, &rgb_color.y, &rgb_color.z};
            for (int c = 0; c < 3; ++c) {
                V ambient, diffuse;
                if (color_material) {
                    ambient = clamp_finite(*vc[c] * V(la[c]));
                    diffuse = clamp_finite(*vc[c] * V(ld[c]));
                } else {
                    ambient = V(ap[c]);
                    diffuse = V(dp[c]);
                }
                // Clamped after every step that can overflow (a huge unnormalized
                // normal, pow saturating at FLT_MAX, att up to 1/FLT_MIN), so that
                // no step meets inf - inf or 0 * inf.
                V term = clamp_finite(fma(diffuse, diffuse_factor, ambient));
                if (specular) term = clamp_finite(fma(V(sp[c]), spec_factor, term));
                if (scaled) term = clamp_finite(att_spot * term);
                *out[c] = *out[c] + term;
            }
        };
        add_side(acc_front, max(n_dot_l, zero), spec_front, L.front_ambient, L.front_diffuse, L.front_specular);
        if (two_sided)
            add_side(acc_back, max(-n_dot_l, zero), spec_back, L.back_ambient, L.back_diffuse, L.back_specular);
    }

    // Alpha: the material's diffuse alpha, or the vertex color's with color_material.
    front = {clamp01(acc_front.x), clamp01(acc_front.y), clamp01(acc_front.z),
             clamp01(color_material ? color.w : V(u.front.diffuse.w))};
    if (two_sided)
        back = {clamp01(acc_back.x), clamp01(acc_back.y), clamp01(acc_back.z),
                clamp01(color_material ? color.w : V(u.back.diffuse.w))};
}

}  // namespace TESSERA_SIMD_ISA_NS
}  // namespace tessera::detail
