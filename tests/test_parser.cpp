// Scene-file parsing: Mitsuba 3 XML features, and every error case with its file:line:col.
#include "common.h"
#include "radiant/bsdf.h"
#include "radiant/emitter.h"
#include "radiant/parser.h"
#include "radiant/plugin_registry.h"

#include <gtest/gtest.h>

using namespace radiant;

namespace {

/// Parses `xml` and returns the error message; fails the test when parsing succeeds.
std::string parse_error(const std::string &xml, const ParserOptions &opts = {}) {
    try {
        load_scene_string(xml, opts, "test.xml");
    } catch (const Error &e) {
        return e.what();
    }
    ADD_FAILURE() << "expected an error";
    return {};
}

std::string scene(const std::string &body) {
    return "<scene version=\"3.0.0\">\n" + body + "\n</scene>";
}

} // namespace

TEST(Parser, XmlSyntaxErrorHasLocation) {
    std::string msg = parse_error(scene("<shape type=\"rectangle\">\n</shap>"));
    EXPECT_NE(msg.find("test.xml:3:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("XML syntax error"), std::string::npos) << msg;
}

TEST(Parser, UnknownParameterIsAnErrorWithLocation) {
    std::string msg = parse_error(scene(R"(<sensor type="perspective">
    <film type="hdrfilm"><integer name="widht" value="4"/></film>
</sensor>)"));
    EXPECT_NE(msg.find("test.xml:3:26: hdrfilm: unknown parameter 'widht'"), std::string::npos)
        << msg;
}

TEST(Parser, WrongTypeIsAnError) {
    std::string msg = parse_error(scene(R"(<sensor type="perspective">
    <film type="hdrfilm"><float name="width" value="4"/></film>
</sensor>)"));
    EXPECT_NE(
        msg.find("test.xml:3:26: hdrfilm: parameter 'width' has type float, expected integer"),
        std::string::npos)
        << msg;
}

TEST(Parser, UnsupportedIsDistinctFromUnknown) {
    std::string msg = parse_error(scene(R"(<sensor type="perspective">
    <film type="hdrfilm"><integer name="crop_width" value="4"/></film>
</sensor>)"));
    EXPECT_NE(msg.find("test.xml:3:26: hdrfilm: parameter 'crop_width' is not supported yet"),
              std::string::npos)
        << msg;
}

TEST(Parser, HarmlessMitsubaParametersAreAccepted) {
    auto objs = load_scene_string(scene(R"(<sensor type="perspective">
    <film type="hdrfilm"><string name="pixel_format" value="rgba"/>
        <string name="component_format" value="float16"/><string name="file_format" value="openexr"/>
        <integer name="width" value="7"/></film>
</sensor>)"));
    EXPECT_EQ(objs.sensor->film().width(), 7);
}

TEST(Parser, LenientTurnsUnknownParametersIntoWarnings) {
    PluginRegistry::instance().set_lenient(true);
    auto objs = load_scene_string(
        scene(R"(<bsdf type="diffuse" id="a"><float name="reflectanse" value="0.3"/></bsdf>)"));
    PluginRegistry::instance().set_lenient(false);
    EXPECT_TRUE(objs.sensor);
}

TEST(Parser, NestedObjectOfWrongKindIsRejected) {
    std::string msg = parse_error(scene(R"(<emitter type="point">
    <bsdf type="diffuse"/>
</emitter>)"));
    EXPECT_NE(msg.find("test.xml:3:5: point: a nested <bsdf> is not accepted here"),
              std::string::npos)
        << msg;
}

TEST(Parser, PluginOfWrongKind) {
    std::string msg = parse_error(scene(R"(<bsdf type="point" id="x"/>)"));
    EXPECT_NE(
        msg.find("test.xml:2:1: plugin 'point' is a emitter plugin and cannot be used as a <bsdf>"),
        std::string::npos)
        << msg;
}

TEST(Parser, UnknownPluginSuggestsCloseNamesAndListsFolders) {
    std::string msg = parse_error(scene(R"(<bsdf type="difuse" id="x"/>)"));
    EXPECT_NE(msg.find("test.xml:2:1: unknown plugin 'difuse'; did you mean 'diffuse'"),
              std::string::npos)
        << msg;
    EXPECT_NE(msg.find("searched"), std::string::npos) << msg;
    EXPECT_NE(msg.find("lib/radiant/plugins"), std::string::npos) << msg;
}

TEST(Parser, SuggestionsAreOfTheKindTheElementNeeds) {
    // 'ply' is as close to 'pth' as 'path' but is a shape; 'depth' is an integrator too.
    std::string msg = parse_error(scene(R"(<integrator type="pth"/>)"));
    EXPECT_NE(msg.find("unknown plugin 'pth'; did you mean 'path', 'depth'?"), std::string::npos)
        << msg;
    EXPECT_EQ(msg.find("'ply'"), std::string::npos) << msg;
}

TEST(Parser, UnknownElementAndAttribute) {
    EXPECT_NE(parse_error(scene("<bsdff type=\"diffuse\"/>"))
                  .find("test.xml:2:1: unknown element <bsdff>"),
              std::string::npos);
    EXPECT_NE(parse_error(scene("<bsdf type=\"diffuse\" idd=\"x\"/>"))
                  .find("test.xml:2:1: <bsdf> has no attribute 'idd'"),
              std::string::npos);
    EXPECT_NE(parse_error("<scene><bsdf type=\"diffuse\"/></scene>").find("version"),
              std::string::npos);
}

TEST(Parser, BadValues) {
    auto err = [&](const std::string &prop) {
        return parse_error(scene("<emitter type=\"point\">" + prop + "</emitter>"));
    };
    EXPECT_NE(err(R"(<integer name="x" value="1.5"/>)").find("'1.5' is not an integer"),
              std::string::npos);
    EXPECT_NE(err(R"(<float name="x" value="abc"/>)").find("not a list of numbers"),
              std::string::npos);
    EXPECT_NE(err(R"(<boolean name="x" value="yes"/>)").find("not a boolean"), std::string::npos);
    EXPECT_NE(err(R"(<rgb name="x" value="1 2"/>)").find("needs 1 or 3 values"), std::string::npos);
    EXPECT_NE(err(R"(<spectrum name="x" value="500:1, 400:2"/>)").find("must increase"),
              std::string::npos);
    EXPECT_NE(err(R"(<rgb name="intensity" value="1"/><rgb name="intensity" value="2"/>)")
                  .find("given twice"),
              std::string::npos);
    EXPECT_NE(
        err(R"(<transform name="to_world"><rotate x="1" angle="90"/><scale value="0"/></transform>)")
            .find("singular"),
        std::string::npos);
    EXPECT_NE(
        err(R"(<transform name="to_world"><lookat origin="0,0,0" target="0,0,0"/></transform>)")
            .find("test.xml:2:"),
        std::string::npos);
}

TEST(Properties, IntegersAreRangeCheckedAgainstTheTypeRead) {
    Properties props("test", {"test.xml", 1, 1});
    props.set({"big", PropertyType::Integer, int64_t(4294967297), {"test.xml", 2, 3}});
    props.set({"minus", PropertyType::Integer, int64_t(-1), {"test.xml", 4, 5}});
    auto message = [&](auto read) {
        try {
            read();
        } catch (const Error &e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(message([&] { props.get_int("big"); }),
              "test.xml:2:3: test: 'big' must lie in [-2147483648, 2147483647], got 4294967297");
    EXPECT_EQ(message([&] { props.get_int<uint32_t>("big"); }),
              "test.xml:2:3: test: 'big' must lie in [0, 4294967295], got 4294967297");
    EXPECT_EQ(message([&] { props.get_int<uint32_t>("minus"); }),
              "test.xml:4:5: test: 'minus' must lie in [0, 4294967295], got -1");
    EXPECT_EQ(props.get_int<int64_t>("big"), 4294967297);
    EXPECT_EQ(props.get_int<int8_t>("minus"), -1);
    EXPECT_EQ(props.get_int<uint16_t>("absent", 7), 7);
}

TEST(Properties, PointsAndVectorsAreOneArrayType) {
    // As in Mitsuba 3, where <point> and <vector> are both an array of three (and load_dict
    // gives a plain list for either).
    Properties props("test", {"test.xml", 1, 1});
    props.set({"p", PropertyType::Point, Vector3f(1, 2, 3), {"test.xml", 2, 3}});
    props.set({"v", PropertyType::Vector, Vector3f(4, 5, 6), {"test.xml", 3, 3}});
    props.set({"c", PropertyType::Color, Color(1.f), {"test.xml", 4, 3}});
    EXPECT_EQ(props.get_vector("p").z, 3.f);
    EXPECT_EQ(props.get_point("v").x, 4.f);
    try {
        props.get_point("c");
        ADD_FAILURE() << "a colour read as a point";
    } catch (const Error &e) {
        EXPECT_NE(std::string(e.what()).find("has type rgb, expected point"), std::string::npos)
            << e.what();
    }
}

TEST(Parser, DefaultsSubstitutionAndOverrides) {
    std::string xml = R"(<scene version="3.0.0">
    <default name="res" value="12"/>
    <sensor type="perspective"><film type="hdrfilm"><integer name="width" value="$res"/></film></sensor>
</scene>)";
    EXPECT_EQ(load_scene_string(xml).sensor->film().width(), 12);
    ParserOptions opts;
    opts.defines["res"] = "20";
    EXPECT_EQ(load_scene_string(xml, opts).sensor->film().width(), 20);
    std::string msg = parse_error(
        scene(R"(<emitter type="point"><rgb name="intensity" value="$missing"/></emitter>)"));
    EXPECT_NE(msg.find("test.xml:2:23: undefined parameter '$missing'"), std::string::npos) << msg;
}

TEST(Parser, IdsAndRefs) {
    auto objs = load_scene_string(scene(R"(<bsdf type="diffuse" id="white"/>
<shape type="rectangle"><ref id="white"/></shape>
<shape type="rectangle"><ref name="bsdf" id="white"/></shape>)"));
    ASSERT_EQ(objs.shapes.size(), 2u);
    EXPECT_EQ(objs.shapes[0]->bsdf(), objs.shapes[1]->bsdf());
    EXPECT_EQ(objs.shapes[0]->bsdf()->id(), "white");
    EXPECT_NE(parse_error(scene(R"(<shape type="rectangle"><ref id="nope"/></shape>)"))
                  .find("unknown id 'nope'"),
              std::string::npos);
    EXPECT_NE(parse_error(scene(R"(<bsdf type="diffuse" id="a"/><bsdf type="diffuse" id="a"/>)"))
                  .find("used twice"),
              std::string::npos);
}

TEST(Parser, IncludeAndPath) {
    std::string inc = test::write_temp("sub/part.xml", R"(<scene version="3.0.0">
    <emitter type="point"><point name="position" value="1, 2, 3"/></emitter>
</scene>)");
    std::string main = test::write_temp("main.xml", R"(<scene version="3.0.0">
    <path value="sub"/>
    <include filename="part.xml"/>
</scene>)");
    auto objs = load_scene_file(main);
    ASSERT_EQ(objs.emitters.size(), 1u);
    std::string bad = test::write_temp("bad.xml", R"(<scene version="3.0.0">
    <include filename="sub/part.xml"/>
    <include filename="nothere.xml"/>
</scene>)");
    try {
        load_scene_file(bad);
        FAIL();
    } catch (const Error &e) {
        EXPECT_NE(std::string(e.what()).find("bad.xml:3:5: cannot read included file"),
                  std::string::npos)
            << e.what();
    }
    std::string broken =
        test::write_temp("sub/broken.xml", "<scene version=\"3.0.0\">\n  <foo/>\n</scene>");
    std::string outer = test::write_temp(
        "outer.xml", "<scene version=\"3.0.0\"><include filename=\"sub/broken.xml\"/></scene>");
    try {
        load_scene_file(outer);
        FAIL();
    } catch (const Error &e) {
        EXPECT_NE(std::string(e.what()).find("broken.xml:2:3: unknown element <foo>"),
                  std::string::npos)
            << e.what();
    }
}

TEST(Parser, TransformsComposeInFileOrder) {
    // translate then rotate: the rotation applies after the translation (T = R * T).
    auto objs = load_scene_string(scene(R"(<shape type="rectangle">
    <transform name="to_world">
        <scale value="0.5"/>
        <translate x="2"/>
        <rotate z="1" angle="90"/>
    </transform>
</shape>)"));
    BoundingBox b = objs.shapes[0]->bbox();
    EXPECT_NEAR(b.center().x, 0, 1e-5);
    EXPECT_NEAR(b.center().y, 2, 1e-5);
    EXPECT_NEAR(b.hi.x - b.lo.x, 1, 1e-5);
}

TEST(Parser, SpectraBecomeRgb) {
    auto objs = load_scene_string(
        scene(R"(<emitter type="point"><spectrum name="intensity" value="0.5"/></emitter>
<emitter type="point"><spectrum name="intensity" value="360:1, 830:1"/></emitter>
<emitter type="point"><spectrum name="intensity" value="400:0, 550:0, 600:1, 700:1"/></emitter>)"));
    SurfaceInteraction ref;
    ref.p = {0, 0, 1};
    // Inside an emitter a uniform spectrum is a flat emission spectrum, which Mitsuba's RGB
    // variants turn into 0.5 x sRGB(XYZ 1, 1, 1) (tests/test_spectrum.cpp has its numbers).
    auto grey = objs.emitters[0]->sample_direction(ref, {0.5f, 0.5f}).weight;
    EXPECT_NEAR(grey.r, 0.602397f, 1e-5f);
    EXPECT_NEAR(grey.b, 0.454458f, 1e-5f);
    // A flat spectrum is the equal-energy white E: luminance 1, and in sRGB (D65 white) about
    // (1.20, 0.95, 0.91).
    auto white = objs.emitters[1]->sample_direction(ref, {0.5f, 0.5f}).weight;
    EXPECT_NEAR(white.luminance(), 1.0, 0.02);
    EXPECT_NEAR(white.r, 1.20, 0.03);
    EXPECT_NEAR(white.g, 0.95, 0.03);
    EXPECT_NEAR(white.b, 0.91, 0.03);
    // Long wavelengths only: red dominates.
    auto red = objs.emitters[2]->sample_direction(ref, {0.5f, 0.5f}).weight;
    EXPECT_GT(red.r, 3 * red.b);
}

TEST(Parser, CommandLineOverrides) {
    ParserOptions opts;
    opts.spp = 3, opts.seed = 9, opts.integrator = "path";
    auto objs = load_scene_string(
        scene(R"(<integrator type="nonexistent"><integer name="x" value="1"/></integrator>)"),
        opts);
    EXPECT_EQ(objs.sensor->sampler().sample_count(), 3u);
    EXPECT_EQ(objs.sensor->sampler().seed(), 9u);
    EXPECT_EQ(objs.integrator->plugin_name(), "path");
    // The replacement keeps the parameters it reads; path's rr_depth is only warned about.
    opts.integrator = "whitted";
    objs = load_scene_string(
        scene(
            R"(<integrator type="path"><integer name="max_depth" value="3"/><integer name="rr_depth" value="2"/></integrator>)"),
        opts);
    EXPECT_EQ(objs.integrator->plugin_name(), "whitted");
}

TEST(Parser, ZeroSamplesIsAnError) {
    std::string msg = parse_error(scene(
        R"(<sensor type="perspective"><sampler type="independent"><integer name="sample_count" value="0"/></sampler></sensor>)"));
    EXPECT_NE(msg.find("test.xml:2:56: independent: sample_count must be at least 1"),
              std::string::npos)
        << msg;
    ParserOptions opts;
    opts.spp = 0;
    EXPECT_NE(parse_error(scene(""), opts).find("sample_count must be at least 1"),
              std::string::npos);
}
