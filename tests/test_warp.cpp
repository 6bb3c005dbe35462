// Statistical tests of the sampling warps: each is checked against its own pdf, and a wrong
// pairing is checked to fail, so that a passing test means the harness can actually tell.
#include "radiant/discrete.h"
#include "radiant/warp.h"
#include "stat/chi2.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace radiant;
using radiant::test::Chi2Result;
using radiant::test::sphere_chi2_test;

namespace {

constexpr double Significance = 0.01;

// Same reproducible conversion as the harness: std's distributions differ between libraries.
struct Uniform {
    std::mt19937_64 rng{7};
    Point2f next() {
        float a = float(rng() >> 40) * 0x1p-24f, b = float(rng() >> 40) * 0x1p-24f;
        return {a, b};
    }
};

void expect_pass(const Chi2Result &r) {
    EXPECT_TRUE(r.passes(Significance)) << r.message;
    EXPECT_NEAR(r.pdf_integral, 1, 1e-3) << r.message;
}

void expect_fail(const Chi2Result &r) {
    EXPECT_LT(r.p_value, Significance) << r.message;
}

} // namespace

TEST(Chi2, KnownStatistic) {
    std::vector<double> obs{10, 20}, exp{15, 15};
    Chi2Result r = test::chi2_test(obs, exp);
    EXPECT_NEAR(r.statistic, 10.0 / 3, 1e-12);
    EXPECT_EQ(r.dof, 1);
    EXPECT_NEAR(r.p_value, 0.0679, 1e-4) << r.message;
    EXPECT_DOUBLE_EQ(test::chi2_test(exp, exp).p_value, 1);
}

TEST(Chi2, PoolsSparseCellsAndRejectsSamplesWherePdfIsZero) {
    // The cells expecting 2 and 3 form one bin expecting 5, which matches what it holds.
    std::vector<double> obs{0, 5, 50, 50}, exp{2, 3, 50, 50};
    Chi2Result r = test::chi2_test(obs, exp);
    EXPECT_EQ(r.dof, 2) << r.message;
    EXPECT_NEAR(r.statistic, 0, 1e-12);
    // Everything pooled leaves a single bin: nothing to test.
    EXPECT_EQ(test::chi2_test(std::vector<double>{1, 2}, std::vector<double>{2, 1}).p_value, 0);

    std::vector<double> stray_obs{50, 49, 1}, stray_exp{50, 50, 0};
    EXPECT_EQ(test::chi2_test(stray_obs, stray_exp).p_value, 0);
}

TEST(Chi2, Sidak) {
    EXPECT_NEAR(test::sidak(0.01, 1), 0.01, 1e-15);
    EXPECT_NEAR(test::sidak(0.01, 10), 0.0010045, 1e-7);
}

// Samplers that fail (a BSDF absorbing) are tested against a pdf integrating to the success rate.
TEST(Chi2, FailedSamples) {
    auto lower_half = [](Point2f u) -> std::optional<Vector3f> {
        if (u.x < 0.5f) return std::nullopt;
        return warp::square_to_uniform_sphere(u);
    };
    Chi2Result r =
        sphere_chi2_test(lower_half, [](Vector3f v) { return v.z < 0 ? 0.25f * InvPi : 0; });
    EXPECT_TRUE(r.passes(Significance)) << r.message;
    EXPECT_NEAR(r.pdf_integral, 0.5, 1e-3);

    // Claiming the sampler never fails.
    expect_fail(
        sphere_chi2_test(lower_half, [](Vector3f v) { return v.z < 0 ? 0.5f * InvPi : 0; }));

    auto too_long = [](Point2f u) { return warp::square_to_uniform_sphere(u) * 1.1f; };
    Chi2Result bad = sphere_chi2_test(too_long, [](Vector3f) { return 0.25f * InvPi; });
    EXPECT_EQ(bad.p_value, 0);
    EXPECT_NE(bad.message.find("unit vector"), std::string::npos) << bad.message;
}

TEST(WarpChi2, UniformSphere) {
    expect_pass(sphere_chi2_test(warp::square_to_uniform_sphere,
                                 [](Vector3f) { return warp::square_to_uniform_sphere_pdf(); }));
    // A pdf only 10% off at the poles must already be caught.
    expect_fail(sphere_chi2_test(warp::square_to_uniform_sphere,
                                 [](Vector3f v) { return (1 + 0.1f * v.z) * 0.25f * InvPi; }));
}

TEST(WarpChi2, UniformHemisphere) {
    expect_pass(sphere_chi2_test(warp::square_to_uniform_hemisphere,
                                 warp::square_to_uniform_hemisphere_pdf));
    expect_fail(sphere_chi2_test(warp::square_to_uniform_hemisphere,
                                 warp::square_to_cosine_hemisphere_pdf));
}

TEST(WarpChi2, CosineHemisphere) {
    expect_pass(
        sphere_chi2_test(warp::square_to_cosine_hemisphere, warp::square_to_cosine_hemisphere_pdf));
    expect_fail(sphere_chi2_test(warp::square_to_cosine_hemisphere,
                                 warp::square_to_uniform_hemisphere_pdf));
}

TEST(WarpChi2, UniformCone) {
    auto cone = [](Point2f u) { return warp::square_to_uniform_cone(u, 0.7f); };
    expect_pass(sphere_chi2_test(
        cone, [](Vector3f v) { return warp::square_to_uniform_cone_pdf(v, 0.7f); }));
    // A cone 2% smaller in solid angle.
    expect_fail(sphere_chi2_test(
        cone, [](Vector3f v) { return warp::square_to_uniform_cone_pdf(v, 0.72f); }));
}

TEST(Warp, UniformTriangleStaysInsideAndIsUniform) {
    // Bins over the (b1, b2) unit square: cells below the diagonal are inside the triangle, cells
    // on it are cut in half, cells above it are outside.
    constexpr int n = 10, samples = 100000;
    auto histogram = [&](auto map) {
        std::vector<double> obs(n * n);
        Uniform u;
        for (int s = 0; s < samples; ++s) {
            Point2f b = map(u.next());
            EXPECT_TRUE(b.x >= 0 && b.y >= 0 && b.x + b.y <= 1 + 1e-6f) << b.x << ", " << b.y;
            ++obs[std::min(int(b.x * n), n - 1) * n + std::min(int(b.y * n), n - 1)];
        }
        return obs;
    };
    std::vector<double> exp(n * n);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            exp[i * n + j] = i + j < n - 1    ? 2.0 * samples / (n * n)
                             : i + j == n - 1 ? 1.0 * samples / (n * n)
                                              : 0;
    for (Point2f corner : {Point2f(0, 0), Point2f(0, 1), Point2f(1, 0), Point2f(1, 1)}) {
        Point2f b = warp::square_to_uniform_triangle(corner);
        EXPECT_TRUE(b.x >= 0 && b.y >= 0 && b.x + b.y <= 1 + 1e-6f) << b.x << ", " << b.y;
    }

    Chi2Result r = test::chi2_test(histogram(warp::square_to_uniform_triangle), exp);
    EXPECT_TRUE(r.passes(Significance)) << r.message;
    // The naive map (u1, (1 - u1) u2) stays inside but crowds the b1 = 1 corner.
    auto naive = [](Point2f u) { return Point2f(u.x, (1 - u.x) * u.y); };
    EXPECT_LT(test::chi2_test(histogram(naive), exp).p_value, Significance);
}

TEST(Warp, ConcentricDiskMapsOntoUnitDisk) {
    Point2f c = warp::square_to_uniform_disk_concentric({0.5f, 0.5f});
    EXPECT_EQ(c.x, 0);
    EXPECT_EQ(c.y, 0);
    // The square's boundary goes to the circle.
    for (int i = 0; i <= 16; ++i) {
        float t = i / 16.f;
        for (Point2f u : {Point2f(t, 0), Point2f(t, 1), Point2f(0, t), Point2f(1, t)}) {
            Point2f d = warp::square_to_uniform_disk_concentric(u);
            EXPECT_NEAR(std::hypot(d.x, d.y), 1, 1e-6) << u.x << ", " << u.y;
        }
    }
    // Inside and uniform: cells equal in r^2 and phi have equal area.
    constexpr int nr = 10, nphi = 20, samples = 100000;
    std::vector<double> obs(nr * nphi), exp(nr * nphi, double(samples) / (nr * nphi));
    Uniform u;
    for (int s = 0; s < samples; ++s) {
        Point2f d = warp::square_to_uniform_disk_concentric(u.next());
        float r2 = d.x * d.x + d.y * d.y;
        ASSERT_LE(r2, 1 + 1e-6f) << d.x << ", " << d.y;
        double phi = std::atan2(d.y, d.x) + Pi;
        ++obs[std::min(int(r2 * nr), nr - 1) * nphi +
              std::min(int(phi / (2 * Pi) * nphi), nphi - 1)];
    }
    Chi2Result r = test::chi2_test(obs, exp);
    EXPECT_TRUE(r.passes(Significance)) << r.message;
}

TEST(DiscreteChi2, AliasTablePicksByWeightAndReusesAUniformSample) {
    // Weights spanning four decades, zeros among them (never picked), and the reused sample
    // uniform given the index: each index's reused u falls in 8 bins as often as each other.
    const std::vector<float> weights = {5, 0, 0.001f, 2, 0, 7, 0.5f, 3, 1e-3f, 11};
    radiant::DiscreteDistribution d(weights);
    const size_t n = weights.size(), bins = 8, samples = 400000;
    std::vector<double> picked(n, 0), reuse(n * bins, 0);
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> uni(0, 1);
    for (size_t k = 0; k < samples; ++k) {
        float u = uni(rng);
        uint32_t i = d.sample(u);
        ASSERT_LT(i, n);
        ASSERT_GE(u, 0.f);
        ASSERT_LT(u, 1.f);
        picked[i] += 1;
        reuse[i * bins + std::min(size_t(u * bins), bins - 1)] += 1;
    }
    double total = 0;
    for (float w : weights) total += w;
    std::vector<double> expected(n), expected_reuse(n * bins);
    for (size_t i = 0; i < n; ++i) {
        expected[i] = samples * weights[i] / total;
        EXPECT_FLOAT_EQ(d.pmf(uint32_t(i)), float(weights[i] / total));
        for (size_t b = 0; b < bins; ++b) expected_reuse[i * bins + b] = picked[i] / bins;
    }
    EXPECT_GE(test::chi2_test(picked, expected).p_value, 0.001);
    EXPECT_GE(test::chi2_test(reuse, expected_reuse).p_value, 0.001);
    // The check can fail: the same counts against weights 2% off on one index.
    std::vector<double> off = expected;
    off[0] *= 1.02, off[9] -= expected[0] * 0.02;
    EXPECT_LT(test::chi2_test(picked, off).p_value, 0.001);
}
