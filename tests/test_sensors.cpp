// Sensors: the rays of `orthographic` and `thinlens` as Mitsuba 3 makes them, their
// parameters and errors, and Sensor::sample_direction (light tracing) inverting sample_ray
// for every sensor. Their images are checked against Mitsuba in the reference scenes
// orthographic and thinlens, and their importance by the light-tracer furnace
// (tests/test_direct_ptracer_aov.cpp).
#include "common.h"
#include "radiant/compare.h"
#include "radiant/parser.h"
#include "radiant/sensor.h"

#include <gtest/gtest.h>

#include <random>

using namespace radiant;

namespace {

std::shared_ptr<Sensor> sensor(const std::string &xml, int w = 64, int h = 48) {
    std::string s = fmt::format(R"(<scene version="3.0.0">{}
        <film type="hdrfilm"><integer name="width" value="{}"/><integer name="height" value="{}"/></film>
        </sensor></scene>)",
                                xml, w, h);
    return load_scene_string(s).sensor;
}

std::string error(const std::string &xml) {
    try {
        sensor(xml);
    } catch (const Error &e) {
        return e.what();
    }
    return {};
}

void expect_near(Vector3f a, Vector3f b, float tol, const char *what) {
    EXPECT_NEAR(a.x, b.x, tol) << what;
    EXPECT_NEAR(a.y, b.y, tol) << what;
    EXPECT_NEAR(a.z, b.z, tol) << what;
}

const char *Look = R"(<lookat origin="1, 2, 3" target="0, 0.5, -1" up="0, 1, 0"/>)";

} // namespace

TEST(Orthographic, RaysAreParallelFromTheScaledNearPlane) {
    // Camera space: x in [-1, 1] (+X on the left), y in [-1/aspect, 1/aspect], from z = near.
    auto s = sensor(R"(<sensor type="orthographic"><float name="near_clip" value="0.5"/>
        <float name="far_clip" value="20"/>
        <transform name="to_world"><scale x="2" y="3"/><translate z="1"/></transform>)");
    auto [r00, w00] = s->sample_ray({0, 0}, {0.3f, 0.7f});
    auto [r11, w11] = s->sample_ray({1, 1}, {0.9f, 0.1f});
    auto [rc, wc] = s->sample_ray({0.5f, 0.5f}, {0.5f, 0.5f});
    expect_near(r00.o, {2, 3 * 48.f / 64.f, 1.5f}, 1e-5f, "top left");
    expect_near(r11.o, {-2, -3 * 48.f / 64.f, 1.5f}, 1e-5f, "bottom right");
    expect_near(rc.o, {0, 0, 1.5f}, 1e-6f, "centre");
    for (const Ray &r : {r00, r11, rc}) {
        expect_near(r.d, {0, 0, 1}, 1e-6f, "direction");
        EXPECT_FLOAT_EQ(r.tmax, 19.5f);
    }
    EXPECT_EQ(w00, Color(1.f));
}

TEST(ThinLens, RaysOfOnePixelMeetOnTheFocalPlane) {
    auto s = sensor(fmt::format(R"(<sensor type="thinlens"><float name="fov" value="40"/>
        <float name="aperture_radius" value="0.3"/><float name="focus_distance" value="5"/>
        <transform name="to_world">{}</transform>)",
                                Look));
    auto pinhole = sensor(fmt::format(R"(<sensor type="perspective"><float name="fov" value="40"/>
        <transform name="to_world">{}</transform>)",
                                      Look));
    Point2f pos(0.3f, 0.8f);
    auto [pr, pw] = pinhole->sample_ray(pos, {0.5f, 0.5f});
    // The pinhole ray's point at depth 5 (the focal plane, perpendicular to the view axis).
    Vector3f axis = normalize(Vector3f(0, 0.5f, -1) - Vector3f(1, 2, 3));
    Point3f focus = pr.o + pr.d * (5 / dot(pr.d, axis));
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> U(0, 1);
    float spread = 0;
    for (int i = 0; i < 50; ++i) {
        auto [r, w] = s->sample_ray(pos, {U(rng), U(rng)});
        EXPECT_EQ(w, Color(1.f));
        // The ray starts on the aperture disk (radius 0.3 around the camera origin, across
        // the view axis) and passes through the focus point.
        Vector3f off = r.o - Point3f(1, 2, 3);
        EXPECT_LE(norm(off), 0.3f + 1e-5f);
        EXPECT_NEAR(dot(off, axis), 0, 1e-5f);
        spread = std::max(spread, norm(off));
        Point3f at = r.o + r.d * (dot(focus - r.o, axis) / dot(r.d, axis));
        expect_near(at, focus, 1e-4f, "focus point");
        // Clipped at the near plane as Mitsuba does: tmin = near / cos.
        EXPECT_NEAR(r.tmin * dot(r.d, axis), 1e-2f, 1e-6f);
    }
    EXPECT_GT(spread, 0.2f);
}

TEST(ThinLens, ParametersAsMitsuba) {
    EXPECT_NE(error(R"(<sensor type="thinlens">)").find("aperture_radius"), std::string::npos);
    EXPECT_NE(error(R"(<sensor type="thinlens"><float name="aperture_radius" value="0.1"/>
        <transform name="to_world"><scale value="2"/></transform>)")
                  .find("must not scale"),
              std::string::npos);
    EXPECT_NE(error(R"(<sensor type="thinlens"><float name="aperture_radius" value="0.1"/>
        <float name="focus_distance" value="-1"/>)")
                  .find("positive"),
              std::string::npos);
    // focus_distance defaults to far_clip: rays of one pixel meet there.
    auto s = sensor(R"(<sensor type="thinlens"><float name="aperture_radius" value="0.5"/>
        <float name="far_clip" value="100"/>)");
    auto [a, wa] = s->sample_ray({0.2f, 0.6f}, {0.1f, 0.2f});
    auto [b, wb] = s->sample_ray({0.2f, 0.6f}, {0.8f, 0.9f});
    expect_near(a.o + a.d * (100 / a.d.z), b.o + b.d * (100 / b.d.z), 1e-3f, "far focus");
}

TEST(Sensors, SampleDirectionInvertsSampleRay) {
    // For points in view, the connection's film position and sensor point give back a camera
    // ray through the point; points behind the camera or outside the view get weight 0.
    const std::string sensors[] = {
        fmt::format(R"(<sensor type="perspective"><float name="fov" value="50"/>
            <transform name="to_world">{}</transform>)",
                    Look),
        fmt::format(R"(<sensor type="thinlens"><float name="fov" value="50"/>
            <float name="aperture_radius" value="0.4"/><float name="focus_distance" value="3"/>
            <transform name="to_world">{}</transform>)",
                    Look),
        fmt::format(R"(<sensor type="orthographic">
            <transform name="to_world"><scale x="2" y="2"/>{}</transform>)",
                    Look)};
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> U(0, 1);
    for (const std::string &xml : sensors) {
        auto s = sensor(xml);
        int seen = 0;
        for (int i = 0; i < 200; ++i) {
            // A camera ray's point, then the connection back from it.
            Point2f pos(U(rng), U(rng)), lens(U(rng), U(rng));
            auto [ray, w] = s->sample_ray(pos, lens);
            SurfaceInteraction ref;
            ref.p = ray(ray.tmin + 0.5f + 6 * U(rng));
            auto [ds, importance] = s->sample_direction(ref, lens);
            ASSERT_FALSE(importance.is_black()) << xml;
            ++seen;
            EXPECT_NEAR(ds.film_pos.x, pos.x, 1e-4f) << xml;
            EXPECT_NEAR(ds.film_pos.y, pos.y, 1e-4f) << xml;
            expect_near(ds.p, ray.o, 2e-4f, "sensor point");
            expect_near(ref.p + ds.d * ds.dist, ds.p, 2e-4f, "direction and distance");
            EXPECT_GT(importance.r, 0);
        }
        EXPECT_EQ(seen, 200);
        // Behind the camera: nothing.
        auto [ray, w] = s->sample_ray({0.5f, 0.5f}, {0.5f, 0.5f});
        SurfaceInteraction behind;
        behind.p = ray.o - ray.d * 2;
        EXPECT_TRUE(s->sample_direction(behind, {0.5f, 0.5f}).weight.is_black()) << xml;
    }
}

TEST(RadianceMeter, OneRayFromOriginAlongDirectionAsMitsuba) {
    // Mitsuba 3.9.1: origin (1, 2, 3), direction (0, 0, -2) gives the ray o = (1, 2, 2.99991),
    // d = (0, 0, -1) for any film position, and the same from a look-at to_world.
    const char *film = R"(<film type="hdrfilm"><integer name="width" value="1"/>
        <integer name="height" value="1"/></film>)";
    auto a =
        load_scene_string(test::in_scene(fmt::format(
                              R"(<sensor type="radiancemeter"><point name="origin" value="1, 2, 3"/>
        <vector name="direction" value="0, 0, -2"/>{}</sensor>)",
                              film)))
            .sensor;
    auto b = load_scene_string(test::in_scene(fmt::format(R"(<sensor type="radiancemeter">
        <transform name="to_world"><lookat origin="1, 2, 3" target="1, 2, 0" up="0, 1, 0"/></transform>
        {}</sensor>)",
                                                          film)))
                 .sensor;
    for (auto *s : {a.get(), b.get()})
        for (Point2f pos : {Point2f(0.3f, 0.7f), Point2f(0.9f, 0.1f)}) {
            auto [ray, w] = s->sample_ray(pos, {0.5f, 0.5f});
            expect_near(ray.o, {1, 2, 3}, 1e-4f, "origin");
            expect_near(ray.d, {0, 0, -1}, 1e-6f, "direction");
            EXPECT_EQ(w, Color(1.f));
        }
}

TEST(RadianceMeter, ParametersAreCheckedAsMitsubaDoes) {
    auto err = [](const std::string &xml) {
        try {
            load_scene_string(test::in_scene(xml));
        } catch (const Error &e) {
            return std::string(e.what());
        }
        return std::string();
    };
    const char *film = R"(<film type="hdrfilm"><integer name="width" value="1"/>
        <integer name="height" value="1"/></film>)";
    EXPECT_NE(err(R"(<sensor type="radiancemeter"/>)").find("the film must be 1x1"),
              std::string::npos);
    EXPECT_NE(
        err(fmt::format(
                R"(<sensor type="radiancemeter"><point name="origin" value="0, 0, 0"/>{}</sensor>)",
                film))
            .find("give both origin and direction"),
        std::string::npos);
    EXPECT_NE(err(fmt::format(R"(<sensor type="radiancemeter"><point name="origin" value="0, 0, 0"/>
        <vector name="direction" value="0, 0, 1"/><transform name="to_world"/>{}</sensor>)",
                              film))
                  .find("not both"),
              std::string::npos);
    EXPECT_NE(
        err(fmt::format(R"(<sensor type="radiancemeter"><float name="fov" value="30"/>{}</sensor>)",
                        film))
            .find("unknown parameter 'fov'"),
        std::string::npos);
}

TEST(RadianceMeter, ReferenceSceneRejectsAMeterTwoDegreesOff) {
    // The reference scene `radiancemeter` passes test_reference; its direction turned by 2
    // degrees (a meter that misreads it) looks at another point of the sphere and must fail.
    CompareResult r = test::compare_with_reference(
        "radiancemeter", {}, R"(<vector name="direction" value="-0.3, -0.7, -4"/>)",
        R"(<vector name="direction" value="-0.44, -0.7, -4"/>)");
    EXPECT_FALSE(r.passed()) << r.summary();
}

namespace {

/// The 1x1 render of `body` (a scene's contents) by `path` at `spp`: the mean of the red
/// channel and four standard errors of it (from `moment`'s second moment).
struct Reading {
    double mean, tolerance;
};
Reading meter_value(const std::string &body, int spp) {
    Scene scene(load_scene_string(test::in_scene(
        R"(<integrator type="moment"><integrator type="path"/></integrator>)" + body)));
    scene.sensor().sampler().set_sample_count(uint32_t(spp));
    RenderOptions ro;
    scene.integrator().preprocess(scene, ro);
    scene.integrator().render(scene, ro);
    Image img = scene.sensor().film().develop();
    double mean = img.data[0], var = std::max(double(img.data[3]) - mean * mean, 0.0);
    return {mean, 4 * std::sqrt(var / spp) + 1e-5 * mean};
}

const char *Film1x1 = R"(<film type="hdrfilm"><integer name="width" value="1"/>
    <integer name="height" value="1"/><rfilter type="box"/></film>)";

} // namespace

TEST(Sensors, ASceneWithSeveralSensorsRendersTheOneAskedFor) {
    // As Mitsuba's -s: sensors numbered from 0 in file order, those nested in shapes included.
    std::string xml = test::in_scene(fmt::format(
        R"(<sensor type="perspective"><film type="hdrfilm"><integer name="width" value="8"/>
        <integer name="height" value="4"/></film></sensor>
        <shape type="rectangle"><sensor type="irradiancemeter">{}</sensor></shape>
        <sensor type="orthographic"><film type="hdrfilm"><integer name="width" value="6"/>
        <integer name="height" value="4"/></film></sensor>)",
        Film1x1));
    for (auto [index, width, type] :
         {std::tuple{0, 8, "perspective"}, std::tuple{1, 1, "irradiancemeter"},
          std::tuple{2, 6, "orthographic"}}) {
        ParserOptions opts;
        opts.sensor = index;
        SceneObjects objs = load_scene_string(xml, opts);
        EXPECT_EQ(objs.sensors.size(), 3u);
        EXPECT_EQ(objs.sensor->plugin_name(), type);
        EXPECT_EQ(objs.sensor->film().width(), width);
    }
    ParserOptions opts;
    opts.sensor = 3;
    try {
        load_scene_string(xml, opts);
        ADD_FAILURE() << "sensor 3 of 3 was accepted";
    } catch (const Error &e) {
        EXPECT_NE(std::string(e.what()).find("the scene has 3"), std::string::npos) << e.what();
    }
}

TEST(IrradianceMeter, MeasuresPiTimesTheRadianceOfAUniformSky) {
    // Irradiance under a sky of radiance 0.5 is pi 0.5 at every point facing it, and every
    // sample of the meter is exactly that (a meter without its weight pi would read 0.5).
    Reading e = meter_value(
        fmt::format(R"(<emitter type="constant"><rgb name="radiance" value="0.5"/></emitter>
        <shape type="disk"><sensor type="irradiancemeter">{}</sensor></shape>)",
                    Film1x1),
        64);
    EXPECT_NEAR(e.mean, Pi * 0.5, 1e-5);
    // A black wall (200 x 200) in the plane x = 1, at the disk's edge, hides the directions
    // with x > 0 from every point of the disk: half the cosine-weighted sky. Each sample reads
    // 0 or pi.
    // A meter that drew its directions uniformly over the hemisphere would still read half,
    // which is why the open sky above is the check of the cosine weighting.
    Reading half = meter_value(
        fmt::format(R"(<emitter type="constant"><rgb name="radiance" value="0.5"/></emitter>
        <shape type="rectangle"><transform name="to_world"><scale value="100"/>
            <rotate y="1" angle="90"/><translate x="1.0001"/></transform><bsdf type="diffuse"><rgb name="reflectance" value="0"/></bsdf></shape>
        <shape type="disk"><sensor type="irradiancemeter">{}</sensor></shape>)",
                    Film1x1),
        4096);
    EXPECT_NEAR(half.mean, 0.5 * e.mean, half.tolerance);
    EXPECT_LT(half.tolerance, 0.1 * half.mean) << "too few samples to tell";
    try {
        meter_value(fmt::format(R"(<sensor type="irradiancemeter">{}</sensor>)", Film1x1), 1);
        ADD_FAILURE() << "a meter outside a shape was accepted";
    } catch (const Error &err) {
        EXPECT_NE(std::string(err.what()).find("must be nested in a <shape>"), std::string::npos);
    }
}

TEST(Distant, RadianceLeavingATargetAlongADirection) {
    // A 2x2 diffuse square (reflectance 0.5) under a sky of radiance 1 sends 0.5 everywhere.
    // Aimed at a point or at the square itself (a nested target shape), every sample reads
    // 0.5; without a target the rays cover the cross section of the scene's bounding sphere
    // (radius sqrt 2), of which the square covers 4 / (2 pi): 0.5 there, the sky's 1 elsewhere.
    const std::string scene = R"(<emitter type="constant"/>
        <shape type="rectangle"><bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf></shape>)";
    auto distant = [&](const std::string &params, double expected) {
        Reading r = meter_value(scene + fmt::format(R"(<sensor type="distant">
            <vector name="direction" value="0, 0, -1"/>{}{}</sensor>)",
                                                    params, Film1x1),
                                16384);
        EXPECT_NEAR(r.mean, expected, r.tolerance) << params;
        EXPECT_LT(r.tolerance, 0.02 * expected) << "too few samples to tell";
    };
    distant(R"(<point name="target" value="0.3, -0.2, 0"/>)", 0.5);
    distant(R"(<shape type="rectangle" name="target"/>)", 0.5);
    const double share = 4 / (2 * Pi);
    distant("", 0.5 * share + (1 - share));
    EXPECT_NE(error(R"(<sensor type="distant">)").find("the film must be 1x1"), std::string::npos);
}

namespace {

/// Mean and standard error of the red channel over columns [x0, x1) of a moment render at
/// 256 spp.
std::pair<double, double> half_mean(const Image &img, int x0, int x1) {
    double sum = 0, var = 0;
    int n = 0;
    const double spp = 256;
    for (int y = 0; y < img.height; ++y)
        for (int x = x0; x < x1; ++x, ++n) {
            const float *p = img.pixel(x, y);
            sum += p[0];
            var += std::max(double(p[3]) - double(p[0]) * p[0], 0.0) / spp;
        }
    return {sum / n, std::sqrt(var) / n};
}

std::string batch_scene(const std::string &integrator, int width) {
    return test::in_scene(fmt::format(
        R"(<integrator type="moment"><integrator type="{}"/></integrator>
        <emitter type="point"><point name="position" value="0, 3, 3"/><rgb name="intensity" value="20"/></emitter>
        <shape type="sphere"><bsdf type="diffuse"/></shape>
        <shape type="rectangle"><transform name="to_world"><scale value="4"/><rotate x="1" angle="-90"/>
            <translate y="-1"/></transform><bsdf type="diffuse"/></shape>
        <sensor type="batch">
            <sensor type="perspective"><float name="fov" value="50"/><transform name="to_world">
                <lookat origin="0, 1, 5" target="0, 0, 0" up="0, 1, 0"/></transform></sensor>
            <sensor type="perspective"><float name="fov" value="50"/><transform name="to_world">
                <lookat origin="4, 1, 3" target="0, 0, 0" up="0, 1, 0"/></transform></sensor>
            <film type="hdrfilm"><integer name="width" value="{}"/><integer name="height" value="12"/>
                <rfilter type="box"/></film>
            <sampler type="independent"><integer name="sample_count" value="256"/></sampler>
        </sensor>)",
        integrator, width));
}

Image render_xml(const std::string &xml) {
    Scene scene(load_scene_string(xml));
    RenderOptions ro;
    scene.integrator().preprocess(scene, ro);
    scene.integrator().render(scene, ro);
    return scene.sensor().film().develop();
}

} // namespace

TEST(Batch, SensorsSideBySideAsEachAloneAndForTheLightTracer) {
    // The batch's left slice is its first sensor alone at 12x12, bit for bit (the same pixels,
    // samples and rays); the right slice is the second sensor's image (other pixel indices, so
    // other random numbers: equal within noise). The light tracer, which reaches the slices
    // through sample_direction, renders the same two images.
    std::string xml = batch_scene("path", 24);
    Image batch = render_xml(xml);
    const std::string second =
        R"(<sensor type="perspective"><float name="fov" value="50"/><transform name="to_world">
                <lookat origin="4, 1, 3" target="0, 0, 0" up="0, 1, 0"/></transform></sensor>)";
    std::string alone_xml = batch_scene("path", 12);
    // The first sensor alone: the batch with only it and a 12-pixel film.
    alone_xml.replace(alone_xml.find(second), second.size(), "");
    Image first_alone = render_xml(alone_xml);
    bool same = true;
    for (int y = 0; y < 12; ++y)
        for (int x = 0; x < 12; ++x)
            for (int k = 0; k < 3; ++k) same &= batch.pixel(x, y)[k] == first_alone.pixel(x, y)[k];
    EXPECT_TRUE(same) << "the left slice differs from the first sensor alone";
    Image traced = render_xml(batch_scene("ptracer", 24));
    for (auto [x0, x1] : {std::pair{0, 12}, std::pair{12, 24}}) {
        auto [a, sa] = half_mean(batch, x0, x1);
        auto [b, sb] = half_mean(traced, x0, x1);
        EXPECT_NEAR(a, b, 4 * std::hypot(sa, sb)) << "slice from " << x0;
        EXPECT_GT(a, 0.01) << "slice from " << x0 << " must be lit";
    }
    // The two slices see different things.
    EXPECT_GT(std::abs(half_mean(batch, 0, 12).first - half_mean(batch, 12, 24).first),
              4 * std::hypot(half_mean(batch, 0, 12).second, half_mean(batch, 12, 24).second));
    try {
        render_xml(batch_scene("path", 25));
        ADD_FAILURE() << "a film 25 wide was accepted for two sensors";
    } catch (const Error &e) {
        EXPECT_NE(std::string(e.what()).find("must be a multiple"), std::string::npos);
    }
}
