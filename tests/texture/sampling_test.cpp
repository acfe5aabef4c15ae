// The kernels' sampler (texture/texture_sampling.h, here on scalar lanes)
// against a double-precision reference written from OpenGL ES 1.1 3.8:
// nearest, linear and the four mipmap filters, repeat and clamp-to-edge at
// the edges, the magnification/minification switch c, lambda, and every
// texture environment mode.
#include "texture/texture_sampling.h"

#include <tessera/simd/simd.h>
#include <tessera/texture.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace {

using namespace tessera;
using detail::SamplerUniforms;
using V = simd::vfloat1;

// ---- the reference ----

glm::dvec4 ref_texel(const Texture& t, int level, int i, int j) { return glm::dvec4(t.texel(level, i, j)) / 255.0; }

int ref_wrap(int i, int n, TextureWrap w) {
    if (w == TextureWrap::Repeat) return ((i % n) + n) % n;
    return i < 0 ? 0 : (i >= n ? n - 1 : i);
}

glm::dvec4 ref_level(const Texture& t, int level, double s, double tc, bool linear, const TextureUnit& u) {
    const int w = t.level_width(level), h = t.level_height(level);
    if (!linear) {
        // 3.8.7: i = floor(u); clamp-to-edge clamps to [0, N - 1], repeat wraps.
        const int i = ref_wrap(int(std::floor(s * w)), w, u.wrap_s);
        const int j = ref_wrap(int(std::floor(tc * h)), h, u.wrap_t);
        return ref_texel(t, level, i, j);
    }
    const double x = s * w - 0.5, y = tc * h - 0.5;
    const int i0 = int(std::floor(x)), j0 = int(std::floor(y));
    const double a = x - std::floor(x), b = y - std::floor(y);
    const int ia = ref_wrap(i0, w, u.wrap_s), ib = ref_wrap(i0 + 1, w, u.wrap_s);
    const int ja = ref_wrap(j0, h, u.wrap_t), jb = ref_wrap(j0 + 1, h, u.wrap_t);
    return (1 - a) * (1 - b) * ref_texel(t, level, ia, ja) + a * (1 - b) * ref_texel(t, level, ib, ja) +
           (1 - a) * b * ref_texel(t, level, ia, jb) + a * b * ref_texel(t, level, ib, jb);
}

glm::dvec4 ref_sample(const Texture& t, const TextureUnit& u, double s, double tc, double lambda) {
    using F = TextureFilter;
    const bool c_half = u.mag_filter == F::Linear && (u.min_filter == F::NearestMipmapNearest || u.min_filter == F::NearestMipmapLinear);
    const double c = c_half ? 0.5 : 0.0;
    if (lambda <= c) return ref_level(t, 0, s, tc, u.mag_filter == F::Linear, u);
    const int q = t.level_count() - 1;
    const bool linear = u.min_filter == F::Linear || u.min_filter == F::LinearMipmapNearest || u.min_filter == F::LinearMipmapLinear;
    switch (u.min_filter) {
        case F::Nearest:
        case F::Linear: return ref_level(t, 0, s, tc, linear, u);
        case F::NearestMipmapNearest:
        case F::LinearMipmapNearest: {
            int d = lambda <= 0.5 ? 0 : int(std::ceil(lambda + 0.5)) - 1;
            if (d > q) d = q;
            return ref_level(t, d, s, tc, linear, u);
        }
        default: {
            if (lambda >= q) return ref_level(t, q, s, tc, linear, u);
            const int d = int(std::floor(lambda));
            const double f = lambda - d;
            return (1 - f) * ref_level(t, d, s, tc, linear, u) + f * ref_level(t, d + 1, s, tc, linear, u);
        }
    }
}

glm::dvec4 ref_env(const TextureUnit& u, TextureFormat fmt, glm::dvec4 cf, glm::dvec4 ct) {
    const glm::dvec3 f(cf), tx(ct), cc(glm::clamp(glm::dvec4(u.env_color), 0.0, 1.0));
    glm::dvec3 c;
    double a;
    switch (u.env) {
        case TextureEnv::Modulate: c = f * tx; a = cf.a * ct.a; break;
        case TextureEnv::Replace: c = tx; a = ct.a; break;
        case TextureEnv::Decal: c = f * (1.0 - ct.a) + tx * ct.a; a = cf.a; break;
        case TextureEnv::Add: c = glm::min(f + tx, glm::dvec3(1.0)); a = cf.a * ct.a; break;
        default: c = f * (glm::dvec3(1.0) - tx) + cc * tx; a = cf.a * ct.a; break;
    }
    if (fmt == TextureFormat::Alpha) c = f;                                 // no texture color
    if (fmt == TextureFormat::RGB || fmt == TextureFormat::Luminance) a = cf.a;  // no texture alpha
    return glm::dvec4(c, a);
}

// ---- the sampler under test ----

glm::dvec4 sample(const SamplerUniforms& su, double s, double t, double lambda) {
    V rgba[4];
    detail::sample_texture(su, V(float(s)), V(float(t)), V(float(lambda)), rgba);
    return glm::dvec4(rgba[0].v, rgba[1].v, rgba[2].v, rgba[3].v);
}

Texture random_texture(int w, int h, std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::vector<std::uint8_t> px(std::size_t(w) * h * 4);
    for (auto& p : px) p = std::uint8_t(rng() & 0xffu);
    return Texture(w, h, px.data());
}

// True if x is within eps of a texel boundary (of nearest or of linear
// sampling) in any level: float and double may round to different texels there.
bool near_boundary(double x, int n0, int levels) {
    for (int l = 0; l < levels; ++l) {
        const int n = std::max(1, n0 >> l);
        for (double v : {x * n, x * n - 0.5}) {
            const double f = v - std::floor(v);
            if (f < 1e-3 || f > 1 - 1e-3) return true;
        }
    }
    return false;
}

constexpr double kTolerance = 2e-5;  // float filtering of 8-bit texels

void expect_near(glm::dvec4 got, glm::dvec4 want, const std::string& what) {
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(got[k], want[k], kTolerance) << what << " channel " << k;
}

const TextureFilter kAllFilters[] = {TextureFilter::Nearest, TextureFilter::Linear, TextureFilter::NearestMipmapNearest,
                                     TextureFilter::LinearMipmapNearest, TextureFilter::NearestMipmapLinear,
                                     TextureFilter::LinearMipmapLinear};

TEST(TextureSampling, EveryFilterAndWrapAgainstTheReference) {
    // Power-of-two and odd sizes.
    for (auto [w, h] : {std::pair{16, 8}, std::pair{12, 5}, std::pair{1, 4}}) {
        const Texture tex = random_texture(w, h, std::uint32_t(w * 100 + h));
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> coord(-2.5, 3.5), lod(-1.0, 6.0);
        for (TextureFilter min : kAllFilters)
            for (TextureFilter mag : {TextureFilter::Nearest, TextureFilter::Linear})
                for (TextureWrap ws : {TextureWrap::Repeat, TextureWrap::ClampToEdge})
                    for (TextureWrap wt : {TextureWrap::Repeat, TextureWrap::ClampToEdge}) {
                        TextureUnit u;
                        u.texture = &tex;
                        u.min_filter = min;
                        u.mag_filter = mag;
                        u.wrap_s = ws;
                        u.wrap_t = wt;
                        const SamplerUniforms su = detail::make_sampler_uniforms(u);
                        int checked = 0;
                        while (checked < 200) {
                            const double s = coord(rng), t = coord(rng), l = lod(rng);
                            if (near_boundary(s, w, tex.level_count()) || near_boundary(t, h, tex.level_count()))
                                continue;
                            const double lf = l - std::floor(l);
                            if (std::abs(lf - 0.5) < 1e-3 || lf < 1e-3 || lf > 1 - 1e-3) continue;  // level ties
                            expect_near(sample(su, s, t, l), ref_sample(tex, u, s, t, l),
                                        "size " + std::to_string(w) + "x" + std::to_string(h) + " min " +
                                            std::to_string(int(min)) + " mag " + std::to_string(int(mag)) + " wrap " +
                                            std::to_string(int(ws)) + std::to_string(int(wt)) + " s " +
                                            std::to_string(s) + " t " + std::to_string(t) + " lambda " +
                                            std::to_string(l));
                            ++checked;
                        }
                    }
    }
}

TEST(TextureSampling, EdgesRepeatAndClamp) {
    // 4x1: texels 0, 85, 170, 255 in red.
    const std::uint8_t px[16] = {0, 0, 0, 255, 85, 0, 0, 255, 170, 0, 0, 255, 255, 0, 0, 255};
    const Texture tex(4, 1, px);
    TextureUnit u;
    u.texture = &tex;
    u.min_filter = u.mag_filter = TextureFilter::Linear;
    u.wrap_s = TextureWrap::Repeat;
    SamplerUniforms su = detail::make_sampler_uniforms(u);
    // s = 0: halfway between the last and the first texel when repeating.
    EXPECT_NEAR(sample(su, 0.0, 0.5, 0).r, 0.5, 1e-6);
    EXPECT_NEAR(sample(su, 1.0, 0.5, 0).r, 0.5, 1e-6);
    EXPECT_NEAR(sample(su, -0.75, 0.5, 0).r, 42.5 / 255.0, 1e-6);  // repeats to 0.25: between texels 0 and 1
    u.wrap_s = TextureWrap::ClampToEdge;
    su = detail::make_sampler_uniforms(u);
    EXPECT_NEAR(sample(su, 0.0, 0.5, 0).r, 0.0, 1e-6);   // clamped: only the edge texel
    EXPECT_NEAR(sample(su, -5.0, 0.5, 0).r, 0.0, 1e-6);
    EXPECT_NEAR(sample(su, 1.0, 0.5, 0).r, 1.0, 1e-6);
    EXPECT_NEAR(sample(su, 7.0, 0.5, 0).r, 1.0, 1e-6);
    // Nearest: texel floor(s * 4), repeat wraps s = 1 to texel 0.
    u.min_filter = u.mag_filter = TextureFilter::Nearest;
    u.wrap_s = TextureWrap::Repeat;
    su = detail::make_sampler_uniforms(u);
    EXPECT_EQ(sample(su, 1.0, 0.5, 0).r, 0.0);
    EXPECT_NEAR(sample(su, 0.99, 0.5, 0).r, 1.0, 1e-6);
    EXPECT_NEAR(sample(su, -0.01, 0.5, 0).r, 1.0, 1e-6);
    // Non-finite coordinates stay inside the texture (any texel, no crash).
    const glm::dvec4 nan = sample(su, std::nan(""), INFINITY, 0);
    EXPECT_TRUE(nan.r >= 0.0 && nan.r <= 1.0);
}

TEST(TextureSampling, TZeroIsTheBottomRow) {
    // 1x2: row 0 (given first) red, row 1 green.
    const std::uint8_t px[8] = {255, 0, 0, 255, 0, 255, 0, 255};
    const Texture tex(1, 2, px);
    TextureUnit u;
    u.texture = &tex;
    u.min_filter = u.mag_filter = TextureFilter::Nearest;
    const SamplerUniforms su = detail::make_sampler_uniforms(u);
    EXPECT_EQ(sample(su, 0.5, 0.25, 0), glm::dvec4(1, 0, 0, 1));
    EXPECT_EQ(sample(su, 0.5, 0.75, 0), glm::dvec4(0, 1, 0, 1));
}

TEST(TextureSampling, MagnificationSwitchAtC) {
    // A 2x2 level 0 of four colors over a 1x1 level 1 of their mean: just above
    // c, nearest_mipmap_* switches from the mag filter to level 0's nearest
    // texel (c = 0.5 with a linear mag filter, else 0).
    const std::uint8_t px[16] = {0, 0, 0, 255, 255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255};
    const Texture tex(2, 2, px);
    for (TextureFilter min : kAllFilters)
        for (TextureFilter mag : {TextureFilter::Nearest, TextureFilter::Linear}) {
            TextureUnit u;
            u.texture = &tex;
            u.min_filter = min;
            u.mag_filter = mag;
            const SamplerUniforms su = detail::make_sampler_uniforms(u);
            const bool c_half = mag == TextureFilter::Linear &&
                                (min == TextureFilter::NearestMipmapNearest || min == TextureFilter::NearestMipmapLinear);
            EXPECT_EQ(su.lambda_switch, c_half ? 0.5f : 0.0f);
            for (double l : {-3.0, 0.0, 0.01, 0.49, 0.5, 0.51, 0.99, 1.0, 1.2, 1.6, 30.0})
                expect_near(sample(su, 0.3, 0.4, l), ref_sample(tex, u, 0.3, 0.4, l),
                            "min " + std::to_string(int(min)) + " mag " + std::to_string(int(mag)) + " lambda " +
                                std::to_string(l));
        }
}

TEST(TextureSampling, QuadLambdaIsLog2OfRho) {
    const Texture tex = random_texture(64, 16, 3);
    TextureUnit u;
    u.texture = &tex;
    const SamplerUniforms su = detail::make_sampler_uniforms(u);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> d(-0.2, 0.2);
    for (int i = 0; i < 1000; ++i) {
        const double s0 = d(rng), t0 = d(rng), dsdx = d(rng), dtdx = d(rng), dsdy = d(rng), dtdy = d(rng);
        const double rho = std::max(std::hypot(dsdx * 64, dtdx * 16), std::hypot(dsdy * 64, dtdy * 16));
        const V l = detail::quad_lambda(su, V(float(s0)), V(float(t0)), V(float(s0 + dsdx)), V(float(t0 + dtdx)),
                                        V(float(s0 + dsdy)), V(float(t0 + dtdy)));
        // The differences are formed in float: a relative error of about
        // 1e-7 / |d| in rho, tiny in log2 for these sizes.
        EXPECT_NEAR(l.v, std::log2(rho), 1e-4) << i;
    }
    EXPECT_LT(detail::quad_lambda(su, V(0.5f), V(0.5f), V(0.5f), V(0.5f), V(0.5f), V(0.5f)).v, -60.0f);  // constant: rho = 0
    for (float x : {1e-30f, 0.7f, 1.0f, 3.0f, 1024.5f, 3e38f}) {
        const double want = std::log2(double(x));
        EXPECT_NEAR(detail::texture_log2(V(x)).v, want, 2e-6 * std::max(1.0, std::abs(want))) << x;
    }
}

TEST(TextureSampling, EveryEnvironmentModeAndFormatRow) {
    const std::uint8_t px[4] = {10, 20, 30, 40};
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> c01(0.0, 1.0);
    for (TextureFormat fmt : {TextureFormat::RGBA, TextureFormat::RGB, TextureFormat::Luminance,
                              TextureFormat::LuminanceAlpha, TextureFormat::Alpha}) {
        const Texture tex(1, 1, px, 0, fmt);
        for (TextureEnv env : {TextureEnv::Modulate, TextureEnv::Replace, TextureEnv::Decal, TextureEnv::Add,
                               TextureEnv::Blend}) {
            for (int i = 0; i < 50; ++i) {
                TextureUnit u;
                u.texture = &tex;
                u.env = env;
                u.env_color = glm::vec4(c01(rng) * 1.4 - 0.2, c01(rng), c01(rng), c01(rng));  // clamped when drawn
                const SamplerUniforms su = detail::make_sampler_uniforms(u);
                const glm::dvec4 cf(c01(rng), c01(rng), c01(rng), c01(rng)), ct(c01(rng), c01(rng), c01(rng), c01(rng));
                V color[4], texel[4];
                for (int k = 0; k < 4; ++k) {
                    color[k] = V(float(cf[k]));
                    texel[k] = V(float(ct[k]));
                }
                detail::apply_texture_env(su, texel, color);
                const glm::dvec4 want = ref_env(u, fmt, glm::dvec4(glm::vec4(cf)), glm::dvec4(glm::vec4(ct)));
                for (int k = 0; k < 4; ++k)
                    EXPECT_NEAR(color[k].v, want[k], 1e-6) << "format " << int(fmt) << " env " << int(env) << " channel " << k;
            }
        }
    }
}

}  // namespace
