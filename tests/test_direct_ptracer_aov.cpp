// Mitsuba 3's `direct`, `ptracer` and `aov` integrators: furnaces with known answers, the
// estimators against each other, determinism of the light tracer's splatting, and the AOV
// channels named and filled as Mitsuba does. Their reference scenes (direct, ptracer) are in
// tests/test_reference.cpp.
#include "common.h"
#include "radiant/compare.h"
#include "radiant/image_io.h"
#include "radiant/integrator.h"
#include "radiant/plugin.h"
#include "radiant/scene.h"
#include "stat/plugin_checks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace radiant;

namespace {

// Inside a closed emitting diffuse sphere (Le 1, albedo 0.5) every point sees radiance 2;
// direct light alone is Le + albedo Le = 1.5.
const char *Closed = R"(<shape type="sphere"><boolean name="flip_normals" value="true"/>
    <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
    <emitter type="area"><rgb name="radiance" value="1"/></emitter></shape>)";

const char *Box = R"(
<bsdf type="diffuse" id="grey"><rgb name="reflectance" value="0.6, 0.5, 0.4"/></bsdf>
<shape type="rectangle"><transform name="to_world"><scale value="3"/><translate z="-1"/></transform><ref id="grey"/></shape>
<shape type="sphere"><point name="center" value="0.3, 0, 0"/><float name="radius" value="0.6"/>
    <bsdf type="roughconductor"><float name="alpha" value="0.3"/></bsdf></shape>
<shape type="rectangle">
    <transform name="to_world"><rotate x="1" angle="90"/><scale value="0.5"/><translate y="1.5" z="0.5"/></transform>
    <emitter type="area"><rgb name="radiance" value="8"/></emitter>
</shape>)";

/// A scene of `body` seen by `sensor` (inner XML of a <sensor> without film and sampler).
std::string
scene(const std::string &integrator, const std::string &body, int res, int spp,
      const std::string &sensor = R"(<sensor type="perspective"><float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, 0, 4" target="0, 0, 0" up="0, 1, 0"/></transform>)") {
    return fmt::format(R"(<scene version="3.0.0">{}
    {}
        <film type="hdrfilm"><integer name="width" value="{}"/><integer name="height" value="{}"/>
            <rfilter type="box"/></film>
        <sampler type="independent"><integer name="sample_count" value="{}"/></sampler>
    </sensor>{}</scene>)",
                       integrator, sensor, res, res, spp, body);
}

/// Renders with `integrator` wrapped in `moment`; returns the estimate.
Estimate render_estimate(const std::string &integrator, const std::string &body, int res, int spp,
                         const std::string &sensor) {
    Image img = test::render_string(scene(
        "<integrator type=\"moment\">" + integrator + "</integrator>", body, res, spp, sensor));
    return make_estimate(img, nullptr, uint32_t(spp));
}

/// z-score of the image mean against `expected`, with the variance the render records.
double mean_z(const Estimate &e, double expected, double *mean_out = nullptr) {
    double sum = 0, var = 0;
    for (size_t i = 0; i < e.mean.data.size(); ++i)
        sum += e.mean.data[i], var += e.variance_of_mean[i];
    double n = double(e.mean.data.size()), mean = sum / n;
    if (mean_out) *mean_out = mean;
    // A zero-variance estimator (BSDF samples alone in the furnace) must be exact.
    if (var == 0) return std::abs(mean - expected) < 1e-5 * expected ? 0 : Inf;
    return (mean - expected) / (std::sqrt(var) / n);
}

const std::string Perspective = R"(<sensor type="perspective"><float name="fov" value="30"/>
    <transform name="to_world"><lookat origin="0, 0, 0.3" target="0, 0, -1" up="0, 1, 0"/></transform>)";
const std::string ThinLens = R"(<sensor type="thinlens"><float name="fov" value="30"/>
    <float name="aperture_radius" value="0.2"/><float name="focus_distance" value="0.8"/>
    <transform name="to_world"><lookat origin="0, 0, 0.3" target="0, 0, -1" up="0, 1, 0"/></transform>)";
const std::string Ortho = R"(<sensor type="orthographic">
    <transform name="to_world"><scale x="0.3" y="0.3"/><lookat origin="0, 0, 0.3" target="0, 0, -1" up="0, 1, 0"/></transform>)";

} // namespace

TEST(Ptracer, FurnaceGivesTwoThroughEverySensor) {
    // The light tracer reaches the image only through Sensor::sample_direction, so this checks
    // each sensor's importance normalization as well as the transport.
    for (const std::string &sensor : {Perspective, ThinLens, Ortho}) {
        double mean;
        double z = mean_z(
            render_estimate(R"(<integrator type="ptracer"/>)", Closed, 8, 256, sensor), 2.0, &mean);
        EXPECT_LT(std::abs(z), 4) << sensor << "\nmean " << mean;
    }
}

TEST(Ptracer, MaxDepthAndHideEmittersCountAsInMitsuba) {
    // max_depth 1: the emitter seen directly (1); 2: plus one bounce (1.5); hidden emitters
    // remove the 1 seen directly.
    const std::pair<const char *, double> cases[] = {
        {R"(<integrator type="ptracer"><integer name="max_depth" value="1"/></integrator>)", 1.0},
        {R"(<integrator type="ptracer"><integer name="max_depth" value="2"/></integrator>)", 1.5},
        {R"(<integrator type="ptracer"><integer name="max_depth" value="2"/>
             <boolean name="hide_emitters" value="true"/></integrator>)",
         0.5}};
    for (auto &[integrator, expected] : cases) {
        double mean;
        double z =
            mean_z(render_estimate(integrator, Closed, 8, 128, Perspective), expected, &mean);
        EXPECT_LT(std::abs(z), 4) << integrator << "\nmean " << mean;
    }
}

TEST(Ptracer, BitIdenticalAcrossThreadCounts) {
    std::string xml = scene(R"(<integrator type="ptracer"/>)", Box, 24, 16);
    Image one = test::render_string(xml, 1), two = test::render_string(xml, 2);
    ASSERT_EQ(one.data.size(), two.data.size());
    EXPECT_EQ(0, std::memcmp(one.data.data(), two.data.data(), one.data.size() * sizeof(float)));
    double sum = 0;
    for (float v : one.data) sum += v;
    EXPECT_GT(sum, 0);
}

TEST(Ptracer, AgreesWithThePathTracer) {
    // The same image by light tracing and by path tracing (a glossy sphere, a directly seen
    // light), through a thin lens: compare's pixel and global tests, at a level corrected for
    // the two sensors checked.
    CompareOptions opts;
    opts.alpha = 0.005;
    const std::string look =
        R"(<lookat origin="0, 0.2, 3.5" target="0, 0, 0" up="0, 1, 0"/></transform>)";
    for (const std::string &s :
         {R"(<sensor type="thinlens"><float name="fov" value="50"/>
             <float name="aperture_radius" value="0.3"/><float name="focus_distance" value="3"/>
             <transform name="to_world">)" +
              look,
          R"(<sensor type="orthographic"><transform name="to_world"><scale x="1.6" y="1.6"/>)" +
              look}) {
        Estimate light = render_estimate(
            R"(<integrator type="ptracer"><integer name="max_depth" value="4"/></integrator>)", Box,
            16, 512, s);
        Estimate path = render_estimate(
            R"(<integrator type="path"><integer name="max_depth" value="4"/></integrator>)", Box,
            16, 256, s);
        CompareResult r = compare(light, path, opts);
        EXPECT_TRUE(r.passed()) << s << "\n" << r.summary();
    }
}

TEST(Ptracer, PassesTestPlugin) {
    test::PluginCheckOptions o;
    o.reference_spp = 0;
    test::expect_passes(test::check_plugin("ptracer", o));
}

TEST(Direct, FurnaceAndSampleCounts) {
    // Every mix of emitter and BSDF samples estimates the same 1.5.
    for (
        const char *params :
        {"", R"(<integer name="shading_samples" value="3"/>)",
         R"(<integer name="emitter_samples" value="0"/><integer name="bsdf_samples" value="2"/>)",
         R"(<integer name="emitter_samples" value="3"/><integer name="bsdf_samples" value="0"/>)",
         R"(<integer name="emitter_samples" value="2"/><integer name="bsdf_samples" value="3"/>)"}) {
        double mean;
        double z = mean_z(
            render_estimate(fmt::format(R"(<integrator type="direct">{}</integrator>)", params),
                            Closed, 8, 64, Perspective),
            1.5, &mean);
        EXPECT_LT(std::abs(z), 4) << params << "\nmean " << mean;
    }
}

TEST(Direct, RejectsContradictorySampleCounts) {
    auto error = [](const std::string &params) {
        try {
            load_scene_string(test::scene_xml(
                "", 4, 1, "<integrator type=\"direct\">" + params + "</integrator>"));
        } catch (const Error &e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_NE(
        error(
            R"(<integer name="shading_samples" value="2"/><integer name="bsdf_samples" value="1"/>)")
            .find("not both"),
        std::string::npos);
    EXPECT_NE(
        error(
            R"(<integer name="emitter_samples" value="0"/><integer name="bsdf_samples" value="0"/>)")
            .find("at least one"),
        std::string::npos);
}

TEST(Direct, SkipsBsdfSamplesOnlyWhereNoRayFindsEmission) {
    // `direct` leaves its BSDF samples out where every emitter is a delta light: the scene
    // must tell those apart from emitters a ray can hit.
    const char *delta[] = {
        R"(<emitter type="point"/>)",
        R"(<emitter type="spot"/>)",
        R"(<emitter type="directional"><vector name="direction" value="0, -1, 0"/></emitter>)",
        R"(<shape type="rectangle"><emitter type="directionalarea"/></shape>)",
    };
    const char *hittable[] = {
        R"(<shape type="rectangle"><emitter type="area"/></shape>)",
        R"(<emitter type="constant"/>)",
    };
    for (const char *e : delta) {
        Scene scene(load_scene_string(test::scene_xml(e, 4, 1)));
        EXPECT_FALSE(scene.has_hittable_emitters()) << e;
        for (const char *h : hittable) {
            Scene both(load_scene_string(test::scene_xml(std::string(e) + h, 4, 1)));
            EXPECT_TRUE(both.has_hittable_emitters()) << e << h;
        }
    }
    EXPECT_FALSE(Scene(load_scene_string(test::scene_xml("", 4, 1))).has_hittable_emitters());
}

TEST(Direct, PassesTestPlugin) {
    test::PluginCheckOptions o;
    o.reference_spp = 0;
    // No reference scenes exist for direct light alone.
    test::expect_passes(test::check_plugin("direct", o), {"reference scenes"});
}

namespace {

// Camera at the origin looking down +Z at a sphere of radius 1.5 at distance 5.
const char *AovBody = R"(<shape type="sphere"><point name="center" value="0, 0, 5"/>
    <float name="radius" value="1.5"/><bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.4, 0.6"/></bsdf></shape>
    <emitter type="constant"/>)";
const char *AovSensor = R"(<sensor type="perspective"><float name="fov" value="60"/>)";

} // namespace

TEST(Aov, ChannelsAreNamedAsMitsubaNamesThem) {
    // Mitsuba 3.6.4 names these channels so (its film's bitmap for the same aovs string).
    auto objs = load_scene_string(scene(R"(<integrator type="aov">
        <string name="aovs" value="dd.y:depth, nn:sh_normal,pp:position,gn:geo_normal,uv:uv,al:albedo"/>
        </integrator>)",
                                        AovBody, 4, 1, AovSensor));
    auto &aov = dynamic_cast<SamplingIntegrator &>(*objs.integrator);
    EXPECT_EQ(aov.aov_names(), (std::vector<std::string>{"dd.y.T", "nn.X", "nn.Y", "nn.Z", "pp.X",
                                                         "pp.Y", "pp.Z", "gn.X", "gn.Y", "gn.Z",
                                                         "uv.U", "uv.V", "al.R", "al.G", "al.B"}));
    // With a nested integrator (id "foo") Mitsuba adds foo.R, foo.G, foo.B, foo.A first.
    objs = load_scene_string(scene(R"(<integrator type="aov">
        <string name="aovs" value="dd:depth"/><integrator type="path" id="foo"/></integrator>)",
                                   AovBody, 4, 1, AovSensor));
    EXPECT_EQ(dynamic_cast<SamplingIntegrator &>(*objs.integrator).aov_names(),
              (std::vector<std::string>{"foo.R", "foo.G", "foo.B", "foo.A", "dd.T"}));
}

TEST(Aov, ValuesOfAHitAndAMiss) {
    auto objs = load_scene_string(scene(R"(<integrator type="aov">
        <string name="aovs" value="d:depth,p:position,n:geo_normal,s:sh_normal,a:albedo,t:uv"/>
        <integrator type="path"/></integrator>)",
                                        AovBody, 4, 1, AovSensor));
    Scene sc(std::move(objs));
    auto &aov = dynamic_cast<SamplingIntegrator &>(sc.integrator());
    auto sampler = sc.sensor().sampler().clone();
    sampler->start(0, 0, 0);
    std::vector<float> v(aov.aov_names().size());
    // Straight at the sphere's centre: depth 3.5, the point (0, 0, 3.5), normal -Z.
    Color L = aov.sample(sc, *sampler, Ray({0, 0, 0}, {0, 0, 1}), v.data());
    // After the nested radiance (R, G, B): alpha, depth, position, geo and shading normals,
    // albedo.
    const float expected[] = {1, 3.5f, 0, 0, 3.5f, 0, 0, -1, 0, 0, -1, 0.2f, 0.4f, 0.6f};
    ASSERT_GE(v.size(), 3 + std::size(expected));
    for (size_t i = 0; i < std::size(expected); ++i)
        EXPECT_NEAR(v[3 + i], expected[i], 1e-4f) << aov.aov_names()[3 + i];
    // The nested radiance is the returned colour too (a white sky seen by a grey sphere).
    EXPECT_FLOAT_EQ(L.r, v[0]);
    // A miss: every AOV is 0, alpha too.
    aov.sample(sc, *sampler, Ray({0, 0, 0}, {0, 1, 0}), v.data());
    for (size_t i = 3; i < v.size(); ++i) EXPECT_EQ(v[i], 0.f) << aov.aov_names()[i];
}

TEST(Aov, DevelopsIntoOneMultichannelExr) {
    std::string xml =
        scene(R"(<integrator type="aov"><string name="aovs" value="dd:depth,nn:sh_normal"/>
        <integrator type="path"/></integrator>)",
              AovBody, 8, 4, AovSensor);
    Image img = test::render_string(xml, 2);
    EXPECT_EQ(img.channels,
              (std::vector<std::string>{"R", "G", "B", "_arg_0.R", "_arg_0.G", "_arg_0.B",
                                        "_arg_0.A", "dd.T", "nn.X", "nn.Y", "nn.Z"}));
    // The pixels next to the centre see the sphere at depths 3.5 - 3.75 (3.5 on the axis); a
    // corner sees the sky (depth 0).
    EXPECT_NEAR(img.pixel(4, 4)[7], 3.625f, 0.125f);
    EXPECT_EQ(img.pixel(0, 0)[7], 0.f);
    std::string file = test::write_temp("aov.exr", "");
    write_image(img, file);
    Image back = read_image(file);
    for (const char *c : {"dd.T", "nn.Z", "_arg_0.A", "R"})
        EXPECT_NE(std::find(back.channels.begin(), back.channels.end(), c), back.channels.end())
            << c;
    // Wrapped in moment, the AOVs come after the moments.
    Image m = test::render_string(scene(
        R"(<integrator type="moment"><integrator type="aov"><string name="aovs" value="dd:depth"/></integrator></integrator>)",
        AovBody, 8, 4, AovSensor));
    EXPECT_EQ(m.channels,
              (std::vector<std::string>{"R", "G", "B", "m2.R", "m2.G", "m2.B", "dd.T"}));
}

TEST(Aov, RejectsUnknownTypes) {
    EXPECT_THROW(load_scene_string(scene(
                     R"(<integrator type="aov"><string name="aovs" value="a:bogus"/></integrator>)",
                     AovBody, 4, 1, AovSensor)),
                 Error);
    EXPECT_THROW(load_scene_string(scene(
                     R"(<integrator type="aov"><string name="aovs" value="depth"/></integrator>)",
                     AovBody, 4, 1, AovSensor)),
                 Error);
}
