// Dispatch of the vertex-stage kernels: one copy per instruction set, and
// the choice of variant (vertex_variants.h) that every copy makes the same.
#include "vertex/vertex_kernels.h"

#include "vertex/vertex_variants.h"

namespace tessera::detail {

VertexKernels vertex_kernels_for(SimdLevel level) {
    switch (level) {
        case SimdLevel::AVX512: return {&isa_avx512::shade_vertices};
        case SimdLevel::AVX2: return {&isa_avx2::shade_vertices};
        case SimdLevel::SSE4: return {&isa_sse4::shade_vertices};
        case SimdLevel::Scalar:
        case SimdLevel::Auto: break;  // Auto is a caller error; scalar runs everywhere
    }
    return {&isa_scalar::shade_vertices};
}

int vertex_math_index(const VertexUniforms& u) { return 2 * int(u.fast_rsqrt) + (u.fast_pow ? 1 : 0); }

VertexKernels vertex_kernels_reference() { return {&isa_scalar::shade_vertices_double}; }

const char* vertex_math_name(const VertexUniforms& u) {
    static constexpr const char* kNames[kVertexMathCount] = {"",
                                                             "/pow_fast",
                                                             "/rsqrt_newton",
                                                             "/rsqrt_newton/pow_fast",
                                                             "/rsqrt_fast",
                                                             "/rsqrt_fast/pow_fast"};
    return kNames[vertex_math_index(u)];
}

int vertex_variant_index(const VertexUniforms& u) {
    if (u.force_generic) return kGenericVertexVariant;
    for (int i = 0; i < kVertexVariantCount; ++i) {
        const VertexVariant& v = kVertexVariants[i];
        if ((u.features & ~v.features) == 0 && u.light_count <= v.max_lights) return i;
    }
    return kGenericVertexVariant;
}

const char* vertex_kernel_name(const VertexUniforms& u) { return kVertexVariants[vertex_variant_index(u)].name; }

}  // namespace tessera::detail
