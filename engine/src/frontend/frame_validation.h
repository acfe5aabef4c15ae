// Checks a Frame before it is queued, so invalid arguments are reported at
// Device::submit() (the call that made them), never later on a worker.
#pragma once

#include <tessera/device.h>

namespace tessera::detail {

// Throws tessera::Error naming the draw and the problem.
void validate_frame(const Frame& frame, const Framebuffer& target);

}  // namespace tessera::detail
