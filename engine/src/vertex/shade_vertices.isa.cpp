// The vertex-stage kernel, compiled once per instruction set (V::width = 16
// on AVX-512, 8 on AVX2, 4 on SSE4.1, 1 scalar): AoS attributes in, SoA
// ShadedVertices out, through the variant of vertex_variants.h that the
// draw's state selects and the math policy (lighting.h LightingMath) that
// DeviceOptions' fast_rsqrt and fast_pow select. The scalar copy also has the
// precise reference: the generic variant on double lanes.
//
// ODR safety: this file is compiled four times with different -m flags, so
// it calls no inline function that lives outside an ISA namespace (no STL,
// no glm functions: glm data is read through members and float pointers)
// and allocates nothing.
#include "vertex/lighting.h"
#include "vertex/vertex_kernels.h"
#include "vertex/vertex_variants.h"

#include <tessera/simd/isa_lanes.h>

namespace tessera::detail::TESSERA_ISA_NS {
namespace {

using VF = simd::isa_lanes::vfloat;

// AoS floats in, SoA floats out, for float lanes (V::width records) and
// for the double lanes of the reference (one record, rounded to float once).
template <class V>
constexpr bool kFloatLanes = sizeof(typename V::value_type) == sizeof(float);
template <class V>
void load4(const float* p, Vec4<V>& v) {
    if constexpr (kFloatLanes<V>) load_aos4(p, v.x, v.y, v.z, v.w);
    else v = {V(p[0]), V(p[1]), V(p[2]), V(p[3])};
}
template <class V>
void load3(const float* p, Vec3<V>& v) {
    if constexpr (kFloatLanes<V>) load_aos3(p, v.x, v.y, v.z);
    else v = {V(p[0]), V(p[1]), V(p[2])};
}
template <class V>
void put(float* p, V v) {
    if constexpr (kFloatLanes<V>) storeu(p, v);
    else *p = float(v.v);
}

// Eye-space kinds of varyings: they need eye = V * M * p.
constexpr std::uint32_t kEyeVaryings = (1u << kVaryingFogDepth) | (1u << kVaryingEyeX) | (1u << kVaryingEyeY) |
                                       (1u << kVaryingEyeZ);

// The batch's varyings (shaded_vertices.h) at index i. `eye` is valid when
// the layout has kEyeVaryings kinds. One store per used kind.
template <class V>
void write_varyings(const VaryingLayout& l, const Vec4<V>& eye, std::size_t i, ShadedVertices& out) {
    // Signed: |z_e| is not linear along an edge crossing the eye plane, z_e
    // is (clipping and interpolation keep it exact); the fog stage takes |.|.
    if (l.has(kVaryingFogDepth)) put(out.varying[l.slot[kVaryingFogDepth]] + i, eye.z / eye.w);
    if (l.has(kVaryingEyeX)) {  // Phong: P = eye / w, as the vertex lighting computes it
        const V inv_w = rcp(eye.w);
        put(out.varying[l.slot[kVaryingEyeX]] + i, eye.x * inv_w);
        put(out.varying[l.slot[kVaryingEyeY]] + i, eye.y * inv_w);
        put(out.varying[l.slot[kVaryingEyeZ]] + i, eye.z * inv_w);
    }
}

// V::width consecutive vertices: positions p[4N], normals nrm[3N] (or null:
// (0,0,1)), colors col[4N] (or null: the current color); outputs at index i.
template <unsigned F, int MaxLights, class M, class V>
void shade_batch(const VertexUniforms& u, const float* p, const float* nrm, const float* col, std::size_t i,
                 ShadedVertices& out) {
    Vec4<V> obj;
    load4(p, obj);
    const Vec4<V> clip = transform4(floats(u.mvp), obj);
    put(out.clip[0] + i, clip.x);
    put(out.clip[1] + i, clip.y);
    put(out.clip[2] + i, clip.z);
    put(out.clip[3] + i, clip.w);

    const bool lit = compiled(F, kFeatureLighting) && u.lighting;
    const int planes = compiled(F, kFeatureClipPlanes) ? u.clip_plane_count : 0;
    // Only read where computed below; obj instead of zeros keeps the
    // compiler from clearing it in memory (a rep stos per batch at AVX2).
    Vec4<V> eye = obj;
    const bool eye_varyings = (out.varyings.kinds & kEyeVaryings) != 0;
    if ((lit && needs_eye_position(F)) || planes > 0 || eye_varyings) eye = transform4(floats(u.modelview), obj);
    if (out.varyings.count > 0) write_varyings(out.varyings, eye, i, out);
    for (int j = 0; j < planes; ++j) put(out.clip_dist[j] + i, plane_distance(u.eye_clip_planes[j], eye));

    Vec4<V> color;
    if (col) load4(col, color);
    else color = splat<V>(u.current_color);

    Vec4<V> front, back;
    if (lit) {
        Vec3<V> n_object;
        if (nrm) load3(nrm, n_object);
        else n_object = {V(0.0f), V(0.0f), V(1.0f)};
        const Vec3<V> n = eye_normal<F, M>(u, n_object);
        if (compiled(F, kFeaturePhong) && u.phong) {
            // Per-pixel lighting (raster/pixel_phong.h): the eye normal goes
            // on as varyings (P did in write_varyings), the color unlit and
            // unclamped (color_material reads it per pixel); setup makes no
            // use of back colors (the raster lights back faces).
            const VaryingLayout& l = out.varyings;
            if (l.has(kVaryingNormalX)) {
                put(out.varying[l.slot[kVaryingNormalX]] + i, n.x);
                put(out.varying[l.slot[kVaryingNormalY]] + i, n.y);
                put(out.varying[l.slot[kVaryingNormalZ]] + i, n.z);
            }
            put(out.front[0] + i, color.x);
            put(out.front[1] + i, color.y);
            put(out.front[2] + i, color.z);
            put(out.front[3] + i, color.w);
            return;
        }
        Vec3<V> P{};
        if constexpr (needs_eye_position(F)) {
            const V inv_w = rcp(eye.w);  // lighting uses P / w (pipeline.md section 1)
            P = {eye.x * inv_w, eye.y * inv_w, eye.z * inv_w};
        }
        light_vertices<F, MaxLights, M>(u, P, n, color, front, back);
        if (compiled(F, kFeatureTwoSided) && u.two_sided && out.back[0]) {
            put(out.back[0] + i, back.x);
            put(out.back[1] + i, back.y);
            put(out.back[2] + i, back.z);
            put(out.back[3] + i, back.w);
        }
    } else {
        front = unlit_color(color);
    }
    put(out.front[0] + i, front.x);
    put(out.front[1] + i, front.y);
    put(out.front[2] + i, front.z);
    put(out.front[3] + i, front.w);
}

template <unsigned F, int MaxLights, class M, class V = VF>
void shade_range(const VertexUniforms& u, const VertexInput& in, std::size_t first, std::size_t count,
                 ShadedVertices& out) {
    const float* positions = reinterpret_cast<const float*>(in.positions);
    const float* normals = reinterpret_cast<const float*>(in.normals);
    const float* colors = reinterpret_cast<const float*>(in.colors);
    constexpr int N = V::width;
    const std::size_t end = first + count;
    std::size_t i = first;
    for (; i + N <= end; i += N)
        shade_batch<F, MaxLights, M, V>(u, positions + 4 * i, normals ? normals + 3 * i : nullptr,
                                        colors ? colors + 4 * i : nullptr, i, out);
    if (i == end) return;

    // Tail: the inputs are the caller's arrays, not padded, so copy the last
    // vertices into a full batch (padding with harmless values) and store
    // whole vectors: the outputs are padded (shaded_vertices.h).
    const std::size_t rest = end - i;
    alignas(64) float tail_p[4 * N], tail_n[3 * N], tail_c[4 * N];
    for (std::size_t k = 0; k < std::size_t(N); ++k) {
        const bool real = k < rest;
        for (int c = 0; c < 4; ++c) tail_p[4 * k + c] = real ? positions[4 * (i + k) + c] : (c == 3 ? 1.0f : 0.0f);
        for (int c = 0; c < 3; ++c) tail_n[3 * k + c] = real && normals ? normals[3 * (i + k) + c] : (c == 2 ? 1.0f : 0.0f);
        for (int c = 0; c < 4; ++c) tail_c[4 * k + c] = real && colors ? colors[4 * (i + k) + c] : 1.0f;
    }
    shade_batch<F, MaxLights, M, V>(u, tail_p, normals ? tail_n : nullptr, colors ? tail_c : nullptr, i, out);
}

// kVertexVariants[I] compiled for this instruction set with math policy
// LightingMath<R, P>, reduced to what the variant uses (an unlit variant has
// no 1/sqrt, one without specular or spot no pow), so equal kernels are
// compiled once.
template <int I, FastRsqrt R, bool P>
void shade_variant(const VertexUniforms& u, const VertexInput& in, std::size_t first, std::size_t count,
                   ShadedVertices& out) {
    constexpr unsigned F = kVertexVariants[I].features;
    constexpr FastRsqrt r = compiled(F, kFeatureLighting) ? R : FastRsqrt::Off;
    constexpr bool p = compiled(F, kFeatureSpecular) || compiled(F, kFeatureSpot) ? P : false;
    shade_range<F, kVertexVariants[I].max_lights, LightingMath<r, p>>(u, in, first, count, out);
}
// Indexed by vertex_math_index.
template <int I>
constexpr ShadeVerticesFn kMathVariants[kVertexMathCount] = {
    &shade_variant<I, FastRsqrt::Off, false>,        &shade_variant<I, FastRsqrt::Off, true>,
    &shade_variant<I, FastRsqrt::NewtonStep, false>, &shade_variant<I, FastRsqrt::NewtonStep, true>,
    &shade_variant<I, FastRsqrt::Raw, false>,        &shade_variant<I, FastRsqrt::Raw, true>};
constexpr const ShadeVerticesFn* kShadeVariants[] = {kMathVariants<0>, kMathVariants<1>, kMathVariants<2>,
                                                     kMathVariants<3>, kMathVariants<4>, kMathVariants<5>,
                                                     kMathVariants<6>};
static_assert(sizeof(kShadeVariants) / sizeof(kShadeVariants[0]) == kVertexVariantCount,
              "one entry per kVertexVariants entry");

}  // namespace

void shade_vertices(const VertexUniforms& u, const VertexInput& in, std::size_t first, std::size_t count,
                    ShadedVertices& out) {
    if (count == 0) return;
    kShadeVariants[vertex_variant_index(u)][vertex_math_index(u)](u, in, first, count, out);
}

#if TESSERA_ISA_LEVEL == 1
void shade_vertices_double(const VertexUniforms& u, const VertexInput& in, std::size_t first, std::size_t count,
                           ShadedVertices& out) {
    if (count == 0) return;
    shade_range<kFeaturesGeneric, kMaxLights, ExactMath, simd::vdouble1>(u, in, first, count, out);
}
#endif

}  // namespace tessera::detail::TESSERA_ISA_NS
