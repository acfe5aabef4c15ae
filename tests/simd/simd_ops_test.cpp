// Every lane operation of every width against plain scalar C++, bit for bit
// (NaN matches any NaN): the arithmetic is the same IEEE operation, except
// fma, which is fused exactly when the copy's target has FMA (AVX2, AVX-512).
#include "simd_isa_list.h"

#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <random>

namespace tessera::simd_test {
namespace {

std::uint32_t bits_of(float x) {
    std::uint32_t u;
    std::memcpy(&u, &x, 4);
    return u;
}
float float_of(std::int32_t i) {
    float f;
    std::memcpy(&f, &i, 4);
    return f;
}
bool same_float(float x, float y) { return (std::isnan(x) && std::isnan(y)) || bits_of(x) == bits_of(y); }
std::int32_t wrap(std::uint32_t u) { return static_cast<std::int32_t>(u); }

// cvtps2dq / cvttps2dq: ties to even (the default rounding mode), INT_MIN out of range.
std::int32_t cvt(float x, bool truncate) {
    if (!(x >= -2147483648.0f && x < 2147483648.0f)) return INT32_MIN;
    return static_cast<std::int32_t>(truncate ? std::trunc(x) : std::nearbyint(x));
}

OpInputs make_inputs(unsigned seed, int shift) {
    OpInputs in{};
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> wide(-1000.0f, 1000.0f);
    const float specials[] = {0.0f, -0.0f, 0.5f, 1.5f, 2.5f, -0.5f, -1.5f, -2.5f, 3.0e9f, -3.0e9f, 1e-40f, -1e-42f,
                              INFINITY, -INFINITY, NAN, 1.0f, -1.0f, 8388608.5f, 2147483520.0f, -2147483648.0f};
    constexpr int kSpecials = sizeof(specials) / sizeof(specials[0]);
    for (int k = 0; k < kCount; ++k) {
        in.a[k] = k < kSpecials ? specials[k] : wide(rng);
        in.b[k] = (k % 7 == 0) ? in.a[k] : wide(rng);  // some equal pairs for cmp_eq
        if (k == 3) in.b[k] = NAN;
        in.c[k] = wide(rng);
        in.ia[k] = k < 4 ? (k == 0 ? INT32_MIN : k == 1 ? INT32_MAX : k == 2 ? -1 : 0) : static_cast<std::int32_t>(rng());
        in.ib[k] = (k % 5 == 0) ? in.ia[k] : static_cast<std::int32_t>(rng());
    }
    in.shift = shift;
    return in;
}

class SimdOps : public testing::TestWithParam<IsaCopy> {};

TEST_P(SimdOps, WidthIsTheIsaLevelsWidth) {
    const IsaCopy& isa = GetParam();
    TESSERA_SKIP_UNLESS_CPU_RUNS(isa);
    EXPECT_EQ(isa.lane_width(), isa.level == 4 ? 16 : isa.level == 3 ? 8 : isa.level == 2 ? 4 : 1);
    EXPECT_EQ(isa.fused_fma(), isa.level >= 3);
}

TEST_P(SimdOps, EveryOperationMatchesScalarBitForBit) {
    const IsaCopy& isa = GetParam();
    TESSERA_SKIP_UNLESS_CPU_RUNS(isa);
    const int width = isa.lane_width();
    for (int shift : {0, 1, 7, 31}) {
        const OpInputs in = make_inputs(1234u + unsigned(shift), shift);
        auto out = std::make_unique<OpOutputs>();
        isa.run_ops(in, *out);
        for (int k = 0; k < kCount; ++k) {
            const float a = in.a[k], b = in.b[k], c = in.c[k];
            const std::int32_t ia = in.ia[k], ib = in.ib[k];
            const std::uint32_t ua = std::uint32_t(ia), ub = std::uint32_t(ib);
            float fused_or_not;
            if (isa.fused_fma()) {
                fused_or_not = std::fma(a, b, c);
            } else {
                const float p = a * b;
                fused_or_not = p + c;
            }
            const float expect_f[kFloatOpCount] = {
                a + b, a - b, a * b, a / b, -a, fused_or_not, a < b ? a : b, a > b ? a : b, std::fabs(a),
                std::sqrt(a), 1.0f / std::sqrt(a), 1.0f / a, std::floor(a), a < b ? a : c, float(ia),
                float_of(ia)};
            for (int op = 0; op < kFloatOpCount; ++op)
                EXPECT_TRUE(same_float(out->f[op][k], expect_f[op]))
                    << "float op " << op << " lane " << k << ": a=" << a << " b=" << b << " c=" << c << " got "
                    << out->f[op][k] << " want " << expect_f[op];

            const std::int32_t expect_i[kIntOpCount] = {
                cvt(a, false), cvt(a, true), std::int32_t(bits_of(a)), wrap(ua + ub), wrap(ua - ub), wrap(ua * ub),
                wrap(0u - ua), wrap(ua << shift), ia >> shift, wrap(ua >> shift), ia & ib, ia | ib, ia ^ ib,
                ia < ib ? ia : ib, ia > ib ? ia : ib, ia > ib ? ia : wrap(ub * 3u)};
            for (int op = 0; op < kIntOpCount; ++op)
                EXPECT_EQ(out->i[op][k], expect_i[op]) << "int op " << op << " lane " << k << " a=" << a
                                                      << " ia=" << ia << " ib=" << ib << " shift=" << shift;

            const bool lt = a < b, gt = a > c;
            const bool expect_m[kMaskOpCount] = {lt, a <= b, a > b, a >= b, a == b, a != b, ia == ib, ia != ib,
                                                 ia < ib, ia <= ib, ia > ib, ia >= ib, std::isfinite(a),
                                                 std::isnan(a), lt && gt, lt || gt, lt != gt, !lt};
            for (int op = 0; op < kMaskOpCount; ++op)
                EXPECT_EQ(out->m[op][k], expect_m[op] ? 1 : 0) << "mask op " << op << " lane " << k << " a=" << a;
        }
        for (int v = 0; v < kCount / width; ++v) {
            int bits = 0;
            for (int lane = 0; lane < width; ++lane)
                if (in.a[v * width + lane] < in.b[v * width + lane]) bits |= 1 << lane;
            EXPECT_EQ(out->movemask[v], bits) << "vector " << v;
            EXPECT_EQ(out->any[v], bits != 0);
            EXPECT_EQ(out->all[v], bits == (1 << width) - 1);
            EXPECT_EQ(out->none[v], bits == 0);
        }
    }
}

TEST_P(SimdOps, RoundToIntTiesToEven) {
    const IsaCopy& isa = GetParam();
    TESSERA_SKIP_UNLESS_CPU_RUNS(isa);
    OpInputs in = make_inputs(7u, 0);
    const float ties[8] = {0.5f, 1.5f, 2.5f, -0.5f, -1.5f, -2.5f, 254.5f, 76.5f};
    const std::int32_t want[8] = {0, 2, 2, 0, -2, -2, 254, 76};
    for (int k = 0; k < kCount; ++k) in.a[k] = ties[k % 8];
    auto out = std::make_unique<OpOutputs>();
    isa.run_ops(in, *out);
    for (int k = 0; k < kCount; ++k) {
        EXPECT_EQ(out->i[kRoundToInt][k], want[k % 8]) << ties[k % 8];
        EXPECT_EQ(out->i[kTruncToInt][k], std::int32_t(ties[k % 8])) << ties[k % 8];
    }
}

TEST_P(SimdOps, AosRecordsBecomeSoaLanesWithoutReadingPastTheEnd) {
    const IsaCopy& isa = GetParam();
    TESSERA_SKIP_UNLESS_CPU_RUNS(isa);
    const int width = isa.lane_width();
    // Exactly sized heap arrays: AddressSanitizer builds catch any over-read.
    auto records4 = std::make_unique<float[]>(4 * kCount);
    auto records3 = std::make_unique<float[]>(3 * kCount);
    auto strided = std::make_unique<float[]>(5 * kCount);
    for (int k = 0; k < 4 * kCount; ++k) records4[k] = float(k) + 0.25f;
    for (int k = 0; k < 3 * kCount; ++k) records3[k] = -float(k);
    for (int k = 0; k < 5 * kCount; ++k) strided[k] = float(k) * 2.0f;
    auto out = std::make_unique<MemoryOutputs>();
    isa.run_memory(records4.get(), records3.get(), strided.get(), *out);
    for (int k = 0; k < kCount; ++k) {
        for (int c = 0; c < 4; ++c) EXPECT_EQ(out->aos4[c][k], records4[4 * k + c]) << "record " << k << " c " << c;
        for (int c = 0; c < 3; ++c) EXPECT_EQ(out->aos3[c][k], records3[3 * k + c]) << "record " << k << " c " << c;
        EXPECT_EQ(out->soa[k], strided[5 * k + 2]);
        EXPECT_EQ(out->gathered[k], 1000 + (37 * k + 11) % kCount) << k;
        EXPECT_EQ(out->aligned[k], records4[k]);
    }
    for (int n = 0; n <= width; ++n) {
        for (int lane = 0; lane < width; ++lane) {
            EXPECT_EQ(out->first[n][lane], lane < n ? records4[lane] : 0.0f) << "load_first n=" << n;
            EXPECT_EQ(out->stored[n][lane], lane < n ? records4[lane] : -1.0f) << "store_first n=" << n;
        }
        for (int k = width; k < kCount; ++k) EXPECT_EQ(out->stored[n][k], -1.0f);
    }
}

INSTANTIATE_TEST_SUITE_P(Isa, SimdOps, testing::ValuesIn(kIsaCopies), isa_name);

}  // namespace
}  // namespace tessera::simd_test
