// The four compiled copies of the SIMD test kernels, for parameterized tests.
#pragma once

#include "simd_test_kernels.h"

#include <gtest/gtest.h>

#include <ostream>
#include <string>

namespace tessera::simd_test {

struct IsaCopy {
    const char* name;
    int level;  // TESSERA_ISA_LEVEL: 1 scalar, 2 SSE4.1, 3 AVX2, 4 AVX-512
    int (*lane_width)();
    bool (*fused_fma)();
    void (*run_ops)(const OpInputs&, OpOutputs&);
    void (*run_memory)(const float*, const float*, const float*, MemoryOutputs&);
    void (*run_math)(const MathArrays&);
    void (*run_fast_math)(const FastMathArrays&);
};

inline const IsaCopy kIsaCopies[] = {
    {"scalar", 1, isa_scalar::lane_width, isa_scalar::fused_fma, isa_scalar::run_ops, isa_scalar::run_memory,
     isa_scalar::run_math, isa_scalar::run_fast_math},
    {"sse4", 2, isa_sse4::lane_width, isa_sse4::fused_fma, isa_sse4::run_ops, isa_sse4::run_memory,
     isa_sse4::run_math, isa_sse4::run_fast_math},
    {"avx2", 3, isa_avx2::lane_width, isa_avx2::fused_fma, isa_avx2::run_ops, isa_avx2::run_memory,
     isa_avx2::run_math, isa_avx2::run_fast_math},
    {"avx512", 4, isa_avx512::lane_width, isa_avx512::fused_fma, isa_avx512::run_ops, isa_avx512::run_memory,
     isa_avx512::run_math, isa_avx512::run_fast_math},
};

inline bool cpu_runs(const IsaCopy& isa) {
    __builtin_cpu_init();
    if (isa.level >= 4)
        return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
               __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq");
    if (isa.level >= 3) return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    if (isa.level == 2) return __builtin_cpu_supports("sse4.1");
    return true;
}

inline void PrintTo(const IsaCopy& isa, std::ostream* os) { *os << isa.name; }

inline std::string isa_name(const testing::TestParamInfo<IsaCopy>& info) { return info.param.name; }

// Skips the test when the CPU cannot run this copy.
#define TESSERA_SKIP_UNLESS_CPU_RUNS(isa) \
    if (!cpu_runs(isa)) GTEST_SKIP() << (isa).name << " is not supported by this CPU"

}  // namespace tessera::simd_test
