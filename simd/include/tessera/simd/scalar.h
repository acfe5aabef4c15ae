// Scalar lanes: vfloat1, vdouble1 (vreal1<T>), vint1, vmask1.
//
// The same operations as the 4- and 8-wide lanes, so that kernels written
// once as templates over the lane type also run one element at a time, in
// float (the scalar instruction-set level) or in double (a precise
// reference pipeline). Results are bit-identical to the SSE4 lanes for every
// operation whose arithmetic is the same: min/max follow minps/maxps (the
// second operand when either is NaN), conversions follow cvtps2dq/cvttps2dq
// (ties to even; INT_MIN for NaN and out of range).
//
// The functions of vreal1<T> are hidden friends: call them unqualified
// (found by argument-dependent lookup), as generic kernels do anyway.
#pragma once

#include "tessera/simd/isa_namespace.h"

#include <cfloat>
#include <cstdint>
#include <type_traits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__SSE__)
#include <xmmintrin.h>
#endif

namespace tessera::simd {
inline namespace TESSERA_SIMD_ISA_NS {

struct vmask1 {
    static constexpr int width = 1;
    bool m = false;
    vmask1() = default;
    constexpr explicit vmask1(bool b) : m(b) {}
};
inline vmask1 operator&(vmask1 a, vmask1 b) { return vmask1(a.m && b.m); }
inline vmask1 operator|(vmask1 a, vmask1 b) { return vmask1(a.m || b.m); }
inline vmask1 operator^(vmask1 a, vmask1 b) { return vmask1(a.m != b.m); }
inline vmask1 operator~(vmask1 a) { return vmask1(!a.m); }
inline bool any(vmask1 a) { return a.m; }
inline bool all(vmask1 a) { return a.m; }
inline bool none(vmask1 a) { return !a.m; }
inline int movemask(vmask1 a) { return a.m ? 1 : 0; }

struct vint1 {
    using value_type = std::int32_t;
    using mask_type = vmask1;
    static constexpr int width = 1;
    std::int32_t v = 0;

    vint1() = default;
    constexpr vint1(std::int32_t x) : v(x) {}  // broadcast
    static vint1 load(const std::int32_t* p) { return vint1(*p); }
    static vint1 loadu(const std::int32_t* p) { return vint1(*p); }
    // Lanes [0, n) from p, the others 0; reads nothing beyond p[n-1].
    static vint1 load_first(const std::int32_t* p, int n) { return vint1(n > 0 ? *p : 0); }
};
inline void store(std::int32_t* p, vint1 a) { *p = a.v; }
inline void storeu(std::int32_t* p, vint1 a) { *p = a.v; }
inline void store_first(std::int32_t* p, vint1 a, int n) {
    if (n > 0) *p = a.v;
}

// Wrapping arithmetic, like paddd/pmulld (signed overflow is not UB here).
inline vint1 wrap(std::uint32_t x) { return vint1(static_cast<std::int32_t>(x)); }
inline std::uint32_t bits(vint1 a) { return static_cast<std::uint32_t>(a.v); }
inline vint1 operator+(vint1 a, vint1 b) { return wrap(bits(a) + bits(b)); }
inline vint1 operator-(vint1 a, vint1 b) { return wrap(bits(a) - bits(b)); }
inline vint1 operator-(vint1 a) { return wrap(0u - bits(a)); }
inline vint1 operator*(vint1 a, vint1 b) { return wrap(bits(a) * bits(b)); }
inline vint1 operator&(vint1 a, vint1 b) { return wrap(bits(a) & bits(b)); }
inline vint1 operator|(vint1 a, vint1 b) { return wrap(bits(a) | bits(b)); }
inline vint1 operator^(vint1 a, vint1 b) { return wrap(bits(a) ^ bits(b)); }
// Shift counts must be in [0, 31].
inline vint1 operator<<(vint1 a, int n) { return wrap(bits(a) << n); }
inline vint1 operator>>(vint1 a, int n) { return vint1(a.v >> n); }  // arithmetic (C++20)
inline vint1 shr_logical(vint1 a, int n) { return wrap(bits(a) >> n); }
inline vint1 min(vint1 a, vint1 b) { return a.v < b.v ? a : b; }
inline vint1 max(vint1 a, vint1 b) { return a.v > b.v ? a : b; }
inline vmask1 cmp_eq(vint1 a, vint1 b) { return vmask1(a.v == b.v); }
inline vmask1 cmp_neq(vint1 a, vint1 b) { return vmask1(a.v != b.v); }
inline vmask1 cmp_lt(vint1 a, vint1 b) { return vmask1(a.v < b.v); }
inline vmask1 cmp_le(vint1 a, vint1 b) { return vmask1(a.v <= b.v); }
inline vmask1 cmp_gt(vint1 a, vint1 b) { return vmask1(a.v > b.v); }
inline vmask1 cmp_ge(vint1 a, vint1 b) { return vmask1(a.v >= b.v); }
inline vint1 select(vmask1 m, vint1 a, vint1 b) { return m.m ? a : b; }
// Lane k = base[index[k]] (indices must be in range).
inline vint1 gather(const std::int32_t* base, vint1 index) { return vint1(base[index.v]); }

template <class T>
struct vreal1 {
    static_assert(std::is_same_v<T, float> || std::is_same_v<T, double>);
    using value_type = T;
    using mask_type = vmask1;
    using int_type = vint1;
    static constexpr int width = 1;
    T v = 0;

    vreal1() = default;
    constexpr vreal1(T x) : v(x) {}  // broadcast
    static vreal1 load(const T* p) { return vreal1(*p); }
    static vreal1 loadu(const T* p) { return vreal1(*p); }
    static vreal1 load_first(const T* p, int n) { return vreal1(n > 0 ? *p : T(0)); }
    // Lane k = base[k * stride + component]: one field of consecutive AoS records.
    static vreal1 load_soa(const T* base, int /*stride*/, int component) { return vreal1(base[component]); }

    // One AoS record of 4 (or 3) values into SoA lanes, as the wide lanes do for 4 or 8 records.
    friend void load_aos4(const T* p, vreal1& x, vreal1& y, vreal1& z, vreal1& w) {
        x = vreal1(p[0]), y = vreal1(p[1]), z = vreal1(p[2]), w = vreal1(p[3]);
    }
    friend void load_aos3(const T* p, vreal1& x, vreal1& y, vreal1& z) {
        x = vreal1(p[0]), y = vreal1(p[1]), z = vreal1(p[2]);
    }

    friend void store(T* p, vreal1 a) { *p = a.v; }
    friend void storeu(T* p, vreal1 a) { *p = a.v; }
    friend void store_first(T* p, vreal1 a, int n) {
        if (n > 0) *p = a.v;
    }

    friend vreal1 operator+(vreal1 a, vreal1 b) { return vreal1(a.v + b.v); }
    friend vreal1 operator-(vreal1 a, vreal1 b) { return vreal1(a.v - b.v); }
    friend vreal1 operator*(vreal1 a, vreal1 b) { return vreal1(a.v * b.v); }
    friend vreal1 operator/(vreal1 a, vreal1 b) { return vreal1(a.v / b.v); }
    friend vreal1 operator-(vreal1 a) { return vreal1(-a.v); }
    vreal1& operator+=(vreal1 b) { return *this = *this + b; }
    vreal1& operator-=(vreal1 b) { return *this = *this - b; }
    vreal1& operator*=(vreal1 b) { return *this = *this * b; }

    friend vreal1 fma(vreal1 a, vreal1 b, vreal1 c) {
#if TESSERA_SIMD_FUSED_FMA
        if constexpr (std::is_same_v<T, float>) return vreal1(__builtin_fmaf(a.v, b.v, c.v));
        else return vreal1(__builtin_fma(a.v, b.v, c.v));
#else
        // Two statements: a compiler that contracts within an expression
        // (clang's -ffp-contract=on) must not fuse this.
        const T p = a.v * b.v;
        return vreal1(p + c.v);
#endif
    }
    // minps/maxps semantics: the second operand when either is NaN.
    friend vreal1 min(vreal1 a, vreal1 b) { return a.v < b.v ? a : b; }
    friend vreal1 max(vreal1 a, vreal1 b) { return a.v > b.v ? a : b; }
    friend vreal1 abs(vreal1 a) {
        if constexpr (std::is_same_v<T, float>) return vreal1(__builtin_fabsf(a.v));
        else return vreal1(__builtin_fabs(a.v));
    }
    // Builtins rather than std::sqrt/std::floor: those are inline library
    // functions outside our namespace, whose out-of-line copies (at -O0) an
    // ISA translation unit could share with a baseline one.
    friend vreal1 sqrt(vreal1 a) {
        if constexpr (std::is_same_v<T, float>) return vreal1(__builtin_sqrtf(a.v));
        else return vreal1(__builtin_sqrt(a.v));
    }
    friend vreal1 rsqrt(vreal1 a) { return vreal1(T(1) / sqrt(a).v); }  // exact: sqrt then divide
    // float: rsqrtss, the approximation (about 12 bits) of the 4- and 8-wide
    // lanes' rsqrtps, so the scalar level computes the same bits; double (and
    // a target without SSE): exact.
    friend vreal1 rsqrt_approx(vreal1 a) {
#if defined(__SSE__)
        if constexpr (std::is_same_v<T, float>) return vreal1(_mm_cvtss_f32(_mm_rsqrt_ss(_mm_set_ss(a.v))));
#endif
        return rsqrt(a);
    }
    friend vreal1 rcp(vreal1 a) { return vreal1(T(1) / a.v); }
    friend vreal1 floor(vreal1 a) {
        if constexpr (std::is_same_v<T, float>) return vreal1(__builtin_floorf(a.v));
        else return vreal1(__builtin_floor(a.v));
    }

    friend vmask1 cmp_eq(vreal1 a, vreal1 b) { return vmask1(a.v == b.v); }
    friend vmask1 cmp_neq(vreal1 a, vreal1 b) { return vmask1(a.v != b.v); }  // true with NaN, like cmpneqps
    friend vmask1 cmp_lt(vreal1 a, vreal1 b) { return vmask1(a.v < b.v); }
    friend vmask1 cmp_le(vreal1 a, vreal1 b) { return vmask1(a.v <= b.v); }
    friend vmask1 cmp_gt(vreal1 a, vreal1 b) { return vmask1(a.v > b.v); }
    friend vmask1 cmp_ge(vreal1 a, vreal1 b) { return vmask1(a.v >= b.v); }
    friend vmask1 is_finite(vreal1 a) { return vmask1(abs(a).v <= (std::is_same_v<T, float> ? FLT_MAX : DBL_MAX)); }
    friend vmask1 is_nan(vreal1 a) { return vmask1(a.v != a.v); }
    friend vreal1 select(vmask1 m, vreal1 a, vreal1 b) { return m.m ? a : b; }

    // Round to nearest, ties to even (the default MXCSR mode, as cvtps2dq);
    // NaN and out-of-range values give INT_MIN, as the SIMD conversions do.
    friend vint1 round_to_int(vreal1 a) {
#if defined(__SSE2__)
        if constexpr (std::is_same_v<T, float>) return vint1(_mm_cvtss_si32(_mm_set_ss(a.v)));
        else return vint1(_mm_cvtsd_si32(_mm_set_sd(a.v)));
#else
        return convert_portable(__builtin_rint(double(a.v)));
#endif
    }
    friend vint1 trunc_to_int(vreal1 a) {
#if defined(__SSE2__)
        if constexpr (std::is_same_v<T, float>) return vint1(_mm_cvttss_si32(_mm_set_ss(a.v)));
        else return vint1(_mm_cvttsd_si32(_mm_set_sd(a.v)));
#else
        return convert_portable(double(a.v) < 0 ? -__builtin_floor(-double(a.v)) : __builtin_floor(double(a.v)));
#endif
    }

private:
    [[maybe_unused]] static vint1 convert_portable(double r) {
        if (!(r >= -2147483648.0 && r < 2147483648.0)) return vint1(INT32_MIN);
        return vint1(static_cast<std::int32_t>(r));
    }
};

using vfloat1 = vreal1<float>;
using vdouble1 = vreal1<double>;
using vmaskd1 = vmask1;  // the mask of vdouble1 (one bool, as for vfloat1)

inline vfloat1 to_float(vint1 a) { return vfloat1(static_cast<float>(a.v)); }
inline vdouble1 to_double(vint1 a) { return vdouble1(static_cast<double>(a.v)); }
inline vint1 as_int(vfloat1 a) { return vint1(__builtin_bit_cast(std::int32_t, a.v)); }
inline vfloat1 as_float(vint1 a) { return vfloat1(__builtin_bit_cast(float, a.v)); }

}  // namespace TESSERA_SIMD_ISA_NS
}  // namespace tessera::simd
