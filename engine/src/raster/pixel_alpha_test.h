// Alpha test per fragment (state.h AlphaTest), before blending: on the
// 8-bit alpha as it would be stored. Include ONLY from *.isa.cpp files.
#pragma once

#include "raster/pixel_lanes.h"
#include "raster/raster_kernels.h"

namespace tessera::detail::TESSERA_ISA_NS {

// Lanes whose 8-bit alpha a8 (0..255) passes `a8 func ref`.
inline Lanes::I alpha_test_pass(const PixelAlphaTest& at, Lanes::I a8) {
    using L = Lanes;
    // Small integers are exact in float: the float compare is the integer one.
    return L::compare(at.func, L::to_float(a8), L::fsplat(float(at.ref)));
}

}  // namespace tessera::detail::TESSERA_ISA_NS
