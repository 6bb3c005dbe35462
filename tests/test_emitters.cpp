// Emitter sampling tests. Direction sampling is checked against each emitter's own pdf with the
// chi-square harness, and a deliberately wrong pdf must fail in the same test, so that a pass
// means the test could tell. Emitters come from scene XML so that the parser, the plugins and
// the scene's wiring of area lights into shapes are exercised end to end.
#include "common.h"
#include "radiant/compare.h"
#include "radiant/image_io.h"
#include "radiant/parser.h"
#include "radiant/scene.h"
#include "radiant/transform.h"
#include "stat/chi2.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <stdexcept>

using namespace radiant;
using radiant::test::Chi2Result;
using radiant::test::DirectionPdf;
using radiant::test::SphereChi2Config;

namespace {

// The chi-square tests below that are expected to pass; Šidák keeps the chance that any of them
// fails by bad luck at 1%.
constexpr int PassingChi2Tests = 8;
const double Alpha = test::sidak(0.01, PassingChi2Tests);

struct Loaded {
    std::unique_ptr<Scene> scene;
    const Emitter *emitter = nullptr;
};

// A scene with `body` that must hold exactly one emitter (area lights included).
Loaded load(const std::string &body) {
    Loaded l;
    l.scene = std::make_unique<Scene>(load_scene_string(test::scene_xml(body)));
    if (l.scene->emitters().size() != 1)
        throw std::runtime_error(
            fmt::format("scene has {} emitters, expected 1", l.scene->emitters().size()));
    l.emitter = l.scene->emitters().front().get();
    return l;
}

SurfaceInteraction at(Point3f p) {
    SurfaceInteraction ref;
    ref.p = p;
    return ref;
}

test::DirectionSampler sampler(const Loaded &l, const SurfaceInteraction &ref) {
    return [e = l.emitter, ref](Point2f u) -> std::optional<Vector3f> {
        auto [ds, w] = e->sample_direction(ref, u);
        if (w.is_black() || !(ds.pdf > 0)) return std::nullopt;
        return ds.d;
    };
}

// The sample that a ray from `ref` along `d` produces: its first hit, if that is on the
// emitter's shape, as an integrator finds it before asking for the pdf (MIS).
std::optional<DirectionSample> ds_for(const Loaded &l, const SurfaceInteraction &ref, Vector3f d) {
    SurfaceInteraction si = l.scene->ray_intersect(Ray(ref.p, d));
    if (!si.is_valid() || si.shape->emitter() != l.emitter) return std::nullopt;
    DirectionSample ds;
    ds.p = si.p, ds.n = si.n, ds.uv = si.uv, ds.d = d, ds.dist = si.t;
    return ds;
}

// Builds a pdf over directions from `f(ds)` evaluated at the emitter's hit (0 on a miss).
template <class F>
DirectionPdf surface_pdf(const Loaded &l, const SurfaceInteraction &ref, F f) {
    return [&l, ref, f](Vector3f d) -> float {
        std::optional<DirectionSample> ds = ds_for(l, ref, d);
        return ds ? float(f(*ds)) : 0.f;
    };
}

DirectionPdf emitter_pdf(const Loaded &l, const SurfaceInteraction &ref) {
    return surface_pdf(
        l, ref, [&l, ref](const DirectionSample &ds) { return l.emitter->pdf_direction(ref, ds); });
}

// `pdf` divided by its integral on the harness's grid, so that a wrong pdf has to fail by its
// shape and not just by the normalization that the harness catches anyway.
DirectionPdf normalized(DirectionPdf pdf, SphereChi2Config c) {
    c.sample_count = 1;
    auto never = [](Point2f) { return std::optional<Vector3f>(); };
    double integral = test::sphere_chi2_test(never, pdf, c).pdf_integral;
    return [pdf, integral](Vector3f d) { return float(pdf(d) / integral); };
}

// Directions in `frame`'s local coordinates, for the sampler and the pdf alike.
test::DirectionSampler rotated(test::DirectionSampler s, Frame frame) {
    return [s, frame](Point2f u) -> std::optional<Vector3f> {
        std::optional<Vector3f> d = s(u);
        if (d) return frame.to_local(*d);
        return d;
    };
}
DirectionPdf rotated(DirectionPdf pdf, Frame frame) {
    return [pdf, frame](Vector3f v) { return pdf(frame.to_world(v)); };
}

Vector3f from_z_phi(float z, float phi) {
    float s = std::sqrt(std::max(0.f, 1 - z * z));
    return {s * std::cos(phi), s * std::sin(phi), z};
}
std::pair<float, float> to_z_phi(Vector3f v) {
    float phi = std::atan2(v.y, v.x);
    return {v.z, phi < 0 ? phi + 2 * Pi : phi};
}

// Chi-square cells laid out on an emitter's surface rather than on the sphere of directions:
// an equal-area map takes the shape's uv square to the sphere, so the support is the whole
// sphere and has no boundary for the harness's midpoints to miss. The density there is the
// solid-angle pdf times d(omega)/dA = cos / dist^2 times dA/d(sphere) = area / 4 pi, with the
// area taken from the scene file rather than from the shape, so that a wrong surface_area()
// cannot cancel out.
struct SurfaceMap {
    std::function<Vector3f(Point2f)> to_sphere;  // uv of a hit -> unit vector
    std::function<Point3f(Vector3f)> to_surface; // unit vector -> world point on the shape
    double area;
};

test::DirectionSampler surface_sampler(const Loaded &l, const SurfaceInteraction &ref,
                                       const SurfaceMap &map) {
    return [&l, ref, &map](Point2f u) -> std::optional<Vector3f> {
        auto [ds, w] = l.emitter->sample_direction(ref, u);
        if (w.is_black() || !(ds.pdf > 0)) return std::nullopt;
        // Where a ray along the sampled direction lands, as the pdf side finds it; a miss is a
        // failed sample, which the pdf integrating to 1 says never happens.
        std::optional<DirectionSample> hit = ds_for(l, ref, ds.d);
        if (!hit) return std::nullopt;
        return map.to_sphere(hit->uv);
    };
}

template <class F>
DirectionPdf surface_density(const Loaded &l, const SurfaceInteraction &ref, const SurfaceMap &map,
                             F pdf) {
    return [&l, ref, &map, pdf](Vector3f v) -> float {
        std::optional<DirectionSample> ds = ds_for(l, ref, normalize(map.to_surface(v) - ref.p));
        if (!ds) return 0;
        double jacobian =
            absdot(ds->d, ds->n) / (double(ds->dist) * ds->dist) * map.area / (4 * Pi);
        return float(pdf(*ds) * jacobian);
    };
}

Chi2Result chi2(const char *what, const test::DirectionSampler &s, const DirectionPdf &pdf,
                const SphereChi2Config &c) {
    Chi2Result r = test::sphere_chi2_test(s, pdf, c);
    // Printed so that the margins are visible in the log, not only pass or fail.
    fmt::print("  [chi2] {}: p = {:.3g} (alpha {:.3g}), pdf integral {:.5f}\n", what, r.p_value,
               Alpha, r.pdf_integral);
    return r;
}

void expect_pass(const Chi2Result &r, double integral_tol = 2e-3) {
    EXPECT_GE(r.p_value, Alpha) << r.message;
    EXPECT_NEAR(r.pdf_integral, 1, integral_tol) << r.message;
}

void expect_fail(const Chi2Result &r) {
    EXPECT_LT(r.p_value, Alpha) << r.message;
}

SphereChi2Config grid(int cos_theta_bins, int phi_bins, int sub_grid = 8) {
    SphereChi2Config c;
    c.cos_theta_bins = cos_theta_bins, c.phi_bins = phi_bins, c.sub_grid = sub_grid;
    c.sample_count = 100000;
    return c;
}

// A 32x16 lat-long map: a colour gradient with a bright spot, written as EXR to the test's
// temporary folder. Returns its path.
std::string write_envmap() {
    Image img;
    img.width = 32, img.height = 16;
    img.channels = {"R", "G", "B"};
    img.data.resize(size_t(img.width) * img.height * 3);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            float gx = x / 31.f, gy = y / 15.f;
            float dx = x - 20.f, dy = y - 5.f;
            float spot = 40 * std::exp(-(dx * dx + dy * dy) / (2 * 1.5f * 1.5f));
            float *p = img.pixel(x, y);
            p[0] = 0.2f + 0.8f * gx + spot;
            p[1] = 0.5f + 0.5f * gy + 0.75f * spot;
            p[2] = 1.0f - 0.5f * gx + 0.5f * spot;
        }
    std::filesystem::path dir =
        std::filesystem::path(test::write_temp("env/placeholder", "")).parent_path();
    std::filesystem::path file = dir / "env.exr";
    write_image(img, file);
    return file.string();
}

// Mean of `f(u1, u2)` over independent uniform samples (reproducible, as in the harness), with
// its standard error.
template <class F>
std::pair<double, double> mc_mean(F f, int n) {
    std::mt19937_64 rng(3);
    auto u = [&] { return float(rng() >> 40) * 0x1p-24f; };
    double sum = 0, sum2 = 0;
    for (int i = 0; i < n; ++i) {
        Point2f u1(u(), u()), u2(u(), u());
        double v = f(u1, u2);
        sum += v, sum2 += v * v;
    }
    double mean = sum / n;
    return {mean, std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n)};
}

constexpr const char *SphereLight = R"(
    <shape type="sphere">
        <point name="center" value="0.2, -0.1, 0.3"/><float name="radius" value="0.5"/>
        <emitter type="area"><rgb name="radiance" value="1, 2, 3"/></emitter>
    </shape>)";

// Rectangle [-3,3]x[-1,1] in z=0 facing +Z: wide, so that a grazing view still covers a
// usable solid angle.
constexpr const char *RectangleLight = R"(
    <shape type="rectangle">
        <transform name="to_world"><scale x="3" y="1" z="1"/></transform>
        <emitter type="area"><rgb name="radiance" value="2, 1, 0.5"/></emitter>
    </shape>)";

// An ellipse, tilted so that its normal is (0, sin 60, cos 60).
constexpr const char *DiskLight = R"(
    <shape type="disk">
        <transform name="to_world">
            <scale x="0.8" y="0.5" z="1"/><rotate x="1" angle="-60"/>
            <translate x="0" y="0.2" z="-0.3"/>
        </transform>
        <emitter type="area"><rgb name="radiance" value="1, 1, 1"/></emitter>
    </shape>)";

std::string envmap_xml(const std::string &file, const std::string &to_world = "") {
    return fmt::format(R"(<emitter type="envmap"><string name="filename" value="{}"/>{}</emitter>
        <shape type="sphere"><float name="radius" value="0.5"/></shape>)",
                       file, to_world);
}

constexpr const char *EnvRotation = R"(<transform name="to_world">
        <rotate x="1" angle="50"/><rotate z="1" angle="30"/></transform>)";

} // namespace

// Cone sampling from outside: uniform over the cone in which the sphere is seen. The harness
// integrates the pdf at midpoints of its cells, which cannot see a support boundary that cuts a
// corner off a cell: samples there look like samples where the pdf is 0 and fail the test
// outright. So directions are rotated to put the cone around +Z, and the distances are chosen so
// that its edge, cos(theta) = cos_max, falls halfway through a cell, between two rows of
// midpoints, where the midpoint rule is exact for the constant pdf.
TEST(EmitterChi2, SphereAreaLight) {
    Loaded l = load(SphereLight);
    const Point3f c(0.2f, -0.1f, 0.3f);
    const double r = 0.5;
    const Vector3f axis = normalize(Vector3f(1, 0.3f, 0.2f));
    const Frame frame(-axis);
    struct Case {
        const char *name;
        double cos_max;
        SphereChi2Config config;
    };
    // Near, the sphere fills a cone of 58 degrees; far, one of 11 degrees. Both cones span 9.5
    // bins in cos(theta): 0.525 = -1 + 30.5 * 2/40 and 0.981 = -1 + 990.5 * 2/1000.
    for (const Case &k :
         {Case{"sphere near", 0.525, grid(40, 80)}, Case{"sphere far", 0.981, grid(1000, 40)}}) {
        SCOPED_TRACE(k.name);
        double dist = r / std::sqrt(1 - k.cos_max * k.cos_max);
        SurfaceInteraction ref = at(c + axis * float(dist));
        expect_pass(chi2(k.name, rotated(sampler(l, ref), frame),
                         rotated(emitter_pdf(l, ref), frame), k.config),
                    1e-3);

        // Uniform area sampling of the visible cap: it crowds directions towards the limb.
        // Normalized on the grid, since the midpoints underestimate its 1 / cos peak there.
        double cap = 2 * Pi * r * r * (1 - r / dist);
        auto cap_pdf = surface_pdf(l, ref, [cap](const DirectionSample &ds) {
            return ds.dist * ds.dist / (absdot(ds.d, ds.n) * cap);
        });
        expect_fail(chi2("sphere, visible-cap area pdf (wrong)", rotated(sampler(l, ref), frame),
                         normalized(rotated(cap_pdf, frame), k.config), k.config));
    }
}

// Area sampling converted to solid angle, seen from in front and at a grazing angle. The cells
// lie on the rectangle (see SurfaceMap): its silhouette would cut the harness's cells anywhere.
TEST(EmitterChi2, RectangleAreaLight) {
    Loaded l = load(RectangleLight);
    // uv is linear over [-3,3]x[-1,1]; u <-> cos(theta) and v <-> phi preserve area up to a
    // constant.
    SurfaceMap map{[](Point2f uv) { return from_z_phi(2 * uv.x - 1, 2 * Pi * uv.y); },
                   [](Vector3f v) {
                       auto [z, phi] = to_z_phi(v);
                       return Point3f(3 * z, phi * InvPi - 1, 0);
                   },
                   12};
    SphereChi2Config c = grid(16, 32, 4);

    SurfaceInteraction front = at({0.4f, -0.3f, 1.2f});
    auto pdf = [&](const DirectionSample &ds) { return l.emitter->pdf_direction(front, ds); };
    expect_pass(chi2("rectangle front", surface_sampler(l, front, map),
                     surface_density(l, front, map, pdf), c));
    expect_fail(chi2(
        "rectangle front, pdf x 1.05 (wrong)", surface_sampler(l, front, map),
        surface_density(l, front, map, [&](const DirectionSample &ds) { return 1.05 * pdf(ds); }),
        c));

    // 0.05 above the plane and 0.3 in front of the near edge: directions from 9.5 down to 1.3
    // degrees below the horizon, where dist^2 / cos is largest.
    SurfaceInteraction graze = at({0.3f, -1.3f, 0.05f});
    // Other samples: area sampling does not depend on the reference point.
    c.seed = 2;
    expect_pass(chi2("rectangle grazing", surface_sampler(l, graze, map),
                     surface_density(l, graze, map,
                                     [&](const DirectionSample &ds) {
                                         return l.emitter->pdf_direction(graze, ds);
                                     }),
                     c));
    // Without the cosine (normalized): at grazing angles the cosine varies most.
    auto no_cos = surface_density(
        l, graze, map, [](const DirectionSample &ds) { return ds.dist * ds.dist / 12.0; });
    expect_fail(chi2("rectangle grazing, no cosine (wrong)", surface_sampler(l, graze, map),
                     normalized(no_cos, c), c));
}

TEST(EmitterChi2, DiskAreaLight) {
    Loaded l = load(DiskLight);
    // The disk's to_world as in DiskLight; its uv is (r, phi / 2pi), and r^2 <-> cos(theta)
    // preserves area up to a constant.
    const Transform to_world = Transform::translate({0, 0.2f, -0.3f}) *
                               Transform::rotate({1, 0, 0}, -60) *
                               Transform::scale({0.8f, 0.5f, 1});
    SurfaceMap map{[](Point2f uv) { return from_z_phi(2 * uv.x * uv.x - 1, 2 * Pi * uv.y); },
                   [&to_world](Vector3f v) {
                       auto [z, phi] = to_z_phi(v);
                       float r = std::sqrt(std::max(0.f, (z + 1) / 2));
                       return to_world.apply_point({r * std::cos(phi), r * std::sin(phi), 0});
                   },
                   Pi * 0.8 * 0.5};
    SphereChi2Config c = grid(16, 32, 4);
    SurfaceInteraction ref = at({0.5f, 1.0f, 0.4f});
    expect_pass(chi2("disk", surface_sampler(l, ref, map),
                     surface_density(l, ref, map,
                                     [&](const DirectionSample &ds) {
                                         return l.emitter->pdf_direction(ref, ds);
                                     }),
                     c));
    // Distance instead of squared distance (normalized): a plausible slip.
    auto dist1 = surface_density(l, ref, map, [&](const DirectionSample &ds) {
        return ds.dist / (absdot(ds.d, ds.n) * map.area);
    });
    expect_fail(chi2("disk, dist not squared (wrong)", surface_sampler(l, ref, map),
                     normalized(dist1, c), c));
}

// Luminance times sin(theta) importance sampling, with and without a rotation.
TEST(EmitterChi2, EnvironmentMap) {
    std::string file = write_envmap();
    Loaded plain = load(envmap_xml(file)), rotated = load(envmap_xml(file, EnvRotation));
    SurfaceInteraction ref = at({0.1f, 0.2f, -0.1f});
    SphereChi2Config c = grid(40, 80);
    auto env_pdf = [](const Loaded &l) {
        return [e = l.emitter](Vector3f d) { return e->pdf_environment(d); };
    };
    // pdf_direction must agree with pdf_environment for any sample it is given.
    auto via_direction = [&ref](const Loaded &l) {
        return [e = l.emitter, ref](Vector3f d) {
            DirectionSample ds;
            ds.d = d;
            return e->pdf_direction(ref, ds);
        };
    };

    expect_pass(chi2("envmap", sampler(plain, ref), env_pdf(plain), c));
    expect_pass(chi2("envmap rotated", sampler(rotated, ref), via_direction(rotated), c));
    // Ignoring the map (and sin(theta)) altogether, and ignoring to_world in the pdf.
    expect_fail(chi2(
        "envmap, uniform pdf (wrong)", sampler(plain, ref), [](Vector3f) { return 0.25f * InvPi; },
        c));
    expect_fail(
        chi2("envmap rotated, unrotated pdf (wrong)", sampler(rotated, ref), env_pdf(plain), c));
}

// A dim map with a bright bottom (pole) row above a black one: sin(theta) at the pole is the
// sine of the float nearest pi, slightly negative, which must give neither a negative cell
// weight (that refused the map) nor a negative pdf next to the pole.
TEST(EmitterChi2, EnvironmentMapBrightPoleRow) {
    for (int height : {6, 7, 9, 16}) {
        Image img;
        img.width = 8, img.height = height;
        img.channels = {"R", "G", "B"};
        img.data.assign(size_t(img.width) * img.height * 3, 0.05f);
        for (int x = 0; x < img.width; ++x)
            for (int c = 0; c < 3; ++c)
                img.pixel(x, height - 2)[c] = 0, img.pixel(x, height - 1)[c] = 5,
                                      img.pixel(x, 1)[c] = 0.01f * float(x + 1);
        std::filesystem::path file =
            std::filesystem::path(test::write_temp("pole" + std::to_string(height) + ".exr", ""));
        write_image(img, file);
        Loaded l = load(envmap_xml(file.string()));
        for (float gap : {1e-1f, 1e-2f, 1e-3f, 1e-4f, 1e-5f, 1e-6f})
            for (float phi : {0.1f, 2.f, 4.f}) {
                float theta = Pi - gap;
                Vector3f d(std::sin(phi) * std::sin(theta), std::cos(theta),
                           -std::cos(phi) * std::sin(theta));
                EXPECT_GE(l.emitter->pdf_environment(d), 0.f) << height << " " << gap;
            }
        SurfaceInteraction ref = at({0, 0, 0});
        std::string name = "envmap, bright pole row, height " + std::to_string(height);
        expect_pass(chi2(
            name.c_str(), sampler(l, ref),
            [e = l.emitter](Vector3f d) { return e->pdf_environment(d); }, grid(40, 80)));
        // The same samples against a pdf that leaves out the lat-long map's 1 / sin(theta).
        std::string wrong = name + ", pdf without 1 / sin(theta) (wrong)";
        expect_fail(chi2(
            wrong.c_str(), sampler(l, ref),
            [e = l.emitter](Vector3f d) {
                return e->pdf_environment(d) * std::sqrt(std::max(0.f, 1 - d.y * d.y));
            },
            grid(40, 80)));
    }
}

TEST(EmitterChi2, ConstantEnvironment) {
    Loaded l = load(R"(<emitter type="constant"><rgb name="radiance" value="0.5, 1, 2"/></emitter>
        <shape type="sphere"><float name="radius" value="0.5"/></shape>)");
    SurfaceInteraction ref = at({0.3f, -0.2f, 0.1f});
    SphereChi2Config c = grid(20, 40);
    expect_pass(chi2(
        "constant", sampler(l, ref),
        [&](Vector3f d) {
            DirectionSample ds;
            ds.d = d;
            return l.emitter->pdf_direction(ref, ds);
        },
        c));
    // A pdf only 10% off at the poles.
    expect_fail(chi2(
        "constant, tilted pdf (wrong)", sampler(l, ref),
        [](Vector3f d) { return (1 + 0.1f * d.z) * 0.25f * InvPi; }, c));
    EXPECT_FLOAT_EQ(l.emitter->pdf_environment({0, 0, 1}), 0.25f * InvPi);
}

// Delta lights: one deterministic sample of probability 1 that pdf_direction never matches.
TEST(DeltaEmitters, PointLight) {
    Loaded l = load(R"(<emitter type="point"><point name="position" value="1, 2, 3"/>
        <rgb name="intensity" value="4, 8, 12"/></emitter>)");
    SurfaceInteraction ref = at({1, 0, 1});
    auto [ds, w] = l.emitter->sample_direction(ref, {0.3f, 0.7f});
    EXPECT_TRUE(ds.delta);
    EXPECT_EQ(ds.pdf, 1);
    EXPECT_FLOAT_EQ(ds.dist, std::sqrt(8.f));
    EXPECT_NEAR(ds.d.y, 2 / std::sqrt(8.f), 1e-6);
    EXPECT_NEAR(ds.d.z, 2 / std::sqrt(8.f), 1e-6);
    // Intensity over squared distance.
    EXPECT_FLOAT_EQ(w.r, 0.5f);
    EXPECT_FLOAT_EQ(w.g, 1.f);
    EXPECT_FLOAT_EQ(w.b, 1.5f);
    EXPECT_EQ(l.emitter->pdf_direction(ref, ds), 0);
    EXPECT_TRUE(l.emitter->is_delta());
}

TEST(DeltaEmitters, SpotLightFalloff) {
    // At (0, 0, 2), shining down -Z: full intensity to 20 degrees, then linear to 0 at 30.
    Loaded l = load(R"(<emitter type="spot">
        <float name="cutoff_angle" value="30"/><float name="beam_width" value="20"/>
        <rgb name="intensity" value="2, 4, 6"/>
        <transform name="to_world"><lookat origin="0, 0, 2" target="0, 0, 0" up="0, 1, 0"/></transform>
    </emitter>)");
    const float dist = 1.5f;
    struct Case {
        float degrees, falloff;
    };
    for (Case k : {Case{0, 1}, Case{10, 1}, Case{19.5f, 1}, Case{22.5f, 0.75f}, Case{25, 0.5f},
                   Case{28, 0.2f}, Case{31, 0}, Case{60, 0}, Case{120, 0}}) {
        SCOPED_TRACE(fmt::format("{} degrees off the axis", k.degrees));
        float t = radians(k.degrees);
        // Around the axis at an odd azimuth, so that the falloff cannot depend on it.
        Vector3f off(std::sin(t) * std::cos(0.7f), std::sin(t) * std::sin(0.7f), -std::cos(t));
        SurfaceInteraction ref = at(Point3f(0, 0, 2) + off * dist);
        auto [ds, w] = l.emitter->sample_direction(ref, {0.5f, 0.5f});
        EXPECT_TRUE(ds.delta);
        EXPECT_EQ(ds.pdf, 1);
        EXPECT_NEAR(ds.dist, dist, 1e-5);
        float scale = k.falloff / (dist * dist);
        EXPECT_NEAR(w.r, 2 * scale, 1e-4);
        EXPECT_NEAR(w.g, 4 * scale, 1e-4);
        EXPECT_NEAR(w.b, 6 * scale, 1e-4);
        EXPECT_EQ(l.emitter->pdf_direction(ref, ds), 0);
    }
}

TEST(DeltaEmitters, DirectionalLight) {
    Loaded l = load(R"(<emitter type="directional"><vector name="direction" value="1, -2, 2"/>
        <rgb name="irradiance" value="3, 2, 1"/></emitter>
        <shape type="sphere"><float name="radius" value="0.5"/></shape>)");
    for (Point3f p : {Point3f(0, 0, 0), Point3f(10, -3, 2)}) {
        SurfaceInteraction ref = at(p);
        auto [ds, w] = l.emitter->sample_direction(ref, {0.1f, 0.9f});
        EXPECT_TRUE(ds.delta);
        EXPECT_EQ(ds.pdf, 1);
        // Towards the light: against the direction of travel.
        EXPECT_NEAR(ds.d.x, -1 / 3.f, 1e-6);
        EXPECT_NEAR(ds.d.y, 2 / 3.f, 1e-6);
        EXPECT_NEAR(ds.d.z, -2 / 3.f, 1e-6);
        EXPECT_FLOAT_EQ(w.r, 3);
        EXPECT_FLOAT_EQ(w.g, 2);
        EXPECT_FLOAT_EQ(w.b, 1);
        EXPECT_EQ(l.emitter->pdf_direction(ref, ds), 0);
    }
}

// The scene picks emitters by power(); light tracing weights rays by sample_ray. Both must
// describe the same emitted power, or the two kinds of estimator disagree.
TEST(EmitterPower, SampleRayMeanMatchesPower) {
    std::string env = write_envmap();
    std::string textured = fmt::format(R"(
        <shape type="rectangle">
            <transform name="to_world"><scale x="2" y="0.5" z="1"/><rotate y="1" angle="30"/></transform>
            <emitter type="area"><texture type="bitmap" name="radiance">
                <string name="filename" value="{}"/></texture></emitter>
        </shape>)",
                                       env);
    struct Case {
        const char *name;
        std::string body;
    };
    const std::string ball = R"(<shape type="sphere"><float name="radius" value="0.5"/></shape>)";
    for (const Case &k : {
             Case{"sphere area", SphereLight},
             Case{"rectangle area", RectangleLight},
             Case{"textured rectangle area", textured},
             Case{"disk area", DiskLight},
             Case{"envmap", envmap_xml(env, EnvRotation)},
             Case{"constant", R"(<emitter type="constant"><rgb name="radiance" value="0.5, 1, 2"/>
                  </emitter>)" + ball},
             Case{"point", R"(<emitter type="point"><rgb name="intensity" value="1, 2, 3"/>
                  </emitter>)"},
             Case{"spot", R"(<emitter type="spot"><float name="cutoff_angle" value="40"/>
                  <float name="beam_width" value="15"/></emitter>)"},
             Case{"directional", R"(<emitter type="directional">
                  <vector name="direction" value="0, 0, -1"/></emitter>)" +
                                     ball},
         }) {
        SCOPED_TRACE(k.name);
        Loaded l = load(k.body);
        auto [mean, std_error] = mc_mean(
            [&](Point2f u1, Point2f u2) {
                auto [ray, w] = l.emitter->sample_ray(u1, u2);
                return double(w.mean());
            },
            400000);
        float power = l.emitter->power();
        fmt::print("  [power] {}: sample_ray mean {:.5g} +- {:.2g}, power() {:.5g}, ratio {:.4f}\n",
                   k.name, mean, std_error, power, mean / power);
        EXPECT_GT(power, 0);
        // 1% for discretization (the envmap's bilinear lookup against its per-pixel pdf) on top
        // of the Monte Carlo error.
        EXPECT_NEAR(mean, power, 4 * std_error + 0.01 * power);
    }
}

TEST(EmitterSelection, BySamplingWeightAsMitsuba) {
    // Mitsuba 3.9.1 gives pdf_emitter 0.75 and 0.25 for these weights, whatever the powers.
    Scene weighted(load_scene_string(test::scene_xml(R"(
        <emitter type="point"><float name="sampling_weight" value="3"/></emitter>
        <emitter type="constant"><rgb name="radiance" value="100"/></emitter>
        <shape type="sphere"/>)")));
    ASSERT_EQ(weighted.emitters().size(), 2u);
    EXPECT_FLOAT_EQ(weighted.pdf_emitter(weighted.emitters()[0].get()), 0.75f);
    EXPECT_FLOAT_EQ(weighted.pdf_emitter(weighted.emitters()[1].get()), 0.25f);
    // By default uniformly, an area light included.
    Scene uniform(load_scene_string(test::scene_xml(R"(
        <emitter type="point"/><emitter type="constant"/>
        <shape type="sphere"><emitter type="area"/></shape>)")));
    for (const auto &e : uniform.emitters()) EXPECT_FLOAT_EQ(uniform.pdf_emitter(e.get()), 1 / 3.f);
}

TEST(DirectionalArea, EmitsAlongTheNormalWithRadianceTimesArea) {
    // Mitsuba 3.9.1: a default rectangle (area 4, normal +z) with a directionalarea of radiance
    // 1 samples rays along +z of weight 4, and has flags Surface | DeltaDirection; nothing
    // reaches it from a reference point.
    Scene scene(load_scene_string(test::in_scene(R"(<shape type="rectangle">
        <transform name="to_world"><rotate x="1" angle="-90"/></transform>
        <emitter type="directionalarea"><rgb name="radiance" value="1, 2, 3"/></emitter></shape>)")));
    const Emitter &e = *scene.emitters()[0];
    EXPECT_EQ(e.flags(), uint32_t(EmitterSurface | EmitterDeltaDirection));
    for (Point2f u : {Point2f(0.3f, 0.7f), Point2f(0.9f, 0.05f)}) {
        EmitterRaySample r = e.sample_ray(u, {0.5f, 0.5f});
        EXPECT_NEAR(r.ray.d.y, 1, 1e-6f);
        EXPECT_NEAR(r.ray.o.y, 0, 1e-4f);
        EXPECT_NEAR(r.weight.r, 4, 1e-5f);
        EXPECT_NEAR(r.weight.b, 12, 1e-5f);
    }
    EXPECT_NEAR(e.power(), 8, 1e-5f);
    SurfaceInteraction ref;
    ref.p = {0, 2, 0};
    EXPECT_EQ(e.sample_direction(ref, {0.5f, 0.5f}).weight, Color());
}

TEST(DirectionalArea, ReferenceSceneRejectsADiffuseAreaLight) {
    // The reference scene `directionalarea` passes test_reference (by ptracer); the same light
    // as a diffuse `area` emitter of the same radiance, the nearest mistake, must fail.
    CompareResult r = test::compare_with_reference(
        "directionalarea", {}, R"(<emitter type="directionalarea">)", R"(<emitter type="area">)");
    EXPECT_FALSE(r.passed()) << r.summary();
}
