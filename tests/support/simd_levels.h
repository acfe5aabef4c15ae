// The SIMD levels the tests run a case at: every level this CPU runs,
// scalar first (SimdLevel order), for tests that compare levels or cover
// each one.
#pragma once

#include <tessera/device.h>

#include <vector>

namespace tessera::test {

inline std::vector<SimdLevel> supported_levels() {
    std::vector<SimdLevel> v;
    for (SimdLevel l : {SimdLevel::Scalar, SimdLevel::SSE4, SimdLevel::AVX2, SimdLevel::AVX512})
        if (static_cast<int>(l) <= static_cast<int>(detect_simd_level())) v.push_back(l);
    return v;
}

}  // namespace tessera::test
