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
           (W * std::atan(1 / W) + H * std::atan(1 / H) -
            std::sqrt(S) * std::atan(1 / std::sqrt(S)) + 0.25 * std::log(a * b * c));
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
                F += point_form_factor(nullptr, Point3f(0, 0, 0), Normal3f(0, 0, 1), t.data(), rng,
                                       o)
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

/// Patches of the uniform mesh at `max_edge` (the finest the hierarchical solver may use).
size_t uniform_patches(const test::RefScene &s, float max_edge) {
    ParserOptions opts;
    opts.defines = s.defines;
    Scene scene(load_scene_file(Root / s.file, opts));
    PatchMesh mesh(scene, max_edge);
    mesh.subdivide_uniformly();
    return mesh.leaves().size();
}

/// Least-squares slope of log(y) against log(x).
double loglog_slope(const std::vector<double> &x, const std::vector<double> &y) {
    double mx = 0, my = 0, sxx = 0, sxy = 0;
    for (size_t i = 0; i < x.size(); ++i)
        mx += std::log(x[i]) / x.size(), my += std::log(y[i]) / x.size();
    for (size_t i = 0; i < x.size(); ++i) {
        double dx = std::log(x[i]) - mx;
        sxx += dx * dx, sxy += dx * (std::log(y[i]) - my);
    }
    return sxy / sxx;
}

} // namespace

// relMSE at 256 spp against the Mitsuba references (the list's overrides, max_depth=6 with
// radiosity's bounce limit of the same meaning) for max_edge 0.4, 0.2, 0.1 (four halvings
// of the patch area) and at the defaults (max_edge 0.05, epsilon_bf 1e-4). The bounds are 1.5x
// the values measured when this test was written (docs/validation.md).
TEST(RadiosityReference, RelMSEFallsWithRefinementAndStaysUnderTheBoundAtTheDefaults) {
    struct Case {
        const char *name;
        double bound;
    };
    for (const Case &c :
         {Case{"cornell-box", 1.5 * 0.00223}, Case{"indirect-room", 1.5 * 0.0941}}) {
        test::RefScene s = ref_scene(c.name);
        Estimate ref = test::read_reference(Root, s);
        std::vector<double> patches, err;
        for (const char *edge : {"0.4", "0.2", "0.1"}) {
            Estimate e = render_radiosity(s, param("float", "max_edge", edge), 256);
            patches.push_back(double(uniform_patches(s, std::stof(edge))));
            err.push_back(compare(e, ref).relmse);
            std::printf("%s max_edge %s: %.0f patches, relMSE %.5f (noise removed %.6f)\n", c.name,
                        edge, patches.back(), err.back(), excess_relmse(e, ref));
        }
        double slope = loglog_slope(patches, err);
        Estimate d = render_radiosity(s, "", 256);
        double at_defaults = compare(d, ref).relmse;
        std::printf("%s: log-log slope of relMSE against patches %.3f; at the defaults relMSE "
                    "%.5f (bound %.5f)\n",
                    c.name, slope, at_defaults, c.bound);
        EXPECT_LE(slope, -0.3) << c.name;
        EXPECT_LT(at_defaults, c.bound) << c.name;
    }
}

// The shooting solvers on the coarsest mesh agree with the hierarchical solver there (relMSE
// 0.0110; bounds 1.5x each one's measured value, 0.0111 and 0.0105).
TEST(RadiosityReference, ShootingSolversOnACoarseMesh) {
    test::RefScene s = ref_scene("cornell-box");
    Estimate ref = test::read_reference(Root, s);
    for (auto [solver, measured] : {std::pair{"progressive", 0.0111}, {"stochastic", 0.0105}}) {
        Estimate e = render_radiosity(
            s, param("string", "solver", solver) + param("float", "max_edge", "0.4"), 256);
        double err = compare(e, ref).relmse;
        std::printf("cornell-box, %s, max_edge 0.4: relMSE %.5f\n", solver, err);
        EXPECT_LT(err, 1.5 * measured) << solver;
    }
}

// Radiosity's max_depth keeps the path tracer's meaning; solving all bounces against the
// depth-6 reference leaves a measurable excess that a bounce limit removes.
TEST(RadiosityReference, BounceLimitMatchesThePathTracersMaxDepth) {
    test::RefScene s = ref_scene("cornell-box");
    Estimate ref = test::read_reference(Root, s);
    Estimate limited = render_radiosity(s, "", 256);
    Estimate all =
        test::render_reference_scene(Root, s, {{"max_depth", "-1"}}, test::PathIntegratorTag,
                                     "<integrator type=\"radiosity\">", 256, 1);
    CompareResult a = compare(limited, ref), b = compare(all, ref);
    std::printf("cornell-box: max_depth 6 bias %.3f%% +- %.3f%%, all bounces bias %.3f%% +- "
                "%.3f%%\n",
                100 * a.bias, 100 * a.bias_stderr, 100 * b.bias, 100 * b.bias_stderr);
    EXPECT_GT(b.bias, a.bias + 4 * b.bias_stderr);
}

namespace {

/// A 16x16 box-filtered camera with a 60-degree view from `eye` towards `target`.
std::string small_sensor(const std::string &eye, const std::string &target, int spp) {
    return fmt::format(R"(<sensor type="perspective">
        <float name="fov" value="60"/>
        <transform name="to_world"><lookat origin="{}" target="{}" up="0, 1, 0"/></transform>
        <film type="hdrfilm"><integer name="width" value="16"/><integer name="height" value="16"/>
            <rfilter type="box"/></film>
        <sampler type="independent"><integer name="sample_count" value="{}"/></sampler>
    </sensor>)",
                       eye, target, spp);
}

/// A closed box (the inside of a cube) that emits radiance Le everywhere and reflects rho.
std::string furnace_box(float rho, float Le, const std::string &integrator) {
    return fmt::format(R"(<scene version="3.0.0">
    {}
    {}
    <shape type="cube"><boolean name="flip_normals" value="true"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="{}"/></bsdf>
        <emitter type="area"><rgb name="radiance" value="{}"/></emitter>
    </shape>
</scene>)",
                       integrator, small_sensor("0, 0, 0", "0, 0, -1", 64), rho, Le);
}

} // namespace

TEST(RadiosityFurnace, ClosedBoxReachesEOverOneMinusRho) {
    // Every patch emits E = pi Le and sees only the box, so B = E / (1 - rho) everywhere.
    const float rho = 0.6f, Le = 1;
    const double B = Pi * Le / (1 - rho);
    Scene scene(load_scene_string(furnace_box(rho, Le, "<integrator type=\"path\"/>")));
    for (std::string solver : {"progressive", "hierarchical", "stochastic"}) {
        PatchMesh mesh(scene, 0.6f);
        SolveOptions o;
        o.residual = 1e-5;
        o.ff.samples = 256;
        // Stochastic Jacobi's rays sample the form factors: 65536 per patch at first.
        o.rays_per_patch = 1 << 16;
        SolveStats st = solver == "progressive"  ? solve_progressive(scene, mesh, o)
                        : solver == "stochastic" ? solve_stochastic(scene, mesh, o)
                                                 : solve_hierarchical(scene, mesh, o);
        double worst = 0, mean = 0, area = 0;
        for (uint32_t l : mesh.leaves()) {
            const Element &e = mesh.elements()[l];
            worst = std::max(worst, std::abs(e.B.mean() / B - 1));
            mean += e.B.mean() * e.area, area += e.area;
        }
        mean /= area;
        std::printf("%s: %zu patches, residual %.1e, mean B / (E / (1 - rho)) - 1 = %.2e, worst "
                    "patch %.2e\n",
                    solver.c_str(), st.patches, st.residual, mean / B - 1, worst);
        // A form factor between patches sharing an edge scatters by 0.08 / sqrt(rays) per
        // ray (RadiosityFormFactor), and rho / (1 - rho) = 1.5 amplifies a patch's row sum.
        EXPECT_NEAR(mean / B, 1, 2e-3) << solver;
        EXPECT_LT(worst, 1e-2) << solver;
    }
    // The displays show radiance B / pi.
    for (const char *display : {"gather", "direct"}) {
        Image img = test::render_string(furnace_box(
            rho, Le,
            fmt::format(R"(<integrator type="radiosity"><string name="display" value="{}"/>
                <float name="max_edge" value="0.3"/><float name="residual" value="1e-5"/></integrator>)",
                        display)));
        double sum = 0;
        for (float v : img.data) sum += v;
        sum /= img.data.size();
        EXPECT_NEAR(sum, B / Pi, 1e-2 * B / Pi) << display;
    }
}

namespace {

/// A small lit room whose solution file, camera and wall colour are -D parameters.
const std::string SolutionScene = std::string(R"(<scene version="3.0.0">
    <default name="save" value=""/>
    <default name="load" value=""/>
    <default name="eye" value="0, 1, 3"/>
    <default name="wall" value="0.7"/>
    <integrator type="radiosity">
        <string name="save_solution" value="$save"/>
        <string name="load_solution" value="$load"/>
        <float name="max_edge" value="0.2"/>
    </integrator>
    )") + small_sensor("$eye", "0, 1, 0", 16) +
                                  R"(
    <shape type="cube"><transform name="to_world"><translate y="1"/></transform>
        <boolean name="flip_normals" value="true"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="$wall"/></bsdf></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.3"/><rotate x="1" angle="90"/>
        <translate y="1.99"/></transform>
        <emitter type="area"><rgb name="radiance" value="10"/></emitter></shape>
</scene>)";

} // namespace

TEST(RadiositySolution, SavedSolutionRendersOtherCamerasAndAChangedSceneIsRefused) {
    std::string scene = test::write_temp("room.xml", SolutionScene);
    std::string dir = fs::path(scene).parent_path().string();
    std::string sol = dir + "/room.radsol";
    auto render = [&](const std::string &defines, const std::string &out) {
        return test::run_radiant("render " + scene + " " + defines + " -o " + dir + "/" + out);
    };
    test::RunResult solved = render("-D save=" + sol, "solved.exr");
    ASSERT_EQ(solved.exit_code, 0) << solved.output;
    EXPECT_NE(solved.output.find("radiosity (hierarchical)"), std::string::npos);
    ASSERT_TRUE(fs::exists(sol));

    // The same view from the file is the same image; another camera renders without solving.
    test::RunResult same = render("-D load=" + sol, "loaded.exr");
    ASSERT_EQ(same.exit_code, 0) << same.output;
    EXPECT_NE(same.output.find("not solving"), std::string::npos) << same.output;
    EXPECT_EQ(same.output.find("radiosity (hierarchical)"), std::string::npos);
    Image a = read_image(dir + "/solved.exr"), b = read_image(dir + "/loaded.exr");
    EXPECT_EQ(a.data, b.data);
    test::RunResult moved = render("-D load=" + sol + " -D eye=0.5,0.5,2.5", "moved.exr");
    EXPECT_EQ(moved.exit_code, 0) << moved.output;
    EXPECT_NE(moved.output.find("not solving"), std::string::npos) << moved.output;

    // A changed material invalidates the file, with an error that says so.
    test::RunResult changed = render("-D load=" + sol + " -D wall=0.5", "changed.exr");
    EXPECT_NE(changed.exit_code, 0);
    EXPECT_NE(changed.output.find("was solved for a different scene"), std::string::npos)
        << changed.output;
}

TEST(RadiosityErrors, NonAreaEmittersAreRefusedAndNonDiffuseBSDFsWarn) {
    const std::string point = test::scene_xml(
        R"(<shape type="rectangle"/><emitter type="point"><point name="position" value="0, 0, 1"/></emitter>)",
        8, 1, "<integrator type=\"radiosity\"/>");
    try {
        test::render_string(point);
        FAIL() << "a point light was accepted";
    } catch (const std::exception &e) {
        EXPECT_NE(std::string(e.what()).find("only area lights"), std::string::npos) << e.what();
    }
    std::string metal = test::write_temp(
        "metal.xml",
        test::scene_xml(R"(<shape type="rectangle"><bsdf type="roughconductor"/></shape>
            <shape type="rectangle"><transform name="to_world"><translate z="1"/><rotate x="1" angle="180"/></transform>
            <emitter type="area"><rgb name="radiance" value="1"/></emitter></shape>)",
                        8, 1, "<integrator type=\"radiosity\"/>"));
    test::RunResult r = test::run_radiant("render " + metal + " -o " +
                                          (fs::path(metal).parent_path() / "metal.exr").string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("BSDF 'roughconductor' is not diffuse"), std::string::npos) << r.output;
}
