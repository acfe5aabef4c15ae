// Fixed-point limits of primitive setup and rasterization, each with its
// derivation (pipeline.md 5 and 6).
//
// Window positions are snapped to a grid of 1/256 pixel (kSubpixelBits = 8,
// as llvmpipe: X = round_to_nearest_even((x_w - 0.5) * 256)), so pixel
// (i, j) has its center at the integer point (256 i, 256 j). Snapped
// coordinates are int32; edge functions are evaluated exactly in int64.
//
// DeviceOptions::subpixel_bits = 4 snaps to 1/16 pixel instead, keeping the
// 1/256 units: X = round_to_nearest_even((x_w - 0.5) * 16) * 16. Those are a
// subset of the 8-bit grid values with |X| <= M as well (the clamp bound is
// M / 16 * 16), so every bound below, and the fill rule, hold unchanged.
//
// Guard band: a triangle whose vertices all lie within
//   -kGuardBandPixels <= x_w <= width + kGuardBandPixels  (same for y)
// is rasterized without x/y clipping (the rasterizer scissors it to the
// viewport). Only triangles leaving that band are clipped in homogeneous
// space against the guard-band planes |x| <= kGuardBandScale(width) * w,
// kGuardBandScale = 1 + 2 * kGuardBandPixels / width.
//
// No-overflow proof. Let M = kMaxSnapped = 2^29 bound |X|, |Y|.
//  - Snapping: |x_w| <= kGuardBandPixels + kMaxViewport + kGuardBandSlack
//    pixels, times 256 <= M (static_assert below), so the float -> int32
//    conversion cannot overflow. kGuardBandSlack absorbs the float rounding
//    of clipped vertices (relative error < 2^-21, i.e. < 1 pixel at 2^21).
//  - Edge coefficients A = Y0 - Y1, B = X1 - X0: |A|, |B| <= 2M = 2^30, int32.
//  - Edge constant C = -(A X0 + B Y0) (+ fill-rule bias of -1):
//    |C| <= 2 * 2^30 * 2^29 + 1 = 2^60 + 1.
//  - E at a pixel center P inside the viewport (|P| <= 256 * 2^14 = 2^22):
//    |A Px + B Py + C| <= 2 * 2^30 * 2^22 + 2^60 + 1 < 2^61 < 2^63.
//  - Twice the area (X1-X0)(Y2-Y0) - (X2-X0)(Y1-Y0): <= 2 * 2^30 * 2^30 = 2^61.
//  - Block classification adds 7 * 256 * (|A| + |B|) <= 2^42 to E: < 2^62.
//
// 32-bit fast path: inside a partially covered 8x8 block an edge that
// straddles the block has |E| <= 7 * 256 * (|A| + |B|) at every pixel of the
// block (E changes sign within the block, and spans that much). When
// |A| + |B| <= kMaxEdgeSum32 that fits int32, so such triangles evaluate
// their partial blocks 8 (AVX2) or 4 (SSE) pixels at a time in 32-bit lanes.
#pragma once

#include <tessera/framebuffer.h>
#include <tessera/state.h>

#include <cstdint>

namespace tessera::detail {

inline constexpr int kSubpixelBits = 8;
inline constexpr std::int32_t kSubpixelOne = 1 << kSubpixelBits;  // 256 per pixel
inline constexpr int kMinSubpixelBits = 4;  // the coarse grid of DeviceOptions::subpixel_bits
static_assert(kMinSubpixelBits <= kSubpixelBits);

inline constexpr std::int64_t kMaxViewport = Framebuffer::kMaxSize;
inline constexpr std::int64_t kMaxSnapped = std::int64_t(1) << 29;

// 2^21 - 2^16 = 2,031,616 pixels beyond each viewport edge.
inline constexpr std::int64_t kGuardBandPixels = (std::int64_t(1) << 21) - (std::int64_t(1) << 16);
inline constexpr std::int64_t kGuardBandSlack = (std::int64_t(1) << 16) - kMaxViewport;  // 49,152 pixels

static_assert(kGuardBandSlack > 1024, "room for the float rounding of clipped vertices");
static_assert((kGuardBandPixels + kMaxViewport + kGuardBandSlack) * kSubpixelOne <= kMaxSnapped,
              "snapped guard-band coordinates fit the bound of the overflow proof");
static_assert(kMaxSnapped <= (std::int64_t(1) << 30), "edge coefficients (2 * kMaxSnapped) fit int32");
static_assert(2 * (2 * kMaxSnapped) * kMaxSnapped + 1 + 2 * (2 * kMaxSnapped) * (kMaxViewport * kSubpixelOne) +
                      7 * kSubpixelOne * 2 * (2 * kMaxSnapped) <
                  (std::int64_t(1) << 62),
              "edge functions and block classification fit int64");
static_assert(kGuardBandPixels >= 1000000 + kMaxViewport, "a triangle 1e6 pixels off screen needs no x/y clip");

// Edges with |A| + |B| <= kMaxEdgeSum32 allow 32-bit evaluation in a block.
inline constexpr std::int64_t kBlockSize = 8;
inline constexpr std::int64_t kMaxEdgeSum32 = ((std::int64_t(1) << 31) - 1) / ((kBlockSize - 1) * kSubpixelOne);
static_assert((kBlockSize - 1) * kSubpixelOne * kMaxEdgeSum32 <= INT32_MAX);

// w below this is treated as behind the eye: vertices with w < kMinW are
// clipped away (the eye plane, pipeline.md 5), so 1/w stays finite.
inline constexpr float kMinW = 1e-30f;

// Sutherland-Hodgman adds at most one vertex per plane: 3 + near, far, eye,
// 4 guard-band planes and kMaxClipPlanes user planes.
inline constexpr int kMaxClipPlanesTotal = 7 + kMaxClipPlanes;
inline constexpr int kMaxClipVertices = 3 + kMaxClipPlanesTotal;

// Tile sizes (DeviceOptions::tile_size): powers of two, multiples of the block.
inline constexpr int kMinTileSize = 16;
inline constexpr int kMaxTileSize = 256;
static_assert(kMinTileSize % kBlockSize == 0, "8x8 blocks never straddle tiles");

}  // namespace tessera::detail
