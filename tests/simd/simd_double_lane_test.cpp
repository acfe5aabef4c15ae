// The scalar lanes in this (baseline) translation unit: vdouble1, the lane
// of reference pipelines, and vfloat1 used directly.
#include <tessera/simd/simd.h>

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>

namespace tessera::simd {
namespace {

TEST(DoubleLane, ArithmeticIsDoublePrecision) {
    const vdouble1 a(1.0), b(3.0);
    EXPECT_EQ((a / b).v, 1.0 / 3.0);
    EXPECT_EQ(fma(vdouble1(0.1), vdouble1(10.0), vdouble1(-1.0)).v, TESSERA_SIMD_FUSED_FMA ? std::fma(0.1, 10.0, -1.0) : 0.1 * 10.0 - 1.0);
    EXPECT_EQ(sqrt(vdouble1(2.0)).v, std::sqrt(2.0));
    EXPECT_EQ(rsqrt(vdouble1(4.0)).v, 0.5);
    EXPECT_EQ(rcp(vdouble1(8.0)).v, 0.125);
    EXPECT_EQ(floor(vdouble1(-1.5)).v, -2.0);
    EXPECT_EQ(abs(vdouble1(-3.0)).v, 3.0);
    EXPECT_EQ(min(vdouble1(1.0), vdouble1(2.0)).v, 1.0);
    EXPECT_EQ(max(vdouble1(1.0), vdouble1(2.0)).v, 2.0);
    EXPECT_EQ(round_to_int(vdouble1(2.5)).v, 2);
    EXPECT_EQ(round_to_int(vdouble1(-3.5)).v, -4);
    EXPECT_EQ(trunc_to_int(vdouble1(-3.7)).v, -3);
    EXPECT_EQ(round_to_int(vdouble1(1e12)).v, INT32_MIN);
    EXPECT_EQ(to_double(vint1(7)).v, 7.0);
}

TEST(DoubleLane, MasksAndSelect) {
    const vdouble1 a(1.0), b(2.0);
    EXPECT_TRUE(any(cmp_lt(a, b)));
    EXPECT_TRUE(none(cmp_gt(a, b)));
    EXPECT_TRUE(all(cmp_le(a, a) & cmp_ge(a, a) & cmp_eq(a, a)));
    EXPECT_TRUE(any(cmp_neq(vdouble1(NAN), vdouble1(NAN))));
    EXPECT_EQ(movemask(cmp_lt(a, b)), 1);
    EXPECT_EQ(select(cmp_lt(a, b), a, b).v, 1.0);
    EXPECT_FALSE(any(is_finite(vdouble1(INFINITY))));
    EXPECT_TRUE(any(is_finite(vdouble1(1e300))));
    EXPECT_TRUE(any(is_nan(vdouble1(NAN))));
}

TEST(DoubleLane, PowFollowsOpenGl) {
    EXPECT_EQ(pow(vdouble1(0.0), vdouble1(0.0)).v, 1.0);
    EXPECT_EQ(pow(vdouble1(0.0), vdouble1(5.0)).v, 0.0);
    EXPECT_EQ(pow(vdouble1(1e-30), vdouble1(1e4)).v, 0.0);
    EXPECT_DOUBLE_EQ(pow(vdouble1(0.5), vdouble1(3.0)).v, 0.125);
    EXPECT_DOUBLE_EQ(log2(vdouble1(8.0)).v, 3.0);
    EXPECT_DOUBLE_EQ(exp2(vdouble1(-2.0)).v, 0.25);
}

TEST(FloatLane, ScalarMinMaxFollowMinpsForNaN) {
    // minps/maxps return the second operand when either is NaN.
    EXPECT_EQ(min(vfloat1(NAN), vfloat1(1.0f)).v, 1.0f);
    EXPECT_TRUE(std::isnan(min(vfloat1(1.0f), vfloat1(NAN)).v));
    EXPECT_EQ(max(vfloat1(NAN), vfloat1(1.0f)).v, 1.0f);
    EXPECT_TRUE(std::isnan(clamp(vfloat1(NAN), vfloat1(0.0f), vfloat1(1.0f)).v));  // clamp propagates NaN
    EXPECT_EQ(clamp(vfloat1(3.0f), vfloat1(0.0f), vfloat1(1.0f)).v, 1.0f);
}

TEST(NativeLanes, MatchTheCompileFlags) {
    EXPECT_EQ(native::width, TESSERA_SIMD_HAS_AVX512 ? 16 : TESSERA_SIMD_HAS_AVX2 ? 8 : TESSERA_SIMD_HAS_SSE4 ? 4 : 1);
    EXPECT_EQ(native::vfloat::width, native::width);
    EXPECT_EQ(lanes<1>::vfloat::width, 1);
}

}  // namespace
}  // namespace tessera::simd
