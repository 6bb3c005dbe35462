// Spectral inputs in RGB mode: every <spectrum> form Mitsuba 3 accepts (a uniform value,
// wavelength:value lists, .spd files) read as a reflectance, an emission and an index of
// refraction, compared with the RGB Mitsuba 3.6.4 itself makes of the same input; and the
// spectrum objects (<spectrum type="...">), compared with Mitsuba 3.9.1 (see their tests).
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
#include "radiant/compare.h"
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

/// The reflectance of a diffuse BSDF whose `reflectance` is the XML `element`: pi times its
/// value towards the normal.
Color reflectance_of(const std::string &element) {
    auto objs = load(R"(<shape type="sphere"><bsdf type="diffuse">)" + element + "</bsdf></shape>");
    SurfaceInteraction si;
    si.wi = {0, 0, 1};
    return objs.shapes[0]->bsdf()->eval({}, si, {0, 0, 1}) * Pi;
}

/// The reflectance of <spectrum name="reflectance" `spectrum`/>.
Color reflectance(const char *spectrum) {
    return reflectance_of(fmt::format(R"(<spectrum name="reflectance" {}/>)", spectrum));
}

Color area_radiance(const char *spectrum) {
    auto objs = load(fmt::format(R"(<shape type="sphere"><emitter type="area">
        <spectrum name="radiance" {}/></emitter></shape>)",
                                 spectrum));
    SurfaceInteraction si;
    si.wi = {0, 0, 1};
    return objs.shapes[0]->emitter()->eval(si);
}

/// The intensity of a point light whose `intensity` is the XML `element`: its sample weight
/// seen from distance 1.
Color intensity_of(const std::string &element) {
    auto objs = load(R"(<emitter type="point">)" + element + "</emitter>");
    SurfaceInteraction ref;
    ref.p = {0, 0, 1};
    return objs.emitters[0]->sample_direction(ref, {0.5f, 0.5f}).weight;
}

/// The intensity of <spectrum name="intensity" `spectrum`/>.
Color point_intensity(const char *spectrum) {
    return intensity_of(fmt::format(R"(<spectrum name="intensity" {}/>)", spectrum));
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

namespace {

/// <spectrum type="`type`" name="`name`"> with the XML `children`.
std::string typed(const char *type, const char *name, const std::string &children) {
    return fmt::format(R"(<spectrum type="{}" name="{}">{}</spectrum>)", type, name, children);
}

} // namespace

// Mitsuba 3.9.1's scalar_rgb, mi.traverse of a diffuse reflectance and of a point light's
// intensity: uniform, d65 and srgb are taken as given in both, unlike <spectrum value=...>,
// whose flat emission spectrum becomes illuminant E's white.
TEST(SpectrumTypes, UniformD65AndSrgbAreTheirValuesAsInMitsuba) {
    const std::pair<std::string, Color> cases[] = {
        {R"(<float name="value" value="0.7"/>)", Color(0.7f)},
        {"", Color(1.f)},
        {R"(<float name="scale" value="2"/>)", Color(2.f)},
        {R"(<rgb name="color" value="0.2, 0.5, 0.9"/>)", Color(0.2f, 0.5f, 0.9f)}};
    const char *types[] = {"uniform", "d65", "d65", "srgb"};
    for (int i = 0; i < 4; ++i) {
        auto [children, mitsuba] = cases[i];
        Color r = reflectance_of(typed(types[i], "reflectance", children));
        Color e = intensity_of(typed(types[i], "intensity", children));
        EXPECT_TRUE(matches(r, mitsuba)) << types[i] << ": " << show(r);
        EXPECT_TRUE(matches(e, mitsuba)) << types[i] << ": " << show(e);
    }
    // An srgb colour outside [0, 1] needs unbounded, as in Mitsuba (inside emitters too).
    Color e = intensity_of(typed("srgb", "intensity",
                                 R"(<rgb name="color" value="2, 0.5, 0.9"/>
                                    <boolean name="unbounded" value="true"/>)"));
    EXPECT_TRUE(matches(e, {2, 0.5f, 0.9f})) << show(e);
}

// Mitsuba's RGB variants cannot evaluate regular and irregular spectra (an error when the
// render starts); radiant converts them as Mitsuba converts the same spectrum written as a
// wavelength:value list, 400:0.1, 550:0.5, 700:0.9 (Mitsuba 3.9.1's values).
TEST(SpectrumTypes, RegularAndIrregularAreTheirWavelengthLists) {
    const Color refl(0.742852807f, 0.481140077f, 0.208324552f),
        emit(0.872214794f, 0.458728492f, 0.1813014f);
    const std::pair<const char *, std::string> cases[] = {
        {"regular", R"(<float name="wavelength_min" value="400"/>
                       <float name="wavelength_max" value="700"/>
                       <string name="values" value="0.1, 0.5, 0.9"/>)"},
        {"irregular", R"(<string name="wavelengths" value="400, 550, 700"/>
                         <string name="values" value="0.1 0.5 0.9"/>)"}};
    for (auto [type, children] : cases) {
        Color r = reflectance_of(typed(type, "reflectance", children));
        Color e = intensity_of(typed(type, "intensity", children));
        EXPECT_TRUE(matches(r, refl)) << type << ": " << show(r);
        EXPECT_TRUE(matches(e, emit)) << type << ": " << show(e);
    }
}

// Mitsuba's RGB variants cannot evaluate a black body either; radiant gives what Mitsuba 3.9.1's
// scalar_spectral renders of a `constant` environment of that radiance seen directly (16x16
// pixels at 8192 spp, box filter; mean and standard error over the pixels). The tolerance is 4
// standard errors of Mitsuba's estimate (radiant's integral is exact to 1e-7). Mitsuba's
// parser rule for lists, which sums 1000 points times 470/1000 nm and so comes out 0.1% low,
// must fail on green, the channel Mitsuba's render pins down best (0.005%).
TEST(SpectrumTypes, BlackbodyMatchesMitsubasSpectralRender) {
    struct Case {
        std::string children;
        Color mean, stderr_;
    };
    const Case cases[] = {
        {R"(<float name="temperature" value="3000"/>)",
         {733.821479f, 349.919202f, 112.781869f},
         {0.0963f, 0.0171f, 0.0512f}},
        {R"(<float name="temperature" value="6504"/>)",
         {44055.2928f, 41554.6576f, 43751.3587f},
         {4.14f, 0.855f, 18.6f}},
        {R"(<float name="temperature" value="5000"/><float name="wavelength_min" value="450"/>
            <float name="wavelength_max" value="650"/>)",
         {13172.3851f, 12868.3226f, 4546.74517f},
         {3.69f, 0.780f, 3.59f}}};
    for (const Case &c : cases) {
        Color e = intensity_of(typed("blackbody", "intensity", c.children));
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(e[k], c.mean[k], 4 * c.stderr_[k]) << c.children << " channel " << k;
        // Green, Mitsuba's most precise channel, sees the list rule's 0.1%.
        EXPECT_GT(std::abs(e.g * 0.999f - c.mean.g), 4 * c.stderr_.g)
            << c.children << ": the list rule would pass";
    }
}

TEST(SpectrumTypes, ParametersAreCheckedAtTheirLocation) {
    auto error = [](const std::string &element) {
        try {
            reflectance_of(element);
        } catch (const Error &e) {
            return std::string(e.what());
        }
        return std::string();
    };
    const std::pair<std::string, const char *> cases[] = {
        {typed("srgb", "reflectance", R"(<rgb name="color" value="2, 0.5, 0.9"/>)"),
         "srgb: color must lie in [0, 1] unless unbounded is true"},
        {typed("uniform", "reflectance", ""), "uniform: missing required parameter 'value'"},
        {typed("blackbody", "reflectance", R"(<float name="temperature" value="-3"/>)"),
         "temperature must be positive"},
        {typed("irregular", "reflectance", R"(<string name="wavelengths" value="500, 400"/>
                                              <string name="values" value="1, 2"/>)"),
         "wavelengths must increase"},
        {typed("irregular", "reflectance", R"(<string name="wavelengths" value="400, 500"/>
                                              <string name="values" value="1, 2, 3"/>)"),
         "2 wavelengths but 3 values"},
        {typed("regular", "reflectance", R"(<float name="wavelength_min" value="400"/>
                                            <float name="wavelength_max" value="700"/>
                                            <string name="values" value="1, x"/>)"),
         "'1, x' is not a list of numbers"},
        {typed("d65", "reflectance", R"(<float name="scael" value="2"/>)"),
         "d65: unknown parameter 'scael'"},
        {typed("spline", "reflectance", ""), "unknown element <spectrum>"}};
    for (auto &[element, message] : cases) {
        std::string e = error(element);
        EXPECT_NE(e.find(message), std::string::npos) << element << ": " << e;
        EXPECT_NE(e.find("spectrum-test:"), std::string::npos) << e;
    }
}

// The reference scene `spectra` passes test_reference with every spectrum object read as
// above; its area light's uniform emission read as <spectrum value=...> reads it (converted to
// illuminant E's white, 20% redder) must fail.
TEST(SpectrumTypes, ReferenceSceneRejectsUniformEmissionReadAsAFlatSpectrum) {
    CompareResult r = test::compare_with_reference(
        "spectra", {},
        R"(<spectrum type="uniform" name="radiance"><float name="value" value="6"/></spectrum>)",
        R"(<spectrum name="radiance" value="6"/>)");
    EXPECT_FALSE(r.passed()) << r.summary();
}

TEST(SpectrumTypes, FloatTexturesTakeSpectraAsTheMeanOfTheirChannels) {
    // Mitsuba 3.9.1 takes a spectrum or <rgb> for alpha (a texture) and reads it as a single
    // value by its srgb texture's eval_1, the mean of the channels (0.2 for 0.1, 0.2, 0.3).
    auto image = [](const std::string &alpha) {
        return test::render_string(test::scene_xml(fmt::format(R"(<shape type="sphere">
            <bsdf type="roughconductor">{}</bsdf></shape><emitter type="constant"/>)",
                                                               alpha)))
            .data;
    };
    auto reference = image(R"(<float name="alpha" value="0.2"/>)");
    EXPECT_EQ(image(R"(<spectrum name="alpha" value="0.2"/>)"), reference);
    EXPECT_EQ(
        image(
            R"(<spectrum type="uniform" name="alpha"><float name="value" value="0.2"/></spectrum>)"),
        reference);
    EXPECT_EQ(image(R"(<rgb name="alpha" value="0.1, 0.2, 0.3"/>)"), reference);
    EXPECT_NE(image(R"(<float name="alpha" value="0.25"/>)"), reference);
}
