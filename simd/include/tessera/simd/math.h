// Transcendental functions on lanes: log2, exp2, pow (OpenGL's convention
// 0^0 = 1), written once over the float lane type (vfloat1/4/8/16); vdouble1
// uses the C library in double, for reference pipelines.
//
// Measured accuracy (2e6 random vectors per width against double libm; ulp
// = ulp of the exact result; tests/simd/simd_math_test.cpp asserts bounds
// with a little margin):
//   log2(x), every positive float incl. subnormals: 1.7 ulp (0.9 with FMA)
//   exp2(x), normal results:                        1.1 ulp (0.85 with FMA)
//   pow(x, y) = exp2(y * log2(x)), normal results:  2 * (1 + |y log2 x|) ulp
//     (1.5 ulp while the result is > 1/2, 5 ulp > 1/16, 24 ulp > 2^-16);
//     the growth with |y log2 x| is the float rounding of that product,
//     inherent to the method.
// pow stays finite for huge y with tiny x (it underflows to 0 through the
// subnormals) and returns +inf only when the true result overflows.
#pragma once

#include "tessera/simd/scalar.h"

#include <cfloat>
#include <type_traits>

namespace tessera::simd {
inline namespace TESSERA_SIMD_ISA_NS {

template <class V>
concept FloatLane = std::is_same_v<typename V::value_type, float>;

// min(max(x, lo), hi), NaN propagating (x is the second operand of max).
template <class V>
inline V clamp(V x, V lo, V hi) {
    return min(hi, max(lo, x));
}

// How exp2 and log2 round their multiply-adds. FusedMulAdd (the default) uses fma(),
// one rounding where the lanes have FMA (AVX2, AVX-512), two elsewhere;
// UnfusedMulAdd multiplies, then adds, at every width, so every width gives
// the same bits (what pixel kernels that must agree across levels want).
struct FusedMulAdd {
    template <FloatLane V>
    static V apply(V a, V b, V c) { return fma(a, b, c); }
};
struct UnfusedMulAdd {
    template <FloatLane V>
    static V apply(V a, V b, V c) { return a * b + c; }
};

// 2^x. Taylor polynomial of degree 7 of 2^g, |g| <= 1/2 (truncation error
// below 6e-9, a tenth of an ulp), scaled by 2^n in two steps so that
// results in the subnormal range are rounded once and 2^128 is reached.
template <FloatLane V, class MulAdd = FusedMulAdd>
inline V exp2(V x) {
    using I = typename V::int_type;
    x = clamp(x, V(-151.0f), V(128.0f));  // beyond: 0 or +inf anyway
    const I n = round_to_int(x);
    const V g = x - to_float(n);  // exact
    V p = V(1.5252733804059838e-05f);
    p = MulAdd::apply(p, g, V(1.5403530393381606e-04f));
    p = MulAdd::apply(p, g, V(1.3333558146428441e-03f));
    p = MulAdd::apply(p, g, V(9.6181291076284772e-03f));
    p = MulAdd::apply(p, g, V(5.5504108664821576e-02f));
    p = MulAdd::apply(p, g, V(2.4022650695910071e-01f));
    p = MulAdd::apply(p, g, V(6.9314718055994531e-01f));
    p = MulAdd::apply(p, g, V(1.0f));
    const I n1 = n >> 1;
    const I n2 = n - n1;  // n1, n2 in [-76, 64]: both 2^n1 and 2^n2 are normal floats
    return p * as_float((n1 + I(127)) << 23) * as_float((n2 + I(127)) << 23);
}

// log2(x): x = 2^e * m with m in [sqrt(1/2), sqrt(2)), then
// ln(1 + f) = f - f^2/2 + f^3 P(f), f = m - 1 (exact), P the minimax
// polynomial of Cephes' logf. Special values as IEEE: log2(0) = -inf,
// log2(x < 0) = NaN, log2(inf) = inf, NaN -> NaN.
template <FloatLane V, class MulAdd = FusedMulAdd>
inline V log2(V x) {
    using I = typename V::int_type;
    const auto subnormal = cmp_lt(x, V(FLT_MIN));
    const V xs = select(subnormal, x * V(8388608.0f), x);  // 2^23: subnormals get an exponent
    const I b = as_int(xs);
    I e = shr_logical(b, 23) - select(subnormal, I(127 + 23), I(127));
    V m = as_float((b & I(0x007fffff)) | I(0x3f800000));  // [1, 2)
    const auto high = cmp_gt(m, V(1.41421356f));
    m = select(high, m * V(0.5f), m);
    e = e + select(high, I(1), I(0));
    const V f = m - V(1.0f);  // exact (Sterbenz)
    const V z = f * f;
    V p = V(7.0376836292e-2f);
    p = MulAdd::apply(p, f, V(-1.1514610310e-1f));
    p = MulAdd::apply(p, f, V(1.1676998740e-1f));
    p = MulAdd::apply(p, f, V(-1.2420140846e-1f));
    p = MulAdd::apply(p, f, V(1.4249322787e-1f));
    p = MulAdd::apply(p, f, V(-1.6668057665e-1f));
    p = MulAdd::apply(p, f, V(2.0000714765e-1f));
    p = MulAdd::apply(p, f, V(-2.4999993993e-1f));
    p = MulAdd::apply(p, f, V(3.3333331174e-1f));
    const V y = MulAdd::apply(f * z, p, V(-0.5f) * z);  // ln(1+f) - f
    // f * log2(e) is the big term: add the rounding error of log2(e) as a
    // float (kLog2eErr) so that, with FMA, it is rounded only once.
    constexpr float kLog2e = 1.44269502f;
    constexpr float kLog2eErr = 1.92596299e-8f;
    const V ef = to_float(e);
    V r = MulAdd::apply(f, V(kLog2e), MulAdd::apply(y, V(kLog2e), f * V(kLog2eErr)));
    r = r + ef;
    r = select(is_finite(x), r, x);                      // inf -> inf, NaN -> NaN
    r = select(cmp_lt(x, V(0.0f)), V(__builtin_nanf("")), r);  // also -inf
    return select(cmp_eq(x, V(0.0f)), V(-__builtin_inff()), r);
}

// x^y for x >= 0 (x < 0 gives NaN), with OpenGL's 0^0 = 1 (and x^0 = 1 for
// every x, as IEEE pow), 0^y = 0 for y > 0 and +inf for y < 0.
template <FloatLane V>
inline V pow(V x, V y) {
    const V r = exp2(y * log2(x));  // 0: log2 = -inf, so y > 0 gives exp2(-inf) = 0
    return select(cmp_eq(y, V(0.0f)), V(1.0f), r);
}

// Short approximations, for lighting's DeviceOptions::fast_pow: about 4 and
// 3 multiply-adds where log2 and exp2 above take 9 and 7, and no special
// values. Polynomials interpolating at Chebyshev nodes (near minimax):
//   log2_fast(x) = e + f q(f), m = 1 + f in [sqrt(1/2), sqrt(2)), q of degree
//     3 fitting log2(1 + f) / f: relative error below 4e-4 (so the error of
//     y log2 x is relative too, and vanishes at x = 1);
//   exp2_fast(x) = 2^n p(g), |g| <= 1/2, p of degree 3: relative error 1e-4.
// Hence |pow_fast - pow| / pow <= 1e-4 + 2.8e-4 |y log2 x|, an absolute error
// below 2.5e-4 for results <= 1 (x <= 1), whatever y. (Measured bounds:
// tests/simd/simd_math_test.cpp.) Domain: log2_fast wants a positive normal
// x (0 and subnormals give about -127, inf and NaN finite garbage);
// exp2_fast clamps x to [-126, 128] (128 gives +inf).
template <FloatLane V>
inline V log2_fast(V x) {
    using I = typename V::int_type;
    const I b = as_int(x);
    I e = shr_logical(b, 23) - I(127);
    V m = as_float((b & I(0x007fffff)) | I(0x3f800000));  // [1, 2)
    const auto high = cmp_gt(m, V(1.41421356f));
    m = select(high, m * V(0.5f), m);
    e = e + select(high, I(1), I(0));
    const V f = m - V(1.0f);
    V q = V(-0.322623590786975f);
    q = fma(q, f, V(0.5101832372272224f));
    q = fma(q, f, V(-0.7246998473568264f));
    q = fma(q, f, V(1.4423070538781522f));
    return fma(f, q, to_float(e));
}
template <FloatLane V>
inline V exp2_fast(V x) {
    using I = typename V::int_type;
    x = clamp(x, V(-126.0f), V(128.0f));
    const I n = round_to_int(x);
    const V g = x - to_float(n);
    V p = V(0.055838282946220126f);
    p = fma(p, g, V(0.24263947854625845f));
    p = fma(p, g, V(0.6931367338836214f));
    p = fma(p, g, V(0.9999245569508709f));
    return p * as_float((n + I(127)) << 23);
}

// Double lanes (reference pipelines): the C library, same conventions.
inline vdouble1 exp2(vdouble1 x) { return vdouble1(__builtin_exp2(x.v)); }
inline vdouble1 log2(vdouble1 x) { return vdouble1(__builtin_log2(x.v)); }
inline vdouble1 pow(vdouble1 x, vdouble1 y) { return vdouble1(y.v == 0.0 ? 1.0 : __builtin_pow(x.v, y.v)); }

}  // namespace TESSERA_SIMD_ISA_NS
}  // namespace tessera::simd
