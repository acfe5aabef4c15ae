/// @file
/// tessera: the device, frames and their statistics.
///
/// Thread-safety contract:
/// - A Device may be used from one caller thread at a time (calls on one
///   Device are not synchronized against each other).
/// - Device::submit() returns at once; the frame is processed by the device's
///   frontend thread (vertex shading, setup, binning) and its worker threads
///   (rasterization). The Frame, the meshes it references and the target
///   Framebuffer must stay alive and must not be touched by the caller until
///   the frame's fence has been waited on (or Device::finish() returned).
/// - Frames are processed in submission order.
/// - No global state: two Devices are independent.
#pragma once

#include <tessera/export.h>
#include <tessera/framebuffer.h>
#include <tessera/mesh.h>
#include <tessera/state.h>

#include <glm/glm.hpp>
#include <oneapi/tbb/task_arena.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>


namespace tessera {

/// Instruction set the kernels use. Auto picks the best the CPU supports.
enum class SimdLevel : std::uint8_t { Auto, Scalar, SSE4, AVX2, AVX512 };
TESSERA_API const char* to_string(SimdLevel level);

/// How colors (and other attributes) are interpolated across a triangle.
/// PerspectiveCorrect is what pipeline.md requires; Affine (linear in window
/// space, one division per pixel less) is a speed knob outside the spec,
/// wrong on surfaces tilted away from the screen.
enum class Interpolation : std::uint8_t { PerspectiveCorrect, Affine };

/// 1/sqrt in the vertex stage (normals, light and half vectors): Off is the
/// correctly rounded sqrt and a division; NewtonStep the CPU's rsqrt
/// instruction (12 bits; 14 on AVX-512) refined by one Newton-Raphson step;
/// Raw the instruction alone. Speed knobs outside the spec.
enum class FastRsqrt : std::uint8_t { Off, NewtonStep, Raw };

struct DeviceOptions {
    int threads = 0;          ///< worker threads; 0 = all cores
    int tile_size = 64;       ///< square screen tiles, a power of two in 16..256
    SimdLevel simd = SimdLevel::Auto;
    /// Run every draw through the generic kernels instead of the variants
    /// specialized for its state (for measuring what specialization buys).
    bool generic_kernels = false;

    /// Speed against accuracy (tessera-report measures each; defaults are the
    /// spec's behaviour). Results are defined at every SIMD level.
    Interpolation interpolation = Interpolation::PerspectiveCorrect;
    FastRsqrt fast_rsqrt = FastRsqrt::Off;
    /// pow of the specular and spot factors through short polynomials
    /// (log2 and exp2 of degree 3; measured error in simd/math.h).
    bool fast_pow = false;
    /// Snap grid of window positions: 8 (1/256 pixel, the spec's minimum and
    /// llvmpipe's) or 4 (1/16 pixel: coarser, outside the spec). Coverage
    /// stays watertight at both.
    int subpixel_bits = 8;
    /// The precise reference: vertex shading (transform and lighting) in
    /// double precision, scalar raster kernels, one thread. Overrides simd,
    /// threads, arena and the speed knobs above (exact math, perspective-
    /// correct, 8 subpixel bits). For measuring the error of everything else.
    bool precise_reference = false;
    /// Optional caller-owned oneTBB arena: if set, workers run in it and
    /// `threads` is ignored. It must outlive the Device.
    tbb::task_arena* arena = nullptr;
    /// Memory for the bins of one batch, in bytes (> 0). A frame is binned
    /// in batches of consecutive triangles; while the workers rasterize one
    /// batch, the next is shaded, set up and binned, so at most two batches
    /// of bins are alive (README "Memory"). A batch closes once its bins
    /// reach this size (it can exceed it by the misestimate of its last
    /// step, at least one chunk of 2048 triangles); images do not depend on
    /// it. The default keeps a batch's bins near the caches: on the
    /// vertex-bound scene 4 MiB batches are faster than 32 MiB ones
    /// (README "Performance"); larger budgets mean fewer batches.
    std::size_t bin_budget_bytes = std::size_t(4) << 20;
};

struct Draw {
    Mesh mesh;
    DrawState state;
};

/// A recorded frame: a clear followed by draws, in order.
struct Frame {
    glm::vec4 clear_color{0.0f, 0.0f, 0.0f, 1.0f};  ///< clamped to [0,1]
    float clear_depth = 1.0f;                        ///< [0,1]
    std::uint8_t clear_stencil = 0;                  ///< with `clear`, if the target has a stencil buffer
    bool clear = true;
    std::vector<Draw> draws;
};

/// Counters of one frame. "Triangles" are the primitives after assembly: a
/// point or a line counts as one (point_line_setup.h: a point outside the view
/// volume is clipped and rejected, a zero-length line culled).
struct FrameStats {
    std::uint64_t triangles_in = 0;       ///< assembled triangles
    std::uint64_t triangles_dropped = 0;  ///< non-finite position (object or clip space)
    std::uint64_t triangles_culled = 0;   ///< rejected by facing or zero area (incl. after clipping)
    std::uint64_t triangles_clipped = 0;  ///< entirely outside the frustum or a clip plane, or that needed a real clip
    std::uint64_t triangles_rejected = 0; ///< entirely outside a plane (part of triangles_clipped)
    std::uint64_t triangles_drawn = 0;    ///< set up and binned
    std::uint64_t pixels_shaded = 0;      ///< fragments that passed coverage and depth
    std::uint64_t draws_rejected = 0;     ///< whole draws skipped: bounding box outside the frustum or the scissor
    std::uint64_t batches = 0;            ///< batches the frame was binned in (DeviceOptions::bin_budget_bytes)
    std::uint64_t batch_bin_bytes_max = 0;  ///< bytes of bins of the largest batch
    /// One line per draw, in order: the kernel variants it ran (vertex and
    /// raster), or why it was skipped. Filled only when stats are requested.
    std::vector<std::string> draw_kernels;
};

class TESSERA_API Fence {
public:
    Fence() = default;
    void wait();                 ///< blocks until the frame is done; rethrows its error
    bool ready() const;

    struct State;  ///< opaque; shared by the fence and the device
private:
    friend class Device;
    std::shared_ptr<State> state_;
};

class TESSERA_API Device {
public:
    explicit Device(const DeviceOptions& options = {});
    ~Device();
    Device(const Device&) = delete;
    Device& operator=(const Device&) = delete;

    /// Queues `frame` for drawing into `target`. Throws tessera::Error on
    /// invalid arguments (found before anything is queued).
    Fence submit(const Frame& frame, Framebuffer& target, FrameStats* stats = nullptr);
    /// Waits for every submitted frame.
    void finish();

    int threads() const;
    int tile_size() const;
    SimdLevel simd() const;  ///< the level actually used (never Auto)

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// Best level the running CPU supports.
TESSERA_API SimdLevel detect_simd_level();

}  // namespace tessera
