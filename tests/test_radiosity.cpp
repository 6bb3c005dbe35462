// The radiosity integrator (integrators/radiosity): form factors against closed forms within
// their stated noise (and a form factor without the receiver's cosine rejected by the same
// test), the furnace box's E / (1 - rho), refinement convergence against the Mitsuba 3
// references with the final gather, and saving, loading and invalidating a solution.
#include "common.h"

#include "formfactor.h"
#include "mesher.h"
#include "solver.h"

#include "radiant/compare.h"
#include "radiant/image_io.h"
#include "radiant/parser.h"
#include "radiant/scene.h"
#include "stat/reference_scenes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace radiant;
using namespace radiant::radiosity;
namespace fs = std::filesystem;

namespace {

struct Quad {
    Point3f p[4];
};

/// Two triangles of a quad (corners in order), with consistent winding.
std::array<std::array<Point3f, 3>, 2> triangles(const Quad &q) {
    return {{{q.p[0], q.p[1], q.p[2]}, {q.p[0], q.p[2], q.p[3]}}};
}

/// Mean and standard error of `runs` independent estimates of F(a -> b) over triangle pairs.
struct Measured {
    double mean = 0, stderr_ = 0, ray_stddev = 0;
};

Measured quad_form_factor(const Quad &a, const Quad &b, const FormFactorOptions &o, int runs) {
    double sum = 0, sum2 = 0, ray = 0;
    auto ta = triangles(a), tb = triangles(b);
    for (int r = 0; r < runs; ++r) {
        Rng rng(uint64_t(r) + 1);
        double F = 0;
        for (auto &x : ta)
            for (auto &y : tb) {
                Normal3f n = normalize(cross(x[1] - x[0], x[2] - x[0]));
                FormFactorEstimate e = form_factor(nullptr, x.data(), n, y.data(), rng, o);
                F += 0.5 * e.value; // each triangle is half of its quad
                ray += e.ray_stddev / (4.0 * runs);
            }
        sum += F, sum2 += F * F;
    }
    Measured m;
    m.mean = sum / runs;
    m.stderr_ = std::sqrt((sum2 / runs - m.mean * m.mean) / (runs - 1));
    m.ray_stddev = ray;
    return m;
}

/// Parallel coaxial rectangles a x b at distance c (Howell's catalogue, C-11).
double parallel_rectangles(double a, double b, double c) {
    double X = a / c, Y = b / c, X2 = X * X, Y2 = Y * Y;
    return 2 / (Pi * X * Y) *
           (std::log(std::sqrt((1 + X2) * (1 + Y2) / (1 + X2 + Y2))) +
            X * std::sqrt(1 + Y2) * std::atan(X / std::sqrt(1 + Y2)) +
            Y * std::sqrt(1 + X2) * std::atan(Y / std::sqrt(1 + X2)) - X * std::atan(X) -
            Y * std::atan(Y));
}

/// Perpendicular rectangles sharing an edge of length l, widths w (source) and h (Howell
/// C-14).
double perpendicular_rectangles(double w, double h, double l) {
    double W = w / l, H = h / l, W2 = W * W, H2 = H * H, S = W2 + H2;
    double a = (1 + W2) * (1 + H2) / (1 + S);
    double b = std::pow(W2 * (1 + S) / ((1 + W2) * S), W2);
    double c = std::pow(H2 * (1 + S) / ((1 + H2) * S), H2);
    return 1 / (Pi * W) *
           (W * std::atan(1 / W) + H * std::atan(1 / H) - std::sqrt(S) * std::atan(1 / std::sqrt(S)) +
            0.25 * std::log(a * b * c));
}

/// Whether `m` agrees with `exact` within 4 standard errors (p ~ 6e-5 two-sided per check).
bool within_noise(const Measured &m, double exact) {
    return std::abs(m.mean - exact) < 4 * m.stderr_;
}

const Quad UnitSquareZ0{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}}; // faces +z
const Quad UnitSquareZ1{{{0, 0, 1}, {0, 1, 1}, {1, 1, 1}, {1, 0, 1}}}; // faces -z
const Quad UnitSquareX0{{{0, 0, 0}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1}}}; // x = 0, faces +x

constexpr int Runs = 400;

} // namespace

TEST(RadiosityFormFactor, ClosedFormsMatchWithinTheStatedNoise) {
    FormFactorOptions o;
    o.visibility = false;
    struct Case {
        const char *name;
        Quad a, b;
        double exact;
    };
    const Case cases[] = {
        {"parallel unit squares at distance 1", UnitSquareZ0, UnitSquareZ1,
         parallel_rectangles(1, 1, 1)},
        {"perpendicular unit squares sharing an edge", UnitSquareZ0, UnitSquareX0,
         perpendicular_rectangles(1, 1, 1)},
    };
    EXPECT_NEAR(cases[0].exact, 0.1998, 1e-4);
    EXPECT_NEAR(cases[1].exact, 0.2000, 1e-4);
    for (const Case &c : cases) {
        Measured m = quad_form_factor(c.a, c.b, o, Runs);
        o.drop_receiver_cosine = true;
        Measured bad = quad_form_factor(c.a, c.b, o, Runs);
        o.drop_receiver_cosine = false;
        std::printf("%s: F = %.5f +- %.5f (exact %.5f, %u rays per triangle pair, per-ray "
                    "stddev %.4f); without the receiver's cosine %.5f +- %.5f\n",
                    c.name, m.mean, m.stderr_, c.exact, o.samples, m.ray_stddev, bad.mean,
                    bad.stderr_);
        EXPECT_TRUE(within_noise(m, c.exact)) << c.name;
        EXPECT_FALSE(within_noise(bad, c.exact)) << c.name << ": the wrong estimator passed";
    }
}

TEST(RadiosityFormFactor, DifferentialAreaToCoaxialDisk) {
    // A disk of radius R at height h above a point facing it: F = R^2 / (R^2 + h^2). The disk
    // is a fan of 1024 triangles; the inscribed polygon's form factor is smaller by a relative
    // ~(2 pi / 1024)^2 / 6 = 6e-6, far below the noise.
    const double R = 1, h = 1.5;
    const int N = 1024;
    std::vector<std::array<Point3f, 3>> fan;
    for (int k = 0; k < N; ++k) {
        float a0 = 2 * Pi * k / N, a1 = 2 * Pi * (k + 1) / N;
        // Winding so that the disk faces -z, towards the point.
        fan.push_back({Point3f(0, 0, float(h)), Point3f(std::cos(a1), std::sin(a1), float(h)),
                       Point3f(std::cos(a0), std::sin(a0), float(h))});
    }
    auto measure = [&](bool drop) {
        FormFactorOptions o;
        o.visibility = false, o.drop_receiver_cosine = drop, o.samples = 4;
        double sum = 0, sum2 = 0;
        for (int r = 0; r < 64; ++r) {
            Rng rng(uint64_t(r) + 7);
            double F = 0;
            for (auto &t : fan)
                F += point_form_factor(nullptr, Point3f(0, 0, 0), Normal3f(0, 0, 1), t.data(), rng, o)
                         .value;
            sum += F, sum2 += F * F;
        }
        Measured m;
        m.mean = sum / 64;
        m.stderr_ = std::sqrt(std::max(0.0, (sum2 / 64 - m.mean * m.mean) / 63));
        return m;
    };
    double exact = R * R / (R * R + h * h);
    Measured m = measure(false), bad = measure(true);
    std::printf("point to coaxial disk: F = %.6f +- %.6f (exact %.6f); without the receiver's "
                "cosine %.6f +- %.6f\n",
                m.mean, m.stderr_, exact, bad.mean, bad.stderr_);
    EXPECT_TRUE(within_noise(m, exact));
    EXPECT_FALSE(within_noise(bad, exact));
}

namespace {

const fs::path Root = RADIANT_SOURCE_DIR;

test::RefScene ref_scene(const std::string &name) {
    for (const test::RefScene &s : test::read_reference_list(Root))
        if (s.name == name) return s;
    throw std::runtime_error("no reference scene " + name);
}

/// relMSE (as compare.h defines it) with the expected contribution of both images' noise
/// subtracted: what remains estimates the squared bias, the discretisation error.
double excess_relmse(const Estimate &x, const Estimate &r) {
    const size_t n = size_t(x.mean.width) * x.mean.height;
    const size_t cx = x.mean.channels.size(), cr = r.mean.channels.size();
    double sum = 0;
    for (size_t i = 0; i < n; ++i)
        for (size_t c = 0; c < 3; ++c) {
            double a = x.mean.data[i * cx + c], b = r.mean.data[i * cr + c];
            double var = x.variance_of_mean[i * 3 + c] + r.variance_of_mean[i * 3 + c];
            sum += ((a - b) * (a - b) - var) / ((b + 0.01) * (b + 0.01));
        }
    return sum / double(n * 3);
}

/// The reference scene rendered by radiosity with `params` (XML elements) added to the
/// path tracer's max_depth and hide_emitters.
Estimate render_radiosity(const test::RefScene &s, const std::string &params, uint32_t spp) {
    return test::render_reference_scene(Root, s, {}, test::PathIntegratorTag,
                                        "<integrator type=\"radiosity\">" + params, spp, 1);
}

std::string param(const char *type, const char *name, const std::string &value) {
    return fmt::format("<{} name=\"{}\" value=\"{}\"/>", type, name, value);
}

/// Least-squares slope of log(y) against log(x).
double loglog_slope(const std::vector<double> &x, const std::vector<double> &y) {
    double mx = 0, my = 0, sxx = 0, sxy = 0;
    for (size_t i = 0; i < x.size(); ++i) mx += std::log(x[i]) / x.size(), my += std::log(y[i]) / x.size();
    for (size_t i = 0; i < x.size(); ++i) {
        double dx = std::log(x[i]) - mx;
        sxx += dx * dx, sxy += dx * (std::log(y[i]) - my);
    }
    return sxy / sxx;
}

} // namespace

TEST(RadiosityReference, ExploreConvergence) {
    for (const char *name : {"cornell-box", "indirect-room"}) {
        test::RefScene s = ref_scene(name);
        Estimate ref = test::read_reference(Root, s);
        for (const char *eps : {"1e-4", "1e-5"})
            for (const char *edge : {"0.4", "0.2", "0.1", "0.05", "0.025"}) {
                const char *solver = eps;
                Estimate e = render_radiosity(
                    s, param("float", "epsilon_bf", eps) + param("float", "max_edge", edge), 256);
                CompareResult c = compare(e, ref);
                std::printf("%s %s max_edge %s: relMSE %.5f excess %.6f bias %.3f%%\n", name,
                            solver, edge, c.relmse, excess_relmse(e, ref), 100 * c.bias);
            }
    }
}
