// Per-pixel Phong shading (ShadeModel::Phong, tessera's extension): THE
// lighting equation of vertex/lighting.h, the same template, evaluated per
// pixel on the raster's lanes from the eye-space normal and eye position
// (P / w) that the vertex stage wrote as varyings and the rasterizer
// interpolates perspective-correctly. The color planes of a Phong draw hold
// the vertex color before lighting (what color_material reads); lighting
// then clamps as at a vertex. Exact math (DeviceOptions' fast_rsqrt and
// fast_pow apply to the vertex stage only).
// Include ONLY from *.isa.cpp files (it uses TESSERA_ISA_NS's Lanes).
#pragma once

#include "raster/pixel_varyings.h"
#include "raster/raster_kernels.h"
#include "vertex/lighting.h"

namespace tessera::detail::TESSERA_ISA_NS {

// Lights the pixels of one lane group. c: in, the interpolated vertex color
// (unclamped); out, the lit color of the face, clamped to [0, 1]. A back
// face (kTriangleBackFace: two-sided lighting) takes -n and the back
// material; only then is the back side computed.
inline void phong_shade(const PixelPhong& ph, const PixelVaryings& pv, bool back_face, Lanes::F c[4]) {
    using V = SimdFloat;  // lighting.h runs on simd/ lanes
    const VertexUniforms& u = *ph.uniforms;
    auto at = [&](int k) { return V(pv.at(ph.slot + k)); };  // normal x, y, z, then P x, y, z
    Vec3<V> n{at(0), at(1), at(2)};
    // Interpolation shortens unit normals between the vertices; the
    // normalize mode says whether they are made unit again (Rescale is
    // linear, so the vertex stage's rescaling carries over).
    if (u.normalize == NormalizeMode::Normalize) n = normalize_with<ExactMath>(n);
    const Vec3<V> P{at(3), at(4), at(5)};
    const Vec4<V> color{V(c[0]), V(c[1]), V(c[2]), V(c[3])};
    Vec4<V> front, back;
    if (back_face) {
        light_vertices<kFeaturesGeneric, kMaxLights, ExactMath>(u, P, n, color, front, back);
        front = back;
    } else {
        light_vertices<kFeaturesGeneric & ~kFeatureTwoSided, kMaxLights, ExactMath>(u, P, n, color, front, back);
    }
    c[0] = front.x.v;
    c[1] = front.y.v;
    c[2] = front.z.v;
    c[3] = front.w.v;
}

}  // namespace tessera::detail::TESSERA_ISA_NS
