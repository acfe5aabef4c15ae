// Conversions between the pipeline's RGBA8 and the other color formats of
// a Framebuffer. The rasterizer writes RGBA8 only; for other formats the
// device renders into an RGBA8 shadow and converts (see device.cpp).
#pragma once

#include <tessera/framebuffer.h>

#include <cstddef>
#include <cstdint>

namespace tessera::detail {

// pipeline.md 6: clamp to [0,1], scale by 255 in single precision, round
// half to even (0.3 -> 76).
std::uint8_t float_to_unorm8(float c);

// Row `y` of `fb` (any format) into `rgba8_row` (width * 4 bytes).
void read_row_as_rgba8(const Framebuffer& fb, int y, std::uint8_t* rgba8_row);
// `rgba8_row` into row `y` of `fb` (any format).
void write_row_from_rgba8(Framebuffer& fb, int y, const std::uint8_t* rgba8_row);

}  // namespace tessera::detail
