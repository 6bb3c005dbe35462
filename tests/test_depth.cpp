// The `depth` integrator: distances from where the sensor starts its rays (the near clipping
// plane), as Mitsuba 3.9.1 measures them, and 0 for rays that escape. Its image is checked
// against Mitsuba in the reference scene `depth`, which must reject a depth measured from the
// camera's origin.
#include "common.h"
#include "radiant/compare.h"

#include <gtest/gtest.h>

using namespace radiant;

namespace {

/// A wall (z = 0, 20 wide) seen from (0, 0, 2) by `sensor` with near_clip 0.5, 3x3 pixels,
/// rendered by `integrator`.
Image wall(const std::string &sensor, const std::string &extra = {},
           const std::string &integrator = R"(<integrator type="depth"/>)") {
    return test::render_string(fmt::format(R"(<scene version="3.0.0">
        {}
        <sensor type="{}"><float name="near_clip" value="0.5"/>{}
            <transform name="to_world"><lookat origin="0, 0, 2" target="0, 0, 0" up="0, 1, 0"/></transform>
            <film type="hdrfilm"><integer name="width" value="3"/><integer name="height" value="3"/>
                <rfilter type="box"/></film>
            <sampler type="independent"><integer name="sample_count" value="16"/></sampler>
        </sensor>
        <shape type="rectangle"><transform name="to_world"><scale value="10"/></transform></shape>
        </scene>)",
                                           integrator, sensor, extra));
}

} // namespace

TEST(Depth, MeasuresFromTheNearPlane) {
    // Mitsuba 3.9.1 gives 1.5 in every pixel of the orthographic view (the near plane is 1.5
    // from the wall), and about 1.505 in the centre pixel of the perspective one.
    Image ortho = wall("orthographic");
    for (float v : ortho.data) EXPECT_NEAR(v, 1.5f, 1e-5f);
    // Perspective: the distance from the near point to the wall is (2 - 0.5) / cos(theta);
    // the centre pixel's rays lie within fov/6 of the axis (45 degrees wide by default).
    Image persp = wall("perspective", R"(<float name="fov" value="45"/>)");
    const float *c = persp.pixel(1, 1);
    float max_cos = 1,
          min_cos = std::cos(std::atan(std::tan(22.5f * Pi / 180) / 3 * std::sqrt(2.f)));
    EXPECT_GE(c[0], 1.5f / max_cos - 1e-5f);
    EXPECT_LE(c[0], 1.5f / min_cos);
    EXPECT_EQ(c[0], c[1]);
    EXPECT_EQ(c[0], c[2]);
}

TEST(Depth, AovDepthIsTheSame) {
    // The aov integrator's depth channel measures as depth does (Mitsuba 3.9.1: 1.5048 in the
    // centre pixel of this perspective view at near_clip 0.5; radiant's aov gave 2.0068, the
    // distance from the camera's origin, before).
    Image depth = wall("perspective"),
          aov =
              wall("perspective", {},
                   R"(<integrator type="aov"><string name="aovs" value="dd:depth"/></integrator>)");
    ASSERT_EQ(aov.channels.back(), "dd.T");
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 3; ++x) EXPECT_FLOAT_EQ(aov.pixel(x, y)[3], depth.pixel(x, y)[0]);
    EXPECT_NEAR(aov.pixel(1, 1)[3], 1.5048f, 2e-3f);
}

TEST(Depth, EscapingRaysGiveZero) {
    Image img = test::render_string(test::scene_xml("", 4, 4, R"(<integrator type="depth"/>)"));
    for (float v : img.data) EXPECT_EQ(v, 0.f);
}

TEST(Depth, RejectsDepthFromTheCameraOrigin) {
    // The reference scene's near plane is 0.5 away; measured from near_clip 0.01 instead (as
    // from the camera's origin, to within 0.01) every hit is about 0.5 deeper.
    CompareResult r = test::compare_with_reference("depth", {{"near", "0.01"}});
    EXPECT_FALSE(r.passed()) << r.summary();
}

TEST(Depth, TakesNoParameters) {
    try {
        load_scene_string(test::scene_xml(
            "", 4, 4,
            R"(<integrator type="depth"><integer name="max_depth" value="2"/></integrator>)"));
        ADD_FAILURE() << "max_depth accepted";
    } catch (const Error &e) {
        EXPECT_NE(std::string(e.what()).find("max_depth"), std::string::npos) << e.what();
    }
}
