// Emitter sampling tests. Direction sampling is checked against each emitter's own pdf with the
// chi-square harness, and a deliberately wrong pdf must fail in the same test, so that a pass
// means the test could tell. Emitters come from scene XML so that the parser, the plugins and
// the scene's wiring of area lights into shapes are exercised end to end.
#include "common.h"
#include "radiant/image_io.h"
#include "radiant/parser.h"
#include "radiant/scene.h"
#include "stat/chi2.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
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

// Mean of `f(u1, u2)` over independent uniform samples (reproducible, as in the harness).
template <class F>
double mc_mean(F f, int n) {
    std::mt19937_64 rng(3);
    auto u = [&] { return float(rng() >> 40) * 0x1p-24f; };
    double sum = 0;
    for (int i = 0; i < n; ++i) {
        Point2f u1(u(), u()), u2(u(), u());
        sum += f(u1, u2);
    }
    return sum / n;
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

// Cone sampling from outside: uniform over the cone in which the sphere is seen.
TEST(EmitterChi2, SphereAreaLight) {
    Loaded l = load(SphereLight);
    const Point3f c(0.2f, -0.1f, 0.3f);
    const float r = 0.5f;
    const Vector3f axis = normalize(Vector3f(1, 0.3f, 0.2f));
    struct Case {
        const char *name;
        float dist;
        SphereChi2Config config;
    };
    // Near, the sphere fills a cone of 56 degrees; far, one of 11.5 degrees, which needs finer
    // cells to be resolved.
    for (const Case &k :
         {Case{"sphere near", 1.2f * r, grid(40, 80)}, Case{"sphere far", 5 * r, grid(70, 140)}}) {
        SCOPED_TRACE(k.name);
        SurfaceInteraction ref = at(c + axis * k.dist);
        expect_pass(chi2(k.name, sampler(l, ref), emitter_pdf(l, ref), k.config));

        // Uniform area sampling of the visible cap (normalized, so only its shape is wrong):
        // it crowds directions towards the limb.
        double cap = 2 * Pi * r * r * (1 - r / k.dist);
        auto cap_pdf = surface_pdf(l, ref, [cap](const DirectionSample &ds) {
            return ds.dist * ds.dist / (absdot(ds.d, ds.n) * cap);
        });
        expect_fail(
            chi2("sphere, visible-cap area pdf (wrong)", sampler(l, ref), cap_pdf, k.config));
    }
}

// Area sampling converted to solid angle, seen from in front and at a grazing angle.
TEST(EmitterChi2, RectangleAreaLight) {
    Loaded l = load(RectangleLight);
    SurfaceInteraction front = at({0.4f, -0.3f, 1.2f});
    SphereChi2Config c = grid(40, 80);
    expect_pass(chi2("rectangle front", sampler(l, front), emitter_pdf(l, front), c));
    DirectionPdf pdf = emitter_pdf(l, front);
    expect_fail(chi2(
        "rectangle front, pdf x 1.05 (wrong)", sampler(l, front),
        [pdf](Vector3f d) { return 1.05f * pdf(d); }, c));

    // 0.05 above the plane and 0.3 in front of the near edge: directions from 9.5 down to 1.3
    // degrees below the horizon, where dist^2 / cos is largest. Fine cos(theta) bins resolve the
    // thin band.
    SurfaceInteraction graze = at({0.3f, -1.3f, 0.05f});
    SphereChi2Config g = grid(120, 120);
    expect_pass(chi2("rectangle grazing", sampler(l, graze), emitter_pdf(l, graze), g), 5e-3);
    // Without the cosine the density is far too flat in elevation.
    auto no_cos =
        surface_pdf(l, graze, [](const DirectionSample &ds) { return ds.dist * ds.dist / 12.0; });
    expect_fail(
        chi2("rectangle grazing, no cosine (wrong)", sampler(l, graze), normalized(no_cos, g), g));
}

TEST(EmitterChi2, DiskAreaLight) {
    Loaded l = load(DiskLight);
    SurfaceInteraction ref = at({0.5f, 1.0f, 0.4f});
    SphereChi2Config c = grid(40, 80);
    expect_pass(chi2("disk", sampler(l, ref), emitter_pdf(l, ref), c));
    // Distance instead of squared distance (normalized): a plausible slip.
    float area = l.scene->shapes().front()->surface_area();
    auto dist1 = surface_pdf(l, ref, [area](const DirectionSample &ds) {
        return ds.dist / (absdot(ds.d, ds.n) * area);
    });
    expect_fail(chi2("disk, dist not squared (wrong)", sampler(l, ref), normalized(dist1, c), c));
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
        double mean = mc_mean(
            [&](Point2f u1, Point2f u2) {
                auto [ray, w] = l.emitter->sample_ray(u1, u2);
                return double(w.mean());
            },
            100000);
        float power = l.emitter->power();
        fmt::print("  [power] {}: sample_ray mean {:.5g}, power() {:.5g}, ratio {:.4f}\n", k.name,
                   mean, power, mean / power);
        EXPECT_GT(power, 0);
        EXPECT_NEAR(mean / power, 1, 0.02);
    }
}
TEST(Debug, Stray) {
    auto run = [](const char *name, const std::string &body, Point3f p) {
        Loaded l = load(body);
        SurfaceInteraction ref = at(p);
        auto s = sampler(l, ref);
        auto pdf = emitter_pdf(l, ref);
        std::mt19937_64 rng(1);
        auto u = [&] { return float(rng() >> 40) * 0x1p-24f; };
        int zero = 0, n = 100000;
        for (int i = 0; i < n; ++i) {
            float a = u(), b = u();
            auto d = s({a, b});
            if (!d) continue;
            if (pdf(*d) == 0) {
                if (zero < 5) {
                    auto [ds, w] = l.emitter->sample_direction(ref, {a, b});
                    SurfaceInteraction si = l.scene->ray_intersect(Ray(ref.p, ds.d));
                    fmt::print("   u=({}, {}) p=({},{},{}) n=({},{},{}) valid={} t={} dist={} cos={}\n", a, b, ds.p.x, ds.p.y, ds.p.z, ds.n.x, ds.n.y, ds.n.z, si.is_valid(), si.t, ds.dist, dot(ds.d, ds.n));
                }
                ++zero;
            }
        }
        fmt::print("{}: {} samples with pdf 0\n", name, zero);
    };
    const Point3f c(0.2f, -0.1f, 0.3f);
    const Vector3f axis = normalize(Vector3f(1, 0.3f, 0.2f));
    run("sphere near", SphereLight, c + axis * 0.6f);
    run("sphere far", SphereLight, c + axis * 2.5f);
    run("rect front", RectangleLight, {0.4f, -0.3f, 1.2f});
    run("rect graze", RectangleLight, {0.3f, -1.3f, 0.05f});
    run("disk", DiskLight, {0.5f, 1.0f, 0.4f});
}
