// Vertex-stage kernels, one copy per instruction set, and their dispatch.
#pragma once

#include "core/isa.h"
#include "vertex/shaded_vertices.h"
#include "vertex/vertex_uniforms.h"

#include <tessera/device.h>

#include <cstddef>

namespace tessera::detail {

// Transforms and lights vertices [first, first + count) of `in` into `out`
// (whose arrays hold at least padded_vertex_count(first + count) entries).
// `first` is a multiple of kVertexPad.
using ShadeVerticesFn = void (*)(const VertexUniforms& u, const VertexInput& in, std::size_t first,
                                 std::size_t count, ShadedVertices& out);

#define TESSERA_DECLARE_VERTEX_KERNELS(ns)                                                            \
    namespace ns {                                                                                  \
    void shade_vertices(const VertexUniforms& u, const VertexInput& in, std::size_t first,          \
                        std::size_t count, ShadedVertices& out);                                    \
    }
TESSERA_FOR_EACH_ISA(TESSERA_DECLARE_VERTEX_KERNELS)
#undef TESSERA_DECLARE_VERTEX_KERNELS

// The precise reference (DeviceOptions::precise_reference): the generic
// variant in double precision, one vertex at a time.
namespace isa_scalar {
void shade_vertices_double(const VertexUniforms& u, const VertexInput& in, std::size_t first, std::size_t count,
                           ShadedVertices& out);
}

struct VertexKernels {
    ShadeVerticesFn shade_vertices = nullptr;
};

// level must not be Auto.
VertexKernels vertex_kernels_for(SimdLevel level);
VertexKernels vertex_kernels_reference();

// Index of the math policy (lighting.h LightingMath) for u.fast_rsqrt and
// u.fast_pow: 2 * rsqrt mode + pow, in [0, kVertexMathCount). Not inline
// (called from the ISA copies; see vertex_variant_index).
inline constexpr int kVertexMathCount = 6;
int vertex_math_index(const VertexUniforms& u);
// "" for exact math, else e.g. "/rsqrt_newton/pow_fast" (appended to the
// variant name in FrameStats::draw_kernels).
const char* vertex_math_name(const VertexUniforms& u);

// Name of the variant shade_vertices runs for these uniforms (the same on
// every instruction set), e.g. "unlit", "directional_diffuse", "generic".
const char* vertex_kernel_name(const VertexUniforms& u);

}  // namespace tessera::detail
