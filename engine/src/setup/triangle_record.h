// Hand-off from primitive setup to the tile rasterizer: one set-up triangle
// in window space (pipeline.md 6), ready for coverage and interpolation.
#pragma once

#include <cstdint>

namespace tessera::detail {

// E(P) = a * Px + b * Py + c for a snapped point P (1/256 pixel units).
// A pixel center P is on the inner side of the edge iff E(P) >= 0; the fill
// rule is folded into c (exclusive edges carry -1), so no tie test remains.
struct EdgeFunction {
    std::int64_t c;
    std::int32_t a, b;
};

// An attribute plane in pixel units (pixel (i, j) has its center at (i, j)):
// value(i, j) = v0 + ddx * (i - origin_x) + ddy * (j - origin_y).
// Kernels evaluate it in double at each 8x8 block's first pixel (bx, by),
// round that to float, and step inside the block in float:
//   value(bx + c, by + r) = (float(value(bx, by)) + fdy * r) + fdx * c,
// in exactly that order at every SIMD level. The origin is a vertex, so the
// result depends only on the triangle and the pixel: not on the tile size,
// and not on where the viewport is (rendering in quarters gives the same
// bytes, pipeline.md 5).
struct AttributePlane {
    double v0, ddx, ddy;
    float fdx, fdy;
};

enum TriangleFlags : std::uint32_t {
    kTriangleSmallEdges = 1u << 0,  // every edge has |a| + |b| <= kMaxEdgeSum32
    // The pixel box lies in one aligned 8x8 block and block_mask is its exact
    // coverage (decided at setup): the rasterizer tests no edge.
    kTriangleBlockMask = 1u << 1,
    // Back-facing, in a Phong draw with two-sided lighting: the raster
    // lights its pixels with -n and the back material (raster/pixel_phong.h).
    kTriangleBackFace = 1u << 2,
};

struct TriangleRecord {
    EdgeFunction edge[3];           // counterclockwise (interior on the left)
    std::int32_t x0, y0, x1, y1;    // pixels whose centers may be covered: [x0, x1) x [y0, y1), in the viewport
    double origin_x, origin_y;      // the planes' origin: vertex 0, in pixels
    std::uint32_t flags;
    std::uint64_t block_mask;       // kTriangleBlockMask: bit 8 r + c = pixel (bx + c, by + r), bx = x0 & ~7, by = y0 & ~7
    AttributePlane z;               // window depth z_w (linear in window space)
    AttributePlane q;               // w_min / w (perspective: color = (color*q) / q)
    AttributePlane color[4];        // color * q per channel; flat: v0 = color, gradients 0
};
// Varyings (vertex/shaded_vertices.h: fog depth, texture coordinates, ...)
// are NOT in the record: a draw with n varyings keeps n AttributePlanes of
// value * q per record in a side array (BinChunk::varying_planes), so draws
// without them keep this size. q is then a real plane even for flat shading.
static_assert(sizeof(TriangleRecord) == 288, "frame_bins.h documents the memory per triangle");

// The float form of a record's planes inside one 8x8 block, as the kernels
// use them (AttributePlane): the value at the block's first pixel (bx, by),
// float(v0 + ddx * (bx - origin_x) + ddy * (by - origin_y)) evaluated in
// double, and the float steps fdx, fdy. Index 0 = z, 1 = q, 2..5 = color.
struct BlockPlanes {
    static constexpr int kZ = 0, kQ = 1, kColor = 2, kCount = 6;
    float v[kCount];
    float dx[kCount], dy[kCount];
};

// A kTriangleBlockMask triangle as the binner stores it: everything the
// kernels need, computed at setup from its TriangleRecord (make_block_record,
// triangle_setup.h), so the same pixels come out, from a third of the bytes.
struct BlockRecord {
    std::uint64_t mask;      // TriangleRecord::block_mask
    std::int16_t bx, by;     // the block's first pixel (multiples of 8)
    std::uint32_t reserved;  // keeps planes 8-byte aligned; 0
    float z_lo, z_hi;        // bounds of the clamped depth over the block (hierarchical depth)
    BlockPlanes planes;
};
static_assert(sizeof(BlockRecord) == 96, "frame_bins.h documents the memory per triangle");

// The records of one bin chunk. A bin entry's low 32 bits name one: with
// kBlockRecordIndex set, blocks[index & ~kBlockRecordIndex], else triangles[index].
// varying_planes: the side array of the draw's varyings (planes of
// triangles[i] at i * n, n = the draw's varying count; draws with varyings
// have no BlockRecords).
struct ChunkRecords {
    const TriangleRecord* triangles = nullptr;
    const BlockRecord* blocks = nullptr;
    const AttributePlane* varying_planes = nullptr;
};
inline constexpr std::uint32_t kBlockRecordIndex = 1u << 31;

}  // namespace tessera::detail
