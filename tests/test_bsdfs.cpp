// BSDFs: diffuse sampling by chi-square, and the smooth conductor and dielectric against the
// Fresnel equations, with the hard cases (normal and grazing incidence, total internal
// reflection, index-matched interfaces).
#include "common.h"
#include "radiant/bsdf.h"
#include "radiant/plugin.h"
#include "stat/bsdf_checks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace radiant;

namespace {

SurfaceInteraction at(float cos_theta, float phi = 0.3f) {
    SurfaceInteraction si;
    float s = safe_sqrt(1 - cos_theta * cos_theta);
    si.wi = {s * std::cos(phi), s * std::sin(phi), cos_theta};
    return si;
}

bool finite_nonnegative(const Color &c) {
    return c.is_finite() && c.r >= 0 && c.g >= 0 && c.b >= 0;
}

} // namespace

TEST(Diffuse, PassesEveryBSDFCheckAndRejectsAWrongPdf) {
    auto d = test::make_bsdf("diffuse", R"(<rgb name="reflectance" value="1"/>)");
    const std::vector<float> cosines = test::test_cosines();
    const double alpha = test::sidak(0.01, int(cosines.size()));
    test::SphereChi2Config cfg;
    cfg.sample_count = 50000;
    for (float c : cosines) {
        SurfaceInteraction si = test::local_interaction(c);
        auto check = test::check_sampling(*d, si, cfg);
        EXPECT_TRUE(check.chi2.passes(alpha)) << c << ": " << check.chi2.message;
        EXPECT_EQ(check.weight_mismatches + check.bad_values, 0) << check.first_problem;
        auto wrong = [&](Vector3f wo) { return wo.z > 0 ? 0.5f * InvPi : 0.f; };
        EXPECT_FALSE(test::check_sampling(*d, si, cfg, wrong).chi2.passes(alpha)) << c;
        // White furnace: a white Lambertian surface reflects everything.
        int bad = 0;
        EXPECT_NEAR(test::directional_albedo(*d, si, 1000, bad).g, 1, 1e-6);
        EXPECT_EQ(bad, 0);
    }
    EXPECT_LT(test::reciprocity_error(*d, 200), 1e-6);
    EXPECT_EQ(test::find_bad_values(*d), "");
    // Light from below a one-sided diffuse surface is not reflected.
    EXPECT_TRUE(d->sample({}, at(-0.5f), 0.5f, {0.3f, 0.3f}).weight.is_black());
}

TEST(Conductor, NoneIsAPerfectMirrorAndNamedMetalsFollowFresnel) {
    const BSDFContext ctx;
    auto mirror = test::make_bsdf("conductor");
    for (float c : {1.f, 0.5f, 1e-4f}) {
        auto [bs, w] = mirror->sample(ctx, at(c), 0.5f, {0.5f, 0.5f});
        EXPECT_NEAR(w.r, 1, 1e-5) << c;
        EXPECT_NEAR(bs.wo.z, c, 1e-6);
        EXPECT_NEAR(bs.wo.x, -at(c).wi.x, 1e-6);
        EXPECT_TRUE(bs.sampled_flags & DeltaReflection);
    }
    // Gold at normal incidence: ((n - 1)^2 + k^2) / ((n + 1)^2 + k^2) per channel.
    auto gold = test::make_bsdf("conductor", R"(<string name="material" value="Au"/>)");
    auto [bs, w] = gold->sample(ctx, at(1), 0.5f, {0.5f, 0.5f});
    const float n[3] = {0.143036f, 0.375307f, 1.44205f}, k[3] = {3.983f, 2.38556f, 1.60336f};
    for (int i = 0; i < 3; ++i) {
        float r = ((n[i] - 1) * (n[i] - 1) + k[i] * k[i]) / ((n[i] + 1) * (n[i] + 1) + k[i] * k[i]);
        EXPECT_NEAR(w[i], r, 1e-4);
    }
    // Towards grazing incidence every conductor reflects everything.
    EXPECT_GT(gold->sample(ctx, at(1e-4f), 0.5f, {0.5f, 0.5f}).weight.b, 0.99f);
    EXPECT_EQ(gold->eval(ctx, at(1), bs.wo), Color());
    EXPECT_EQ(gold->pdf(ctx, at(1), bs.wo), 0.f);
    EXPECT_THROW(test::make_bsdf("conductor", R"(<string name="material" value="Unobtainium"/>)"),
                 Error);
    EXPECT_THROW(
        test::make_bsdf("conductor",
                        R"(<string name="material" value="Au"/><rgb name="eta" value="1"/>)"),
        Error);
}

TEST(Dielectric, LobesAreChosenByFresnelAndObeySnell) {
    const BSDFContext radiance, importance{TransportMode::Importance};
    auto glass = test::make_bsdf("dielectric");
    const float eta = 1.5046f / 1.000277f;
    for (float c : {1.f, 0.8f, 0.3f, 0.02f}) {
        SurfaceInteraction si = at(c);
        int reflected = 0, n = 20000;
        for (int i = 0; i < n; ++i) {
            auto [bs, w] = glass->sample(radiance, si, (i + 0.5f) / n, {0.5f, 0.5f});
            ASSERT_TRUE(finite_nonnegative(w));
            if (bs.sampled_flags & DeltaReflection) {
                ++reflected;
                EXPECT_NEAR(w.r, 1, 1e-6);
            } else {
                // Snell: sin_t = sin_i / eta, and radiance is compressed by 1/eta^2.
                float sin_i = safe_sqrt(1 - c * c), sin_t = safe_sqrt(1 - bs.wo.z * bs.wo.z);
                EXPECT_NEAR(sin_t, sin_i / eta, 1e-5);
                EXPECT_LT(bs.wo.z, 0);
                EXPECT_NEAR(w.r, 1 / (eta * eta), 1e-5);
                EXPECT_NEAR(bs.eta, eta, 1e-6);
                EXPECT_NEAR(glass->sample(importance, si, (i + 0.5f) / n, {0.5f, 0.5f}).weight.r, 1,
                            1e-6);
            }
        }
        // Schlick is not exact; compare the lobe frequency with the Fresnel equations.
        float ci = c, ct = safe_sqrt(1 - (1 - c * c) / (eta * eta));
        float rs = (ci - eta * ct) / (ci + eta * ct), rp = (eta * ci - ct) / (eta * ci + ct);
        EXPECT_NEAR(double(reflected) / n, 0.5 * (rs * rs + rp * rp), 2e-4) << c;
    }
    // Normal incidence: ((eta - 1) / (eta + 1))^2, about 4%.
    int reflected = 0;
    for (int i = 0; i < 100000; ++i)
        reflected +=
            bool(glass->sample(radiance, at(1), (i + 0.5f) / 1e5f, {0.5f, 0.5f}).bs.sampled_flags &
                 DeltaReflection);
    float r0 = (eta - 1) / (eta + 1);
    EXPECT_NEAR(reflected / 1e5, r0 * r0, 1e-4);
}

TEST(Dielectric, TotalInternalReflectionGrazingAndIndexMatched) {
    const BSDFContext ctx;
    auto glass = test::make_bsdf("dielectric");
    // From inside, beyond the critical angle (about 41.7 degrees from the normal).
    for (float c : {-0.5f, -0.2f, -1e-3f}) {
        for (float u : {0.01f, 0.5f, 0.99f}) {
            auto [bs, w] = glass->sample(ctx, at(c), u, {0.5f, 0.5f});
            EXPECT_TRUE(bs.sampled_flags & DeltaReflection) << c;
            EXPECT_NEAR(bs.wo.z, c, 1e-6);
            EXPECT_NEAR(w.r, 1, 1e-6);
        }
    }
    // Exactly on the surface: no sample, and no NaN.
    auto [bs0, w0] = glass->sample(ctx, at(0), 0.5f, {0.5f, 0.5f});
    EXPECT_TRUE(w0.is_black());
    // An index-matched interface lets everything straight through.
    auto matched = test::make_bsdf(
        "dielectric",
        R"(<float name="int_ior" value="1.333"/><string name="ext_ior" value="water"/>)");
    for (float c : {0.9f, 0.1f, -0.4f}) {
        auto [bs, w] = matched->sample(ctx, at(c), 0.999f, {0.5f, 0.5f});
        EXPECT_TRUE(bs.sampled_flags & DeltaTransmission);
        EXPECT_NEAR(bs.wo.x, -at(c).wi.x, 1e-6);
        EXPECT_NEAR(bs.wo.z, -c, 1e-6);
        EXPECT_NEAR(w.r, 1, 1e-6);
    }
    EXPECT_THROW(test::make_bsdf("dielectric", R"(<string name="int_ior" value="glas"/>)"), Error);
    EXPECT_THROW(test::make_bsdf("dielectric", R"(<float name="int_ior" value="-1"/>)"), Error);
}

TEST(RoughConductor, SamplingMatchesPdfForEveryDistribution) {
    const BSDFContext ctx;
    const char *configs[] = {
        R"(<float name="alpha" value="0.3"/>)",
        R"(<string name="distribution" value="ggx"/><float name="alpha" value="0.3"/>)",
        R"(<string name="distribution" value="ggx"/><float name="alpha_u" value="0.2"/><float name="alpha_v" value="0.6"/>)",
        R"(<float name="alpha_u" value="0.5"/><float name="alpha_v" value="0.2"/>)",
        R"(<string name="distribution" value="ggx"/><float name="alpha" value="0.5"/><boolean name="sample_visible" value="false"/>)",
        R"(<float name="alpha" value="0.4"/><boolean name="sample_visible" value="false"/>)",
    };
    std::vector<float> cosines = {0.95f, 0.7f, 0.45f, 0.25f, 0.1f, std::cos(radians(89))};
    const double alpha = test::sidak(0.01, int(std::size(configs) * cosines.size()));
    for (const char *cfg_xml : configs) {
        auto b = test::make_bsdf("roughconductor", cfg_xml);
        for (float c : cosines) {
            SurfaceInteraction si = at(c, 0.7f);
            auto sampler = [&](Point2f s) -> std::optional<Vector3f> {
                auto [bs, w] = b->sample(ctx, si, 0.5f, s);
                if (w.is_black()) return std::nullopt;
                EXPECT_TRUE(finite_nonnegative(w));
                Color f = b->eval(ctx, si, bs.wo);
                EXPECT_NEAR(w.g, f.g / b->pdf(ctx, si, bs.wo), 1e-3 * std::max(1.f, w.g));
                return bs.wo;
            };
            auto pdf = [&](Vector3f wo) { return b->pdf(ctx, si, wo); };
            test::SphereChi2Config cfg;
            cfg.sample_count = 100000;
            cfg.sub_grid = 12;
            auto r = test::sphere_chi2_test(sampler, pdf, cfg);
            EXPECT_TRUE(r.passes(alpha)) << cfg_xml << " cos " << c << ": " << r.message;
            // A pdf without its 1/(4 wo.m) Jacobian must fail the same test.
            auto wrong = [&](Vector3f wo) {
                Vector3f m = normalize(si.wi + wo);
                return b->pdf(ctx, si, wo) * 4 * std::max(dot(wo, m), 0.f);
            };
            EXPECT_FALSE(test::sphere_chi2_test(sampler, wrong, cfg).passes(alpha)) << cfg_xml;
        }
    }
}

TEST(RoughConductor, EnergyAndTheSmoothLimit) {
    const BSDFContext ctx;
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(0, 1);
    auto albedo = [&](const std::shared_ptr<BSDF> &b, float c) {
        double sum = 0;
        const int n = 40000;
        for (int i = 0; i < n; ++i) {
            Color w = b->sample(ctx, at(c), 0.5f, {u(rng), u(rng)}).weight;
            EXPECT_TRUE(finite_nonnegative(w));
            sum += w.g;
        }
        return sum / n;
    };
    // A white rough mirror only loses energy: single-scattering microfacets drop the light that
    // would scatter more than once. The loss grows with roughness and towards grazing angles;
    // at alpha 0.5 GGX's long tail alone sends a fifth of the reflected directions at normal
    // incidence below the horizon. Bounds (measured values are well inside): alpha 0.1 keeps
    // > 97% for cos >= 0.6 and > 85% at cos 0.2; alpha 0.5 keeps > 65% for cos >= 0.6.
    for (const char *d : {"beckmann", "ggx"}) {
        for (float alpha_value : {0.1f, 0.5f}) {
            auto b = test::make_bsdf(
                "roughconductor",
                fmt::format(
                    R"(<string name="distribution" value="{}"/><float name="alpha" value="{}"/>)",
                    d, alpha_value));
            for (float c : {1.f, 0.6f, 0.2f, 0.02f}) {
                double a = albedo(b, c);
                EXPECT_LE(a, 1.0 + 5e-3) << d << " " << alpha_value << " " << c;
                if (alpha_value < 0.2f) {
                    EXPECT_GT(a, c >= 0.6f ? 0.97 : c >= 0.2f ? 0.85 : 0.0) << d << " " << c;
                }
                if (c >= 0.6f) {
                    EXPECT_GT(a, 0.65) << d << " " << alpha_value << " " << c;
                }
            }
        }
    }
    // alpha -> 1e-4 is the smooth conductor.
    auto rough = test::make_bsdf(
        "roughconductor",
        R"(<string name="distribution" value="ggx"/><float name="alpha" value="1e-4"/><string name="material" value="Cu"/>)");
    auto smooth = test::make_bsdf("conductor", R"(<string name="material" value="Cu"/>)");
    for (float c : {0.9f, 0.4f, 0.1f}) {
        float f = smooth->sample(ctx, at(c), 0.5f, {0.5f, 0.5f}).weight.g;
        EXPECT_NEAR(albedo(rough, c), f, 2e-3) << c;
    }
    // Light from below and exactly grazing light give nothing, and no NaN.
    auto b = test::make_bsdf("roughconductor");
    EXPECT_TRUE(b->sample(ctx, at(-0.3f), 0.5f, {0.3f, 0.6f}).weight.is_black());
    EXPECT_TRUE(finite_nonnegative(b->sample(ctx, at(0), 0.5f, {0.3f, 0.6f}).weight));
    EXPECT_EQ(b->pdf(ctx, at(0.5f), {0, 0, -1}), 0.f);
    EXPECT_THROW(
        test::make_bsdf("roughconductor", R"(<string name="distribution" value="phong"/>)"), Error);
    EXPECT_THROW(test::make_bsdf("roughconductor", R"(<float name="alpha" value="0"/>)"), Error);
}

TEST(Textures, FloatAndColourParametersOfConductorsTakeTextures) {
    const std::string bitmap = fmt::format(
        R"(<texture type="bitmap" name="{{}}"><string name="filename" value="{}/scenes/textures/checker.png"/><boolean name="raw" value="true"/></texture>)",
        RADIANT_SOURCE_DIR);
    auto tex_value = [&](Point2f uv) {
        // A white-lit diffuse surface returns its reflectance as the sample weight.
        auto d = test::make_bsdf("diffuse", fmt::format(fmt::runtime(bitmap), "reflectance"));
        return d->sample({}, test::local_interaction(0.8f, 0.3f, uv), 0.5f, {0.3f, 0.3f}).weight;
    };
    auto rough_tex = test::make_bsdf("roughconductor", fmt::format(fmt::runtime(bitmap), "alpha"));
    auto eta_tex = test::make_bsdf("conductor", fmt::format(fmt::runtime(bitmap), "eta"));
    const BSDFContext ctx;
    for (Point2f uv : {Point2f{0.05f, 0.05f}, Point2f{0.2f, 0.07f}, Point2f{0.7f, 0.9f}}) {
        Color c = tex_value(uv);
        auto rough = test::make_bsdf(
            "roughconductor", fmt::format(R"(<float name="alpha" value="{}"/>)", c.luminance()));
        SurfaceInteraction si = test::local_interaction(0.7f, 0.3f, uv);
        Vector3f wo = normalize(Vector3f(0.2f, -0.3f, 0.8f));
        EXPECT_NEAR(rough_tex->eval(ctx, si, wo).g, rough->eval(ctx, si, wo).g,
                    1e-4f * rough->eval(ctx, si, wo).g)
            << uv.x;
        auto eta = test::make_bsdf(
            "conductor", fmt::format(R"(<rgb name="eta" value="{}, {}, {}"/>)", c.r, c.g, c.b));
        EXPECT_NEAR(eta_tex->sample(ctx, si, 0.5f, {}).weight.b,
                    eta->sample(ctx, si, 0.5f, {}).weight.b, 1e-5)
            << uv.x;
    }
    EXPECT_THROW(test::make_bsdf("roughconductor", R"(<float name="alpha_u" value="-0.1"/>)"),
                 Error);
}

namespace {

/// A diffuse BSDF whose eval_pdf's density is one ulp high: the kind of drift a shared-work
/// override could bring in.
class OffByAnUlp final : public BSDF {
public:
    explicit OffByAnUlp(std::shared_ptr<BSDF> inner) : m_inner(std::move(inner)) {
        m_flags = m_inner->flags();
    }
    WeightedBSDFSample sample(const BSDFContext &ctx, const SurfaceInteraction &si, float u1,
                              Point2f u2) const override {
        return m_inner->sample(ctx, si, u1, u2);
    }
    Color eval(const BSDFContext &ctx, const SurfaceInteraction &si, Vector3f wo) const override {
        return m_inner->eval(ctx, si, wo);
    }
    float pdf(const BSDFContext &ctx, const SurfaceInteraction &si, Vector3f wo) const override {
        return m_inner->pdf(ctx, si, wo);
    }
    BSDFEvalPdf eval_pdf(const BSDFContext &ctx, const SurfaceInteraction &si,
                         Vector3f wo) const override {
        auto [value, pdf] = m_inner->eval_pdf(ctx, si, wo);
        return {value, std::nextafter(pdf, Inf)};
    }

private:
    std::shared_ptr<BSDF> m_inner;
};

} // namespace

// The overrides share texture lookups and copied or perturbed interactions between eval and
// pdf; with textured parameters and nested BSDFs they must still return the two calls' bits,
// in both transport modes.
TEST(EvalPdf, IsEvalAndPdfBitForBitAndADriftIsCaught) {
    auto tex = [](const std::string &name) {
        return R"(<texture type="checkerboard")" + (name.empty() ? "" : " name=\"" + name + "\"") +
               R"(><rgb name="color0" value="0.2"/><rgb name="color1" value="0.7"/></texture>)";
    };
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"diffuse", tex("reflectance")},
        {"roughconductor", tex("alpha") + R"(<string name="distribution" value="ggx"/>)"},
        {"roughconductor",
         R"(<float name="alpha_u" value="0.05"/><float name="alpha_v" value="0.4"/>)"},
        {"roughdielectric", tex("alpha")},
        {"roughdielectric",
         R"(<float name="alpha" value="0.3"/><boolean name="sample_visible" value="false"/>)"},
        {"principled",
         tex("base_color") + tex("roughness") + tex("metallic") +
             R"(<float name="spec_trans" value="0.4"/><float name="clearcoat" value="0.5"/>)"},
        {"principledthin",
         tex("base_color") + tex("roughness") +
             R"(<float name="spec_trans" value="0.5"/><float name="diff_trans" value="0.3"/>)"},
        {"blendbsdf", tex("weight") + R"(<bsdf type="diffuse"/><bsdf type="roughconductor"/>)"},
        {"mask", tex("opacity") + R"(<bsdf type="roughplastic"/>)"},
        {"twosided", R"(<bsdf type="roughconductor"/><bsdf type="diffuse"/>)"},
        {"bumpmap", tex("") + R"(<bsdf type="roughconductor"/>)"},
        {"normalmap", R"(<rgb name="normalmap" value="0.6, 0.4, 0.9"/><bsdf type="principled"/>)"},
    };
    for (const auto &[type, params] : cases) {
        auto bsdf = test::make_bsdf(type, params);
        EXPECT_EQ(test::eval_pdf_mismatch(*bsdf), "") << type << params;
        EXPECT_EQ(test::eval_pdf_mismatch(*bsdf, 200, {TransportMode::Importance}), "")
            << type << params;
    }
    OffByAnUlp drift(test::make_bsdf("diffuse"));
    EXPECT_NE(test::eval_pdf_mismatch(drift), "");
}
