// Photon mapping (`photonmapper`, `sppm`): the photon record, kernels, k-d tree and photon
// tracing as units; both integrators against closed forms and the path tracer on small
// scenes, including the hard cases; determinism; and convergence against the Mitsuba 3
// references: SPPM's relMSE falls with passes (and the same check rejects a 10% kernel error
// and alpha = 1), Jensen's method stays under a bound at its defaults.
#include "common.h"
#include "kernels.h"
#include "photon_map.h"
#include "photons.h"
#include "radiant/compare.h"
#include "radiant/logging.h"
#include "radiant/plugin_registry.h"
#include "radiant/scene.h"
#include "stat/reference_scenes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>

namespace fs = std::filesystem;
using namespace radiant;
using namespace radiant::photon;

namespace {

const fs::path Root = RADIANT_SOURCE_DIR;

std::string sppm(int photons, const std::string &extra = {}) {
    return fmt::format(R"(<integrator type="sppm"><integer name="photon_count" value="{}"/>{}
                       </integrator>)",
                       photons, extra);
}

double image_mean(const Image &img) {
    double sum = 0;
    for (float v : img.data) sum += v;
    return sum / double(img.data.size());
}

/// The mean of the central 4x4 pixels.
double centre(const Image &img) {
    double sum = 0;
    for (int y = img.height / 2 - 2; y < img.height / 2 + 2; ++y)
        for (int x = img.width / 2 - 2; x < img.width / 2 + 2; ++x)
            for (int c = 0; c < 3; ++c) sum += img.pixel(x, y)[c] / 48;
    return sum;
}

bool all_finite_nonnegative(const Image &img) {
    for (float v : img.data)
        if (!std::isfinite(v) || v < 0) return false;
    return true;
}

Scene load(const std::string &xml) {
    return Scene(load_scene_string(xml));
}

} // namespace

// --- Units ---------------------------------------------------------------------------------

TEST(PhotonRecord, Is32BytesAndKeepsDirectionsAndNormals) {
    EXPECT_EQ(sizeof(PhotonRecord), 32u);
    std::mt19937 rng(1);
    std::normal_distribution<float> g;
    float worst_dir = 0, worst_normal = 0;
    for (int i = 0; i < 100000; ++i) {
        Vector3f d = normalize(Vector3f(g(rng), g(rng), g(rng)));
        if (i < 6) d = Vector3f(0.f), d[i % 3] = i < 3 ? 1.f : -1.f;
        worst_dir = std::max(worst_dir, norm(decode_direction(encode_direction(d)) - d));
        PhotonRecord r;
        r.normal = encode_normal(d);
        worst_normal = std::max(worst_normal, norm(r.surface_normal() - d));
    }
    EXPECT_LT(worst_dir, 1e-4f);
    // 8 bits per axis: only compared against a 0.5 cosine threshold.
    EXPECT_LT(worst_normal, 0.02f);
}

TEST(PhotonBatch, RecordCountsTravelCompactlyAndExactly) {
    // Runs of photons that stored nothing (a caustic map), counts above a varint byte, and a
    // trailing run, after bytes already packed.
    std::vector<uint64_t> ends;
    uint64_t total = 0;
    for (uint64_t j = 0; j < 20000; ++j) {
        if (j % 150 == 7) total += 1;
        if (j == 9000) total += 300;
        ends.push_back(total);
    }
    Bytes bytes;
    pack(bytes, std::vector<int>{1, 2, 3});
    pack_ends(bytes, ends.data(), ends.size());
    EXPECT_LT(bytes.size(), ends.size() / 20);
    size_t at = 0;
    EXPECT_EQ(unpack<int>(bytes, at), (std::vector<int>{1, 2, 3}));
    std::vector<uint64_t> back(ends.size(), 99);
    unpack_ends(bytes, at, back.data(), back.size());
    EXPECT_EQ(back, ends);
    EXPECT_EQ(at, bytes.size());
    std::vector<uint64_t> none(5, 0), none_back(5, 1);
    Bytes empty;
    pack_ends(empty, none.data(), none.size());
    at = 0;
    unpack_ends(empty, at, none_back.data(), none_back.size());
    EXPECT_EQ(none_back, none);
}

TEST(PhotonKernels, IntegrateToOneOverTheDisk) {
    // Midpoint rule over the radius: int_0^r k(d) 2 pi d dd.
    for (float r2 : {1e-4f, 1.f, 9.f}) {
        float r = std::sqrt(r2);
        for (auto kernel : {uniform_kernel, epanechnikov_kernel}) {
            double sum = 0;
            const int n = 20000;
            for (int i = 0; i < n; ++i) {
                double d = (i + 0.5) / n * r;
                sum += kernel(float(d * d), r2) * 2 * Pi * d * (r / n);
            }
            EXPECT_NEAR(sum, 1, 1e-4);
            EXPECT_EQ(kernel(r2 * 1.01f, r2), 0);
        }
    }
}

TEST(PhotonMap, NearestMatchesBruteForce) {
    std::mt19937 rng(2);
    std::uniform_real_distribution<float> u(0, 1);
    std::vector<PhotonRecord> records(5000);
    for (auto &r : records) r.p = Point3f(u(rng), u(rng), u(rng) * 0.1f);
    std::vector<PhotonRecord> copy = records;
    PhotonMap map(std::move(copy), 5000);
    EXPECT_GT(map.index_bytes(), 0u);
    EXPECT_EQ(map.record_bytes(), 5000 * 32u);
    std::vector<PhotonMap::Neighbour> found(50);
    for (int q = 0; q < 200; ++q) {
        Point3f p(u(rng), u(rng), 0.05f);
        float r2 = q % 2 ? 0.001f : 0.05f;
        size_t k = map.nearest(p, 50, r2, found.data());
        std::vector<float> d2;
        for (const auto &r : records)
            if (squared_norm(r.p - p) < r2) d2.push_back(squared_norm(r.p - p));
        std::sort(d2.begin(), d2.end());
        ASSERT_EQ(k, std::min<size_t>(50, d2.size()));
        for (size_t j = 0; j < k; ++j) EXPECT_FLOAT_EQ(found[j].d2, d2[j]);
    }
    EXPECT_EQ(map.nearest({0.5f, 0.5f, 0}, 10, 0, found.data()), 0u);
    PhotonMap empty({}, 0);
    EXPECT_EQ(empty.nearest({0, 0, 0}, 10, 1, found.data()), 0u);
}

// Emitted photons carry the emitters' power: on a closed diffuse-free view, the flux stored
// at first hits (depth 1) sums to the power reaching the surfaces. A unit sphere around a
// point light catches all of it; around an area light inside, the part leaving the light.
TEST(PhotonTracing, FirstHitsCarryTheEmittedPower) {
    const std::string enclosure = R"(<shape type="sphere"><float name="radius" value="3"/>
        <boolean name="flip_normals" value="true"/><bsdf type="diffuse"/></shape>)";
    struct Case {
        const char *name, *light;
        double power;
    };
    for (const Case &c : {
             Case{"point", R"(<emitter type="point"><rgb name="intensity" value="2"/></emitter>)",
                  4 * Pi * 2},
             Case{"spot", R"(<emitter type="spot"><rgb name="intensity" value="2"/>
                  <float name="cutoff_angle" value="30"/><float name="beam_width" value="30"/>
                  </emitter>)",
                  2 * Pi * (1 - std::cos(radians(30))) * 2},
             Case{"sphere area", R"(<shape type="sphere"><float name="radius" value="0.5"/>
                  <emitter type="area"><rgb name="radiance" value="1"/></emitter></shape>)",
                  Pi * 4 * Pi * 0.25},
         }) {
        SCOPED_TRACE(c.name);
        Scene scene = load(test::scene_xml(enclosure + c.light, 4, 1));
        EmitterTable table(scene);
        TraceOptions opts;
        opts.max_depth = 1;
        const uint64_t n = 200000;
        PhotonBatch batch = trace_photons(scene, table, opts, 0, n);
        double sum = 0;
        for (const auto &r : batch.records) {
            EXPECT_EQ(r.depth, 1);
            sum += r.power.mean();
        }
        EXPECT_EQ(batch.offsets.back(), batch.records.size());
        // The spot's smooth falloff has no closed form beyond the hard cone: 1%.
        EXPECT_NEAR(sum / n, c.power, 0.01 * c.power);
    }
}

TEST(PhotonTracing, DeterministicAndInIndexOrder) {
    Scene scene = load(test::scene_xml(
        R"(<shape type="sphere"><float name="radius" value="3"/><boolean name="flip_normals" value="true"/>
           <bsdf type="diffuse"/></shape>
           <emitter type="point"><rgb name="intensity" value="1"/></emitter>)",
        4, 1));
    EmitterTable table(scene);
    TraceOptions opts;
    PhotonBatch all = trace_photons(scene, table, opts, 0, 10000);
    // Photons 5000.. traced alone give the same records as within the whole batch.
    PhotonBatch tail = trace_photons(scene, table, opts, 5000, 5000);
    ASSERT_EQ(tail.records.size(), all.records.size() - all.offsets[5000]);
    for (size_t i = 0; i < tail.records.size(); ++i) {
        const PhotonRecord &a = tail.records[i], &b = all.records[all.offsets[5000] + i];
        ASSERT_EQ(a.p, b.p);
        ASSERT_EQ(a.power, b.power);
        ASSERT_EQ(a.depth, b.depth);
    }
}

// --- Both integrators on small scenes --------------------------------------------------------

namespace {

const char *LitSquare = R"(
    <shape type="rectangle"><bsdf type="diffuse"><rgb name="reflectance" value="0.6"/></bsdf></shape>
    <emitter type="point"><point name="position" value="0, 0, 2"/><rgb name="intensity" value="4"/></emitter>)";

const std::string Jensen = R"(<integrator type="photonmapper">
    <integer name="global_photons" value="100000"/><integer name="caustic_photons" value="20000"/>
    <integer name="direct_samples" value="4"/><integer name="gather_samples" value="8"/>
</integrator>)";

} // namespace

// Only delta lights: a point, a spot and a directional light over a diffuse square, where
// L = rho/pi E at the centre in closed form. SPPM gets all of it from photons (no emitter
// sampling), so this checks each light's photon power and direction, and the density
// estimate's normalisation; Jensen's method gets it by emitter sampling.
TEST(PhotonIntegrators, DeltaLightsOnADiffuseSquare) {
    const std::string square =
        R"(<shape type="rectangle"><bsdf type="diffuse"><rgb name="reflectance" value="0.6"/></bsdf></shape>)";
    struct Case {
        const char *name, *light;
        double irradiance;
    };
    for (const Case &c : {
             Case{"point", R"(<emitter type="point"><point name="position" value="0, 0, 2"/>
                  <rgb name="intensity" value="4"/></emitter>)",
                  1},
             Case{"spot", R"(<emitter type="spot"><rgb name="intensity" value="4"/>
                  <transform name="to_world"><lookat origin="0, 0, 2" target="0, 0, 0"/></transform>
                  </emitter>)",
                  1},
             Case{"directional",
                  R"(<emitter type="directional"><vector name="direction" value="0, 0, -1"/>
                  <rgb name="irradiance" value="2"/></emitter>)",
                  2},
         }) {
        SCOPED_TRACE(c.name);
        const double expected = 0.6 / Pi * c.irradiance;
        std::string body = square + c.light;
        Image img = test::render_string(test::scene_xml(body, 32, 32, sppm(50000)));
        EXPECT_NEAR(centre(img), expected, 0.02 * expected);
        Image pm = test::render_string(test::scene_xml(body, 32, 4, Jensen));
        EXPECT_NEAR(centre(pm), expected, 0.01 * expected);
    }
}

// Photons arriving on back faces: a light under a one-sided and under a two-sided diffuse
// square seen from above. Photons land on their undersides and must not show on top.
TEST(PhotonIntegrators, PhotonsOnBackFacesStayThere) {
    for (const char *bsdf :
         {R"(<bsdf type="diffuse"/>)", R"(<bsdf type="twosided"><bsdf type="diffuse"/></bsdf>)"}) {
        SCOPED_TRACE(bsdf);
        std::string body = fmt::format(R"(<shape type="rectangle"><transform name="to_world">
            <scale value="3"/></transform>{}</shape>
            <emitter type="point"><point name="position" value="0, 0, -0.5"/>
            <rgb name="intensity" value="4"/></emitter>)",
                                       bsdf);
        for (const std::string &integrator : {sppm(20000), Jensen}) {
            Image img = test::render_string(test::scene_xml(body, 16, 8, integrator));
            EXPECT_EQ(image_mean(img), 0) << integrator;
        }
    }
}

// A scene with no specular surface (the caustic map stays empty, and is not even shot for:
// 10^9 caustic photons wanted would not finish otherwise), against the path tracer.
TEST(PhotonMapper, NoSpecularSurfacesMatchesPath) {
    const std::string body = std::string(LitSquare) + R"(
        <shape type="rectangle"><transform name="to_world"><rotate y="1" angle="80"/>
            <translate x="-0.9"/></transform>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.3, 0.3"/></bsdf></shape>)";
    const std::string pm = R"(<integrator type="photonmapper">
        <integer name="global_photons" value="100000"/><integer name="caustic_photons" value="1000000000"/>
        <integer name="direct_samples" value="4"/><integer name="gather_samples" value="16"/>
        <integer name="max_depth" value="3"/></integrator>)";
    Image img = test::render_string(test::scene_xml(body, 16, 4, pm));
    Image ref = test::render_string(test::scene_xml(
        body, 16, 256,
        R"(<integrator type="path"><integer name="max_depth" value="3"/></integrator>)"));
    EXPECT_NEAR(image_mean(img), image_mean(ref), 0.02 * image_mean(ref));
}

// max_depth counts path segments from the camera to the light, as in `path` (Mitsuba 3):
// 2 is direct light only, 3 adds one bounce. Both photon integrators split the segments
// between the camera path and the photon path, and must match the path tracer at each.
TEST(PhotonIntegrators, MaxDepthMeansWhatItMeansForPath) {
    // A bright wall beside the lit square, facing the light and the square.
    const std::string body = std::string(LitSquare) + R"(
        <shape type="rectangle"><transform name="to_world"><rotate y="1" angle="70"/>
            <translate x="-0.9" z="0.3"/></transform>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.9"/></bsdf></shape>)";
    std::vector<double> path_means;
    for (int depth : {2, 3}) {
        SCOPED_TRACE(depth);
        std::string d = fmt::format(R"(<integer name="max_depth" value="{}"/>)", depth);
        double path = image_mean(test::render_string(
            test::scene_xml(body, 16, 256, "<integrator type=\"path\">" + d + "</integrator>")));
        double s = image_mean(test::render_string(test::scene_xml(
            body, 16, 32, sppm(160000, d + R"(<float name="initial_radius" value="0.03"/>)"))));
        double pm = image_mean(test::render_string(test::scene_xml(
            body, 16, 4,
            R"(<integrator type="photonmapper"><integer name="global_photons" value="100000"/>
               <integer name="gather_samples" value="16"/>)" +
                d + "</integrator>")));
        fmt::print("  max_depth {}: path {:.5f}, sppm {:.5f}, photonmapper {:.5f}\n", depth, path,
                   s, pm);
        // SPPM keeps some bias at the square's edges after 32 passes (-0.6%).
        EXPECT_NEAR(s, path, 0.03 * path);
        EXPECT_NEAR(pm, path, 0.02 * path);
        path_means.push_back(path);
    }
    // The bounce is worth more than the tolerances, so a depth off by one fails.
    EXPECT_GT(path_means[1], 1.08 * path_means[0]);
}

// A light inside glass: next-event estimation is blocked, so everything reaching the floor
// comes through the caustic map (Jensen) or photons (SPPM). Image means against the path
// tracer, which finds the light by BSDF sampling through the glass.
TEST(PhotonIntegrators, LightInsideGlassMatchesPath) {
    const std::string body = R"(
        <shape type="rectangle"><transform name="to_world"><scale value="2"/></transform>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.7"/></bsdf></shape>
        <shape type="sphere"><point name="center" value="0, 0, 0.8"/><float name="radius" value="0.5"/>
            <bsdf type="dielectric"/></shape>
        <shape type="sphere"><point name="center" value="0, 0, 0.8"/><float name="radius" value="0.3"/>
            <emitter type="area"><rgb name="radiance" value="2"/></emitter></shape>)";
    const std::string depth = R"(<integer name="max_depth" value="6"/>)";
    Image ref = test::render_string(
        test::scene_xml(body, 16, 4096, "<integrator type=\"path\">" + depth + "</integrator>"));
    Image s = test::render_string(test::scene_xml(body, 16, 32, sppm(40000, depth)));
    Image pm = test::render_string(test::scene_xml(
        body, 16, 4,
        R"(<integrator type="photonmapper"><integer name="caustic_photons" value="200000"/>
            <integer name="global_photons" value="100000"/><integer name="gather_samples" value="8"/>)" +
            depth + "</integrator>"));
    double r = image_mean(ref);
    fmt::print("  light in glass: path {:.5f}, sppm {:.5f}, photonmapper {:.5f}\n", r,
               image_mean(s), image_mean(pm));
    EXPECT_NEAR(image_mean(s), r, 0.03 * r);
    EXPECT_NEAR(image_mean(pm), r, 0.03 * r);
}

// Radii whose square underflows: SPPM starts at the smallest usable radius instead, and a
// photon map lookup finds nothing rather than dividing by zero.
TEST(PhotonIntegrators, RadiusThatWouldUnderflow) {
    Image s = test::render_string(test::scene_xml(
        LitSquare, 16, 4, sppm(1000, R"(<float name="initial_radius" value="1e-30"/>)")));
    EXPECT_TRUE(all_finite_nonnegative(s));
    Image pm = test::render_string(test::scene_xml(LitSquare, 16, 2, R"(
        <integrator type="photonmapper"><integer name="global_photons" value="1000"/>
        <float name="global_lookup_radius" value="1e-30"/><float name="caustic_lookup_radius" value="1e-30"/>
        <integer name="direct_samples" value="1"/><integer name="gather_samples" value="2"/></integrator>)"));
    EXPECT_TRUE(all_finite_nonnegative(pm));
    // Direct light alone is still there.
    EXPECT_GT(centre(pm), 0.1);
}

TEST(PhotonIntegrators, SameImageAtAnyThreadCount) {
    const std::string body = std::string(LitSquare) + R"(
        <shape type="sphere"><point name="center" value="0.3, 0, 0.5"/><float name="radius" value="0.3"/>
            <bsdf type="dielectric"/></shape>)";
    for (const std::string &integrator : {sppm(20000), Jensen}) {
        Image one = test::render_string(test::scene_xml(body, 16, 4, integrator), 1);
        Image two = test::render_string(test::scene_xml(body, 16, 4, integrator), 2);
        EXPECT_EQ(one.data, two.data) << integrator;
    }
}

TEST(PhotonIntegrators, RejectInvalidParameters) {
    for (
        const char *bad : {
            R"(<integrator type="sppm"><float name="alpha" value="0"/></integrator>)",
            R"(<integrator type="sppm"><float name="alpha" value="1.5"/></integrator>)",
            R"(<integrator type="sppm"><integer name="photon_count" value="0"/></integrator>)",
            R"(<integrator type="sppm"><float name="initial_radius" value="-1"/></integrator>)",
            R"(<integrator type="photonmapper"><integer name="lookup_size" value="0"/></integrator>)",
            R"(<integrator type="photonmapper"><float name="global_lookup_radius" value="0"/></integrator>)",
            R"(<integrator type="photonmapper"><integer name="max_depth" value="-2"/></integrator>)",
        }) {
        EXPECT_THROW(test::render_string(test::scene_xml(LitSquare, 4, 1, bad)), Error) << bad;
    }
}

// --- Convergence against the Mitsuba 3 references -------------------------------------------

namespace {

test::RefScene ref_scene(const std::string &name) {
    for (const test::RefScene &s : test::read_reference_list(Root))
        if (s.name == name) return s;
    throw Error("no reference scene " + name);
}

/// The scene rendered with its `path` integrator element replaced by `integrator` (an open
/// tag: the scene's own parameters, max_depth and hide_emitters, stay inside it).
Image render_with(const test::RefScene &s, const std::string &integrator, uint32_t spp,
                  uint32_t seed) {
    std::ifstream in(Root / s.file);
    std::string xml((std::istreambuf_iterator<char>(in)), {});
    size_t pos = xml.find(test::PathIntegratorTag);
    if (pos == std::string::npos) throw Error(s.file + " has no path integrator");
    xml.replace(pos, test::PathIntegratorTag.size(), integrator);
    ParserOptions opts;
    opts.defines = s.defines;
    opts.spp = spp, opts.seed = seed;
    Scene scene(load_scene_string(xml, opts, s.file, (Root / s.file).parent_path()));
    scene.integrator().preprocess(scene, {});
    scene.integrator().render(scene, {});
    return scene.sensor().film().develop();
}

struct Convergence {
    std::vector<uint32_t> passes;
    std::vector<double> relmse;
    double slope = 0;
    std::string str() const {
        std::string s;
        for (size_t i = 0; i < passes.size(); ++i)
            s += fmt::format("{}:{:.3g} ", passes[i], relmse[i]);
        return s + fmt::format("slope {:.3f}", slope);
    }
};

/// relMSE (reference variance subtracted) after 4, 8, ..., 64 passes, and the log-log slope.
Convergence sppm_convergence(const std::string &scene, const std::string &plugin,
                             const std::string &params, uint32_t last) {
    test::RefScene s = ref_scene(scene);
    Estimate ref = test::read_reference(Root, s);
    Convergence c;
    for (uint32_t passes = 4, seed = 1; passes <= last; passes *= 2, ++seed) {
        std::string tag = fmt::format("<integrator type=\"{}\">{}", plugin, params);
        c.passes.push_back(passes);
        c.relmse.push_back(relmse_corrected(render_with(s, tag, passes, seed), ref));
    }
    double sx = 0, sy = 0, sxx = 0, sxy = 0, n = double(c.passes.size());
    for (size_t i = 0; i < c.passes.size(); ++i) {
        double x = std::log(double(c.passes[i])), y = std::log(std::max(c.relmse[i], 1e-12));
        sx += x, sy += y, sxx += x * x, sxy += x * y;
    }
    c.slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    return c;
}

/// Convergence: slope <= -0.4 over the four doublings and the last error under
/// `bound` (set at most 1.5x the value measured with the correct integrator).
bool converges(const Convergence &c, double bound) {
    return c.slope <= -0.4 && c.relmse.back() < bound;
}

struct ConvergenceCase {
    const char *scene;
    std::string params;
    double bound;
    uint32_t last_passes;
};

void check_sppm_convergence(const ConvergenceCase &k) {
    Convergence good = sppm_convergence(k.scene, "sppm", k.params, k.last_passes);
    fmt::print("  [sppm {}] {}, bound {}\n", k.scene, good.str(), k.bound);
    EXPECT_TRUE(converges(good, k.bound)) << good.str();
    // The same check must reject a kernel normalised 10% too large, and alpha = 1 (the radius
    // never shrinks, so the bias stays).
    PluginRegistry::instance().set_search_path({RADIANT_TEST_PLUGINS "/broken"});
    Convergence bad_kernel = sppm_convergence(k.scene, "sppm_badkernel", k.params, k.last_passes);
    PluginRegistry::instance().set_search_path({});
    fmt::print("  [sppm_badkernel {}] {}\n", k.scene, bad_kernel.str());
    EXPECT_FALSE(converges(bad_kernel, k.bound)) << bad_kernel.str();
    Convergence alpha1 = sppm_convergence(
        k.scene, "sppm", k.params + R"(<float name="alpha" value="1"/>)", k.last_passes);
    fmt::print("  [sppm alpha=1 {}] {}\n", k.scene, alpha1.str());
    EXPECT_FALSE(converges(alpha1, k.bound)) << alpha1.str();
}

} // namespace

TEST(SPPMConvergence, CornellBox) {
    check_sppm_convergence(
        {"cornell-box",
         R"(<integer name="photon_count" value="20000"/><float name="initial_radius" value="0.06"/>)",
         0.0046, 128});
}

TEST(SPPMConvergence, Caustic) {
    check_sppm_convergence(
        {"caustic",
         R"(<integer name="photon_count" value="20000"/><float name="initial_radius" value="0.2"/>)",
         0.0219, 64});
}

TEST(PhotonMapperConvergence, CornellBoxAtDefaults) {
    test::RefScene s = ref_scene("cornell-box");
    Estimate ref = test::read_reference(Root, s);
    double err = relmse_corrected(render_with(s, R"(<integrator type="photonmapper">)", 4, 1), ref);
    fmt::print("  [photonmapper cornell-box] relMSE {:.4g}\n", err);
    EXPECT_LT(err, 0.011);
}
