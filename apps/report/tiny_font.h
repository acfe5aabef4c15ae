// A 3x5 pixel bitmap font of our own (digits, capital letters, a few signs),
// enough for the plot's ticks, labels and legend. Lowercase prints as capitals.
#pragma once

#include <cstdint>
#include <string_view>

namespace tessera::report {

inline constexpr int kGlyphWidth = 3, kGlyphHeight = 5;

// The glyph of `c` as 5 rows of 3 characters ('#' set), or nullptr if the
// font lacks it (it is then drawn as a blank).
const char* glyph(char c);

}  // namespace tessera::report
