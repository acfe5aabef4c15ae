// The specialized vertex kernels (vertex_variants.h): the state of a draw
// selects the first variant that covers it, vertex_kernel_name reports that
// variant, and every variant gives bit for bit what the generic kernel gives
// on the draws it covers (the arithmetic is the same; only code for unused
// features is compiled away).
#include "vertex_test_support.h"

#include "vertex/varyings.h"
#include "vertex/vertex_variants.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <string>

namespace tessera::test {
namespace {

using detail::kGenericVertexVariant;
using detail::kVertexVariantCount;
using detail::kVertexVariants;

// A random draw made to fit variant `target` (the selection may still pick
// an earlier, cheaper one that also covers it).
DrawState random_state_for(Random& r, int target) {
    DrawState s = random_state(r);
    const unsigned f = kVertexVariants[target].features;
    if (!(f & detail::kFeatureLighting)) s.lighting = false;
    // Phong draws all go to phong_varyings: the generic target gets none.
    const bool phong = (f & detail::kFeaturePhong) && target != kGenericVertexVariant;
    s.shade_model = phong ? ShadeModel::Phong : ShadeModel::Smooth;
    if (!(f & detail::kFeatureLocalViewer)) s.light_model.local_viewer = false;
    if (!(f & detail::kFeatureTwoSided)) s.light_model.two_sided = false;
    if (!(f & detail::kFeatureColorMaterial)) s.color_material = false;
    s.light_count = 1 + r.below(kVertexVariants[target].max_lights > 0 ? kVertexVariants[target].max_lights : 1);
    for (int i = 0; i < s.light_count; ++i) {
        Light& l = s.lights[std::size_t(i)];
        if (!(f & detail::kFeatureSpot)) l.spot_cutoff = 180.0f;
        if (!(f & detail::kFeaturePointLights)) l.position.w = 0.0f;
        if (!(f & detail::kFeatureSpecular)) l.specular = {0, 0, 0, 1};
        if ((f & detail::kFeaturePointLights) && r.coin(0.3)) l.attenuation = {1, 0, 0};  // unattenuated point light
    }
    return s;
}

OutputBuffers shade_uniforms(const KernelCopy& k, const VertexUniforms& u, const DrawState& s, const Mesh& m) {
    OutputBuffers b(m.positions.size(), s.lighting && s.light_model.two_sided, s.clip_plane_count,
                    detail::varying_layout_of(s));
    k.shade(u, m.input(), 0, m.positions.size(), b.out);
    return b;
}

TEST(VertexVariants, EveryVariantIsBitIdenticalToTheGenericKernelOnTheDrawsItCovers) {
    int hits[kVertexVariantCount] = {};
    for (unsigned seed = 0; seed < 1200; ++seed) {
        Random r(seed);
        const int target = int(seed % unsigned(kVertexVariantCount));
        const DrawState s = random_state_for(r, target);
        const Mesh m = random_mesh(r, 1 + std::size_t(r.below(50)), r.coin(0.9), r.coin(0.5));
        VertexUniforms u = detail::make_vertex_uniforms(s);
        const int chosen = detail::vertex_variant_index(u);
        ASSERT_LE(chosen, target) << "seed " << seed << ": a draw made for " << kVertexVariants[target].name
                                  << " went to " << kVertexVariants[chosen].name;
        ++hits[chosen];
        if (chosen == kGenericVertexVariant) continue;
        VertexUniforms forced = u;
        forced.force_generic = true;
        ASSERT_EQ(detail::vertex_variant_index(forced), kGenericVertexVariant);
        for (const KernelCopy& k : kKernelCopies) {
            if (!cpu_runs(k)) continue;
            const OutputBuffers variant = shade_uniforms(k, u, s, m), generic = shade_uniforms(k, forced, s, m);
            ASSERT_TRUE(variant.guard_intact());
            for (std::size_t a = 0; a < variant.arrays.size(); ++a)
                ASSERT_EQ(std::memcmp(variant.arrays[a].data(), generic.arrays[a].data(),
                                      m.positions.size() * sizeof(float)),
                          0)
                    << k.name << " " << kVertexVariants[chosen].name << " seed " << seed << " array " << a;
        }
    }
    for (int v = 0; v < kVertexVariantCount; ++v) {
        std::printf("%-22s %d random draws\n", kVertexVariants[v].name, hits[v]);
        EXPECT_GE(hits[v], 50) << kVertexVariants[v].name << " was hardly tested";
    }
}

TEST(VertexVariants, NameIsTheSelectedVariant) {
    DrawState unlit;
    unlit.lighting = false;
    DrawState diffuse;
    diffuse.lighting = true;
    diffuse.light_count = 1;
    diffuse.lights[0].position = {0, 0, 1, 0};
    diffuse.front_material.specular = {0, 0, 0, 1};
    DrawState diffuse3 = diffuse;
    diffuse3.light_count = 3;
    diffuse3.lights[1].position = diffuse3.lights[2].position = {1, 0, 0, 0};
    DrawState specular = diffuse3;
    specular.front_material.specular = {1, 1, 1, 1};
    specular.lights[1].specular = {1, 1, 1, 1};
    DrawState point = specular;
    point.lights[2].position = {1, 2, 3, 1};
    DrawState spot = point;
    spot.lights[2].spot_cutoff = 30.0f;
    DrawState two_sided = diffuse;
    two_sided.light_model.two_sided = true;
    DrawState phong = spot;  // whatever the lights: the raster lights
    phong.shade_model = ShadeModel::Phong;
    phong.light_model.two_sided = true;
    struct Case {
        const DrawState* s;
        const char* name;
    };
    for (const Case& c : {Case{&unlit, "unlit"}, Case{&diffuse, "directional_diffuse_1"},
                          Case{&diffuse3, "directional_diffuse"}, Case{&specular, "directional_specular"},
                          Case{&point, "point_specular"}, Case{&spot, "generic"}, Case{&two_sided, "generic"},
                          Case{&phong, "phong_varyings"}}) {
        VertexUniforms u = detail::make_vertex_uniforms(*c.s);
        EXPECT_EQ(std::string(detail::vertex_kernel_name(u)), c.name);
        EXPECT_EQ(std::string(detail::vertex_kernel_name(u)), kVertexVariants[detail::vertex_variant_index(u)].name);
        u.force_generic = true;
        EXPECT_EQ(std::string(detail::vertex_kernel_name(u)), "generic") << c.name << " forced";
    }
}

TEST(VertexVariants, NamesAreUniqueAndTheLastCoversEverything) {
    for (int a = 0; a < kVertexVariantCount; ++a)
        for (int b = a + 1; b < kVertexVariantCount; ++b)
            EXPECT_NE(std::string(kVertexVariants[a].name), kVertexVariants[b].name);
    VertexUniforms u;
    u.features = detail::kFeaturesGeneric;
    u.light_count = kMaxLights;
    EXPECT_EQ(detail::vertex_variant_index(u), kGenericVertexVariant);
    EXPECT_STREQ(detail::vertex_kernel_name(u), "generic");
}

}  // namespace
}  // namespace tessera::test
