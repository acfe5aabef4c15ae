// log2 / exp2 / pow of every width against double-precision libm, with the
// precision of simd/include/tessera/simd/math.h asserted in ulps (of the
// exact result), their special values, and agreement between the widths.
#include "simd_isa_list.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

namespace tessera::simd_test {
namespace {

// Bounds asserted (math.h states the measured figures; small margin).
constexpr double kLog2MaxUlp = 2.0;
constexpr double kExp2MaxUlp = 1.5;
double pow_max_ulp(double y_log2_x) { return 2.25 * (1.0 + std::fabs(y_log2_x)); }

double ulp_of(double exact) {
    int e;
    std::frexp(exact, &e);
    return std::ldexp(1.0, std::max(e - 24, -149));  // float ulp at |exact| (subnormal spacing below)
}
bool is_normal_float(double x) { return std::fabs(x) >= FLT_MIN && std::fabs(x) <= FLT_MAX; }

struct MathRun {
    std::vector<float> x, y, log2_x, exp2_x, pow_xy;
    explicit MathRun(std::size_t n) : x(n), y(n), log2_x(n), exp2_x(n), pow_xy(n) {}
    void run(const IsaCopy& isa) {
        isa.run_math({x.data(), y.data(), log2_x.data(), exp2_x.data(), pow_xy.data(), int(x.size())});
    }
};

class SimdMath : public testing::TestWithParam<IsaCopy> {};

TEST_P(SimdMath, Log2IsAccurateOverEveryPositiveFloat) {
    const IsaCopy& isa = GetParam();
    TESSERA_SKIP_UNLESS_CPU_RUNS(isa);
    MathRun r(1 << 20);
    std::mt19937 rng(11);
    for (std::size_t k = 0; k < r.x.size(); ++k) {
        const std::uint32_t b = 1u + rng() % 0x7f7fffffu;  // (0, FLT_MAX], subnormals included
        std::memcpy(&r.x[k], &b, 4);
        if (k % 4 == 0) r.x[k] = 1.0f + std::ldexp(float(int(rng() % 2000000) - 1000000), -24);  // near 1
        r.y[k] = 1.0f;
    }
    r.run(isa);
    double worst = 0.0;
    for (std::size_t k = 0; k < r.x.size(); ++k) {
        const double exact = std::log2(double(r.x[k]));
        const double err = exact == 0.0 ? std::fabs(r.log2_x[k]) : std::fabs(r.log2_x[k] - exact) / ulp_of(exact);
        worst = std::max(worst, err);
        ASSERT_LE(err, kLog2MaxUlp) << "log2(" << r.x[k] << ") = " << r.log2_x[k] << ", exact " << exact;
    }
    std::printf("[%s] log2: max error %.2f ulp\n", isa.name, worst);
}

TEST_P(SimdMath, Exp2IsAccurateWhereTheResultIsNormal) {
    const IsaCopy& isa = GetParam();
    TESSERA_SKIP_UNLESS_CPU_RUNS(isa);
    MathRun r(1 << 20);
    std::mt19937 rng(12);
    std::uniform_real_distribution<float> range(-126.0f, 128.0f);
    for (std::size_t k = 0; k < r.x.size(); ++k) {
        r.x[k] = k % 3 == 0 ? std::uniform_real_distribution<float>(-1.0f, 1.0f)(rng) : range(rng);
        r.y[k] = 1.0f;
    }
    r.run(isa);
    double worst = 0.0;
    for (std::size_t k = 0; k < r.x.size(); ++k) {
        const double exact = std::exp2(double(r.x[k]));
        if (!is_normal_float(exact)) continue;
        const double err = std::fabs(r.exp2_x[k] - exact) / ulp_of(exact);
        worst = std::max(worst, err);
        ASSERT_LE(err, kExp2MaxUlp) << "exp2(" << r.x[k] << ") = " << r.exp2_x[k] << ", exact " << exact;
    }
    std::printf("[%s] exp2: max error %.2f ulp\n", isa.name, worst);
}

TEST_P(SimdMath, PowIsAccurateForLightingExponents) {
    const IsaCopy& isa = GetParam();
    TESSERA_SKIP_UNLESS_CPU_RUNS(isa);
    MathRun r(1 << 20);
    std::mt19937 rng(13);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (std::size_t k = 0; k < r.x.size(); ++k) {
        r.x[k] = k % 2 ? 1.0f - unit(rng) * 1e-3f : unit(rng);  // n.h is mostly near 1 where it matters
        if (k % 7 == 0) r.x[k] = unit(rng) * 4.0f;                  // unnormalized normals: x > 1
        const float ymax = k % 3 == 0 ? 1e4f : k % 3 == 1 ? 128.0f : 2.0f;
        r.y[k] = unit(rng) * ymax;
    }
    r.run(isa);
    double worst_small = 0.0, worst_factor = 0.0;
    for (std::size_t k = 0; k < r.x.size(); ++k) {
        const double exact = std::pow(double(r.x[k]), double(r.y[k]));
        const double t = double(r.y[k]) * std::log2(double(r.x[k]));
        ASSERT_TRUE(std::isfinite(r.pow_xy[k]) || exact > FLT_MAX) << r.x[k] << "^" << r.y[k];
        if (!is_normal_float(exact)) continue;
        const double err = std::fabs(r.pow_xy[k] - exact) / ulp_of(exact);
        worst_factor = std::max(worst_factor, err / (1.0 + std::fabs(t)));
        if (std::fabs(t) < 1.0) worst_small = std::max(worst_small, err);
        ASSERT_LE(err, pow_max_ulp(t)) << r.x[k] << "^" << r.y[k] << " = " << r.pow_xy[k] << ", exact " << exact;
    }
    std::printf("[%s] pow: max error %.2f ulp where |y log2 x| < 1; max error / (1 + |y log2 x|) = %.2f ulp\n",
                isa.name, worst_small, worst_factor);
}

TEST_P(SimdMath, SpecialValues) {
    const IsaCopy& isa = GetParam();
    TESSERA_SKIP_UNLESS_CPU_RUNS(isa);
    struct Case { float x, y, pow; };
    const Case cases[] = {
        {0.0f, 0.0f, 1.0f},        // OpenGL: 0^0 = 1
        {0.0f, 1e4f, 0.0f},        {0.0f, 0.5f, 0.0f}, {1e-30f, 1e4f, 0.0f},  // huge y, tiny x: 0, finite
        {1e-45f, 128.0f, 0.0f},    {0.5f, 1e4f, 0.0f}, {1.0f, 1e4f, 1.0f},    {7.0f, 0.0f, 1.0f},
        {2.0f, 3.0f, 8.0f},        {4.0f, 0.5f, 2.0f}, {2.0f, 1e4f, INFINITY}, {0.0f, -1.0f, INFINITY},
        {INFINITY, 0.0f, 1.0f},
    };
    constexpr int kCases = sizeof(cases) / sizeof(cases[0]);
    MathRun r(64);
    for (int k = 0; k < 64; ++k) r.x[k] = cases[k % kCases].x, r.y[k] = cases[k % kCases].y;
    r.run(isa);
    for (int k = 0; k < 64; ++k) {
        const Case& c = cases[k % kCases];
        EXPECT_EQ(r.pow_xy[k], c.pow) << c.x << "^" << c.y;
    }

    MathRun s(64);
    const float xs[8] = {0.0f, -1.0f, INFINITY, NAN, 1.0f, 0.25f, 1e-45f, -INFINITY};
    for (int k = 0; k < 64; ++k) s.x[k] = xs[k % 8], s.y[k] = 1.0f;
    s.run(isa);
    for (int k = 0; k < 64; k += 8) {
        EXPECT_EQ(s.log2_x[k + 0], -INFINITY);
        EXPECT_TRUE(std::isnan(s.log2_x[k + 1]));
        EXPECT_EQ(s.log2_x[k + 2], INFINITY);
        EXPECT_TRUE(std::isnan(s.log2_x[k + 3]));
        EXPECT_EQ(s.log2_x[k + 4], 0.0f);
        EXPECT_EQ(s.log2_x[k + 5], -2.0f);
        EXPECT_EQ(s.log2_x[k + 6], -149.0f);
        EXPECT_TRUE(std::isnan(s.log2_x[k + 7]));
        EXPECT_EQ(s.exp2_x[k + 0], 1.0f);
        EXPECT_EQ(s.exp2_x[k + 2], INFINITY);
        EXPECT_TRUE(std::isnan(s.exp2_x[k + 3]));
        EXPECT_EQ(s.exp2_x[k + 7], 0.0f);
    }

    // Exact powers of two, across the whole range including subnormals.
    MathRun p(288);
    for (int k = 0; k < 288; ++k) p.x[k] = float(k - 149), p.y[k] = 1.0f;
    p.run(isa);
    for (int k = 0; k < 288; ++k) {
        const float want = k - 149 <= 127 ? std::ldexp(1.0f, k - 149) : INFINITY;
        EXPECT_EQ(p.exp2_x[k], want) << "exp2(" << k - 149 << ")";
    }
    MathRun q(288);  // a multiple of every width (16)
    for (int k = 0; k < 288; ++k) q.x[k] = std::ldexp(1.0f, k - 149), q.y[k] = 1.0f;
    q.run(isa);
    for (int k = 0; k < 277; ++k) EXPECT_EQ(q.log2_x[k], float(k - 149)) << "log2(2^" << k - 149 << ")";
}

// Scalar and SSE4 run the same IEEE operations (mul + add for fma): their
// results must be identical; AVX2 fuses its fma and may differ by rounding.
TEST(SimdMathAcrossWidths, ScalarAndSse4AreBitIdentical) {
    if (!cpu_runs(kIsaCopies[1])) GTEST_SKIP() << "no SSE4.1";
    MathRun a(1 << 16), b(1 << 16);
    std::mt19937 rng(14);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (std::size_t k = 0; k < a.x.size(); ++k) {
        a.x[k] = b.x[k] = k % 2 ? unit(rng) * 200.0f - 100.0f : unit(rng);
        a.y[k] = b.y[k] = unit(rng) * 200.0f;
    }
    a.run(kIsaCopies[0]);
    b.run(kIsaCopies[1]);
    for (std::size_t k = 0; k < a.x.size(); ++k) {
        ASSERT_EQ(std::memcmp(&a.log2_x[k], &b.log2_x[k], 4), 0) << "log2 " << a.x[k];
        ASSERT_EQ(std::memcmp(&a.exp2_x[k], &b.exp2_x[k], 4), 0) << "exp2 " << a.x[k];
        ASSERT_EQ(std::memcmp(&a.pow_xy[k], &b.pow_xy[k], 4), 0) << "pow " << a.x[k] << " " << a.y[k];
    }
}

// The approximations behind DeviceOptions::fast_pow and fast_rsqrt, with the
// bounds math.h and device.h state (relative errors; measured figures printed).
TEST_P(SimdMath, FastApproximationsMeetTheirBounds) {
    const IsaCopy& isa = GetParam();
    TESSERA_SKIP_UNLESS_CPU_RUNS(isa);
    constexpr std::size_t n = 1 << 18;
    std::vector<float> x(n), lg(n), ex(n), rs(n);
    std::mt19937 rng(31);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (std::size_t k = 0; k < n; ++k) {
        // Normal floats over the whole range, a quarter of them near 1.
        x[k] = k % 4 ? std::ldexp(1.0f + unit(rng), int(rng() % 253) - 126) : 1.0f + (unit(rng) - 0.5f) * 0.1f;
    }
    isa.run_fast_math({x.data(), lg.data(), ex.data(), rs.data(), int(n)});
    double worst_log = 0, worst_rsqrt = 0;
    const double rsqrt_bound = isa.level >= 4 ? std::ldexp(1.0, -14) : 1.5 * std::ldexp(1.0, -12);
    for (std::size_t k = 0; k < n; ++k) {
        const double exact = std::log2(double(x[k]));
        const double err = std::fabs(lg[k] - exact);
        ASSERT_LE(err, 4.0e-4 * std::fabs(exact) + 1e-6) << "log2_fast(" << x[k] << ") = " << lg[k];
        if (std::fabs(exact) > 1e-3) worst_log = std::max(worst_log, err / std::fabs(exact));
        const double r = 1.0 / std::sqrt(double(x[k]));
        const double rel = std::fabs(rs[k] - r) / r;
        worst_rsqrt = std::max(worst_rsqrt, rel);
        ASSERT_LE(rel, rsqrt_bound) << "rsqrt_approx(" << x[k] << ") = " << rs[k];
    }
    // exp2_fast over [-126, 127].
    for (std::size_t k = 0; k < n; ++k) x[k] = -126.0f + 253.0f * unit(rng);
    isa.run_fast_math({x.data(), lg.data(), ex.data(), rs.data(), int(n)});
    double worst_exp = 0;
    for (std::size_t k = 0; k < n; ++k) {
        const double exact = std::exp2(double(x[k]));
        const double rel = std::fabs(ex[k] - exact) / exact;
        worst_exp = std::max(worst_exp, rel);
        ASSERT_LE(rel, 1.05e-4) << "exp2_fast(" << x[k] << ") = " << ex[k];
    }
    std::printf("[%s] log2_fast: max relative error %.2e; exp2_fast: %.2e; rsqrt_approx: %.2e\n", isa.name,
                worst_log, worst_exp, worst_rsqrt);
}

INSTANTIATE_TEST_SUITE_P(Isa, SimdMath, testing::ValuesIn(kIsaCopies), isa_name);

}  // namespace
}  // namespace tessera::simd_test
