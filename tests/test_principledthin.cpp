// The thin principled BSDF: its values against Mitsuba 3.9.1's from both sides, sampling by
// chi-square for each kind of lobe (with a wrong pdf that must fail), and no bad values at
// grazing or degenerate directions.
#include "radiant/bsdf.h"
#include "stat/bsdf_checks.h"
#include "stat/chi2.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace radiant;

namespace {

// Mitsuba's parameter sets of the value test: defaults; specular transmission; anisotropic,
// tinted specular; diffuse transmission with sheen and flatness; every lobe with sampling rates.
const std::string Configs[] = {
    R"()",
    R"(<rgb name="base_color" value="0.7, 0.2, 0.3"/><float name="roughness" value="0.3"/><float name="spec_trans" value="0.6"/><float name="eta" value="1.4"/>)",
    R"(<rgb name="base_color" value="0.2, 0.6, 0.9"/><float name="roughness" value="0.45"/><float name="spec_trans" value="0.8"/><float name="anisotropic" value="0.7"/><float name="spec_tint" value="0.5"/><float name="eta" value="1.6"/>)",
    R"(<rgb name="base_color" value="0.5, 0.7, 0.3"/><float name="roughness" value="0.6"/><float name="diff_trans" value="1.2"/><float name="sheen" value="0.8"/><float name="sheen_tint" value="0.4"/><float name="flatness" value="0.5"/>)",
    R"(<rgb name="base_color" value="0.9, 0.8, 0.6"/><float name="roughness" value="0.35"/><float name="spec_trans" value="0.4"/><float name="diff_trans" value="0.7"/><float name="spec_tint" value="0.3"/><float name="anisotropic" value="0.4"/><float name="sheen" value="0.5"/><float name="flatness" value="0.2"/><float name="eta" value="1.3"/><float name="specular_reflectance_sampling_rate" value="2"/><float name="diffuse_transmittance_sampling_rate" value="0.5"/>)",
};

} // namespace

// Values of Mitsuba 3.9.1 (scalar_rgb) `principledthin` for these parameter sets at random
// pairs of directions on either side (eval is f cos, and pdf), made with its Python bindings.
TEST(PrincipledThin, MatchesMitsubasValues) {
    struct Row {
        int config;
        Vector3f wi, wo;
        Color f;
        float pdf;
    };
    const Row rows[] = {
        // clang-format off
        {0, {0.003033931f, 0.7367971f, -0.6761071f}, {-0.6323985f, -0.3228562f, -0.7041562f}, {0.1121472f, 0.1121472f, 0.1121472f}, 0.2241399f},
        {0, {0.1125166f, -0.9931592f, -0.03122269f}, {0.4397685f, -0.8501948f, -0.2894348f}, {0.06902914f, 0.06902914f, 0.06902914f}, 0.09212997f},
        {0, {-0.8147481f, -0.2543883f, -0.5210299f}, {-0.5186734f, 0.6803099f, -0.5178382f}, {0.08351733f, 0.08351733f, 0.08351733f}, 0.164833f},
        {0, {-0.669024f, 0.04158148f, 0.7420767f}, {-0.8722102f, 0.4844811f, 0.0672864f}, {0.01318433f, 0.01318433f, 0.01318433f}, 0.02141793f},
        {0, {-0.2870411f, 0.8951337f, 0.3410911f}, {-0.899811f, 0.05590857f, 0.4326828f}, {0.07176193f, 0.07176193f, 0.07176193f}, 0.1377272f},
        {0, {-0.265278f, 0.9596306f, -0.09347063f}, {0.3871055f, 0.8345629f, -0.3919873f}, {0.07875282f, 0.07875282f, 0.07875282f}, 0.1247734f},
        {1, {0.4568062f, 0.5820712f, -0.672697f}, {-0.3546777f, 0.2887364f, -0.8892891f}, {0.07952438f, 0.02291448f, 0.03423646f}, 0.117976f},
        {1, {-0.3448361f, -0.0724314f, 0.9358642f}, {0.8134909f, -0.3861091f, -0.4349165f}, {0.0007873842f, 0.0002249669f, 0.0003374504f}, 0.0005821031f},
        {1, {-0.1561604f, 0.9509169f, -0.2671535f}, {-0.6316726f, 0.7334054f, -0.2512094f}, {0.02302732f, 0.006610877f, 0.009894165f}, 0.03280359f},
        {1, {-0.1743627f, -0.9846288f, -0.01018284f}, {-0.3149896f, 0.828074f, 0.4637619f}, {0.003874466f, 0.00110699f, 0.001660485f}, 0.003238112f},
        {1, {-0.5995002f, 0.1610007f, -0.7840142f}, {-0.9061456f, -0.1355557f, -0.4006554f}, {0.03588514f, 0.01027809f, 0.0153995f}, 0.0516522f},
        {1, {0.03247456f, -0.9704442f, 0.2391304f}, {-0.654537f, 0.741592f, 0.1470463f}, {0.009864637f, 0.003043651f, 0.004407848f}, 0.02012019f},
        {2, {-0.7389968f, 0.2939259f, -0.6062105f}, {0.5498146f, -0.6143028f, 0.5659824f}, {0.004405621f, 0.01321686f, 0.01982529f}, 0.01201338f},
        {2, {-0.1081919f, -0.6599462f, 0.743482f}, {-0.5639629f, -0.05317724f, -0.8240862f}, {0.0007161319f, 0.002148396f, 0.003222593f}, 0.001897561f},
        {2, {-0.329751f, -0.6729744f, 0.662095f}, {-0.1575174f, 0.9874223f, 0.01362119f}, {0.0004434652f, 0.000747096f, 0.0009748189f}, 0.009643327f},
        {2, {-0.7308384f, -0.3438262f, -0.589626f}, {0.01656559f, -0.7810578f, -0.624239f}, {0.00810572f, 0.0241379f, 0.03616203f}, 0.04140602f},
        {2, {-0.5995291f, -0.3508897f, 0.719334f}, {-0.5185693f, -0.8143529f, 0.2606055f}, {0.003626597f, 0.01075649f, 0.0161039f}, 0.01789252f},
        {2, {-0.03100803f, 0.09449235f, -0.9950426f}, {0.6318326f, -0.749247f, -0.1985357f}, {0.002755195f, 0.007918449f, 0.01179089f}, 0.01616477f},
        {3, {-0.5229744f, -0.5738637f, 0.6302208f}, {-0.8653936f, 0.4977637f, -0.05766467f}, {0.00550657f, 0.007709198f, 0.003303942f}, 0.01101314f},
        {3, {-0.4785912f, -0.5510785f, 0.6835663f}, {-0.891894f, -0.4474534f, 0.06565551f}, {0.005617212f, 0.007864085f, 0.003370338f}, 0.008359519f},
        {3, {0.8332408f, 0.4819596f, 0.2709698f}, {-0.3185974f, -0.7812526f, 0.5367869f}, {0.04461511f, 0.06119492f, 0.02803531f}, 0.06834582f},
        {3, {0.8652972f, -0.1259816f, 0.4851694f}, {0.5328817f, 0.5668014f, 0.6283099f}, {0.04268954f, 0.0597652f, 0.02561388f}, 0.0799989f},
        {3, {-0.2262105f, 0.7521719f, -0.6189234f}, {0.6514487f, 0.3734047f, 0.6604419f}, {0.06306756f, 0.08829458f, 0.03784054f}, 0.1261351f},
        {3, {0.7078924f, 0.5592458f, -0.4314308f}, {-0.7917337f, 0.3829984f, -0.4758886f}, {0.03589716f, 0.05007837f, 0.02171595f}, 0.06059201f},
        {4, {-0.006720491f, 0.4549137f, -0.8905102f}, {-0.992317f, 0.1219475f, 0.02087454f}, {0.001255824f, 0.001116288f, 0.0008372163f}, 0.0006371508f},
        {4, {-0.2744064f, 0.04301893f, -0.9606511f}, {-0.8379056f, -0.09226399f, -0.5379605f}, {0.05833866f, 0.05186819f, 0.03892726f}, 0.06900599f},
        {4, {-0.9551712f, 0.2938956f, -0.03568413f}, {0.3237231f, -0.7877862f, -0.5240193f}, {0.04941307f, 0.04438081f, 0.03431628f}, 0.06967565f},
        {4, {-0.7400512f, -0.6567889f, 0.1447504f}, {-0.8466364f, 0.3850172f, 0.3673807f}, {0.04714528f, 0.04191823f, 0.03146415f}, 0.04863732f},
        {4, {0.7749342f, -0.5329551f, 0.3397586f}, {-0.06160153f, -0.009657755f, -0.9980541f}, {0.0608498f, 0.05408871f, 0.04056654f}, 0.03088062f},
        {4, {-0.5241254f, 0.8464446f, -0.09393653f}, {0.06792092f, -0.2436111f, 0.9674918f}, {0.05973319f, 0.05309617f, 0.03982213f}, 0.03032857f},
        // clang-format on
    };
    std::vector<std::shared_ptr<BSDF>> bsdfs;
    for (const std::string &c : Configs) bsdfs.push_back(test::make_bsdf("principledthin", c));
    for (const Row &r : rows) {
        SurfaceInteraction si = test::local_interaction(0.5f);
        si.wi = r.wi;
        Color f = bsdfs[r.config]->eval({}, si, r.wo);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(f[k], r.f[k], 1e-4 * r.f[k]) << r.config;
        EXPECT_NEAR(bsdfs[r.config]->pdf({}, si, r.wo), r.pdf, 1e-4 * r.pdf) << r.config;
    }
}

// Chi-square of sample against pdf on both sides at test_cosines()' incident cosines,
// Šidák-corrected at 0.01 over all of them. The sets' low roughnesses (0.3, 0.35) are raised to
// 0.55 and 0.6 here: at 89 degrees their specular peak at the horizon is narrower than the
// pdf's integration (32 x 32 midpoints per cell) resolves (measured at 0.3: the pdf integrates
// to 0.912 with 32, 0.987 with 128, against 0.983 for the sampler). A wrong pdf must fail: the
// material's with its roughness unsquared or, for the purely diffuse set, diff_trans changed.
// The default set has no parameter that moves its pdf, so it has no wrong one.
TEST(PrincipledThin, SamplingMatchesPdfAndRejectsAWrongPdf) {
    const std::vector<float> cosines = test::test_cosines();
    const double alpha = test::sidak(0.01, int(std::size(Configs) * cosines.size() * 2));
    const std::pair<std::string, std::string> raised[] = {
        {"", ""},
        {R"("roughness" value="0.3")", R"("roughness" value="0.55")"},
        {"", ""},
        {"", ""},
        {R"("roughness" value="0.35")", R"("roughness" value="0.6")"}};
    const std::pair<std::string, std::string> wrong_of[] = {
        {"", ""},
        {R"("roughness" value="0.55")", R"("roughness" value="0.7416")"},
        {R"("roughness" value="0.45")", R"("roughness" value="0.6708")"},
        {R"("diff_trans" value="1.2")", R"("diff_trans" value="0.6")"},
        {R"("roughness" value="0.6")", R"("roughness" value="0.7746")"}};
    auto replaced = [](std::string xml, const std::pair<std::string, std::string> &r) {
        if (!r.first.empty()) xml.replace(xml.find(r.first), r.first.size(), r.second);
        return xml;
    };
    test::SphereChi2Config cfg;
    cfg.sample_count = 100000;
    cfg.sub_grid = 32;
    for (size_t c = 0; c < std::size(Configs); ++c) {
        const std::string xml = replaced(Configs[c], raised[c]);
        auto b = test::make_bsdf("principledthin", xml);
        auto wrong_bsdf = test::make_bsdf("principledthin", replaced(xml, wrong_of[c]));
        for (int side = 0; side < 2; ++side)
            for (float cos_theta : cosines) {
                SurfaceInteraction si = test::local_interaction(side ? -cos_theta : cos_theta);
                auto check = test::check_sampling(*b, si, cfg);
                EXPECT_TRUE(check.chi2.passes(alpha))
                    << c << " cos " << si.wi.z << ": " << check.chi2.message;
                EXPECT_EQ(check.weight_mismatches + check.bad_values, 0)
                    << c << " cos " << si.wi.z << ": " << check.first_problem;
                if (wrong_of[c].first.empty()) continue;
                auto wrong = [&](Vector3f wo) { return wrong_bsdf->pdf({}, si, wo); };
                EXPECT_FALSE(test::check_sampling(*b, si, cfg, wrong).chi2.passes(alpha))
                    << c << " cos " << si.wi.z;
            }
    }
}

TEST(PrincipledThin, HardCasesGiveNoBadValues) {
    for (const std::string &c : Configs)
        EXPECT_EQ(test::find_bad_values(*test::make_bsdf("principledthin", c)), "") << c;
}
