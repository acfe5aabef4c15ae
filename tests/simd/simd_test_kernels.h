// What the per-ISA test kernels (simd_ops.isa.cpp, compiled once per
// instruction set) compute, as plain arrays, so that the GoogleTest side is
// compiled with baseline flags only and never shares an inline function
// with an AVX2 translation unit.
#pragma once

#include <cstdint>

namespace tessera::simd_test {

inline constexpr int kCount = 64;     // elements per input array: a multiple of every width
inline constexpr int kMaxWidth = 16;  // the widest lanes (AVX-512)

enum FloatOp { kAdd, kSub, kMul, kDiv, kNeg, kFma, kMin, kMax, kAbs, kSqrt, kRsqrt, kRcp, kFloor,
               kSelectLt, kIntToFloat, kIntAsFloat, kFloatOpCount };
enum IntOp { kRoundToInt, kTruncToInt, kFloatAsInt, kIAdd, kISub, kIMul, kINeg, kIShl, kISra, kISrl, kIAnd,
             kIOr, kIXor, kIMin, kIMax, kISelect, kIntOpCount };
// Per-lane masks as 0/1.
enum MaskOp { kCmpLt, kCmpLe, kCmpGt, kCmpGe, kCmpEq, kCmpNeq, kICmpEq, kICmpNeq, kICmpLt, kICmpLe, kICmpGt,
              kICmpGe, kIsFinite, kIsNan, kMaskAnd, kMaskOr, kMaskXor, kMaskNot, kMaskOpCount };

struct OpInputs {
    float a[kCount], b[kCount], c[kCount];
    std::int32_t ia[kCount], ib[kCount];
    int shift;
};

struct OpOutputs {
    float f[kFloatOpCount][kCount];
    std::int32_t i[kIntOpCount][kCount];
    std::int32_t m[kMaskOpCount][kCount];
    // One entry per vector (kCount / width of them), for cmp_lt(a, b).
    std::int32_t movemask[kCount], any[kCount], all[kCount], none[kCount];
};

// Memory operations: AoS records to SoA lanes, strided and partial loads.
struct MemoryOutputs {
    float aos4[4][kCount];   // load_aos4 of kCount records of 4 floats
    float aos3[3][kCount];   // load_aos3 of kCount records of 3 floats
    float soa[kCount];       // load_soa(base, stride 5, component 2), per vector
    std::int32_t gathered[kCount];  // gather(table, index): table[k] = 1000 + k, index (37 k + 11) % kCount
    float first[kMaxWidth + 1][kCount];   // [n]: load_first(p, n) of the first vector, stored whole
    float stored[kMaxWidth + 1][kCount];  // [n]: store_first(dst, vector of p, n) into a buffer of -1
    float aligned[kCount];   // load then store, aligned
};

// Math: log2, exp2 and pow over n elements (n a multiple of the width).
struct MathArrays {
    const float* x;
    const float* y;
    float* log2_x;
    float* exp2_x;
    float* pow_xy;
    int n;
};

// The approximations of the speed knobs: log2_fast, exp2_fast, rsqrt_approx.
struct FastMathArrays {
    const float* x;
    float* log2_x;
    float* exp2_x;
    float* rsqrt_x;
    int n;
};

#define TESSERA_SIMD_TEST_DECLARE(ns)                                                      \
    namespace ns {                                                                         \
    int lane_width();                                                                      \
    bool fused_fma();                                                                      \
    void run_ops(const OpInputs& in, OpOutputs& out);                                      \
    void run_memory(const float* records4, const float* records3, const float* strided,   \
                    MemoryOutputs& out);                                                   \
    void run_math(const MathArrays& arrays);                                               \
    void run_fast_math(const FastMathArrays& arrays);                                      \
    }
TESSERA_SIMD_TEST_DECLARE(isa_scalar)
TESSERA_SIMD_TEST_DECLARE(isa_sse4)
TESSERA_SIMD_TEST_DECLARE(isa_avx2)
TESSERA_SIMD_TEST_DECLARE(isa_avx512)
#undef TESSERA_SIMD_TEST_DECLARE

}  // namespace tessera::simd_test
