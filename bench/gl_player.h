// A tessera Scene replayed with legacy fixed-function OpenGL on Mesa's
// llvmpipe through OSMesa, for timing: unlike the conformance oracle
// (tests/conformance/osmesa_oracle.h), which makes a context, draws once and
// reads back, a GlPlayer uploads the meshes once into vertex buffer objects
// (GL 1.5, entry points from OSMesaGetProcAddress) and then draws frames
// from them as often as asked.
//
// The context, clear, read-back and state translation are the oracle's own
// (tests/conformance/gl_replay.h, library tessera_gl_replay:
// framebuffer object with RGBA8 color and 32-bit float depth, lights through
// the view matrix, modelview = view * model). Refused (GlPlayerError): textures, fog, alpha test,
// scissor, points and lines (the benchmark scenes use none).
//
// LP_NUM_THREADS and GALLIUM_DRIVER are read by Mesa once per process, when
// the first context is made: the first GlPlayer of a process sets them.
#pragma once

#include "gl_replay_error.h"

#include <tessera/scene/scene.h>

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace tessera::bench {

// Also what the shared GL replay (tests/conformance/gl_replay.h) throws.
using GlPlayerError = glreplay::GlReplayError;

class GlPlayer {
public:
    // `scene` must outlive the player. threads < 0 leaves LP_NUM_THREADS as it is.
    GlPlayer(const scene::Scene& scene, int threads);
    ~GlPlayer();
    GlPlayer(const GlPlayer&) = delete;
    GlPlayer& operator=(const GlPlayer&) = delete;

    // Clear, every object, glFinish.
    void draw_frame();
    // width*height RGBA8, top row first (as Framebuffer::read_rgba8_top_down).
    std::vector<std::uint8_t> read_rgba8_top_down();
    const std::string& renderer() const;

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
};

}  // namespace tessera::bench
