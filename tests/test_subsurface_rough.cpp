// Subsurface's rough boundary (`alpha` given): its tabulated reflectance and transmittance
// albedos agree with a Monte Carlo integral of `roughdielectric` (and the same tables 5% off
// are rejected), the entry BSDF passes the chi-square, weight, energy and bad-value checks,
// the exit term reflects everything, the smallest alpha matches the smooth boundary, grazing
// light stays finite, and the parameter errors. (tests/test_subsurface.cpp's hard cases
// include rough boundaries too.)
#include "common.h"
#include "radiant/bssrdf.h"
#include "radiant/error.h"
#include "stat/bsdf_checks.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

using namespace radiant;

namespace {

/// Boundaries of the tests: the validation's (Beckmann 0.3), GGX, a rough GGX into a denser
/// medium, a narrow Beckmann lobe sampled without visible normals, and a lighter interior
/// (total internal reflection from outside).
const char *const Boundaries[] = {
    R"(<float name="alpha" value="0.3"/>)",
    R"(<float name="alpha" value="0.3"/><string name="distribution" value="ggx"/>)",
    R"(<float name="alpha" value="0.8"/><string name="distribution" value="ggx"/><float name="int_ior" value="1.5"/>)",
    R"(<float name="alpha" value="0.05"/><boolean name="sample_visible" value="false"/>)",
    R"(<float name="alpha" value="0.2"/><float name="int_ior" value="1.1"/><float name="ext_ior" value="1.5"/>)",
};

std::shared_ptr<BSDF> subsurface(const std::string &boundary) {
    return test::make_bsdf("subsurface", R"(<string name="material" value="skin1"/>)" + boundary);
}

struct Albedo {
    float reflect, transmit;
};

/// The entry BSDF's tables R(cos) and T(cos): it enters with probability 1 - R and weight
/// T / (1 - R).
Albedo tables(const BSDF &b, float cos_theta) {
    auto [bs, w] = b.sample({}, test::local_interaction(cos_theta), 1 - 0x1p-24f, {0.5f, 0.5f});
    EXPECT_TRUE(bs.sampled_flags & DeltaTransmission);
    return {1 - bs.pdf, w.g * bs.pdf};
}

struct Estimate {
    double mean, se;
};

/// roughdielectric's reflectance and transmittance albedos at `cos_theta`: the mean weights of
/// its reflections and transmissions, in importance mode (energy, without the radiance's
/// 1 / eta^2).
std::pair<Estimate, Estimate> roughdielectric_albedos(const BSDF &rd, float cos_theta, int n) {
    std::mt19937_64 rng(5);
    auto u = [&] { return float(rng() >> 40) * 0x1p-24f; };
    SurfaceInteraction si = test::local_interaction(cos_theta);
    BSDFContext ctx;
    ctx.mode = TransportMode::Importance;
    double s[2] = {0, 0}, s2[2] = {0, 0};
    for (int i = 0; i < n; ++i) {
        auto [bs, w] = rd.sample(ctx, si, u(), {u(), u()});
        int k = (bs.sampled_flags & GlossyReflection) ? 0 : 1;
        s[k] += w.g, s2[k] += double(w.g) * w.g;
    }
    Estimate e[2];
    for (int k = 0; k < 2; ++k) {
        double m = s[k] / n;
        e[k] = {m, std::sqrt(std::max(s2[k] / n - m * m, 0.0) / n)};
    }
    return {e[0], e[1]};
}

/// Whether a table agrees with the estimates at every cosine: within 4 standard errors and 1%
/// (the table's quadrature and interpolation error is under 0.8%).
bool table_agrees(const std::function<float(float)> &table, const std::vector<float> &cosines,
                  const std::vector<Estimate> &mc, std::string *msg) {
    for (size_t i = 0; i < cosines.size(); ++i) {
        float r = table(cosines[i]);
        if (!(std::abs(r - mc[i].mean) <= 4 * mc[i].se + 0.01 * mc[i].mean)) {
            *msg = fmt::format("cos {}: table {} against {} +- {}", cosines[i], r, mc[i].mean,
                               mc[i].se);
            return false;
        }
    }
    return true;
}

} // namespace

TEST(SubsurfaceRough, TablesMatchMonteCarloOfRoughdielectricAndFivePercentOffFails) {
    const std::vector<float> cosines = test::test_cosines();
    for (const char *boundary : Boundaries) {
        SCOPED_TRACE(boundary);
        auto b = subsurface(boundary);
        std::string ior = std::string(boundary).find("int_ior") == std::string::npos
                              ? R"(<float name="int_ior" value="1.33"/>)"
                              : "";
        auto rd = test::make_bsdf("roughdielectric", boundary + ior);
        std::vector<Estimate> mc_r, mc_t;
        for (float c : cosines) {
            auto [r, t] = roughdielectric_albedos(*rd, c, 1 << 18);
            mc_r.push_back(r), mc_t.push_back(t);
        }
        std::string msg;
        for (int k = 0; k < 2; ++k) {
            const std::vector<Estimate> &mc = k == 0 ? mc_r : mc_t;
            auto table = [&](float c) {
                Albedo a = tables(*b, c);
                return k == 0 ? a.reflect : a.transmit;
            };
            EXPECT_TRUE(table_agrees(table, cosines, mc, &msg)) << k << ": " << msg;
            auto high = [&](float c) { return 1.05f * table(c); };
            auto low = [&](float c) { return 0.95f * table(c); };
            EXPECT_FALSE(table_agrees(high, cosines, mc, &msg)) << k;
            EXPECT_FALSE(table_agrees(low, cosines, mc, &msg)) << k;
        }
    }
}

TEST(SubsurfaceRough, EntryAndExitPassTheBSDFChecks) {
    const std::vector<float> cosines = test::test_cosines();
    const double alpha = test::sidak(0.01, int(std::size(Boundaries) * cosines.size()));
    test::SphereChi2Config cfg;
    cfg.sample_count = 100000;
    const BSDFContext ctx;
    for (const char *boundary : Boundaries) {
        auto b = subsurface(boundary);
        EXPECT_TRUE(b->flags() & GlossyReflection);
        for (float c : cosines) {
            SCOPED_TRACE(fmt::format("{} cos {}", boundary, c));
            SurfaceInteraction si = test::local_interaction(c, 0.7f);
            // Near the horizon the lobe needs a finer grid to integrate its pdf (roughplastic's).
            cfg.sub_grid = c < 0.1f ? 64 : 12;
            test::BSDFChi2Check check = test::check_sampling(*b, si, cfg);
            EXPECT_TRUE(check.chi2.passes(alpha)) << check.chi2.message;
            EXPECT_EQ(check.weight_mismatches + check.bad_values, 0) << check.first_problem;
            // The lobe's pdf integrates to at most its probability R (the rest enters).
            Albedo t = tables(*b, c);
            EXPECT_LE(check.chi2.pdf_integral, t.reflect + 2e-3);
            // A pdf without the reflection's Jacobian 1 / (4 wo.m) must fail the same test.
            auto wrong = [&](Vector3f wo) {
                Vector3f m = normalize(si.wi + wo);
                return b->pdf(ctx, si, wo) * 4 * std::max(dot(wo, m), 0.f);
            };
            EXPECT_FALSE(test::check_sampling(*b, si, cfg, wrong).chi2.passes(alpha));
            // Energy: the lobe's reflectance R plus the part T that enters, at most 1.
            int bad = 0;
            Color a = test::directional_albedo(*b, si, 100000, bad);
            EXPECT_EQ(bad, 0);
            EXPECT_LE(a.g, 1.f);
            EXPECT_NEAR(a.g, t.reflect + t.transmit, 0.01f * t.reflect + 2e-3f);
        }
        EXPECT_EQ(test::find_bad_values(*b), "") << boundary;
        EXPECT_LT(test::reciprocity_error(*b, 2000), 1e-4) << boundary;
        // Reciprocity of the BSSRDF T(cos_o) Sp T(cos_i) / (c pi): the exit term Sw is the
        // entry's T as a function of the outside cosine, up to the constant c pi.
        const BSDF &exit_term = b->bssrdf()->exit_bsdf();
        SurfaceInteraction up = test::local_interaction(1);
        auto sw = [&](float c) {
            return exit_term.eval({}, up, Vector3f(std::sqrt(1 - c * c), 0, c)).g / c;
        };
        const float k = sw(1) / tables(*b, 1).transmit;
        for (float c : cosines)
            EXPECT_NEAR(sw(c), k * tables(*b, c).transmit, 1e-4 * k) << boundary << " cos " << c;
        // The exit term T cos / (c pi) reflects everything and is sampled as its pdf says.
        for (float c : {0.9f, 0.3f}) {
            int bad = 0;
            SurfaceInteraction si = test::local_interaction(c);
            EXPECT_NEAR(test::directional_albedo(exit_term, si, 200000, bad).g, 1, 5e-3)
                << boundary;
            EXPECT_EQ(bad, 0);
            // Under total internal reflection from outside Sw is zero: those cosine samples
            // weigh nothing and count as failures, so the pdf is compared where Sw > 0.
            auto where_nonzero = [&](Vector3f wo) {
                return exit_term.eval({}, si, wo).g > 0 ? exit_term.pdf({}, si, wo) : 0.f;
            };
            auto check = test::check_sampling(exit_term, si, {}, where_nonzero);
            EXPECT_TRUE(check.chi2.passes(0.01)) << check.chi2.message;
            EXPECT_EQ(check.weight_mismatches + check.bad_values, 0) << check.first_problem;
        }
        EXPECT_EQ(test::find_bad_values(exit_term), "") << boundary;
    }
}

// At the smallest alpha (1e-4, the clamp) the rough boundary is the smooth one: R = F and
// T = 1 - F, the same exit term and total reflectance, and (up to noise) the same image.
TEST(SubsurfaceRough, SmallestAlphaMatchesTheSmoothBoundary) {
    auto smooth = subsurface("");
    auto rough = subsurface(R"(<float name="alpha" value="1e-4"/>)");
    for (float c : {1.f, 0.8f, 0.5f, 0.3f, 0.15f, 0.05f, 0.01f}) {
        Albedo r = tables(*rough, c), f = tables(*smooth, c);
        EXPECT_NEAR(r.reflect, f.reflect, 1e-3) << c;
        EXPECT_NEAR(r.transmit, 1 - f.reflect, 1e-3) << c;
    }
    const BSSRDF &s = *smooth->bssrdf(), &r = *rough->bssrdf();
    for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(r.total_reflectance()[k], s.total_reflectance()[k],
                    2e-3 * s.total_reflectance()[k]);
    SurfaceInteraction si = test::local_interaction(1);
    for (float c : {0.95f, 0.6f, 0.3f, 0.1f}) {
        Vector3f wo(std::sqrt(1 - c * c), 0, c);
        float fs = s.exit_bsdf().eval({}, si, wo).g, fr = r.exit_bsdf().eval({}, si, wo).g;
        EXPECT_NEAR(fr, fs, 3e-3 * fs) << c;
    }
    // A sphere under a sky and a sun, 16x16 pixels at 256 spp: the mean agrees within 4
    // standard errors of the pixels' spread.
    auto render = [](const std::string &boundary) {
        return test::render_string(test::scene_xml(
            R"(<shape type="sphere"><float name="radius" value="0.8"/><bsdf type="subsurface">
                <string name="material" value="skin1"/><float name="scale" value="10"/>)" +
                boundary + R"(</bsdf></shape>
            <emitter type="constant"><rgb name="radiance" value="0.3"/></emitter>
            <emitter type="directional"><vector name="direction" value="-1, -1, -1"/>
                <rgb name="irradiance" value="2"/></emitter>)",
            16, 256));
    };
    Image a = render(""), b = render(R"(<float name="alpha" value="1e-4"/>)");
    double ma = 0, mb = 0, var = 0;
    size_t n = a.data.size();
    for (size_t i = 0; i < n; ++i) ma += a.data[i] / n, mb += b.data[i] / n;
    for (size_t i = 0; i < n; ++i) var += (a.data[i] - b.data[i]) * (a.data[i] - b.data[i]) / n;
    EXPECT_NEAR(ma, mb, 4 * std::sqrt(var / n) + 1e-3 * ma);
}

// Light and view at grazing angles on a rough and a smooth flat boundary: no NaN, Inf or
// negative value.
TEST(SubsurfaceRough, GrazingLightStaysFinite) {
    for (const char *boundary :
         {"", R"(<float name="alpha" value="1e-4"/>)",
          R"(<float name="alpha" value="1"/><string name="distribution" value="ggx"/>)"}) {
        Image img = test::render_string(
            test::scene_xml(std::string(R"(<shape type="rectangle"><transform name="to_world">
                <rotate x="1" angle="-89.9"/><scale value="10"/></transform>
                <bsdf type="subsurface"><string name="material" value="marble"/>)") +
                                boundary + R"(</bsdf></shape>
            <emitter type="directional"><vector name="direction" value="1, -0.001, 0"/>
                <rgb name="irradiance" value="100"/></emitter>)",
                            8, 64));
        for (float v : img.data) EXPECT_TRUE(std::isfinite(v) && v >= 0) << boundary;
    }
}

TEST(SubsurfaceRough, InvalidParameters) {
    EXPECT_NO_THROW(
        subsurface(R"(<float name="alpha_u" value="0.2"/><float name="alpha_v" value="0.2"/>)"));
    // The tables are integrated for one isotropic, plain alpha (as roughplastic's).
    EXPECT_THROW(
        subsurface(R"(<float name="alpha_u" value="0.1"/><float name="alpha_v" value="0.2"/>)"),
        Error);
    EXPECT_THROW(subsurface(R"(<float name="alpha" value="0"/>)"), Error);
    EXPECT_THROW(
        subsurface(R"(<float name="alpha" value="0.1"/><float name="alpha_u" value="0.1"/>)"),
        Error);
    EXPECT_THROW(
        subsurface(
            R"(<float name="alpha" value="0.1"/><string name="distribution" value="phong"/>)"),
        Error);
    EXPECT_THROW(subsurface(R"(<texture type="checkerboard" name="alpha"/>)"), Error);
    // Without alpha the boundary is smooth, and the microfacet parameters are mistakes.
    EXPECT_THROW(subsurface(R"(<string name="distribution" value="ggx"/>)"), Error);
    EXPECT_THROW(subsurface(R"(<boolean name="sample_visible" value="false"/>)"), Error);
}
