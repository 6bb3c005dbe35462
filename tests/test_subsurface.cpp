// Subsurface scattering: the better dipole's profile integrates to its closed-form total
// diffuse reflectance R_d within 1% over the albedo range (and a profile 5% off fails the same
// check), the exit-point sampling is an unbiased estimator of that integral on a flat surface,
// the presets and parameter checks, the hard cases (a thin slab, albedo 0.999, a very short
// mean free path, sigma_s = 0 in one channel, an object smaller than the mean free path; with
// smooth and rough boundaries) without NaN, Inf or negative values, and a white furnace bound.
// The rough boundary's own checks are in tests/test_subsurface_rough.cpp.
#include "common.h"
#include "radiant/bssrdf.h"
#include "radiant/plugin.h"
#include "radiant/scene.h"
#include "stat/bsdf_checks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace radiant;

namespace {

const BSSRDF &bssrdf_of(const std::shared_ptr<BSDF> &bsdf) {
    const BSSRDF *s = bsdf->bssrdf();
    if (!s) throw std::runtime_error("no BSSRDF");
    return *s;
}

std::shared_ptr<BSDF> make(Color sigma_a, Color sigma_s, float ior = 1.33f) {
    return test::make_bsdf("subsurface", fmt::format(R"(<rgb name="sigma_a" value="{}, {}, {}"/>
            <rgb name="sigma_s" value="{}, {}, {}"/><float name="int_ior" value="{}"/>)",
                                                     sigma_a.r, sigma_a.g, sigma_a.b, sigma_s.r,
                                                     sigma_s.g, sigma_s.b, ior));
}

/// int_0^inf 2 pi r R(r) dr by the trapezoidal rule in log r (the profile spans many decades).
Color integrate_profile(const std::function<Color(float)> &R, float mfp) {
    Color sum;
    const int n = 20000;
    double lo = std::log(1e-6 * mfp), hi = std::log(1e6 * mfp), h = (hi - lo) / n;
    for (int i = 0; i <= n; ++i) {
        double r = std::exp(lo + i * h), w = (i == 0 || i == n) ? 0.5 : 1.0;
        // dr = r dlog(r)
        sum += R(float(r)) * float(2 * Pi * r * r * h * w);
    }
    return sum;
}

/// Whether a profile integrates to R_d within 1% in every channel.
bool profile_matches(const std::function<Color(float)> &R, Color Rd, float mfp, std::string *msg) {
    Color I = integrate_profile(R, mfp);
    for (int c = 0; c < 3; ++c)
        if (!(std::abs(I[c] - Rd[c]) <= 0.01f * Rd[c])) {
            *msg = fmt::format("channel {}: integral {} vs R_d {}", c, I[c], Rd[c]);
            return false;
        }
    return true;
}

bool good(Color c) {
    return c.is_finite() && c.r >= 0 && c.g >= 0 && c.b >= 0;
}

} // namespace

TEST(Subsurface, ProfileIntegratesToTotalReflectanceAndAFivePercentErrorFails) {
    // Albedos from 0.01 to 1 (sigma_a = 0), at two indices of refraction.
    for (float ior : {1.0f, 1.33f, 1.5f})
        for (float albedo : {0.01f, 0.1f, 0.3f, 0.5f, 0.7f, 0.9f, 0.95f, 0.99f, 0.999f, 1.f}) {
            auto bsdf = make(Color(1 - albedo), Color(albedo), ior);
            const BSSRDF &s = bssrdf_of(bsdf);
            Color Rd = s.total_reflectance();
            std::string msg;
            auto R = [&](float r) { return s.profile(r); };
            EXPECT_TRUE(profile_matches(R, Rd, 1, &msg)) << ior << " " << albedo << ": " << msg;
            auto off = [&](float r) { return s.profile(r) * 1.05f; };
            EXPECT_FALSE(profile_matches(off, Rd, 1, &msg)) << ior << " " << albedo;
            EXPECT_GE(Rd.g, 0.f);
            EXPECT_LE(Rd.g, 1.f + 1e-5f);
        }
    // Without absorption the dipole reflects everything.
    EXPECT_NEAR(bssrdf_of(make(Color(0), Color(1))).total_reflectance().g, 1, 1e-5);
}

// On a large flat square, the exit points found by probe rays estimate the integral of Sp over
// the surface, which is R_d up to the truncation at the sampling radius (well under 1%).
TEST(Subsurface, ExitSamplingEstimatesTheProfileIntegral) {
    for (std::string material : {"skin1", "marble", "ketchup"}) {
        auto bsdf = test::make_bsdf("subsurface",
                                    R"(<string name="material" value=")" + material + R"("/>)");
        const BSSRDF &s = bssrdf_of(bsdf);
        Scene scene(load_scene_string(R"(<scene version="3.0.0"><shape type="rectangle">
            <transform name="to_world"><scale value="100000"/></transform></shape></scene>)"));
        Ray down(Point3f(0.1f, 0.2f, 1), Vector3f(0, 0, -1));
        SurfaceInteraction po = scene.ray_intersect(down);
        ASSERT_TRUE(po.is_valid());
        const int n = 200000;
        Color sum, sum2;
        uint64_t state = 7;
        auto rnd = [&] {
            state = state * 6364136223846793005ull + 1442695040888963407ull;
            return float(state >> 40) / float(1 << 24);
        };
        for (int i = 0; i < n; ++i) {
            BSSRDFSample e = s.sample(scene, po, rnd(), Point2f(rnd(), rnd()));
            ASSERT_TRUE(good(e.weight));
            sum += e.weight, sum2 += e.weight * e.weight;
        }
        Color Rd = s.total_reflectance();
        for (int c = 0; c < 3; ++c) {
            double m = sum[c] / n, se = std::sqrt(std::max(sum2[c] / n - m * m, 0.0) / n);
            EXPECT_NEAR(m, Rd[c], 4 * se + 0.01 * Rd[c]) << material << " channel " << c;
        }
    }
}

// On a sphere about as large as the diffusion length, probe rays along all three axes find
// exits all around it: their estimate of the integral of Sp over the sphere matches uniform
// area sampling of the same integral (4 pi r^2 times the mean of Sp).
TEST(Subsurface, ExitSamplingOnACurvedSurfaceMatchesAreaSampling) {
    auto bsdf = test::make_bsdf("subsurface", R"(<string name="material" value="skin1"/>)");
    const BSSRDF &s = bssrdf_of(bsdf);
    Scene scene(load_scene_string(R"(<scene version="3.0.0"><shape type="sphere">
        <float name="radius" value="4"/></shape></scene>)"));
    SurfaceInteraction po = scene.ray_intersect(Ray(Point3f(0.5f, 1, 10), Vector3f(0, 0, -1)));
    ASSERT_TRUE(po.is_valid());
    uint64_t state = 11;
    auto rnd = [&] {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return float(state >> 40) / float(1 << 24);
    };
    const int n = 400000;
    Color probe, probe2, area, area2;
    for (int i = 0; i < n; ++i) {
        Color w = s.sample(scene, po, rnd(), Point2f(rnd(), rnd())).weight;
        probe += w, probe2 += w * w;
        PositionSample ps = scene.shapes()[0]->sample_position(Point2f(rnd(), rnd()));
        SurfaceInteraction pi;
        pi.p = ps.p;
        Color a = s.eval(po, pi) / ps.pdf;
        area += a, area2 += a * a;
    }
    for (int c = 0; c < 3; ++c) {
        double m1 = probe[c] / n, m2 = area[c] / n;
        double se = std::sqrt((probe2[c] / n - m1 * m1 + area2[c] / n - m2 * m2) / n);
        EXPECT_NEAR(m1, m2, 4 * se + 0.005 * m2) << "channel " << c;
    }
}

TEST(Subsurface, PresetsParametersAndTheExitTerm) {
    for (const char *m : {"apple", "chicken1", "chicken2", "cream", "ketchup", "marble", "potato",
                          "skimmilk", "skin1", "skin2", "spectralon", "wholemilk"}) {
        auto bsdf = test::make_bsdf("subsurface",
                                    fmt::format(R"(<string name="material" value="{}"/>)", m));
        Color Rd = bssrdf_of(bsdf).total_reflectance();
        EXPECT_TRUE(good(Rd) && Rd.max_value() <= 1) << m;
    }
    EXPECT_THROW(test::make_bsdf("subsurface", R"(<string name="material" value="jelly"/>)"),
                 Error);
    EXPECT_THROW(test::make_bsdf(
                     "subsurface",
                     R"(<string name="material" value="skin1"/><rgb name="sigma_a" value="1"/>)"),
                 Error);
    EXPECT_THROW(test::make_bsdf("subsurface", R"(<float name="g" value="1"/>)"), Error);
    EXPECT_THROW(test::make_bsdf("subsurface", R"(<rgb name="sigma_a" value="-1"/>)"), Error);
    // The exit term reflects everything (white furnace), sampled by cosine exactly as its pdf.
    auto bsdf = test::make_bsdf("subsurface", R"(<string name="material" value="marble"/>)");
    const BSDF &exit = bssrdf_of(bsdf).exit_bsdf();
    int bad = 0;
    EXPECT_NEAR(test::directional_albedo(exit, test::local_interaction(0.5f), 200000, bad).g, 1,
                5e-3);
    EXPECT_EQ(bad, 0);
    auto check = test::check_sampling(exit, test::local_interaction(0.5f));
    EXPECT_TRUE(check.chi2.passes(0.01)) << check.chi2.message;
    EXPECT_EQ(check.weight_mismatches + check.bad_values, 0) << check.first_problem;
    EXPECT_EQ(test::find_bad_values(*bsdf), "");
    EXPECT_EQ(test::find_bad_values(exit), "");
}

// The hard cases render without NaN, Inf or negative values, with path, and the furnace bound:
// under a uniform sky of 1 nothing may exceed 1 (up to noise), with smooth and rough boundaries.
TEST(Subsurface, HardCasesStayFiniteAndNonNegative) {
    const std::string cases[] = {
        // Albedo 0.999.
        R"(<rgb name="sigma_a" value="0.001"/><rgb name="sigma_s" value="0.999"/>)",
        // A very short mean free path (1e-4 of the object).
        R"(<rgb name="sigma_a" value="10"/><rgb name="sigma_s" value="10000"/>)",
        // No scattering in one channel.
        R"(<rgb name="sigma_a" value="0.1"/><rgb name="sigma_s" value="1, 0, 1"/>)",
        // An object smaller than the mean free path (sphere radius 0.5, mfp 100).
        R"(<rgb name="sigma_a" value="0.001"/><rgb name="sigma_s" value="0.01"/>)",
        // The same with rough boundaries: alpha at its minimum, a very rough GGX sampled
        // without visible normals, and the validation's Beckmann 0.3.
        R"(<rgb name="sigma_a" value="0.001"/><rgb name="sigma_s" value="0.999"/>
           <float name="alpha" value="1e-4"/>)",
        R"(<rgb name="sigma_a" value="10"/><rgb name="sigma_s" value="10000"/>
           <float name="alpha" value="1"/><string name="distribution" value="ggx"/>
           <boolean name="sample_visible" value="false"/>)",
        R"(<rgb name="sigma_a" value="0.1"/><rgb name="sigma_s" value="1, 0, 1"/>
           <float name="alpha" value="0.3"/>)",
        R"(<rgb name="sigma_a" value="0.001"/><rgb name="sigma_s" value="0.01"/>
           <float name="alpha" value="0.3"/>)",
        // Rough boundaries into a lighter interior (total internal reflection from outside)
        // and between equal indices.
        R"(<rgb name="sigma_a" value="0.01"/><rgb name="sigma_s" value="1"/>
           <float name="alpha" value="0.3"/><float name="int_ior" value="1.1"/>
           <float name="ext_ior" value="1.5"/>)",
        R"(<rgb name="sigma_a" value="0.01"/><rgb name="sigma_s" value="1"/>
           <float name="alpha" value="0.3"/><float name="int_ior" value="1.5"/>
           <float name="ext_ior" value="1.5"/>)"};
    for (const std::string &params : cases) {
        Image img = test::render_string(test::scene_xml(
            R"(<shape type="sphere"><float name="radius" value="0.5"/><bsdf type="subsurface">)" +
                params +
                R"(</bsdf></shape><emitter type="constant"><rgb name="radiance" value="1"/></emitter>)",
            8, 64));
        double mean = 0;
        for (float v : img.data) {
            EXPECT_TRUE(std::isfinite(v) && v >= 0) << params;
            mean += v / img.data.size();
        }
        EXPECT_LT(mean, 1.02) << params;
    }
    // sigma_s = 0 in one channel gives zero profile there.
    auto bsdf = make(Color(0.1f), Color(1, 0, 1));
    EXPECT_EQ(bssrdf_of(bsdf).total_reflectance().g, 0.f);
    EXPECT_EQ(bssrdf_of(bsdf).profile(0.1f).g, 0.f);
}
