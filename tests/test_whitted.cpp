// The Whitted integrator on scenes with a closed-form answer: direct light from a point light,
// a mirror's exact copy of it, a glass pane's Fresnel split, the ambient term and the
// parameters' errors. Its reference tests against Mitsuba are in test_reference.cpp.
#include "common.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace radiant;

namespace {

const char *Whitted = R"(<integrator type="whitted"/>)";

/// The mean of the central 2x2 pixels, where the light's falloff over the pixels is < 1e-4.
double centre(const Image &img) {
    double sum = 0;
    for (int y = img.height / 2 - 1; y <= img.height / 2; ++y)
        for (int x = img.width / 2 - 1; x <= img.width / 2; ++x)
            for (int c = 0; c < 3; ++c) sum += img.pixel(x, y)[c] / 12;
    return sum;
}

constexpr int Res = 64;

// A white diffuse square facing the camera at z = 0, lit by a point light on the axis.
const char *LitSquare = R"(
    <shape type="rectangle"><bsdf type="diffuse"><rgb name="reflectance" value="0.6"/></bsdf></shape>
    <emitter type="point"><point name="position" value="0, 0, 2"/><rgb name="intensity" value="4"/></emitter>)";

} // namespace

TEST(Whitted, PointLightOnADiffuseSquareIsExact) {
    // Camera at distance 4 with a narrow view: every pixel sees the square near its centre,
    // where the irradiance is I cos / r^2 with cos ~ 1 and r ~ 2.
    Image img = test::render_string(test::scene_xml(LitSquare, Res, 4, Whitted));
    const double expected = 0.6 / Pi * 4 / 4.0;
    EXPECT_NEAR(centre(img), expected, 2e-3 * expected);
}

TEST(Whitted, MirrorAndGlassSplitByFresnel) {
    // Seen through a tilted mirror, the square keeps its radiance; through a glass pane (one
    // dielectric interface in, one out), it keeps (1 - R)^2 up to inter-reflections.
    const std::string square = R"(
        <shape type="rectangle"><transform name="to_world"><rotate y="1" angle="90"/>
            <translate x="-3"/></transform>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.6"/></bsdf></shape>
        <emitter type="point"><point name="position" value="-1, 0, 0"/><rgb name="intensity" value="4"/></emitter>)";
    const std::string mirror = R"(
        <shape type="rectangle"><transform name="to_world"><scale value="3"/>
            <rotate y="1" angle="-45"/></transform><bsdf type="conductor"/></shape>)";
    Image direct = test::render_string(test::scene_xml(
        R"(<shape type="rectangle"><bsdf type="diffuse"><rgb name="reflectance" value="0.6"/></bsdf></shape>
           <emitter type="point"><point name="position" value="0, 0, 2"/><rgb name="intensity" value="4"/></emitter>)",
        Res, 4, Whitted));
    Image mirrored = test::render_string(test::scene_xml(square + mirror, Res, 4, Whitted));
    EXPECT_NEAR(centre(mirrored), centre(direct), 2e-3 * centre(direct));

    // A pane between the camera and the lit square; the light sits behind the pane too.
    Image through = test::render_string(test::scene_xml(std::string(LitSquare) + R"(
        <shape type="cube"><transform name="to_world"><scale x="2" y="2" z="0.05"/>
            <translate z="3"/></transform><bsdf type="dielectric"/></shape>)",
                                                        Res, 4, Whitted));
    const double eta = 1.5046 / 1.000277, r = std::pow((eta - 1) / (eta + 1), 2);
    // Transmission through two interfaces with all inter-reflections: (1 - R) / (1 + R).
    EXPECT_NEAR(centre(through) / centre(direct), (1 - r) / (1 + r), 2e-3);
}

TEST(Whitted, AmbientIsTheAlbedoTimesTheAmbientRadiance) {
    Image img = test::render_string(test::scene_xml(
        R"(<shape type="rectangle"><bsdf type="diffuse"><rgb name="reflectance" value="0.6"/></bsdf></shape>)",
        16, 16, R"(<integrator type="whitted"><rgb name="ambient" value="0.5"/></integrator>)"));
    EXPECT_NEAR(centre(img), 0.3, 1e-5);
}

TEST(Whitted, ParametersAreChecked) {
    for (const char *bad :
         {R"(<integer name="shadow_samples" value="0"/>)",
          R"(<integer name="max_depth" value="-2"/>)", R"(<float name="min_weight" value="-1"/>)",
          R"(<integer name="rr_depth" value="5"/>)"}) {
        std::string xml = test::scene_xml(
            LitSquare, 4, 1, std::string(R"(<integrator type="whitted">)") + bad + "</integrator>");
        EXPECT_THROW(test::render_string(xml), Error) << bad;
    }
}
