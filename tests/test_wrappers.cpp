// BSDFs that wrap other BSDFs: twosided, mask, blendbsdf, bumpmap and normalmap. Each passes the
// chi-square test of its sampling (and fails it with a wrong pdf), has weight = eval / pdf,
// conserves energy as its parts do, and gives no NaN, Inf or negative value; the frame
// perturbations leave a flat map exactly alone and tilt a mirror by the expected angle.
#include "common.h"
#include "radiant/bsdf.h"
#include "radiant/image_io.h"
#include "stat/bsdf_checks.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

using namespace radiant;

namespace {

const BSDFContext Ctx;

/// A shading point with cosine `c` (negative: from below) and a geometric normal along +Z.
SurfaceInteraction at(float c, float phi = 0.3f) {
    SurfaceInteraction si = test::local_interaction(std::abs(c), phi);
    if (c < 0) si.wi.z = -si.wi.z;
    si.n = {0, 0, 1};
    return si;
}

Vector3f dir(float c, float phi) {
    float s = safe_sqrt(1 - c * c);
    return {s * std::cos(phi), s * std::sin(phi), c};
}

/// The chi-square test at every incident cosine, with weight = eval / pdf on every sample, and
/// the same test failing with `wrong` (a density built from `si`). Cosines may be negative;
/// `phi` is the azimuth of wi (towards a tilted normal, so that grazing wi stays above it).
using WrongPdf = std::function<float(const SurfaceInteraction &, Vector3f)>;
void check_every_cosine(const BSDF &b, const std::vector<float> &cosines, const WrongPdf &wrong,
                        const std::string &what, int sample_count = 50000, int sub_grid = 8,
                        float phi = 0.3f) {
    const double alpha = test::sidak(0.01, int(cosines.size()));
    test::SphereChi2Config cfg;
    cfg.sample_count = sample_count;
    cfg.sub_grid = sub_grid;
    for (float c : cosines) {
        SurfaceInteraction si = at(c, phi);
        auto check = test::check_sampling(b, si, cfg);
        EXPECT_TRUE(check.chi2.passes(alpha)) << what << " cos " << c << ": " << check.chi2.message;
        EXPECT_EQ(check.weight_mismatches + check.bad_values, 0)
            << what << ": " << check.first_problem;
        auto bad = [&](Vector3f wo) { return wrong(si, wo); };
        EXPECT_FALSE(test::check_sampling(b, si, cfg, bad).chi2.passes(alpha)) << what << " " << c;
    }
}

std::vector<float> both_sides(std::vector<float> c) {
    size_t n = c.size();
    for (size_t i = 0; i < n; ++i) c.push_back(-c[i]);
    return c;
}

/// Mean sample weight (green) at cosine `c` over `n` samples.
float albedo(const BSDF &b, float c, int n = 100000) {
    int bad = 0;
    float a = test::directional_albedo(b, at(c), n, bad).g;
    EXPECT_EQ(bad, 0);
    return a;
}

/// `a` and `b` give bit-identical values, samples and densities.
void expect_identical(const BSDF &a, const BSDF &b) {
    for (float c : {0.9f, 0.4f, 0.05f})
        for (float co : {0.8f, 0.3f}) {
            Vector3f wo = dir(co, 2.5f);
            EXPECT_EQ(a.eval(Ctx, at(c), wo), b.eval(Ctx, at(c), wo));
            EXPECT_EQ(a.pdf(Ctx, at(c), wo), b.pdf(Ctx, at(c), wo));
            auto [sa, wa] = a.sample(Ctx, at(c), 0.5f, {co, 0.3f});
            auto [sb, wb] = b.sample(Ctx, at(c), 0.5f, {co, 0.3f});
            EXPECT_EQ(sa.wo, sb.wo);
            EXPECT_EQ(wa, wb);
        }
}

/// A float EXR in the test's temporary folder, `w` x `h` texels of colour `f(x, y)`.
std::string write_exr(const std::string &name, int w, int h,
                      const std::function<Color(int, int)> &f) {
    std::filesystem::path file = test::write_temp(name, "");
    Image img;
    img.width = w, img.height = h;
    img.channels = {"R", "G", "B"};
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int k = 0; k < 3; ++k) img.data.push_back(f(x, y)[k]);
    write_image(img, file);
    return file.string();
}

/// `w` x 2 grey texels, `f(x)` in column x.
std::string ramp_exr(const std::string &name, int w, const std::function<float(int)> &f) {
    return write_exr(name, w, 2, [&](int x, int) { return Color(f(x)); });
}

/// A bitmap texture element reading `file` linearly with clamped edges.
std::string bitmap(const std::string &name, const std::string &file) {
    return fmt::format(R"(<texture type="bitmap" name="{}"><string name="filename" value="{}"/>)"
                       R"(<string name="wrap_mode" value="clamp"/></texture>)",
                       name, file);
}

/// A normal map texel for the unit normal `n`: (n + 1) / 2.
std::string normal_rgb(Vector3f n) {
    return fmt::format(R"(<rgb name="normalmap" value="{}, {}, {}"/>)", (n.x + 1) / 2,
                       (n.y + 1) / 2, (n.z + 1) / 2);
}

const std::string GGXParams =
    R"(<string name="distribution" value="ggx"/><float name="alpha" value="0.3"/>)";
const std::string AnisoParams =
    R"(<float name="alpha_u" value="0.1"/><float name="alpha_v" value="0.4"/>)";
const std::string WhiteParams = R"(<rgb name="reflectance" value="1"/>)";

std::string nested(const std::string &type, const std::string &params = "") {
    return fmt::format(R"(<bsdf type="{}">{}</bsdf>)", type, params);
}

const std::string RoughGGX = nested("roughconductor", GGXParams);
const std::string WhiteDiffuse = nested("diffuse", WhiteParams);
const std::string Mirror = nested("conductor");

/// The shadowing Mitsuba 3.9 gives a perturbed normal `tilt` degrees from the surface normal
/// for light leaving `out` degrees from it (Conty Estevez et al. 2019): Smith's term with
/// alpha^2 = tan^2(tilt) / 8.
float bump_shadowing(float tilt, float out) {
    float a2 = 0.125f * std::pow(std::tan(radians(tilt)), 2.f);
    return 2 / (1 + std::sqrt(1 + a2 * std::pow(std::tan(radians(out)), 2.f)));
}

} // namespace

TEST(TwoSided, OneBSDFServesBothSides) {
    auto b = test::make_bsdf("twosided", WhiteDiffuse);
    auto wrong = [](const SurfaceInteraction &si, Vector3f wo) {
        return wo.z * si.wi.z > 0 ? 0.5f * InvPi : 0.f;
    };
    check_every_cosine(*b, both_sides(test::test_cosines()), wrong, "twosided diffuse");
    // White furnace from either side: a white Lambertian reflects everything.
    for (float c : {0.8f, 0.2f, -0.2f, -0.8f}) EXPECT_NEAR(albedo(*b, c, 1000), 1, 1e-6) << c;
    // Light from below is reflected below, mirrored.
    auto [bs, w] = b->sample(Ctx, at(-0.5f), 0.5f, {0.3f, 0.7f});
    EXPECT_LT(bs.wo.z, 0);
    EXPECT_NEAR(b->eval(Ctx, at(-0.5f), {0, 0, -1}).g, InvPi, 1e-6);
    EXPECT_EQ(b->eval(Ctx, at(-0.5f), {0, 0, 1}), Color());
    EXPECT_LT(test::reciprocity_error(*b, 200), 1e-6);
    EXPECT_EQ(test::find_bad_values(*b), "");
    auto rough = test::make_bsdf("twosided", RoughGGX);
    EXPECT_EQ(test::find_bad_values(*rough), "");
}

TEST(TwoSided, TwoBSDFsAreFrontAndBack) {
    auto b = test::make_bsdf("twosided", WhiteDiffuse + RoughGGX);
    auto rough = test::make_bsdf("roughconductor", GGXParams);
    // The back's lobe mirrored for wi only: the right shape on the wrong side.
    auto wrong = [&](const SurfaceInteraction &si, Vector3f wo) {
        SurfaceInteraction up = si;
        up.wi.z = -si.wi.z;
        return rough->pdf(Ctx, up, wo);
    };
    std::vector<float> back;
    for (float c : test::test_cosines()) back.push_back(-c);
    check_every_cosine(*b, back, wrong, "twosided back", 100000, 12);
    // The back is the rough conductor mirrored through the surface.
    for (float c : {0.9f, 0.4f})
        for (float co : {0.7f, 0.2f}) {
            Vector3f wo = dir(co, 2.f), mirrored = {wo.x, wo.y, -wo.z};
            SurfaceInteraction below = at(-c);
            EXPECT_EQ(b->eval(Ctx, below, mirrored), rough->eval(Ctx, at(c), wo));
            EXPECT_EQ(b->pdf(Ctx, below, mirrored), rough->pdf(Ctx, at(c), wo));
            EXPECT_NEAR(b->eval(Ctx, at(c), wo).g, co * InvPi, 1e-6);
        }
    EXPECT_LT(albedo(*b, -0.6f), 1.0 + 5e-3);
    EXPECT_EQ(test::find_bad_values(*b), "");
    // Exactly on the surface neither side applies.
    EXPECT_TRUE(b->sample(Ctx, at(0), 0.5f, {0.5f, 0.5f}).weight.is_black());
    EXPECT_THROW(test::make_bsdf("twosided", R"(<bsdf type="dielectric"/>)"), Error);
    EXPECT_THROW(test::make_bsdf("twosided", WhiteDiffuse + WhiteDiffuse + WhiteDiffuse), Error);
}

TEST(Mask, OpacityScalesTheBSDFAndTheRestPassesStraightThrough) {
    auto b = test::make_bsdf("mask", R"(<float name="opacity" value="0.3"/>)" + WhiteDiffuse);
    auto diffuse = test::make_bsdf("diffuse", WhiteParams);
    // The unscaled nested density integrates to 1 instead of 0.3.
    auto wrong = [&](const SurfaceInteraction &si, Vector3f wo) {
        return diffuse->pdf(Ctx, si, wo);
    };
    check_every_cosine(*b, test::test_cosines(), wrong, "mask");
    for (float c : {0.7f, 0.1f}) {
        auto [bs, w] = b->sample(Ctx, at(c), 0.6f, {0.2f, 0.4f});
        EXPECT_TRUE(bs.sampled_flags & Null);
        EXPECT_EQ(bs.wo, -at(c).wi);
        EXPECT_EQ(bs.eta, 1.f);
        EXPECT_NEAR(bs.pdf, 0.7f, 1e-6);
        EXPECT_EQ(w, Color(1.f));
        Vector3f wo = dir(0.5f, 1.f);
        EXPECT_NEAR(b->eval(Ctx, at(c), wo).g, 0.3f * diffuse->eval(Ctx, at(c), wo).g, 1e-7);
    }
    // Furnace: opacity * albedo + (1 - opacity) passing through.
    auto grey =
        test::make_bsdf("mask", R"(<float name="opacity" value="0.3"/><bsdf type="diffuse"/>)");
    for (float c : {0.9f, 0.3f}) {
        EXPECT_NEAR(albedo(*grey, c), 0.3 * 0.5 + 0.7, 4e-3) << c;
        EXPECT_NEAR(albedo(*b, c, 1000), 1, 1e-6) << c;
    }
    EXPECT_LT(test::reciprocity_error(*b, 200), 1e-6);
    EXPECT_EQ(test::find_bad_values(*b), "");
    // Default 0.5; opacities outside [0, 1] clamp, as in Mitsuba.
    auto half = test::make_bsdf("mask", WhiteDiffuse);
    EXPECT_NEAR(half->pdf(Ctx, at(1), {0, 0, 1}), 0.5f * InvPi, 1e-7);
    for (const char *o : {"0", "1.5"}) {
        auto m = test::make_bsdf("mask", fmt::format(R"(<float name="opacity" value="{}"/>)", o) +
                                             WhiteDiffuse);
        EXPECT_EQ(test::find_bad_values(*m), "") << o;
        bool opaque = o[0] == '1';
        EXPECT_EQ(bool(m->sample(Ctx, at(0.5f), 0.99f, {0.5f, 0.5f}).bs.sampled_flags &
                       DiffuseReflection),
                  opaque);
    }
    EXPECT_THROW(test::make_bsdf("mask", WhiteDiffuse + WhiteDiffuse), Error);
}

TEST(Mask, OpacityTextureVariesOverTheSurface) {
    std::string file = ramp_exr("opacity.exr", 4, [](int x) { return x / 3.f; });
    auto b = test::make_bsdf("mask", bitmap("opacity", file) + WhiteDiffuse);
    SurfaceInteraction left = at(0.8f), right = at(0.8f);
    left.uv = {0.125f, 0.5f}, right.uv = {0.875f, 0.5f};
    EXPECT_NEAR(b->pdf(Ctx, left, {0, 0, 1}), 0, 1e-7);
    EXPECT_NEAR(b->pdf(Ctx, right, {0, 0, 1}), InvPi, 1e-6);
}

TEST(BlendBSDF, LobesAreChosenByWeight) {
    auto b = test::make_bsdf("blendbsdf",
                             R"(<float name="weight" value="0.3"/>)" + WhiteDiffuse + RoughGGX);
    auto diffuse = test::make_bsdf("diffuse", WhiteParams);
    auto rough = test::make_bsdf("roughconductor", GGXParams);
    // The weights swapped: the right lobes in the wrong proportions.
    auto wrong = [&](const SurfaceInteraction &si, Vector3f wo) {
        return 0.3f * diffuse->pdf(Ctx, si, wo) + 0.7f * rough->pdf(Ctx, si, wo);
    };
    check_every_cosine(*b, test::test_cosines(), wrong, "blend", 100000, 12);
    for (float c : {0.8f, 0.3f}) {
        Vector3f wo = dir(0.6f, 2.f);
        EXPECT_NEAR(b->eval(Ctx, at(c), wo).g,
                    0.7f * diffuse->eval(Ctx, at(c), wo).g + 0.3f * rough->eval(Ctx, at(c), wo).g,
                    1e-6);
        // A white rough mirror loses some energy (single scattering only), the diffuse none.
        float a = albedo(*b, c);
        EXPECT_LE(a, 1 + 5e-3);
        EXPECT_GT(a, 0.9);
    }
    EXPECT_LT(test::reciprocity_error(*b, 200), 1e-5);
    EXPECT_EQ(test::find_bad_values(*b), "");
}

TEST(BlendBSDF, TwoLosslessBSDFsAreLosslessAndOrderFollowsNames) {
    // A white diffuse and a perfect mirror (delta): every sample has weight 1.
    auto b = test::make_bsdf("blendbsdf",
                             R"(<float name="weight" value="0.4"/>)" + WhiteDiffuse + Mirror);
    auto wrong = [](const SurfaceInteraction &si, Vector3f wo) {
        return wo.z > 0 && si.wi.z > 0 ? wo.z * InvPi : 0.f;
    };
    check_every_cosine(*b, test::test_cosines(), wrong, "blend with a mirror");
    for (float c : {0.9f, 0.5f, 0.05f}) EXPECT_NEAR(albedo(*b, c, 1000), 1, 1e-5) << c;
    auto [bs, w] = b->sample(Ctx, at(0.5f), 0.1f, {0.5f, 0.5f});
    EXPECT_TRUE(bs.sampled_flags & DeltaReflection);
    EXPECT_NEAR(bs.pdf, 0.4f, 1e-6);
    EXPECT_EQ(test::find_bad_values(*b), "");
    // Weight 0 is the first BSDF: the one whose name sorts first, else the first in the file.
    const char *red = R"(<rgb name="reflectance" value="1, 0, 0"/>)";
    auto named = test::make_bsdf(
        "blendbsdf",
        fmt::format(R"(<float name="weight" value="0"/><bsdf type="diffuse" name="zz">{}</bsdf>)"
                    R"(<bsdf type="diffuse" name="aa"/>)",
                    red));
    EXPECT_NEAR(named->eval(Ctx, at(1), {0, 0, 1}).r, 0.5f * InvPi, 1e-7);
    auto unnamed = test::make_bsdf(
        "blendbsdf",
        fmt::format(
            R"(<float name="weight" value="0"/><bsdf type="diffuse">{}</bsdf><bsdf type="diffuse"/>)",
            red));
    EXPECT_NEAR(unnamed->eval(Ctx, at(1), {0, 0, 1}).r, InvPi, 1e-7);
    // Default weight 0.5.
    auto half = test::make_bsdf(
        "blendbsdf", fmt::format(R"(<bsdf type="diffuse">{}</bsdf><bsdf type="diffuse"/>)", red));
    EXPECT_NEAR(half->eval(Ctx, at(1), {0, 0, 1}).r, 0.75f * InvPi, 1e-7);
    for (const char *weight : {"0", "1"}) {
        auto edge = test::make_bsdf("blendbsdf",
                                    fmt::format(R"(<float name="weight" value="{}"/>)", weight) +
                                        WhiteDiffuse + RoughGGX);
        EXPECT_EQ(test::find_bad_values(*edge), "") << weight;
    }
    EXPECT_THROW(test::make_bsdf("blendbsdf", WhiteDiffuse), Error);
}

TEST(BumpMap, FlatHeightIsTheNestedBSDFExactly) {
    std::string flat = ramp_exr("flat.exr", 4, [](int) { return 0.7f; });
    auto b =
        test::make_bsdf("bumpmap", bitmap("height", flat) + nested("roughconductor", AnisoParams));
    expect_identical(*b, *test::make_bsdf("roughconductor", AnisoParams));
    EXPECT_THROW(test::make_bsdf("bumpmap", WhiteDiffuse), Error);
}

TEST(BumpMap, ASlopeTiltsTheNormalAndSamplingFollowsIt) {
    // Height u along the texture (a gradient of 1 per unit u); `scale` sets the slope.
    std::string ramp = ramp_exr("ramp.exr", 8, [](int x) { return x / 8.f; });
    const float slope = std::tan(radians(15));
    auto mirror = test::make_bsdf(
        "bumpmap",
        bitmap("height", ramp) +
            fmt::format(R"(<float name="scale" value="{}"/><bsdf type="conductor"/>)", slope));
    // Tangents (1,0,slope) and (0,1,0): the normal leans 15 degrees towards -x, so light
    // arriving along the normal leaves 30 degrees from it.
    auto [bs, w] = mirror->sample(Ctx, at(1), 0.5f, {0.5f, 0.5f});
    EXPECT_NEAR(bs.wo.x, -std::sin(radians(30)), 1e-5);
    EXPECT_NEAR(bs.wo.y, 0, 1e-6);
    EXPECT_NEAR(bs.wo.z, std::cos(radians(30)), 1e-5);
    EXPECT_NEAR(w.g, bump_shadowing(15, 30), 1e-5);
    EXPECT_LT(w.g, 0.9995f);

    auto b = test::make_bsdf(
        "bumpmap", bitmap("height", ramp) +
                       fmt::format(R"(<float name="scale" value="{}"/>)", 0.5f) + RoughGGX);
    auto plain = test::make_bsdf("roughconductor", GGXParams);
    // The unperturbed lobe's density.
    auto wrong = [&](const SurfaceInteraction &si, Vector3f wo) { return plain->pdf(Ctx, si, wo); };
    // wi leans towards -x, where the normal tilts, so that even at 89 degrees it is above it.
    check_every_cosine(*b, test::test_cosines(), wrong, "bumped GGX", 100000, 12, 3.0f);
    // Tilted, a white diffuse loses what the tilted lobe sends below the true surface.
    auto d = test::make_bsdf("bumpmap", bitmap("height", ramp) + WhiteDiffuse);
    for (float c : {0.9f, 0.3f, 0.05f}) EXPECT_LE(albedo(*d, c), 1 + 5e-3) << c;
    EXPECT_EQ(test::find_bad_values(*b), "");
    // So steep that the bumped normal is almost in the surface.
    auto steep = test::make_bsdf(
        "bumpmap", bitmap("height", ramp) + R"(<float name="scale" value="1e4"/>)" + WhiteDiffuse);
    EXPECT_EQ(test::find_bad_values(*steep), "");
}

TEST(NormalMap, ConstantUpIsTheNestedBSDFExactly) {
    auto b =
        test::make_bsdf("normalmap", normal_rgb({0, 0, 1}) + nested("roughconductor", AnisoParams));
    expect_identical(*b, *test::make_bsdf("roughconductor", AnisoParams));
    EXPECT_THROW(test::make_bsdf("normalmap", WhiteDiffuse), Error);
}

TEST(NormalMap, ATiltedNormalTiltsAMirrorAndSamplingFollowsIt) {
    // A normal 20 degrees from the surface normal towards +x turns light arriving along the
    // surface normal by 40 degrees.
    Vector3f n = {std::sin(radians(20)), 0, std::cos(radians(20))};
    auto mirror = test::make_bsdf("normalmap", normal_rgb(n) + Mirror);
    auto [bs, w] = mirror->sample(Ctx, at(1), 0.5f, {0.5f, 0.5f});
    EXPECT_NEAR(bs.wo.x, std::sin(radians(40)), 1e-5);
    EXPECT_NEAR(bs.wo.y, 0, 1e-6);
    EXPECT_NEAR(bs.wo.z, std::cos(radians(40)), 1e-5);
    EXPECT_NEAR(w.g, bump_shadowing(20, 40), 1e-5);
    // Seen from below the tilted normal (wi 80 degrees from the surface normal, towards -x),
    // the normal is mirrored about the surface normal, to 20 degrees towards -x, as Mitsuba
    // 3.9 does: the mirror reflects about that.
    auto [low, wl] = mirror->sample(Ctx, at(std::cos(radians(80)), Pi), 0.5f, {0.5f, 0.5f});
    EXPECT_NEAR(low.wo.x, std::sin(radians(40)), 1e-5);
    EXPECT_NEAR(low.wo.z, std::cos(radians(40)), 1e-5);
    EXPECT_GT(wl.g, 0);

    Vector3f tilt = normalize(Vector3f(0.3f, -0.2f, 0.9f));
    auto b = test::make_bsdf("normalmap", normal_rgb(tilt) + RoughGGX);
    auto plain = test::make_bsdf("roughconductor", GGXParams);
    auto wrong = [&](const SurfaceInteraction &si, Vector3f wo) { return plain->pdf(Ctx, si, wo); };
    check_every_cosine(*b, test::test_cosines(), wrong, "normal-mapped GGX", 100000, 12,
                       std::atan2(tilt.y, tilt.x));
    auto d = test::make_bsdf("normalmap", normal_rgb(tilt) + WhiteDiffuse);
    for (float c : {0.9f, 0.3f, 0.05f}) EXPECT_LE(albedo(*d, c), 1 + 5e-3) << c;
    EXPECT_EQ(test::find_bad_values(*b), "");
}

TEST(NormalMap, NormalsFacingAwayOrDegenerateGiveNoBadValues) {
    // Below the surface, exactly in it, and the zero vector (a mid-grey texel).
    for (Vector3f n : {normalize(Vector3f(1, 0, -0.4f)), Vector3f(0, 0, -1), Vector3f(1, 0, 0),
                       Vector3f(0, 0, 0)})
        for (const std::string &inner : {WhiteDiffuse, RoughGGX, Mirror}) {
            auto b = test::make_bsdf("normalmap", normal_rgb(n) + inner);
            EXPECT_EQ(test::find_bad_values(*b), "") << n.x << " " << n.z << " " << inner;
            EXPECT_LE(albedo(*b, 0.5f, 2000), 1 + 1e-5) << n.x << " " << n.z << " " << inner;
        }
}

TEST(PerturbedFrames, MatchMitsubaOnATiltedSurface) {
    // A shading frame, tangents and geometric normal in general position, and the values that
    // Mitsuba 3.9.1 (scalar_rgb, Python bindings) gives for the same textures at this point
    // (its pdfs are 3.6.4's; its values carry the bump shadowing, taken in the shading frame).
    // The anisotropic nested BSDFs check the perturbed frames' tangents (docs/scene-format.md);
    // a value near 1e-17 is checked only for being tiny.
    const float h[4][4] = {{0.1f, 0.5f, 0.2f, 0.9f},
                           {0.3f, 0.8f, 0.6f, 0.0f},
                           {0.7f, 0.2f, 0.4f, 0.5f},
                           {0.9f, 0.1f, 0.3f, 0.6f}};
    const Color nm[2][2] = {{{0.6f, 0.45f, 0.9f}, {0.4f, 0.55f, 0.95f}},
                            {{0.7f, 0.5f, 0.8f}, {0.5f, 0.3f, 0.9f}}};
    std::string height = fmt::format(
        R"(<texture type="bitmap" name="h"><string name="filename" value="{}"/></texture>)",
        write_exr("h.exr", 4, 4, [&](int x, int y) { return Color(h[y][x]); }));
    std::string normals = fmt::format(
        R"(<texture type="bitmap" name="normalmap"><string name="filename" value="{}"/></texture>)",
        write_exr("n.exr", 2, 2, [&](int x, int y) { return nm[y][x]; }));
    SurfaceInteraction si;
    si.n = normalize(Vector3f(0.1f, -0.2f, 1));
    si.dp_du = {1.5f, 0.2f, 0.1f}, si.dp_dv = {-0.1f, 0.8f, 0.3f};
    si.sh_frame = Frame::from_tangent(normalize(Vector3f(0.2f, -0.3f, 0.93f)), si.dp_du);
    si.uv = {0.37f, 0.58f};
    si.wi = normalize(Vector3f(0.3f, 0.2f, 0.8f));
    si.t = 1;
    const Vector3f wos[3] = {normalize(Vector3f(-0.4f, -0.1f, 0.9f)),
                             normalize(Vector3f(0.2f, 0.5f, 0.6f)),
                             normalize(Vector3f(-0.6f, 0.1f, 0.4f))};
    struct Case {
        std::string type, params;
        float eval[3], pdf[3];
    } cases[] = {
        {"bumpmap",
         height + R"(<float name="scale" value="0.3"/><bsdf type="diffuse"/>)",
         {0.08756561f, 0.1561732f, 0.0516932f},
         {0.1759449f, 0.3178457f, 0.1084552f}},
        {"bumpmap",
         height + R"(<float name="scale" value="0.3"/>)" + RoughGGX,
         {0.04226711f, 0.4257985f, 0.03441624f},
         {0.04453418f, 0.4333238f, 0.04148612f}},
        {"normalmap",
         normals + R"(<bsdf type="diffuse"/>)",
         {0.1178815f, 0.113111f, 0.03852328f},
         {0.235955f, 0.2269276f, 0.07773235f}},
        {"normalmap",
         normals + RoughGGX,
         {0.1451929f, 0.06206375f, 0.02474014f},
         {0.1479441f, 0.06358435f, 0.03189148f}},
        {"bumpmap",
         height + R"(<float name="scale" value="0.3"/>)" + nested("roughconductor", AnisoParams),
         {5.159585e-05f, 0.6674417f, 8.9299e-18f},
         {5.183557e-05f, 0.6791928f, 9.3677e-18f}},
        {"normalmap",
         normals + nested("roughconductor", AnisoParams),
         {2.562219e-06f, 0.2963537f, 0.f},
         {2.564306e-06f, 0.2972778f, 0.f}},
        {"normalmap",
         normals +
             R"(<boolean name="use_shadowing_function" value="false"/><bsdf type="diffuse"/>)",
         {0.1179775f, 0.1134638f, 0.03886617f},
         {0.235955f, 0.2269276f, 0.07773235f}},
    };
    for (const Case &c : cases) {
        auto b = test::make_bsdf(c.type, c.params);
        for (int i = 0; i < 3; ++i) {
            float tol = c.eval[i] < 1e-12f ? 1e-12f : 1e-5f * c.eval[i];
            EXPECT_NEAR(b->eval(Ctx, si, wos[i]).g, c.eval[i], tol) << c.params << i;
            tol = c.pdf[i] < 1e-12f ? 1e-12f : 1e-5f * c.pdf[i];
            EXPECT_NEAR(b->pdf(Ctx, si, wos[i]), c.pdf[i], tol) << c.params << i;
        }
    }
}
