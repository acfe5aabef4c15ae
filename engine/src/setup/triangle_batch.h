// Batched setup of the triangles of dense meshes: a run of triangles is
// classified in SIMD lanes (one triangle per lane) from the per-vertex
// outcodes and window positions (window_vertices.h): culled, covering no
// pixel center, or small (a pixel box of at most 8 x 8) with its exact
// coverage mask, which becomes up to 4 BlockRecords. Only
// the triangles that draw something get per-triangle work (their planes);
// the others, and every triangle the lanes cannot decide exactly (clipping,
// non-finite or rejected vertices, boxes bigger than 8 x 8 pixels, extents
// beyond the int32 bound below), take the per-triangle path
// (setup_primitive), so the records, counts and order are the same as
// setup_primitive gives for every triangle (tests/raster/setup_batch_test).
#pragma once

#include "core/isa.h"
#include "setup/raster_limits.h"
#include "setup/triangle_record.h"

#include <tessera/device.h>

#include <cstdint>

namespace tessera::detail {

inline constexpr int kTriangleBatch = 64;  // triangles per classify call (a multiple of every lane width)

// Lanes compute edge functions in int32: exact while a triangle's snapped
// extent is below 2^14 (64 pixels). Then |A|, |B| < 2^14 and, inside the
// triangle's block, |P - V| < 2^14 + 8 * 256 for a pixel center P and a
// vertex V, so |A (Px - Vx) + B (Py - Vy)| < 2^29.2, and twice the area,
// a difference of two products below 2^28, fits as well.
inline constexpr std::int32_t kMaxBatchExtent = 1 << 14;
static_assert(2 * std::int64_t(kMaxBatchExtent) * (kMaxBatchExtent + kBlockSize * kSubpixelOne) + 1 <
              (std::int64_t(1) << 31));

// What the batch kernels read of a draw (ShadedVertices, DrawSetup):
// make_batch_inputs (primitive_setup.h).
struct TriangleBatchInputs {
    const std::uint32_t* outcode = nullptr;  // ShadedVertices::outcode, window_*
    const std::int32_t* window_x = nullptr;
    const std::int32_t* window_y = nullptr;
    const float* window_z = nullptr;
    const float* clip_w = nullptr;        // ShadedVertices::clip[3]
    const float* const* front = nullptr;  // 4 channels
    const float* const* back = nullptr;   // 4 channels, with two_sided
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;   // the draw's pixel rectangle (WindowTransform)
    bool cull_front = false, cull_back = false;
    bool clockwise_front = false;  // FrontFace::CW
    bool two_sided = false, smooth = true, affine = false;
};

enum TriangleClass : std::int32_t {
    kTrianglePerTriangle = 0,  // take setup_primitive
    kTriangleCulled = 1,       // zero area or a culled face: counted culled
    kTriangleNoPixels = 2,     // counted drawn; covers no pixel center of the rectangle (no record)
    kTriangleSmall = 3,        // counted drawn; pixel box of at most 8 x 8, mask != 0
};

// In: v[k][i], vertex k of triangle i (primitive assembly order). Out, per
// triangle: its class and, for kTriangleSmall, twice its signed area
// (snapped units, > 0 counterclockwise), its pixel box origin (x0, y0) and
// its coverage relative to it: bit 8 r + c of (mask_hi << 32 | mask_lo) is
// pixel (x0 + c, y0 + r).
struct TriangleBatch {
    alignas(64) std::int32_t v[3][kTriangleBatch];
    alignas(64) std::int32_t kind[kTriangleBatch];
    alignas(64) std::int32_t area2[kTriangleBatch];
    alignas(64) std::int32_t x0[kTriangleBatch];
    alignas(64) std::int32_t y0[kTriangleBatch];
    alignas(64) std::int32_t mask_lo[kTriangleBatch];
    alignas(64) std::int32_t mask_hi[kTriangleBatch];
    std::uint8_t blocks[kTriangleBatch];  // small_triangle_blocks: BlockRecords of triangle i (0 if not small)
};

// Classifies triangles [0, count) of `batch` (count <= kTriangleBatch).
using ClassifyTrianglesFn = void (*)(const TriangleBatchInputs& in, int count, TriangleBatch& batch);
// For the kTriangleSmall triangles of a classified batch, in triangle order:
// the record setup_primitive gives each, cut into the up to 4 blocks its
// pixel box overlaps (make_block_record of each block's part of its
// coverage; left blocks first, top first), the same bits (the same IEEE
// double operations, in lanes), into out (room for 4 per small triangle).
// Sets batch.blocks. Returns how many were written.
using SmallTriangleBlocksFn = int (*)(const TriangleBatchInputs& in, int count, TriangleBatch& batch,
                                      BlockRecord* out);

struct TriangleBatchKernels {
    ClassifyTrianglesFn classify = nullptr;
    SmallTriangleBlocksFn small_blocks = nullptr;
};

#define TESSERA_DECLARE_BATCH_KERNELS(ns)                                                               \
    namespace ns {                                                                                      \
    void classify_triangles(const TriangleBatchInputs& in, int count, TriangleBatch& batch);             \
    int small_triangle_blocks(const TriangleBatchInputs& in, int count, TriangleBatch& batch, BlockRecord* out); \
    }
TESSERA_FOR_EACH_ISA(TESSERA_DECLARE_BATCH_KERNELS)
#undef TESSERA_DECLARE_BATCH_KERNELS

// level must not be Auto.
TriangleBatchKernels triangle_batch_kernels_for(SimdLevel level);

}  // namespace tessera::detail
