// The specialized vertex kernels ("variants") and the draws each one can
// shade: ONE table, read by the selection in every ISA copy of
// shade_vertices and by vertex_kernel_name, so the name a frame reports is
// the kernel that ran.
//
// A variant is lighting.h compiled for a set of VertexFeature bits (code for
// the others compiles away) and a light count bound. Order matters: the
// selection takes the FIRST entry that covers the draw, so cheaper variants
// come first and the generic one, which covers everything, last. Keep the
// list short: each entry is compiled once per instruction set.
#pragma once

#include "vertex/vertex_uniforms.h"

namespace tessera::detail {

struct VertexVariant {
    const char* name;
    unsigned features;  // VertexFeature bits compiled in
    int max_lights;     // draws with at most this many lights (a compile-time bound)
};

inline constexpr unsigned kVariantClip = kFeatureClipPlanes;  // clip planes cost nothing when unused
inline constexpr VertexVariant kVertexVariants[] = {
    {"unlit", kVariantClip, 0},
    {"directional_diffuse_1", kFeatureLighting | kVariantClip, 1},
    {"directional_diffuse", kFeatureLighting | kVariantClip, kMaxLights},
    {"directional_specular", kFeatureLighting | kFeatureSpecular | kVariantClip, kMaxLights},
    {"point_specular", kFeatureLighting | kFeatureSpecular | kFeaturePointLights | kVariantClip, kMaxLights},
    {"phong_varyings", kFeatureLighting | kFeaturePhong | kVariantClip, kMaxLights},  // ShadeModel::Phong
    {"generic", kFeaturesGeneric, kMaxLights},
};
inline constexpr int kVertexVariantCount = int(sizeof(kVertexVariants) / sizeof(kVertexVariants[0]));
inline constexpr int kGenericVertexVariant = kVertexVariantCount - 1;
static_assert(kVertexVariants[kGenericVertexVariant].features == kFeaturesGeneric &&
                  kVertexVariants[kGenericVertexVariant].max_lights == kMaxLights,
              "the last variant must cover every draw");

// Index in kVertexVariants of the variant that shades u: the first whose
// features include u.features and whose max_lights >= u.light_count, or the
// generic one when u.force_generic. Not inline: baseline code (in
// vertex_kernels.cpp) that the ISA copies call once per shade_vertices call,
// so no ISA translation unit emits a copy of it (isa_namespace.h).
int vertex_variant_index(const VertexUniforms& u);

}  // namespace tessera::detail
