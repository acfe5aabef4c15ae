// Saturating conversion of query and fixed-point values to GL's 32-bit
// integer types: NaN gives 0 and values beyond the range its nearest end
// (a plain cast leaves both undefined, and glGet of a state set to NaN, say
// a light position, must still answer).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

namespace tessera::gles1 {

inline std::int32_t saturate_to_int32(double d) {
    if (std::isnan(d)) return 0;
    if (d >= 2147483647.0) return std::numeric_limits<std::int32_t>::max();
    if (d <= -2147483648.0) return std::numeric_limits<std::int32_t>::min();
    return static_cast<std::int32_t>(d);  // toward zero
}

}  // namespace tessera::gles1
