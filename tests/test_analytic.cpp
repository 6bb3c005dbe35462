// Scenes with a known answer, checked with the variance the moment integrator reports; each
// test also shows that a 2% bias breaks it.
#include "common.h"
#include "radiant/scene.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace radiant;

namespace {

constexpr int Res = 48, Spp = 32;
// Two-sided bound on |z| for the aggregate tests: p = 1e-4.
constexpr double ZBound = 3.89;

/// Mean and standard error of the average of a set of pixels' estimates.
struct Aggregate {
    double mean = 0, stderr_ = 0;
    size_t pixels = 0;
};

template <typename Select>
Aggregate aggregate(const Image &img, Select select) {
    Aggregate a;
    double var = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            if (!select(x, y)) continue;
            const float *p = img.pixel(x, y);
            for (int c = 0; c < 3; ++c) {
                a.mean += p[c];
                var += std::max(0.0, double(p[3 + c]) - double(p[c]) * p[c]) / Spp;
            }
            ++a.pixels;
        }
    size_t n = 3 * a.pixels;
    a.mean /= double(n);
    a.stderr_ = std::sqrt(var) / double(n);
    return a;
}

/// |z| of the aggregate against `expected`; a zero variance demands an exact match.
double z_score(const Aggregate &a, double expected) {
    if (a.stderr_ == 0) return std::abs(a.mean - expected) < 1e-6 ? 0 : Inf;
    return std::abs(a.mean - expected) / a.stderr_;
}

std::string moment_path(const std::string &params = "") {
    return R"(<integrator type="moment"><integrator type="path">)" + params +
           "</integrator></integrator>";
}

/// Angle between the camera axis and the centre of pixel (x, y), for the test camera.
double pixel_angle(int x, int y) {
    double t = std::tan(radians(20.f));
    double px = (1 - 2 * (x + 0.5) / Res) * t, py = (1 - 2 * (y + 0.5) / Res) * t;
    return std::atan(std::sqrt(px * px + py * py));
}

} // namespace

TEST(Analytic, DiffuseSphereUnderConstantEmitter) {
    // A convex diffuse sphere under uniform radiance 1 reflects exactly its albedo.
    const double silhouette = std::asin(1.0 / 4.0), pixel = 2 * std::tan(radians(20.f)) / Res;
    auto on_sphere = [&](int x, int y) { return pixel_angle(x, y) < silhouette - 2 * pixel; };
    auto off_sphere = [&](int x, int y) { return pixel_angle(x, y) > silhouette + 2 * pixel; };
    for (double albedo : {0.3, 0.8, 1.0}) {
        std::string xml = test::scene_xml(fmt::format(R"(<shape type="sphere">
            <bsdf type="diffuse"><rgb name="reflectance" value="{}"/></bsdf></shape>
            <emitter type="constant"/>)",
                                                      albedo),
                                          Res, Spp, moment_path());
        Image img = test::render_string(xml);
        Aggregate sphere = aggregate(img, on_sphere), around = aggregate(img, off_sphere);
        ASSERT_GT(sphere.pixels, 100u);
        ASSERT_GT(around.pixels, 100u);
        EXPECT_LT(z_score(sphere, albedo), ZBound)
            << "albedo " << albedo << " mean " << sphere.mean;
        EXPECT_LT(z_score(around, 1.0), ZBound) << around.mean;
        // The same check must reject a 2% bias.
        EXPECT_GT(z_score(sphere, albedo * 1.02), ZBound) << "albedo " << albedo;
        EXPECT_GT(z_score(around, 1.02), ZBound);
    }
}

TEST(Analytic, ClosedFurnaceBox) {
    // Inside a closed box whose walls have albedo a and emit Le, every ray sees
    // Le (1 + a + a^2 + ...) = Le / (1 - a).
    const double a = 0.5, Le = 0.3, expected = Le / (1 - a);
    std::string xml = test::scene_xml(fmt::format(R"(<shape type="cube">
        <transform name="to_world"><scale value="6"/></transform>
        <boolean name="flip_normals" value="true"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="{}"/></bsdf>
        <emitter type="area"><rgb name="radiance" value="{}"/></emitter></shape>)",
                                                  a, Le),
                                      Res, Spp, moment_path());
    Image img = test::render_string(xml);
    Aggregate all = aggregate(img, [](int, int) { return true; });
    EXPECT_LT(z_score(all, expected), ZBound) << all.mean << " +- " << all.stderr_;
    EXPECT_GT(z_score(all, expected * 1.02), ZBound) << all.mean << " +- " << all.stderr_;
    EXPECT_GT(z_score(all, expected / 1.02), ZBound) << all.mean << " +- " << all.stderr_;
}
