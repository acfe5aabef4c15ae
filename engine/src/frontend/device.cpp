// The device: a frontend thread that takes submitted frames in order and
// runs each through the pipeline on the worker arena (oneTBB).
#include "framebuffer/pixel_formats.h"
#include "frontend/frame_processor.h"
#include "frontend/frame_validation.h"

#include <tessera/device.h>
#include <tessera/error.h>

#include <oneapi/tbb/info.h>
#include <oneapi/tbb/task_arena.h>

#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace tessera {

struct Fence::State {
    std::mutex mutex;
    std::condition_variable done_cv;
    bool done = false;
    std::exception_ptr error;
};

void Fence::wait() {
    if (!state_) return;
    std::unique_lock lock(state_->mutex);
    state_->done_cv.wait(lock, [&] { return state_->done; });
    if (state_->error) std::rethrow_exception(state_->error);
}

bool Fence::ready() const {
    if (!state_) return true;
    std::lock_guard lock(state_->mutex);
    return state_->done;
}

namespace {

struct Job {
    const Frame* frame;
    Framebuffer* target;
    FrameStats* stats;
    std::shared_ptr<Fence::State> fence;
};

int checked_tile_size(int t) {
    if (t < 16 || t > 256 || (t & (t - 1)) != 0)
        throw Error("DeviceOptions.tile_size = " + std::to_string(t) + ": must be a power of two in 16..256");
    return t;
}

// The options a device runs with: validated, and with precise_reference
// applied (it overrides the level, the threads and every speed knob).
DeviceOptions effective_options(DeviceOptions o) {
    if (o.subpixel_bits != 4 && o.subpixel_bits != 8)
        throw Error("DeviceOptions.subpixel_bits = " + std::to_string(o.subpixel_bits) + ": must be 4 or 8");
    if (o.bin_budget_bytes == 0) throw Error("DeviceOptions.bin_budget_bytes = 0: must be at least 1 byte");
    if (o.precise_reference) {
        o.simd = SimdLevel::Scalar;
        o.threads = 1;
        o.arena = nullptr;
        o.generic_kernels = false;
        o.interpolation = Interpolation::PerspectiveCorrect;
        o.fast_rsqrt = FastRsqrt::Off;
        o.fast_pow = false;
        o.subpixel_bits = 8;
    }
    return o;
}

SimdLevel resolve_level(SimdLevel requested) {
    const SimdLevel best = detect_simd_level();
    if (requested == SimdLevel::Auto) return best;
    if (static_cast<int>(requested) > static_cast<int>(best))
        throw Error(std::string("DeviceOptions.simd = ") + to_string(requested) +
                    ": not supported by this CPU (best: " + to_string(best) + ")");
    return requested;
}

}  // namespace

struct Device::Impl {
    SimdLevel level;
    int tile_size;
    std::optional<tbb::task_arena> owned_arena;
    tbb::task_arena* arena;
    detail::FrameProcessor processor;

    std::mutex mutex;
    std::condition_variable work_cv;
    std::condition_variable idle_cv;
    std::deque<Job> queue;
    bool busy = false;
    bool stopping = false;
    std::thread frontend;

    // Targets in a format other than RGBA8 are drawn through an RGBA8 shadow
    // (kept from frame to frame) and converted at the frame's end.
    std::vector<std::uint8_t> shadow_color;
    std::optional<Framebuffer> shadow;

    explicit Impl(const DeviceOptions& options) : Impl(effective_options(options), 0) {}
    Impl(const DeviceOptions& o, int)
        : level(resolve_level(o.simd)), tile_size(checked_tile_size(o.tile_size)),
          arena(o.arena), processor(level, tile_size, o) {
        if (o.threads < 0) throw Error("DeviceOptions.threads must be >= 0 (0 = all cores)");
        if (!arena) {
            owned_arena.emplace(o.threads > 0 ? o.threads : tbb::info::default_concurrency());
            arena = &*owned_arena;
        }
        frontend = std::thread([this] { loop(); });
    }

    ~Impl() {
        {
            std::lock_guard lock(mutex);
            stopping = true;
        }
        work_cv.notify_all();
        frontend.join();
    }

    Framebuffer& render_target(const Frame& frame, Framebuffer& target) {
        if (target.format() == PixelFormat::RGBA8) return target;
        const std::size_t w = static_cast<std::size_t>(target.width()), h = static_cast<std::size_t>(target.height());
        if (shadow_color.size() < w * h * 4) shadow_color.resize(w * h * 4);
        shadow.emplace(target.width(), target.height(), PixelFormat::RGBA8, shadow_color.data(), w * 4,
                       target.depth(), target.stencil());
        if (!frame.clear)  // blending and uncovered pixels need the target's colors
            for (int y = 0; y < target.height(); ++y) detail::read_row_as_rgba8(target, y, shadow->color_row(y));
        return *shadow;
    }

    void loop() {
        for (;;) {
            Job job;
            {
                std::unique_lock lock(mutex);
                work_cv.wait(lock, [&] { return stopping || !queue.empty(); });
                if (queue.empty()) return;  // stopping, and everything submitted is done
                job = queue.front();
                queue.pop_front();
                busy = true;
            }
            std::exception_ptr error;
            try {
                FrameStats stats;
                Framebuffer& target = render_target(*job.frame, *job.target);
                arena->execute([&] { processor.run(*job.frame, target, stats, job.stats != nullptr); });
                if (&target != job.target)
                    for (int y = 0; y < target.height(); ++y)
                        detail::write_row_from_rgba8(*job.target, y, target.color_row(y));
                if (job.stats) *job.stats = stats;
            } catch (...) {
                error = std::current_exception();
            }
            {
                std::lock_guard lock(job.fence->mutex);
                job.fence->done = true;
                job.fence->error = error;
            }
            job.fence->done_cv.notify_all();
            {
                std::lock_guard lock(mutex);
                busy = false;
            }
            idle_cv.notify_all();
        }
    }
};

Device::Device(const DeviceOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Device::~Device() = default;

Fence Device::submit(const Frame& frame, Framebuffer& target, FrameStats* stats) {
    detail::validate_frame(frame, target);
    Fence fence;
    fence.state_ = std::make_shared<Fence::State>();
    {
        std::lock_guard lock(impl_->mutex);
        impl_->queue.push_back(Job{&frame, &target, stats, fence.state_});
    }
    impl_->work_cv.notify_one();
    return fence;
}

void Device::finish() {
    std::unique_lock lock(impl_->mutex);
    impl_->idle_cv.wait(lock, [&] { return impl_->queue.empty() && !impl_->busy; });
}

int Device::threads() const { return impl_->arena->max_concurrency(); }
int Device::tile_size() const { return impl_->tile_size; }
SimdLevel Device::simd() const { return impl_->level; }

}  // namespace tessera
