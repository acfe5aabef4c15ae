// The reference renderer of the conformance suite: a tessera scene replayed
// with legacy fixed-function OpenGL on Mesa's llvmpipe, through OSMesa.
//
// The oracle draws into a framebuffer object with an RGBA8 color buffer and
// a 32-bit float depth buffer (tessera's depth format, pipeline.md section 6),
// viewport = the whole image, depth range [0, 1]. Lights are specified in
// world coordinates with the view matrix on the modelview stack (so GL moves
// them to eye space, as the loader does); each object is drawn with
// modelview = view * model and its complete DrawState translated to GL state.
//
// Driver: GALLIUM_DRIVER is set to `driver` before the first context is
// created. Mesa reads it, and LP_NUM_THREADS, once per process (when the
// gallium screen is created), so every call in one process uses the driver
// and thread count of the first call. The renderer string is checked: a
// render that did not run on `driver` throws OracleError.
//
// Not thread-safe: one render at a time per process (OSMesa's current
// context is per thread, but the gallium screen is shared).
#pragma once

#include "gl_replay_error.h"

#include <tessera/scene/scene.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace tessera::conformance {

// Also what the shared GL replay (gl_replay.h) throws.
using OracleError = glreplay::GlReplayError;

struct OsmesaOptions {
    std::string driver = "llvmpipe";  // GALLIUM_DRIVER: "llvmpipe" or "softpipe"
    int threads = -1;                 // LP_NUM_THREADS; < 0 leaves the environment as it is
    bool read_depth = false;          // fill OsmesaInfo::depth (for debugging)
};

struct OsmesaInfo {
    std::string renderer;  // glGetString(GL_RENDERER)
    std::string version;   // glGetString(GL_VERSION)
    std::vector<float> depth;  // with read_depth: width*height window z, top row first
};

// Renders `scene` and returns width*height RGBA8 pixels, TOP row first
// (the order of Framebuffer::read_rgba8_top_down). Throws OracleError when
// OSMesa cannot make a context, the driver is not `options.driver`, GL
// reports an error, or the scene uses a feature the oracle does not replay
// (textures).
std::vector<std::uint8_t> render_with_osmesa(const tessera::scene::Scene& scene,
                                             const OsmesaOptions& options = {},
                                             OsmesaInfo* info = nullptr);

}  // namespace tessera::conformance
