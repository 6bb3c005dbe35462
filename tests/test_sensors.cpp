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
