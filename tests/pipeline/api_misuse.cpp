// Misuses of the Device API that must not compile. Built without a
// TESSERA_MISUSE_* definition it holds the correct uses, which must compile;
// tests/pipeline/CMakeLists.txt builds each misuse on its own and expects
// the compiler's diagnostic.
#include <tessera/device.h>

namespace {

[[maybe_unused]] tessera::Frame make_frame() { return {}; }

[[maybe_unused]] void submit_a_frame(tessera::Device& device, tessera::Framebuffer& fb) {
    const tessera::Frame frame = make_frame();
#if defined(TESSERA_MISUSE_TEMPORARY_FRAME)
    // The frame would be destroyed while the device reads it.
    device.submit(make_frame(), fb).wait();
#elif defined(TESSERA_MISUSE_DROPPED_FENCE)
    // Loses the frame's fence, the one handle on its error.
    device.submit(frame, fb);
#else
    device.submit(frame, fb).wait();
#endif
}

}  // namespace
