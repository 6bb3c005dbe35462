// Spectral inputs in RGB mode: every <spectrum> form Mitsuba 3 accepts (a uniform value,
// wavelength:value lists, .spd files) read as a reflectance, an emission and an index of
// refraction, compared with the RGB Mitsuba 3.6.4 itself makes of the same input.
//
// The constants were obtained with /work/main/.venv/bin/python (Mitsuba 3.6.4):
//     mi.set_variant('scalar_rgb')
//     s = mi.load_string('<scene version="3.0.0"><shape type="sphere"><bsdf type="diffuse">'
//                        '<spectrum name="reflectance" value="..."/></bsdf></shape></scene>')
//     mi.traverse(s)['Sphere.bsdf.reflectance.value']
// and likewise for <emitter type="area"> radiance ('...emitter.radiance.value'), <emitter
// type="point"> intensity and <bsdf type="conductor"> eta ('...bsdf.eta.value'), printed with
// 9 significant digits. The .spd file is the text of SpdFile below.
#include "common.h"
#include "radiant/bsdf.h"
#include "radiant/parser.h"
#include "radiant/scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

using namespace radiant;

namespace {

struct MitsubaValues {
    const char *spectrum; // the attributes of the <spectrum> element
    Color reflectance, emission, eta;
};

const char *SpdFile = "# wavelength (nm)  value\n380 0.05\n420 0.3   # a comment after the data\n"
                      "\n455 0.9\n520 0.6\n610 0.25\n700 0.5\n780 0.1\n";

const MitsubaValues Cases[] = {
    {R"(value="0.5")", Color(0.5f), {0.602396965f, 0.474145502f, 0.454458028f}, Color(0.5f)},
    {R"(value="400:0.2, 500:0.8, 600:0.4, 700:0.1")",
     {0.221970335f, 0.66492039f, 0.515090108f},
     {0.305326372f, 0.630848587f, 0.459201932f},
     {0.221970335f, 0.66492039f, 0.515090108f}},
    {R"(filename="test.spd")",
     {0.186845079f, 0.528390825f, 0.741805553f},
     {0.264128715f, 0.499256074f, 0.660270095f},
     {0.186845079f, 0.528390825f, 0.741805553f}},
    // Above 1: a reflectance is clamped to 1, an emission or an IOR is not.
    {R"(value="400:2, 500:3, 600:4, 700:2")",
     Color(1.f),
     {4.47299719f, 3.32045174f, 2.1559689f},
     {3.77398443f, 3.47633195f, 2.40476584f}},
    // Outside the gamut: green below 0, clamped to 0.
    {R"(value="450:1, 470:0")",
     {0.00662145112f, 0.f, 0.19736056f},
     {0.00558054633f, 0.f, 0.166637778f},
     {0.00662145112f, 0.f, 0.19736056f}},
    // Flat over the whole CIE range: D65 white for a reflectance, illuminant E for an emitter.
    {R"(value="360:1, 830:1")",
     {0.998985291f, 0.998873711f, 0.998801589f},
     {1.20488369f, 0.94822818f, 0.909266829f},
     {0.998985291f, 0.998873711f, 0.998801589f}},
};

/// Agreement to 2e-6 of the largest component: Mitsuba computes in double and stores floats.
bool matches(Color a, Color mitsuba) {
    float scale = std::max(mitsuba.max_value(), 1e-3f);
    for (int k = 0; k < 3; ++k)
        if (!(std::abs(a[k] - mitsuba[k]) <= 2e-6f * scale)) return false;
    return true;
}

std::string show(Color c) {
    return fmt::format("({:.9g}, {:.9g}, {:.9g})", c.r, c.g, c.b);
}

SceneObjects load(const std::string &body) {
    std::string dir = std::filesystem::path(test::write_temp("test.spd", SpdFile)).parent_path();
    return load_scene_string(test::scene_xml(body), {}, "spectrum-test", dir);
}

/// The reflectance of a diffuse BSDF: pi times its value towards the normal.
Color reflectance(const char *spectrum) {
    auto objs = load(fmt::format(R"(<shape type="sphere"><bsdf type="diffuse">
        <spectrum name="reflectance" {}/></bsdf></shape>)",
                                 spectrum));
    SurfaceInteraction si;
    si.wi = {0, 0, 1};
    return objs.shapes[0]->bsdf()->eval({}, si, {0, 0, 1}) * Pi;
}

Color area_radiance(const char *spectrum) {
    auto objs = load(fmt::format(R"(<shape type="sphere"><emitter type="area">
        <spectrum name="radiance" {}/></emitter></shape>)",
                                 spectrum));
    SurfaceInteraction si;
    si.wi = {0, 0, 1};
    return objs.shapes[0]->emitter()->eval(si);
}

/// A point light's intensity: its sample weight seen from distance 1.
Color point_intensity(const char *spectrum) {
    auto objs = load(fmt::format(R"(<emitter type="point">
        <spectrum name="intensity" {}/></emitter>)",
                                 spectrum));
    SurfaceInteraction ref;
    ref.p = {0, 0, 1};
    return objs.emitters[0]->sample_direction(ref, {0.5f, 0.5f}).weight;
}

/// A conductor's eta (k = 0), recovered from its reflectance at normal incidence,
/// R = ((eta - 1) / (eta + 1))^2, for eta > 1.
Color conductor_eta(const char *spectrum) {
    auto objs = load(fmt::format(R"(<shape type="sphere"><bsdf type="conductor">
        <spectrum name="eta" {}/><spectrum name="k" value="0"/></bsdf></shape>)",
                                 spectrum));
    SurfaceInteraction si;
    si.wi = {0, 0, 1};
    Color R = objs.shapes[0]->bsdf()->sample({}, si, 0.5f, {0.5f, 0.5f}).weight;
    Color eta;
    for (int k = 0; k < 3; ++k) {
        double s = std::sqrt(double(R[k]));
        eta[k] = float((1 + s) / (1 - s));
    }
    return eta;
}

} // namespace

TEST(Spectrum, ReflectancesMatchMitsuba) {
    for (const MitsubaValues &c : Cases) {
        Color rgb = reflectance(c.spectrum);
        EXPECT_TRUE(matches(rgb, c.reflectance))
            << c.spectrum << ": radiant " << show(rgb) << ", Mitsuba " << show(c.reflectance);
    }
}

TEST(Spectrum, EmissionMatchesMitsubaOnAreaAndPointLights) {
    for (const MitsubaValues &c : Cases) {
        Color area = area_radiance(c.spectrum), point = point_intensity(c.spectrum);
        EXPECT_TRUE(matches(area, c.emission))
            << c.spectrum << ": radiant " << show(area) << ", Mitsuba " << show(c.emission);
        EXPECT_TRUE(matches(point, c.emission))
            << c.spectrum << ": radiant " << show(point) << ", Mitsuba " << show(c.emission);
    }
}

// eta goes through a Fresnel term and back, so it is compared to 1e-4 only; the clamped
// reflectance rule (1, 1, 1) would be far off.
TEST(Spectrum, IndicesOfRefractionAreNotClampedAboveOne) {
    const MitsubaValues &c = Cases[3];
    Color eta = conductor_eta(c.spectrum);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(eta[k], c.eta[k], 1e-4f * c.eta[k]) << k;
}

TEST(Spectrum, RgbIsTakenAsGivenEverywhere) {
    // <rgb> is not converted: the same numbers as a reflectance and inside an emitter.
    auto objs = load(R"(<shape type="sphere"><emitter type="area">
        <rgb name="radiance" value="0.2, 0.5, 0.7"/></emitter></shape>)");
    SurfaceInteraction si;
    si.wi = {0, 0, 1};
    EXPECT_TRUE(matches(objs.shapes[0]->emitter()->eval(si), {0.2f, 0.5f, 0.7f}));
}

// The comparison has the power to reject conversions that are slightly wrong: radiant's
// previous analytic fit of the CIE curves (0.26% off), and the two D65 rules swapped (an
// emitter read as a reflectance and the reverse).
TEST(Spectrum, WrongConversionsFailTheComparison) {
    const MitsubaValues &c = Cases[1];
    EXPECT_FALSE(matches({0.3079f, 0.6297f, 0.4593f}, c.emission));
    EXPECT_FALSE(matches(reflectance(c.spectrum), c.emission));
    EXPECT_FALSE(matches(area_radiance(c.spectrum), c.reflectance));
    EXPECT_FALSE(matches(reflectance(Cases[0].spectrum), Cases[0].emission));
}

TEST(Spectrum, BadInputsAreErrors) {
    auto error = [](const std::string &spectrum) {
        try {
            reflectance(spectrum.c_str());
        } catch (const Error &e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_NE(error(R"(value="500:1, 400:2")").find("must increase"), std::string::npos);
    EXPECT_NE(error(R"(filename="missing.spd")").find("cannot read"), std::string::npos);
    EXPECT_NE(error(R"(filename="test.txt")").find(".spd"), std::string::npos);
    EXPECT_NE(error(R"(filename="test.spd" value="0.5")").find("not both"), std::string::npos);
}
