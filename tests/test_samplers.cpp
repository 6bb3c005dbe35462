// The stratified samplers `stratified`, `multijitter`, `ldsampler` and `orthogonal`: pure functions
// of (seed, pixel, sample index, dimension); one sample per stratum in every dimension of a pixel
// (and, for the others, in both 1D projections of a 2D draw); dimensions independent of each other
// (a chi-square test that a build reusing a dimension fails); unbiased, with a lower variance than
// `independent` on a smooth integrand. Their effect on renders is measured in docs/validation.md
// ("Samplers").
#include "common.h"
#include "radiant/plugin_registry.h"
#include "radiant/sampler.h"
#include "radiant/sensor.h"

#include <boost/math/distributions/chi_squared.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>

using namespace radiant;

namespace {

/// The sampler of a scene whose sensor has <sampler type="`type`"> with `params`.
std::unique_ptr<Sampler> make(const std::string &type, uint32_t count,
                              const std::string &params = {}) {
    auto objs = load_scene_string(fmt::format(R"(<scene version="3.0.0"><sensor type="perspective">
        <sampler type="{}"><integer name="sample_count" value="{}"/>{}</sampler></sensor></scene>)",
                                              type, count, params));
    return objs.sensor->sampler().clone();
}

/// Draws of one sample: 1D, 2D, 1D, 2D, in that order.
struct Draws {
    float a, c;
    Point2f b, d;
};

Draws draw(Sampler &s, uint32_t x, uint32_t y, uint32_t i) {
    s.start(x, y, i);
    Draws r;
    r.a = s.next_1d(), r.b = s.next_2d(), r.c = s.next_1d(), r.d = s.next_2d();
    return r;
}

/// Whether the values fall one per stratum of width 1/strata.
bool one_per_stratum(const std::vector<float> &v, uint32_t strata) {
    std::set<uint32_t> seen;
    for (float u : v) seen.insert(std::min(uint32_t(u * float(strata)), strata - 1));
    return seen.size() == v.size() && v.size() == strata;
}

/// p-value of the chi-square test that the pair of values `pair` takes of each sample's draws
/// is independent and uniform: an 8x8 histogram over `pixels` pixels of sample_count samples.
double independence_p(Sampler &s, uint32_t pixels,
                      const std::function<std::pair<float, float>(const Draws &)> &pair) {
    constexpr int Bins = 8;
    std::vector<double> hist(Bins * Bins, 0);
    uint32_t n = s.sample_count();
    for (uint32_t p = 0; p < pixels; ++p)
        for (uint32_t i = 0; i < n; ++i) {
            auto [u, v] = pair(draw(s, p % 64, p / 64, i));
            hist[std::min(int(u * Bins), Bins - 1) * Bins + std::min(int(v * Bins), Bins - 1)] += 1;
        }
    double expected = double(pixels) * n / (Bins * Bins), chi2 = 0;
    for (double h : hist) chi2 += (h - expected) * (h - expected) / expected;
    return boost::math::cdf(
        boost::math::complement(boost::math::chi_squared(Bins * Bins - 1), chi2));
}

} // namespace

TEST(Samplers, AreFunctionsOfSeedPixelIndexAndDimension) {
    for (const char *type : {"stratified", "multijitter", "ldsampler", "orthogonal"}) {
        auto s = make(type, 16), t = make(type, 16);
        Draws a = draw(*s, 3, 5, 7);
        draw(*t, 9, 1, 2); // another sample first, on another copy
        Draws b = draw(*t, 3, 5, 7);
        EXPECT_EQ(a.a, b.a) << type;
        EXPECT_EQ(a.d.x, b.d.x) << type;
        EXPECT_NE(a.a, draw(*t, 4, 5, 7).a) << type;
        auto seeded = make(type, 16, R"(<integer name="seed" value="3"/>)");
        EXPECT_NE(a.a, draw(*seeded, 3, 5, 7).a) << type;
    }
}

TEST(Samplers, EveryDimensionIsStratified) {
    for (const char *type : {"stratified", "multijitter", "ldsampler", "orthogonal"})
        for (uint32_t count : {16u, 64u, 12u}) {
            auto s = make(type, count);
            uint32_t n = s->sample_count();
            std::vector<float> a, c, bx, by, dx, dy;
            std::set<std::pair<int, int>> cells;
            // stratified and ldsampler round 12 up to 16 (a 4x4 grid), orthogonal to 25 (5 x 5);
            // multijitter keeps 3 x 4.
            uint32_t m = std::string(type) == "stratified" ? uint32_t(std::lround(std::sqrt(n)))
                                                           : uint32_t(std::sqrt(double(n)));
            uint32_t rows = n / m;
            for (uint32_t round = 0; round < 2; ++round)
                for (uint32_t i = 0; i < n; ++i) {
                    Draws d = draw(*s, 2, 3, round * n + i);
                    a.push_back(d.a), c.push_back(d.c), bx.push_back(d.b.x), by.push_back(d.b.y);
                    dx.push_back(d.d.x), dy.push_back(d.d.y);
                    cells.insert({int(d.b.x * float(m)), int(d.b.y * float(rows))});
                }
            for (auto *v : {&a, &c, &bx, &by, &dx, &dy}) {
                std::vector<float> first(v->begin(), v->begin() + n),
                    second(v->begin() + n, v->end());
                // Both rounds of the pattern; the 2D draws' 1D projections only for multijitter.
                bool projection = v != &a && v != &c;
                if (projection && std::string(type) == "stratified") continue;
                EXPECT_TRUE(one_per_stratum(first, n)) << type << " " << count;
                EXPECT_TRUE(one_per_stratum(second, n)) << type << " " << count;
                EXPECT_NE(first, second) << type << " " << count;
            }
            EXPECT_EQ(cells.size(), size_t(n)) << type << " " << count << ": one per 2D cell";
        }
}

TEST(Samplers, OrthogonalArraysOfStrengthThreeStratifyEveryTriple) {
    // Bush's OA(27, 3, 3, 3): any three of the first p = 3 dimensions fill the 3x3x3 grid one
    // sample per cell, and each dimension alone its 27 strata, in every round; the build that
    // reuses the first dimension puts all 27 samples on the grid's diagonal.
    for (bool broken : {false, true}) {
        if (broken) PluginRegistry::instance().set_search_path({RADIANT_TEST_PLUGINS "/broken"});
        auto s = make(broken ? "orthogonal_reusedim" : "orthogonal", 27,
                      R"(<integer name="strength" value="3"/>)");
        for (uint32_t round = 0; round < 2; ++round) {
            std::set<int> cells;
            std::vector<float> dims[3];
            for (uint32_t i = 0; i < 27; ++i) {
                s->start(4, 7, round * 27 + i);
                int cell = 0;
                for (auto &dim : dims) {
                    float u = s->next_1d();
                    dim.push_back(u);
                    cell = cell * 3 + std::min(int(u * 3), 2);
                }
                cells.insert(cell);
            }
            EXPECT_EQ(cells.size() == 27, !broken) << "round " << round;
            for (auto &dim : dims) EXPECT_TRUE(one_per_stratum(dim, 27));
        }
    }
    PluginRegistry::instance().set_search_path({});
}

TEST(Samplers, DimensionsAreIndependentAndAReusedDimensionFails) {
    // Pairs of draws over 2000 pixels of 16 samples: the two 1D draws, the x and the y of the
    // two 2D draws, and a 1D draw against a 2D one; eight tests, Šidák-corrected at 0.01.
    // Stratification makes the histogram's marginals exact, which only lowers the statistic:
    // the test stays valid for these samplers, and still sees a dimension drawn twice.
    const double level = 1 - std::pow(0.99, 1.0 / 8);
    const std::function<std::pair<float, float>(const Draws &)> pairs[] = {
        [](const Draws &d) { return std::pair(d.a, d.c); },
        [](const Draws &d) { return std::pair(d.b.x, d.d.x); },
        [](const Draws &d) { return std::pair(d.b.y, d.d.y); },
        [](const Draws &d) { return std::pair(d.a, d.b.x); }};
    PluginRegistry::instance().set_search_path({RADIANT_TEST_PLUGINS "/broken"});
    for (const char *type : {"stratified", "multijitter", "ldsampler", "orthogonal"}) {
        auto s = make(type, 16);
        // The same plugin built with every draw reusing the first dimension (pattern and
        // jitter): the pairs of draws of one kind coincide, the mixed pair does not.
        auto broken = make(std::string(type) + "_reusedim", 16);
        for (int k = 0; k < 4; ++k) {
            double p = independence_p(*s, 2000, pairs[k]);
            std::printf("%s pair %d: p = %.3g\n", type, k, p);
            EXPECT_GT(p, level) << type << " pair " << k;
            if (k < 3) {
                EXPECT_LT(independence_p(*broken, 2000, pairs[k]), 1e-6) << type << " " << k;
            }
        }
    }
}

TEST(Samplers, UnbiasedWithLessVarianceThanIndependentOnASmoothIntegrand) {
    // f(x, y) = x y e^(x + y) over a 2D draw (integral (1)^2 = 1) and g(u) = 3u^2 over a 1D
    // draw (integral 1): the mean over 4000 pixels of 64 samples must agree (4 standard
    // errors), and the per-pixel variance must be far below independent's (stratification
    // makes it O(N^-2) for a smooth 2D integrand against O(N^-1); a factor 10 at N = 64 is
    // a safe bound).
    auto estimate = [](Sampler &s, bool two_d) {
        uint32_t n = s.sample_count(), pixels = 4000;
        double sum = 0, sum2 = 0;
        for (uint32_t p = 0; p < pixels; ++p) {
            double pixel = 0;
            for (uint32_t i = 0; i < n; ++i) {
                s.start(p % 64, p / 64, i);
                if (two_d) {
                    Point2f q = s.next_2d();
                    pixel += double(q.x) * q.y * std::exp(double(q.x) + q.y);
                } else {
                    double u = s.next_1d();
                    pixel += 3 * u * u;
                }
            }
            pixel /= n;
            sum += pixel, sum2 += pixel * pixel;
        }
        double mean = sum / pixels, var = (sum2 / pixels - mean * mean) * pixels / (pixels - 1);
        return std::pair(mean, var);
    };
    for (bool two_d : {false, true}) {
        auto indep = make("independent", 64);
        auto [mi, vi] = estimate(*indep, two_d);
        for (const char *type : {"stratified", "multijitter", "ldsampler", "orthogonal"}) {
            auto s = make(type, 64);
            auto [m, v] = estimate(*s, two_d);
            EXPECT_NEAR(m, 1.0, 4 * std::sqrt(v / 4000)) << type << (two_d ? " 2D" : " 1D");
            EXPECT_LT(v, vi / 10) << type << (two_d ? " 2D" : " 1D") << ": " << v << " vs " << vi;
        }
        EXPECT_NEAR(mi, 1.0, 4 * std::sqrt(vi / 4000));
    }
}

TEST(Samplers, SampleCountsRoundUpAsMitsubasDo) {
    // Mitsuba 3.9.1's sample_count() after loading, for 10, 20, 30, 50, 100 and 128.
    const uint32_t asked[] = {10, 20, 30, 50, 100, 128};
    const uint32_t stratified[] = {16, 25, 36, 64, 100, 144},
                   multijitter[] = {12, 20, 30, 56, 100, 132},
                   ldsampler[] = {16, 64, 64, 64, 256, 256};
    for (int i = 0; i < 6; ++i) {
        EXPECT_EQ(make("stratified", asked[i])->sample_count(), stratified[i]) << asked[i];
        EXPECT_EQ(make("multijitter", asked[i])->sample_count(), multijitter[i]) << asked[i];
        EXPECT_EQ(make("ldsampler", asked[i])->sample_count(), ldsampler[i]) << asked[i];
    }
    EXPECT_EQ(make("stratified", 10)->sample_count(), 16u);
    EXPECT_EQ(make("stratified", 64)->sample_count(), 64u);
    EXPECT_EQ(make("multijitter", 10)->sample_count(), 12u);
    EXPECT_EQ(make("multijitter", 64)->sample_count(), 64u);
    EXPECT_EQ(make("ldsampler", 10)->sample_count(), 16u);
    EXPECT_EQ(make("ldsampler", 32)->sample_count(), 64u);
    EXPECT_EQ(make("ldsampler", 1)->sample_count(), 4u);
    EXPECT_EQ(make("orthogonal", 16)->sample_count(), 25u);
    EXPECT_EQ(make("orthogonal", 49)->sample_count(), 49u);
    EXPECT_EQ(make("orthogonal", 1)->sample_count(), 4u);
    // Bush's arrays: sample_count up to the t-th power of a prime.
    EXPECT_EQ(make("orthogonal", 27, R"(<integer name="strength" value="3"/>)")->sample_count(),
              27u);
    EXPECT_EQ(make("orthogonal", 10, R"(<integer name="strength" value="3"/>)")->sample_count(),
              27u);
    EXPECT_EQ(make("orthogonal", 16, R"(<integer name="strength" value="4"/>)")->sample_count(),
              16u);
    EXPECT_THROW(make("orthogonal", 16, R"(<integer name="strength" value="0"/>)"), Error);
    EXPECT_THROW(make("orthogonal", 64, R"(<integer name="strength" value="25"/>)"), Error);
    // 3^20 rows would exceed 2^24 samples a pixel.
    EXPECT_THROW(make("orthogonal", (1u << 20) + 1, R"(<integer name="strength" value="20"/>)"),
                 Error);
    // Mitsuba's ldsampler has no jitter: a scene that gives it one is refused.
    try {
        make("ldsampler", 16, R"(<boolean name="jitter" value="false"/>)");
        ADD_FAILURE() << "ldsampler accepted jitter";
    } catch (const Error &e) {
        EXPECT_NE(std::string(e.what()).find("unknown parameter 'jitter'"), std::string::npos);
    }
    try {
        make("stratified", 16, R"(<boolean name="jiter" value="false"/>)");
        ADD_FAILURE() << "a misspelled parameter was accepted";
    } catch (const Error &e) {
        EXPECT_NE(std::string(e.what()).find("unknown parameter 'jiter'"), std::string::npos);
    }
}

TEST(Samplers, RendersAreBitIdenticalAcrossThreadCounts) {
    for (const char *type : {"stratified", "multijitter", "ldsampler", "orthogonal"}) {
        std::string xml =
            test::scene_xml(R"(<shape type="sphere"/><emitter type="constant"/>)", 48, 16);
        xml.replace(xml.find("independent"), 11, type);
        Image one = test::render_string(xml, 1), two = test::render_string(xml, 2);
        EXPECT_EQ(one.data, two.data) << type;
    }
}

TEST(Samplers, ValuesStayBelowOneForLargeSampleCounts) {
    // With N = 2^20 strata, (N - 1 + jitter) / N rounds to 1 in float once the jitter exceeds
    // 15/16: without the clamp, one of 64 dimensions of the pixel's last-stratum samples gives
    // 1 with probability 1 - (15/16)^64 = 98%.
    auto s = make("stratified", 1u << 20);
    float top = 0;
    for (uint32_t i = 0; i < s->sample_count(); ++i) {
        s->start(0, 0, i);
        for (int d = 0; d < 64; ++d) top = std::max(top, s->next_1d());
    }
    EXPECT_LT(top, 1.f);
    EXPECT_GT(top, 0.99999f);
}
