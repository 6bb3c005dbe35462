// Mitsuba-compatibility emitters: `projector`, `spot` with a `texture`, and `area` with a
// textured radiance. Surface emitters go through the chi-square harness of plugin_checks;
// delta emitters are checked against closed forms, against Mitsuba's uv conventions, and for
// agreement between their two estimators: the irradiance that sample_direction gives on a
// plane must equal the flux density that sample_ray deposits there.
#include "common.h"
#include "radiant/image_io.h"
#include "radiant/scene.h"
#include "stat/plugin_checks.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

using namespace radiant;

namespace {

struct Loaded {
    std::unique_ptr<Scene> scene;
    const Emitter *emitter = nullptr;
};

Loaded load(const std::string &body) {
    Loaded l;
    l.scene = std::make_unique<Scene>(load_scene_string(test::scene_xml(body)));
    l.emitter = l.scene->emitters().at(0).get();
    return l;
}

SurfaceInteraction at(Point3f p) {
    SurfaceInteraction ref;
    ref.p = p;
    return ref;
}

/// A 4x2 linear EXR: texel (x, y) is (x + 1, y + 1, 10 x + y + 1) / 10, so every texel differs
/// and its position can be read back from the colour.
std::string write_texels() {
    Image img;
    img.width = 4, img.height = 2;
    img.channels = {"R", "G", "B"};
    img.data.resize(4 * 2 * 3);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 4; ++x) {
            float *p = img.pixel(x, y);
            p[0] = (x + 1) / 10.f, p[1] = (y + 1) / 10.f, p[2] = (10 * x + y + 1) / 10.f;
        }
    std::filesystem::path file =
        std::filesystem::path(test::write_temp("tex/placeholder", "")).parent_path() / "texels.exr";
    write_image(img, file);
    return file.string();
}

/// The colour of texel (x, y) of write_texels.
Color texel(int x, int y) {
    return {(x + 1) / 10.f, (y + 1) / 10.f, (10 * x + y + 1) / 10.f};
}

std::string nearest_bitmap(const std::string &name, const std::string &file) {
    return fmt::format(R"(<texture type="bitmap" name="{}"><string name="filename" value="{}"/>
        <string name="filter_type" value="nearest"/></texture>)",
                       name, file);
}

void expect_color(Color a, Color b, float tol, const std::string &what) {
    EXPECT_NEAR(a.r, b.r, tol * std::max(1.f, std::abs(b.r))) << what;
    EXPECT_NEAR(a.g, b.g, tol * std::max(1.f, std::abs(b.g))) << what;
    EXPECT_NEAR(a.b, b.b, tol * std::max(1.f, std::abs(b.b))) << what;
}

/// Light tracing against next-event estimation on the plane z = `depth` of the emitter's own
/// frame (the emitter sits at the origin and shines along +Z, to_world = identity here): the
/// flux sample_ray deposits per bin over the bin's area must match the irradiance
/// sample_direction gives, averaged over the bin. Returns the worst deviation in standard
/// errors, after allowing `rel` relative discretization error.
double light_tracing_matches_nee(const Emitter &e, float half_width, float half_height,
                                 float depth) {
    constexpr int Bins = 8, Rays = 400000, Sub = 6;
    std::vector<double> sum(Bins * Bins), sum2(Bins * Bins);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> U(0, 1);
    const double bin_area = (2.0 * half_width / Bins) * (2.0 * half_height / Bins);
    for (int i = 0; i < Rays; ++i) {
        auto [ray, w] = e.sample_ray({U(rng), U(rng)}, {U(rng), U(rng)});
        if (!(ray.d.z > 0)) continue;
        float t = (depth - ray.o.z) / ray.d.z;
        float x = ray.o.x + t * ray.d.x, y = ray.o.y + t * ray.d.y;
        int bx = int(std::floor((x + half_width) / (2 * half_width) * Bins));
        int by = int(std::floor((y + half_height) / (2 * half_height) * Bins));
        if (bx < 0 || by < 0 || bx >= Bins || by >= Bins) continue;
        double v = w.g / bin_area;
        sum[by * Bins + bx] += v, sum2[by * Bins + bx] += v * v;
    }
    double worst = 0;
    for (int by = 0; by < Bins; ++by)
        for (int bx = 0; bx < Bins; ++bx) {
            double nee = 0;
            for (int j = 0; j < Sub; ++j)
                for (int i = 0; i < Sub; ++i) {
                    float x = -half_width + 2 * half_width * (bx + (i + 0.5f) / Sub) / Bins;
                    float y = -half_height + 2 * half_height * (by + (j + 0.5f) / Sub) / Bins;
                    SurfaceInteraction ref = at({x, y, depth});
                    auto [ds, w] = e.sample_direction(ref, {0.5f, 0.5f});
                    // Irradiance on the plane (normal -Z): the incident weight times cos.
                    nee += w.g * std::abs(ds.d.z) / (Sub * Sub);
                }
            double mean = sum[by * Bins + bx] / Rays;
            double var = sum2[by * Bins + bx] / Rays - mean * mean;
            double se = std::sqrt(std::max(var, 0.0) / Rays) + 1e-12;
            // Nearest-texel textures jump inside a bin: the sub-grid resolves them to ~3%.
            double dev = std::max(0.0, std::abs(mean - nee) - 0.03 * nee) / se;
            worst = std::max(worst, dev);
        }
    return worst;
}

} // namespace

TEST(TexturedArea, PassesTheEmitterChecksOnASphere) {
    // The harness puts the light on a sphere and checks chi-square of the sampled directions
    // and that every sample's weight equals the radiance (here the texture at the sample's
    // uv) over its density.
    std::string file = write_texels();
    test::PluginCheckOptions o;
    o.params = fmt::format(R"(<texture type="bitmap" name="radiance"><string name="filename"
        value="{}"/></texture>)",
                           file);
    std::vector<test::CheckResult> results = test::check_plugin("area", o);
    for (const test::CheckResult &r : results)
        std::printf("  %-45s %-5s %s\n", r.name.c_str(), r.status.c_str(), r.value.c_str());
    test::expect_passes(results);
}

TEST(TexturedArea, RadianceFollowsTheHitsUv) {
    // A rectangle's uv is ((x + 1) / 2, (y + 1) / 2); Mitsuba's bitmap puts v = 0 on the first
    // row. Seen from the front, each texel's colour comes back at its uv.
    std::string file = write_texels();
    Loaded l = load(fmt::format(R"(<shape type="rectangle"><emitter type="area">{}</emitter>
        </shape>)",
                                nearest_bitmap("radiance", file)));
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 4; ++x) {
            Point3f p(-1 + 2 * (x + 0.5f) / 4, -1 + 2 * (y + 0.5f) / 2, 0);
            SurfaceInteraction si = l.scene->ray_intersect(Ray(p + Vector3f(0, 0, 2), {0, 0, -1}));
            ASSERT_TRUE(si.is_valid());
            expect_color(si.emitter()->eval(si), texel(x, y), 1e-5f, fmt::format("{} {}", x, y));
            // Next-event estimation sees the same radiance at that point.
            SurfaceInteraction ref = at(p + Vector3f(0.01f, 0.02f, 1));
            for (int k = 0; k < 64; ++k) {
                auto [ds, w] =
                    l.emitter->sample_direction(ref, {(k % 8 + 0.5f) / 8, (k / 8 + 0.5f) / 8});
                if (ds.pdf <= 0) continue;
                int tx = std::clamp(int((ds.p.x + 1) / 2 * 4), 0, 3);
                int ty = std::clamp(int((ds.p.y + 1) / 2 * 2), 0, 1);
                expect_color(w * ds.pdf, texel(tx, ty), 1e-4f, "nee");
            }
        }
}

TEST(TexturedSpot, UvsAndWeightsFollowMitsuba) {
    std::string file = write_texels();
    // Along +Z from the origin; cutoff 40 degrees, beam 40 (no falloff inside the cone).
    Loaded l = load(fmt::format(R"(<emitter type="spot"><rgb name="intensity" value="2"/>
        <float name="cutoff_angle" value="40"/><float name="beam_width" value="40"/>{}
        </emitter>)",
                                nearest_bitmap("texture", file)));
    const float tan_c = std::tan(radians(40.f));
    // uv = 0.5 + 0.5 (x, y) / (z tan(cutoff)): +X is u > 0.5 (Mitsuba's spot; its projector
    // is mirrored).
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 4; ++x) {
            float u = (x + 0.5f) / 4, v = (y + 0.5f) / 2;
            Vector3f d((2 * u - 1) * tan_c, (2 * v - 1) * tan_c, 1);
            if (std::acos(normalize(d).z) >= radians(40.f)) continue; // a corner, outside
            Point3f p = Point3f(0, 0, 0) + d * 1.5f;
            auto [ds, w] = l.emitter->sample_direction(at(p), {0.5f, 0.5f});
            float dist2 = squared_norm(p);
            expect_color(w * dist2, texel(x, y) * 2, 1e-5f, fmt::format("{} {}", x, y));
        }
    // Light tracing and NEE agree (the flux of sample_ray is the texture times the falloff).
    EXPECT_LT(light_tracing_matches_nee(*l.emitter, 2 * tan_c, 2 * tan_c, 2), 5);
    // With a falloff too.
    Loaded f = load(fmt::format(R"(<emitter type="spot"><float name="cutoff_angle" value="30"/>
        <float name="beam_width" value="10"/>{}</emitter>)",
                                nearest_bitmap("texture", file)));
    float tan30 = std::tan(radians(30.f));
    EXPECT_LT(light_tracing_matches_nee(*f.emitter, 2 * tan30, 2 * tan30, 2), 5);
    // A uniform texture is refused, as in Mitsuba.
    EXPECT_THROW(load(R"(<emitter type="spot"><rgb name="texture" value="1"/></emitter>)"), Error);
}

TEST(Projector, IrradianceUvsAspectAndFrustum) {
    std::string file = write_texels(); // 4x2: aspect 2
    // fov 60 along x: tan_x = tan 30, tan_y = tan_x / 2.
    Loaded l = load(fmt::format(R"(<emitter type="projector"><float name="fov" value="60"/>
        <float name="scale" value="3"/>{}</emitter>)",
                                nearest_bitmap("irradiance", file)));
    const float tx = std::tan(radians(30.f)), ty = tx / 2;
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 4; ++x) {
            float u = (x + 0.5f) / 4, v = (y + 0.5f) / 2;
            // Mitsuba's camera mapping: u = 0.5 - 0.5 x / (z tan_x) (+X is to the left).
            for (float z : {1.f, 2.5f}) {
                Point3f p((1 - 2 * u) * tx * z, (1 - 2 * v) * ty * z, z);
                auto [ds, w] = l.emitter->sample_direction(at(p), {0.5f, 0.5f});
                EXPECT_TRUE(ds.delta);
                // Irradiance on a plane facing the projector: pi * scale * texel at z = 1,
                // falling off as 1 / z^2 (a point source).
                float cos = z / norm(p);
                expect_color(w * cos, texel(x, y) * (Pi * 3 / (z * z)), 1e-4f,
                             fmt::format("{} {} at z {}", x, y, z));
            }
        }
    // Outside the frustum and behind the projector: nothing.
    EXPECT_TRUE(l.emitter->sample_direction(at({0, 1.1f * ty, 1}), {0.5f, 0.5f}).weight.is_black());
    EXPECT_TRUE(l.emitter->sample_direction(at({1.1f * tx, 0, 1}), {0.5f, 0.5f}).weight.is_black());
    EXPECT_TRUE(l.emitter->sample_direction(at({0, 0, -1}), {0.5f, 0.5f}).weight.is_black());
    EXPECT_LT(light_tracing_matches_nee(*l.emitter, 2 * tx, 2 * ty, 2), 5);
    // fov along y, and the default focal_length (50mm, on the diagonal), change the frustum.
    Loaded fy = load(fmt::format(R"(<emitter type="projector"><float name="fov" value="40"/>
        <string name="fov_axis" value="y"/>{}</emitter>)",
                                 nearest_bitmap("irradiance", file)));
    float t40 = std::tan(radians(20.f));
    EXPECT_FALSE(fy.emitter->sample_direction(at({0, 0.98f * t40, 1}), {}).weight.is_black());
    EXPECT_TRUE(fy.emitter->sample_direction(at({0, 1.02f * t40, 1}), {}).weight.is_black());
    EXPECT_FALSE(fy.emitter->sample_direction(at({1.96f * t40, 0, 1}), {}).weight.is_black());
    Loaded fl = load(fmt::format(R"(<emitter type="projector">{}</emitter>)",
                                 nearest_bitmap("irradiance", file)));
    float diag = std::sqrt(36.f * 36.f + 24.f * 24.f) / 100, dx = diag * 2 / std::sqrt(5.f);
    EXPECT_FALSE(fl.emitter->sample_direction(at({0.98f * dx, 0, 1}), {}).weight.is_black());
    EXPECT_TRUE(fl.emitter->sample_direction(at({1.02f * dx, 0, 1}), {}).weight.is_black());
    // A plain irradiance value has aspect 1, as in Mitsuba; power = pi * scale * E * area.
    Loaded c = load(R"(<emitter type="projector"><float name="fov" value="90"/>
        <rgb name="irradiance" value="0.5"/></emitter>)");
    EXPECT_NEAR(c.emitter->power(), Pi * 0.5 * 4, 1e-4);
    EXPECT_FALSE(c.emitter->sample_direction(at({0.99f, 0.99f, 1}), {}).weight.is_black());
    // irradiance is required; fov and focal_length exclude each other.
    EXPECT_THROW(load(R"(<emitter type="projector"/>)"), Error);
    EXPECT_THROW(load(R"(<emitter type="projector"><rgb name="irradiance" value="1"/>
        <float name="fov" value="30"/><string name="focal_length" value="35mm"/></emitter>)"),
                 Error);
}

TEST(Projector, FollowsToWorld) {
    std::string file = write_texels();
    Loaded l = load(fmt::format(R"(<emitter type="projector"><float name="fov" value="50"/>
        <transform name="to_world"><lookat origin="1, 2, 3" target="1, 0, 3" up="0, 0, 1"/>
        </transform>{}</emitter>)",
                                nearest_bitmap("irradiance", file)));
    // Straight down the axis: the image centre, at the texel boundary (2, 1) with nearest
    // lookup just off centre.
    auto [ds, w] = l.emitter->sample_direction(at({1, -1, 3}), {});
    EXPECT_NEAR(ds.d.y, 1, 1e-6);
    EXPECT_NEAR(ds.dist, 3, 1e-5);
    EXPECT_FALSE(w.is_black());
    auto [ray, power] = l.emitter->sample_ray({0.5f, 0.5f}, {0.5f, 0.5f});
    EXPECT_NEAR(ray.o.y, 2, 1e-6);
    EXPECT_NEAR(ray.d.y, -1, 1e-6);
    // sample_ray's mean is power().
    double mean = 0;
    for (int j = 0; j < 200; ++j)
        for (int i = 0; i < 200; ++i)
            mean += l.emitter->sample_ray({}, {(i + 0.5f) / 200, (j + 0.5f) / 200}).weight.mean();
    EXPECT_NEAR(mean / 40000, l.emitter->power(), 1e-3 * l.emitter->power());
}

TEST(DeltaEmitters, PluginChecksPassForTheNewOnes) {
    std::string file = write_texels();
    for (auto [name, params] : {std::pair{"projector", nearest_bitmap("irradiance", file)},
                                {"spot", nearest_bitmap("texture", file)}}) {
        test::PluginCheckOptions o;
        o.params = params;
        SCOPED_TRACE(name);
        // A delta emitter has no density to test its sampling against.
        test::expect_passes(test::check_plugin(name, o), {"chi-square of direction sampling"});
    }
}
