// The lane operations of one instruction set applied to the test inputs
// (compiled once per ISA; the lanes are chosen by TESSERA_ISA_LEVEL).
#include "simd_test_kernels.h"

#include <tessera/simd/isa_lanes.h>

namespace tessera::simd_test::TESSERA_ISA_NS {
namespace {

using L = simd::isa_lanes;
using VF = L::vfloat;
using VI = L::vint;
using VM = L::vmask;
constexpr int W = L::width;

template <class M>
VI mask_to_int(M m) {
    return select(m, VI(1), VI(0));
}

}  // namespace

int lane_width() { return W; }
bool fused_fma() { return TESSERA_SIMD_FUSED_FMA != 0; }

void run_ops(const OpInputs& in, OpOutputs& out) {
    for (int k = 0; k < kCount; k += W) {
        const VF a = VF::loadu(in.a + k), b = VF::loadu(in.b + k), c = VF::loadu(in.c + k);
        const VI ia = VI::loadu(in.ia + k), ib = VI::loadu(in.ib + k);
        auto f = [&](int op, VF v) { storeu(out.f[op] + k, v); };
        f(kAdd, a + b);
        f(kSub, a - b);
        f(kMul, a * b);
        f(kDiv, a / b);
        f(kNeg, -a);
        f(kFma, fma(a, b, c));
        f(kMin, min(a, b));
        f(kMax, max(a, b));
        f(kAbs, abs(a));
        f(kSqrt, sqrt(a));
        f(kRsqrt, rsqrt(a));
        f(kRcp, rcp(a));
        f(kFloor, floor(a));
        f(kSelectLt, select(cmp_lt(a, b), a, c));
        f(kIntToFloat, to_float(ia));
        f(kIntAsFloat, as_float(ia));

        auto i = [&](int op, VI v) { storeu(out.i[op] + k, v); };
        i(kRoundToInt, round_to_int(a));
        i(kTruncToInt, trunc_to_int(a));
        i(kFloatAsInt, as_int(a));
        i(kIAdd, ia + ib);
        i(kISub, ia - ib);
        i(kIMul, ia * ib);
        i(kINeg, -ia);
        i(kIShl, ia << in.shift);
        i(kISra, ia >> in.shift);
        i(kISrl, shr_logical(ia, in.shift));
        i(kIAnd, ia & ib);
        i(kIOr, ia | ib);
        i(kIXor, ia ^ ib);
        i(kIMin, min(ia, ib));
        i(kIMax, max(ia, ib));
        i(kISelect, select(cmp_gt(ia, ib), ia, ib * VI(3)));

        auto m = [&](int op, VM v) { storeu(out.m[op] + k, mask_to_int(v)); };
        const VM lt = cmp_lt(a, b), gt = cmp_gt(a, c);
        m(kCmpLt, lt);
        m(kCmpLe, cmp_le(a, b));
        m(kCmpGt, cmp_gt(a, b));
        m(kCmpGe, cmp_ge(a, b));
        m(kCmpEq, cmp_eq(a, b));
        m(kCmpNeq, cmp_neq(a, b));
        m(kICmpEq, cmp_eq(ia, ib));
        m(kICmpNeq, cmp_neq(ia, ib));
        m(kICmpLt, cmp_lt(ia, ib));
        m(kICmpLe, cmp_le(ia, ib));
        m(kICmpGt, cmp_gt(ia, ib));
        m(kICmpGe, cmp_ge(ia, ib));
        m(kIsFinite, is_finite(a));
        m(kIsNan, is_nan(a));
        m(kMaskAnd, lt & gt);
        m(kMaskOr, lt | gt);
        m(kMaskXor, lt ^ gt);
        m(kMaskNot, ~lt);

        out.movemask[k / W] = movemask(lt);
        out.any[k / W] = any(lt);
        out.all[k / W] = all(lt);
        out.none[k / W] = none(lt);
    }
}

void run_memory(const float* records4, const float* records3, const float* strided, MemoryOutputs& out) {
    for (int k = 0; k < kCount; k += W) {
        VF x, y, z, w;
        load_aos4(records4 + 4 * k, x, y, z, w);
        storeu(out.aos4[0] + k, x);
        storeu(out.aos4[1] + k, y);
        storeu(out.aos4[2] + k, z);
        storeu(out.aos4[3] + k, w);
        load_aos3(records3 + 3 * k, x, y, z);
        storeu(out.aos3[0] + k, x);
        storeu(out.aos3[1] + k, y);
        storeu(out.aos3[2] + k, z);
        storeu(out.soa + k, VF::load_soa(strided + 5 * k, 5, 2));
        std::int32_t table[kCount], index[kMaxWidth];
        for (int j = 0; j < kCount; ++j) table[j] = 1000 + j;
        for (int j = 0; j < W; ++j) index[j] = (37 * (k + j) + 11) % kCount;
        storeu(out.gathered + k, gather(table, VI::loadu(index)));
    }
    for (int n = 0; n <= W; ++n) {
        for (int k = 0; k < kCount; ++k) out.stored[n][k] = -1.0f;
        storeu(out.first[n], VF::load_first(records4, n));
        store_first(out.stored[n], VF::loadu(records4), n);
    }
    alignas(64) float src[kCount], dst[kCount];
    for (int k = 0; k < kCount; ++k) src[k] = records4[k];
    for (int k = 0; k < kCount; k += W) store(dst + k, VF::load(src + k));
    for (int k = 0; k < kCount; ++k) out.aligned[k] = dst[k];
}

void run_math(const MathArrays& arrays) {
    for (int k = 0; k + W <= arrays.n; k += W) {
        const VF x = VF::loadu(arrays.x + k), y = VF::loadu(arrays.y + k);
        storeu(arrays.log2_x + k, log2(x));
        storeu(arrays.exp2_x + k, exp2(x));
        storeu(arrays.pow_xy + k, pow(x, y));
    }
}

void run_fast_math(const FastMathArrays& arrays) {
    for (int k = 0; k + W <= arrays.n; k += W) {
        const VF x = VF::loadu(arrays.x + k);
        storeu(arrays.log2_x + k, log2_fast(x));
        storeu(arrays.exp2_x + k, exp2_fast(x));
        storeu(arrays.rsqrt_x + k, rsqrt_approx(x));
    }
}

}  // namespace tessera::simd_test::TESSERA_ISA_NS
