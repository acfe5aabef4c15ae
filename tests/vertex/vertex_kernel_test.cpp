// The vertex kernels of every instruction set against the independent double
// reference (reference_vertex.h) on random draws, and against each other.
#include "vertex_test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

namespace tessera::test {
namespace {

// Stated tolerances (the measured maxima are printed by the tests).
// Against the double reference: float rounding of the transforms, and pow
// with shininess/spot exponents up to 128 amplifying a few ulps of n.h.
constexpr double kColorTolerance = 2e-5;             // absolute, colors in [0, 1] (measured 7.7e-6)
constexpr double kPositionRelTolerance = 3e-7;       // relative to the size of the terms (measured 6.8e-8)
// Between copies: AVX2 and AVX-512 fuse the lighting's multiply-adds, SSE4
// and scalar do not (positions are never fused: bit-identical everywhere).
constexpr double kFusedVsSse4ColorTolerance = 1.5e-5;  // absolute (measured 7.5e-6)

bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof(float)) == 0; }

struct MaxErrors {
    double color = 0, position = 0;
};

// |got - want| / (1 + the magnitude of the terms that were summed).
double position_error(float got, double want, double scale) { return std::fabs(double(got) - want) / (1.0 + scale); }

void compare_with_reference(const DrawState& s, const Mesh& m, const OutputBuffers& b, std::size_t from, std::size_t to,
                            MaxErrors& worst, const char* what) {
    const bool two_sided = s.lighting && s.light_model.two_sided;
    for (std::size_t i = from; i < to; ++i) {
        const ReferenceVertex r = reference_vertex(s, m.positions[i], m.normal(i), m.color(i));
        const glm::dvec4 eye = glm::dmat4(s.view) * glm::dmat4(s.model) * glm::dvec4(m.positions[i]);
        const double scale = glm::length(eye) * 4.0;
        for (int c = 0; c < 4; ++c) {
            const double e = position_error(b.out.clip[c][i], r.clip[c], scale);
            worst.position = std::max(worst.position, e);
            ASSERT_LE(e, kPositionRelTolerance) << what << " vertex " << i << " clip[" << c << "]";
        }
        for (int p = 0; p < s.clip_plane_count; ++p) {
            const double e = position_error(b.out.clip_dist[p][i], r.clip_dist[p], scale);
            worst.position = std::max(worst.position, e);
            ASSERT_LE(e, kPositionRelTolerance) << what << " vertex " << i << " clip_dist[" << p << "]";
        }
        if (r.near_discontinuity) continue;
        for (int c = 0; c < 4; ++c) {
            const double e = std::fabs(b.out.front[c][i] - r.front[c]);
            worst.color = std::max(worst.color, e);
            ASSERT_LE(e, kColorTolerance) << what << " vertex " << i << " front[" << c << "] = " << b.out.front[c][i]
                                          << ", reference " << r.front[c];
            if (two_sided) {
                const double eb = std::fabs(b.out.back[c][i] - r.back[c]);
                worst.color = std::max(worst.color, eb);
                ASSERT_LE(eb, kColorTolerance) << what << " vertex " << i << " back[" << c << "] = " << b.out.back[c][i]
                                               << ", reference " << r.back[c];
            }
        }
    }
}

class VertexKernels : public testing::TestWithParam<KernelCopy> {};

TEST_P(VertexKernels, MatchTheDoubleReferenceOnRandomDraws) {
    const KernelCopy& k = GetParam();
    TESSERA_SKIP_UNLESS_CPU_RUNS(k);
    MaxErrors worst;
    int skipped = 0;
    for (unsigned seed = 0; seed < 400; ++seed) {
        Random r(seed);
        const DrawState s = random_state(r);
        const Mesh m = random_mesh(r, 1 + std::size_t(r.below(45)), r.coin(0.9), r.coin(0.5));
        const OutputBuffers b = shade(k, s, m);
        ASSERT_TRUE(b.guard_intact()) << "wrote past the padded outputs, seed " << seed;
        compare_with_reference(s, m, b, 0, m.positions.size(), worst, k.name);
        if (HasFatalFailure()) {
            ADD_FAILURE() << "seed " << seed;
            return;
        }
        for (std::size_t i = 0; i < m.positions.size(); ++i)
            skipped += reference_vertex(s, m.positions[i], m.normal(i), m.color(i)).near_discontinuity;
    }
    std::printf("[%s] vs double reference: max color error %.2e, max position error %.2e (relative); %d vertices "
                "near a discontinuity skipped\n",
                k.name, worst.color, worst.position, skipped);
}

TEST_P(VertexKernels, ShadeOnlyTheirRangeAndNeverReadPastTheInputs) {
    const KernelCopy& k = GetParam();
    TESSERA_SKIP_UNLESS_CPU_RUNS(k);
    Random r(99);
    DrawState s = random_state(r);
    s.lighting = true;
    // 37 vertices in exactly sized heap arrays (AddressSanitizer catches over-reads);
    // shade [16, 37): a first that is a multiple of kVertexPad and a ragged tail.
    const Mesh m = random_mesh(r, 37, true, true);
    const OutputBuffers b = shade(k, s, m, 16, 21);
    EXPECT_TRUE(b.guard_intact());
    for (std::size_t i = 0; i < 16; ++i) EXPECT_EQ(b.out.clip[0][i], kSentinel) << "vertex " << i << " was written";
    MaxErrors worst;
    compare_with_reference(s, m, b, 16, 37, worst, k.name);
}

INSTANTIATE_TEST_SUITE_P(Isa, VertexKernels, testing::ValuesIn(kKernelCopies), kernel_name);

// Positions decide which triangle owns a pixel, so clip coordinates and
// clip distances must not depend on the instruction set (pipeline.md 7):
// every copy computes them with the same unfused operations.
TEST(VertexKernelsAgree, ClipCoordinatesAndClipDistancesAreBitIdenticalOnEveryIsa) {
    int draws = 0;
    for (unsigned seed = 5000; seed < 6500; ++seed) {
        Random r(seed);
        DrawState s = random_state(r);
        if (r.coin(0.3)) s.lighting = false;
        const Mesh m = random_mesh(r, 1 + std::size_t(r.below(70)), r.coin(0.9), r.coin(0.5));
        const OutputBuffers want = shade(kKernelCopies[0], s, m);
        for (const KernelCopy& k : kKernelCopies) {
            if (k.level == 1 || !cpu_runs(k)) continue;
            const OutputBuffers got = shade(k, s, m);
            for (std::size_t i = 0; i < m.positions.size(); ++i) {
                for (int c = 0; c < 4; ++c)
                    ASSERT_TRUE(same_bits(got.out.clip[c][i], want.out.clip[c][i]))
                        << k.name << " seed " << seed << " vertex " << i << " clip[" << c << "]: " << got.out.clip[c][i]
                        << " vs scalar " << want.out.clip[c][i];
                for (int p = 0; p < s.clip_plane_count; ++p)
                    ASSERT_TRUE(same_bits(got.out.clip_dist[p][i], want.out.clip_dist[p][i]))
                        << k.name << " seed " << seed << " vertex " << i << " clip_dist[" << p << "]";
            }
        }
        ++draws;
    }
    std::printf("clip xyzw and clip distances bit-identical on every ISA for %d random draws\n", draws);
}

// Colors: scalar and SSE4 (no FMA) agree bit for bit; AVX2 and AVX-512 fuse
// the lighting's multiply-adds and stay close.
TEST(VertexKernelsAgree, ScalarAndSse4ColorsAreBitIdenticalFusedCopiesAreClose) {
    const KernelCopy &scalar = kKernelCopies[0], &sse4 = kKernelCopies[1];
    if (!cpu_runs(sse4)) GTEST_SKIP() << "no SSE4.1";
    double worst_color[5] = {};
    for (unsigned seed = 1000; seed < 1300; ++seed) {
        Random r(seed);
        const DrawState s = random_state(r);
        const Mesh m = random_mesh(r, 1 + std::size_t(r.below(45)), r.coin(0.9), r.coin(0.5));
        const OutputBuffers a = shade(scalar, s, m), b = shade(sse4, s, m);
        for (std::size_t arr = 0; arr < a.arrays.size(); ++arr)
            for (std::size_t i = 0; i < m.positions.size(); ++i)
                ASSERT_TRUE(same_bits(a.arrays[arr][i], b.arrays[arr][i]))
                    << "seed " << seed << " array " << arr << " vertex " << i << ": " << a.arrays[arr][i] << " vs "
                    << b.arrays[arr][i];
        for (const KernelCopy& k : kKernelCopies) {
            if (k.level < 3 || !cpu_runs(k)) continue;
            const OutputBuffers c = shade(k, s, m);
            for (std::size_t i = 0; i < m.positions.size(); ++i) {
                if (reference_vertex(s, m.positions[i], m.normal(i), m.color(i)).near_discontinuity) continue;
                for (std::size_t arr = 4; arr < (s.lighting && s.light_model.two_sided ? 12u : 8u); ++arr) {
                    const double e = std::fabs(double(c.arrays[arr][i]) - double(b.arrays[arr][i]));
                    worst_color[k.level] = std::max(worst_color[k.level], e);
                    ASSERT_LE(e, kFusedVsSse4ColorTolerance) << k.name << " seed " << seed << " array " << arr
                                                             << " vertex " << i;
                }
            }
        }
    }
    std::printf("vs sse4: max color difference avx2 %.2e, avx512 %.2e (1/255 = 3.9e-3)\n", worst_color[3],
                worst_color[4]);
}

TEST(VertexKernelsDispatch, EachLevelGetsItsCopy) {
    EXPECT_EQ(detail::vertex_kernels_for(SimdLevel::Scalar).shade_vertices, &detail::isa_scalar::shade_vertices);
    EXPECT_EQ(detail::vertex_kernels_for(SimdLevel::SSE4).shade_vertices, &detail::isa_sse4::shade_vertices);
    EXPECT_EQ(detail::vertex_kernels_for(SimdLevel::AVX2).shade_vertices, &detail::isa_avx2::shade_vertices);
    EXPECT_EQ(detail::vertex_kernels_for(SimdLevel::AVX512).shade_vertices, &detail::isa_avx512::shade_vertices);
}

}  // namespace
}  // namespace tessera::test
