// The error of the OSMesa replay (gl_replay.h), without the GL headers.
#pragma once

#include <stdexcept>
#include <string>

namespace tessera::glreplay {

class GlReplayError : public std::runtime_error {
public:
    explicit GlReplayError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace tessera::glreplay
