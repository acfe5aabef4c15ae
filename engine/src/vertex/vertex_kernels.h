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

struct VertexKernels {
    ShadeVerticesFn shade_vertices = nullptr;
};

// level must not be Auto.
VertexKernels vertex_kernels_for(SimdLevel level);

// Name of the variant shade_vertices runs for these uniforms (the same on
// every instruction set), e.g. "unlit", "directional_diffuse", "generic".
const char* vertex_kernel_name(const VertexUniforms& u);

}  // namespace tessera::detail
