// Rendering: determinism across thread counts, and degenerate input that must neither crash
// nor produce NaN.
#include "common.h"
#include "radiant/integrator.h"
#include "radiant/mesh.h"
#include "radiant/scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

using namespace radiant;

namespace {

const char *Box = R"(
<bsdf type="diffuse" id="grey"><rgb name="reflectance" value="0.6, 0.5, 0.4"/></bsdf>
<shape type="rectangle"><transform name="to_world"><scale value="3"/><translate z="-1"/></transform><ref id="grey"/></shape>
<shape type="sphere"><point name="center" value="0.3, 0, 0"/><float name="radius" value="0.6"/><ref id="grey"/></shape>
<shape type="rectangle">
    <transform name="to_world"><rotate x="1" angle="90"/><scale value="0.5"/><translate y="1.5" z="0.5"/></transform>
    <emitter type="area"><rgb name="radiance" value="8"/></emitter>
</shape>
<emitter type="point"><point name="position" value="-1, 1, 2"/><rgb name="intensity" value="2"/></emitter>
)";

bool all_finite(const Image &img) {
    for (float v : img.data)
        if (!std::isfinite(v)) return false;
    return true;
}

} // namespace

TEST(Render, BitIdenticalAcrossThreadCountsWithGaussianFilter) {
    // 96x96 pixels are nine 32x32 tiles; the gaussian filter makes tiles overlap.
    std::string xml = test::scene_xml(Box, 96, 4);
    size_t pos = xml.find("<rfilter type=\"box\"/>");
    xml.replace(pos, 21, "<rfilter type=\"gaussian\"/>");
    Image one = test::render_string(xml, 1), two = test::render_string(xml, 2);
    ASSERT_EQ(one.data.size(), two.data.size());
    EXPECT_EQ(0, std::memcmp(one.data.data(), two.data.data(), one.data.size() * sizeof(float)));
    double sum = 0;
    for (float v : one.data) sum += v;
    EXPECT_GT(sum, 0);
    ParserOptions other_seed;
    other_seed.seed = 7;
    Image three = test::render_string(xml, 2, other_seed);
    EXPECT_NE(0, std::memcmp(one.data.data(), three.data.data(), one.data.size() * sizeof(float)));
}

TEST(Render, EmptySceneIsBlack) {
    Image img = test::render_string(test::scene_xml(""));
    for (float v : img.data) EXPECT_EQ(v, 0.f);
}

TEST(Render, DegenerateTrianglesAreDroppedNotRendered) {
    // Face 2 repeats a vertex and face 3 is a sliver of zero area; only face 1 survives. (A
    // NaN vertex refuses the mesh: tests/bad/cases.txt.)
    std::string obj = test::write_temp("degenerate.obj", R"(v -1 -1 0
v 1 -1 0
v 1 1 0
v 2 2 0
v 3 3 0
f 1 2 3
f 1 1 2
f 3 4 5
)");
    auto objs =
        load_scene_string(test::scene_xml(R"(<shape type="obj"><string name="filename" value=")" +
                                          obj + R"("/><emitter type="area"/></shape>)"));
    const Mesh *mesh = objs.shapes.at(0)->as_mesh();
    ASSERT_TRUE(mesh);
    EXPECT_EQ(mesh->triangle_count(), 1u);
    EXPECT_NEAR(mesh->surface_area(), 2.f, 1e-5);
    Scene scene(std::move(objs));
    RenderOptions ro;
    scene.integrator().render(scene, ro);
    Image img = scene.sensor().film().develop();
    EXPECT_TRUE(all_finite(img));
}

TEST(Render, ZeroAreaLightIsAnError) {
    std::string obj = test::write_temp("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
    std::string xml = test::scene_xml(R"(<shape type="obj"><string name="filename" value=")" + obj +
                                      R"("/><emitter type="area"/></shape>)");
    try {
        Scene scene(load_scene_string(xml, {}, "zero.xml"));
        FAIL() << "expected an error";
    } catch (const Error &e) {
        EXPECT_NE(std::string(e.what()).find("zero surface area"), std::string::npos) << e.what();
    }
}

TEST(Render, GrazingAndTinyScenesStayFinite) {
    std::string xml = test::scene_xml(R"(
<shape type="rectangle"><transform name="to_world"><rotate y="1" angle="89.99"/></transform></shape>
<shape type="sphere"><float name="radius" value="1e-6"/><emitter type="area"/></shape>
<emitter type="constant"/>)",
                                      16, 4);
    EXPECT_TRUE(all_finite(test::render_string(xml)));
}

// Every integrator weighs by this one power heuristic; where both densities are infinite the
// weight is undefined and, as Mitsuba 3's non-finite weights, zero.
TEST(Render, PowerHeuristicLimits) {
    EXPECT_FLOAT_EQ(mis_power_heuristic(1, 1), 0.5f);
    EXPECT_FLOAT_EQ(mis_power_heuristic(3e30f, 4e30f), 9.f / 25.f);
    EXPECT_EQ(mis_power_heuristic(0, 1), 0.f);
    EXPECT_EQ(mis_power_heuristic(Inf, 1), 1.f);
    EXPECT_EQ(mis_power_heuristic(1, Inf), 0.f);
    EXPECT_EQ(mis_power_heuristic(Inf, Inf), 0.f);
}

namespace {

/// An integrator's `Li` without its camera packets: the render loop traces one camera ray at a
/// time through it.
class OneRayAtATime final : public SamplingIntegrator {
public:
    explicit OneRayAtATime(const SamplingIntegrator &inner) : m_inner(inner) {}
    Color Li(const Scene &scene, Sampler &sampler, const Ray &ray) const override {
        return m_inner.Li(scene, sampler, ray);
    }

private:
    const SamplingIntegrator &m_inner;
};

} // namespace

TEST(Render, CameraPacketsMatchOneRayAtATime) {
    // Meshes, spheres (Embree user geometry, called with packets), an instance and an emitter
    // that hide_emitters lets camera rays through; 13 spp in doubling passes (1, 2, 4, 6) gives
    // packets of 1 to 6 rays, 40x40 pixels a partial tile. `direct` also traces its lanes'
    // shadow rays and BSDF samples as packets (`Li_hit_packet`).
    const std::string body = std::string(Box) + R"(
<shape type="shapegroup" id="g">
    <shape type="sphere"><float name="radius" value="0.25"/><ref id="grey"/></shape>
    <shape type="cube"><transform name="to_world"><scale value="0.2"/><translate x="0.5"/></transform><ref id="grey"/></shape>
</shape>
<shape type="instance"><ref id="g"/><transform name="to_world"><rotate z="1" angle="30"/><translate x="-0.8" y="0.6" z="0.4"/></transform></shape>
)";
    const char *integrators[] = {
        R"(<integrator type="path"><integer name="max_depth" value="4"/></integrator>)",
        R"(<integrator type="path"><boolean name="hide_emitters" value="true"/></integrator>)",
        R"(<integrator type="direct"><boolean name="hide_emitters" value="true"/></integrator>)",
        R"(<integrator type="direct"><integer name="emitter_samples" value="2"/><integer name="bsdf_samples" value="2"/></integrator>)",
        R"(<integrator type="depth"/>)"};
    for (const char *integrator : integrators) {
        SCOPED_TRACE(integrator);
        const std::string xml = test::scene_xml(body, 40, 13, integrator);
        Scene scene(load_scene_string(xml));
        auto &inner = dynamic_cast<SamplingIntegrator &>(scene.integrator());
        ASSERT_TRUE(inner.camera_ray_visibility().has_value());
        RenderOptions ro;
        ro.threads = 2;
        OneRayAtATime(inner).render(scene, ro);
        Image scalar = scene.sensor().film().develop();
        for (int threads : {1, 2}) {
            ro.threads = threads;
            inner.render(scene, ro);
            Image packets = scene.sensor().film().develop();
            ASSERT_EQ(packets.data.size(), scalar.data.size());
            EXPECT_EQ(0, std::memcmp(packets.data.data(), scalar.data.data(),
                                     scalar.data.size() * sizeof(float)))
                << threads << " threads";
        }
        double sum = 0;
        for (float v : scalar.data) sum += v;
        EXPECT_GT(sum, 0);
    }
}
