// Tile rasterizer kernels (pipeline.md 6), one copy per instruction set
// (raster/tile_raster.isa.cpp), chosen per level and per pixel state.
//
// A kernel draws a run of triangle records of one draw into the pixels of
// one tile: per triangle, the 8x8 blocks of its box inside the tile are
// classified by their corners (outside / fully covered / partial); partial
// blocks get an exact per-pixel coverage mask; covered pixels go through the
// depth test, perspective-correct color, blending and the RGBA8 store. All
// arithmetic is the same IEEE float and integer sequence at every level, so
// the levels give identical bytes.
#pragma once

#include "core/isa.h"
#include "setup/draw_setup.h"
#include "setup/triangle_record.h"

#include <tessera/device.h>
#include <tessera/state.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace tessera::detail {

// Fog of a draw's fragments (raster/pixel_fog.h).
struct PixelFog {
    bool enabled = false;
    FogMode mode = FogMode::Exp;
    float color[4] = {0, 0, 0, 0};  // clamped to [0, 1]
    float density = 1.0f, start = 0.0f, end = 1.0f;
    int slot = -1;  // varying slot of kVaryingFogDepth
};

// Alpha test (raster/pixel_alpha_test.h): the 8-bit alpha `func` ref.
struct PixelAlphaTest {
    bool enabled = false;
    CompareFunc func = CompareFunc::Always;
    int ref = 0;  // 0..255, as float_to_unorm8 stores it
};

// Per-pixel lighting (ShadeModel::Phong, raster/pixel_phong.h).
struct PixelPhong {
    const VertexUniforms* uniforms = nullptr;  // DrawSetup::phong; null: not Phong
    int slot = -1;  // varying slot of kVaryingNormalX; normal y, z and P x, y, z follow
};

// Texturing of a draw's fragments (raster/pixel_texture.h).
struct PixelTexture {
    const SamplerUniforms* sampler = nullptr;  // null: off (DrawSetup::sampler)
    int slot_s = -1, slot_t = -1;              // varying slots of kVaryingTexS/T
};

// The stencil test (raster/pixel_stencil.h); on only with a stencil buffer.
struct PixelStencil {
    bool enabled = false;
    CompareFunc func = CompareFunc::Always;
    int ref = 0;  // 0..255
    int value_mask = 0xFF, write_mask = 0xFF;
    StencilOp fail = StencilOp::Keep, depth_fail = StencilOp::Keep, pass = StencilOp::Keep;
};

// What a draw's pixels do.
struct PixelState {
    bool smooth = true;
    bool perspective = true;  // smooth colors divided by q (false: DeviceOptions' affine, where q = 1)
    bool depth_test = true;  // false: no depth read or write (also without a depth buffer)
    bool depth_write = true;
    CompareFunc depth_func = CompareFunc::Less;
    BlendMode blend = BlendMode::None;
    int varying_count = 0;  // varying planes per record (DrawSetup::varyings)
    PixelTexture texture;
    PixelFog fog;
    PixelAlphaTest alpha_test;
    PixelPhong phong;
    // The framebuffer stages of GL ES 1.1 beyond the specialized kernels'
    // (only the generic kernel runs them, see kernel_variant): blend factors
    // (BlendMode::Factors), the color mask, the logic op and the stencil test.
    BlendFactor blend_src = BlendFactor::One, blend_dst = BlendFactor::Zero;
    std::uint32_t color_write_mask = 0xFFFFFFFFu;  // bits of the RGBA8 word that are written
    bool logic_op = false;
    LogicOp logic_op_mode = LogicOp::Copy;
    PixelStencil stencil;

    // True if a stage only the generic kernel has is on.
    bool needs_generic() const {
        return blend == BlendMode::Factors || color_write_mask != 0xFFFFFFFFu || logic_op || stencil.enabled;
    }
};

// The stencil test is on only when the target has a stencil buffer (GL: the
// test always passes without one); likewise depth.
PixelState pixel_state_of(const DrawSetup& d, bool has_depth_buffer, bool has_stencil_buffer);

// The state a kernel is compiled for (its template argument). The depth
// variants cover the common cases; others read func and mask at run time.
// Per-pixel stages (texture, fog, alpha test) are compiled in only when on;
// to keep the number of kernels down, kernels with any of them read the
// depth state at run time (DepthVariant::Runtime), the fog mode is a
// run-time switch per row, and textured kernels (whose sampling dominates)
// read fog and alpha test at run time too; the sampler itself is one
// function per instruction set that switches on filters and environment.
// `generic` reads everything from PixelState at run time
// (DeviceOptions::generic_kernels); it is also the kernel of every draw with
// a stage of PixelState::needs_generic (blend factors, color mask, logic op,
// stencil), so those stages cost the other draws nothing. Phong kernels specialize only the blend
// mode: depth, fog and alpha test are read at run time (the per-pixel
// lighting dominates their cost).
enum class DepthVariant : std::uint8_t { Off, LessWrite, LEqualWrite, Runtime };
struct KernelVariant {
    bool generic = false;
    bool smooth = true;
    bool perspective = true;  // smooth only
    BlendMode blend = BlendMode::None;
    DepthVariant depth = DepthVariant::LessWrite;
    bool fog = false;
    bool alpha_test = false;
    bool phong = false;  // per-pixel lighting (smooth, perspective, DepthVariant::Runtime)
    bool texture = false;
};

KernelVariant kernel_variant(const PixelState& ps, bool generic);
// "raster=smooth/depth_less_write/blend_none" (smooth_affine, flat, phong), with
// "/texture", "/fog_linear" (or _exp, _exp2) and "/alpha_test" when on, or
// "raster=generic".
std::string raster_kernel_name(const PixelState& ps, bool generic);

// The pixels of one tile: [x0, x1) x [y0, y1), rows bottom first.
struct TileTarget {
    std::uint8_t* color = nullptr;  // row 0 of the framebuffer
    std::size_t color_stride = 0;   // bytes
    float* depth = nullptr;         // row 0, or null
    std::size_t depth_stride = 0;   // floats
    std::uint8_t* stencil = nullptr;  // row 0, or null
    std::size_t stencil_stride = 0;   // bytes
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    // Early depth rejection: an upper bound of the stored depth of every 8x8
    // block of the tile (row-major, block_zmax_stride per row, block (0, 0)
    // at (x0, y0)); kernels read and maintain it. Null: no early rejection.
    float* block_zmax = nullptr;
    int block_zmax_stride = 0;
};

// Draws the records named by entries[0, count), in order.
// Returns the number of fragments written (pixels_shaded).
using DrawTrianglesFn = std::uint64_t (*)(const ChunkRecords& records, const std::uint64_t* entries,
                                          std::size_t count, const PixelState& ps, const TileTarget& target);

#define TESSERA_DECLARE_RASTER_KERNELS(ns) \
    namespace ns {                         \
    DrawTrianglesFn select_draw_triangles(const KernelVariant& v); \
    }
TESSERA_FOR_EACH_ISA(TESSERA_DECLARE_RASTER_KERNELS)
#undef TESSERA_DECLARE_RASTER_KERNELS

// level Auto picks the best the CPU supports.
DrawTrianglesFn select_draw_triangles(SimdLevel level, const PixelState& ps, bool generic = false);

}  // namespace tessera::detail
