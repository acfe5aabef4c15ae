/// @file
/// tessera: errors.
///
/// Contract: every public call that is given invalid arguments throws
/// tessera::Error at that call, with a message naming the argument and why it
/// is wrong. Nothing in tessera reports errors any other way (no error codes,
/// no global error state). The GL ES facade (tessera/gles1.h) translates these into
/// glGetError codes at its boundary.
#pragma once

#include <tessera/export.h>

#include <stdexcept>
#include <string>

namespace tessera {

class TESSERA_API Error : public std::runtime_error {
public:
    explicit Error(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace tessera
