// CPU feature detection: chosen once, at Device creation.
#include <tessera/device.h>

namespace tessera {

const char* to_string(SimdLevel level) {
    switch (level) {
        case SimdLevel::Auto: return "auto";
        case SimdLevel::Scalar: return "scalar";
        case SimdLevel::SSE4: return "sse4";
        case SimdLevel::AVX2: return "avx2";
        case SimdLevel::AVX512: return "avx512";
    }
    return "unknown";
}

SimdLevel detect_simd_level() {
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
        __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq") &&
        __builtin_cpu_supports("avx512cd") && __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
        __builtin_cpu_supports("bmi2"))
        return SimdLevel::AVX512;
    if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") && __builtin_cpu_supports("bmi2"))
        return SimdLevel::AVX2;
    if (__builtin_cpu_supports("sse4.1") && __builtin_cpu_supports("sse4.2") && __builtin_cpu_supports("popcnt"))
        return SimdLevel::SSE4;
#endif
    return SimdLevel::Scalar;
}

}  // namespace tessera
