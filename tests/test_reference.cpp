// Reference tests: every scene of scenes/validation/list.txt rendered by the path tracer (by
// volpath for the !volpath scenes, which hold participating media, and by the integrator the
// scene names for the !own-integrator ones) passes `compare` against its Mitsuba 3
// reference, and the same comparison rejects three small, deliberate errors (asserted here,
// not through WILL_FAIL) and those its !reject= flags name. Scenes flagged !whitted, where
// Whitted's light transport equals the full one, are also rendered by `whitted`.
// Scenes marked !radiant-ref use models Mitsuba 3 lacks; their reference is radiant's own
// at many more samples, another seed and another estimator (tools/make_radiant_refs.sh), a
// self-consistency check. The scenes with a Mitsuba reference are also judged by Mitsuba's own
// render-test criterion (radiant/mitsuba_criterion.h) at the sample count that Mitsuba's test
// renders them at.
#include "common.h"
#include "radiant/compare.h"
#include "radiant/image_io.h"
#include "radiant/mitsuba_criterion.h"
#include "radiant/plugin_registry.h"
#include "radiant/scene.h"
#include "stat/reference_scenes.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using namespace radiant;

namespace radiant::test {
/// Parameterized tests print their scene by name.
void PrintTo(const RefScene &s, std::ostream *os) {
    *os << s.name;
}
} // namespace radiant::test

namespace {

constexpr uint32_t Spp = 1024;
const fs::path Root = RADIANT_SOURCE_DIR;

using test::RefScene;

std::vector<RefScene> read_list() {
    return test::read_reference_list(Root);
}

/// The scenes where Whitted ray tracing is exact (flag !whitted).
std::vector<RefScene> whitted_list() {
    std::vector<RefScene> list;
    for (const RefScene &s : read_list())
        if (s.flags.count("whitted")) list.push_back(s);
    return list;
}

const std::string &PathTag = test::PathIntegratorTag;

/// The scene rendered at the test's spp and seed, with `from` replaced by `to`.
Estimate render(const RefScene &s, const std::map<std::string, std::string> &defines = {},
                const std::string &from = {}, const std::string &to = {}) {
    return test::render_reference_scene(Root, s, defines, from, to, s.test_spp ? s.test_spp : Spp,
                                        1);
}

Estimate reference(const RefScene &s) {
    return test::read_reference(Root, s);
}

/// The scenes with a Mitsuba reference (not !radiant-ref).
std::vector<RefScene> mitsuba_list() {
    std::vector<RefScene> list;
    for (const RefScene &s : read_list())
        if (!s.flags.count("radiant-ref")) list.push_back(s);
    return list;
}

/// The suite compares many scenes; the significance of each comparison is Šidák-corrected over
/// them, so that the whole suite, not each scene, has a 1% chance of rejecting a correct
/// renderer. The power checks must reject at the same corrected level.
const CompareOptions &suite_options() {
    static const CompareOptions opts = [] {
        CompareOptions o;
        double comparisons = double(read_list().size() + whitted_list().size());
        o.alpha = 1 - std::pow(1 - 0.01, 1.0 / comparisons);
        return o;
    }();
    return opts;
}

class Reference : public ::testing::TestWithParam<RefScene> {};
class MitsubaCriterion : public ::testing::TestWithParam<RefScene> {};
class WhittedReference : public ::testing::TestWithParam<RefScene> {};

} // namespace

TEST_P(Reference, PathTracerMatchesMitsuba) {
    const RefScene &s = GetParam();
    if (s.flags.count("radiant-ref")) {
        // A radiant-made reference must be independent of the render it checks.
        Image ref = read_image((Root / "scenes/refs" / (s.name + ".exr")).string());
        EXPECT_NE(ref.metadata["radiant:seed"], "1") << s.name;
        EXPECT_GE(std::stoul(ref.metadata["radiant:spp"]), 8 * Spp) << s.name;
    }
    Estimate e = render(s);
    CompareResult r = compare(e, reference(s), suite_options());
    EXPECT_TRUE(r.passed()) << s.name << ": " << r.summary();
    std::printf("%s: %s\n", s.name.c_str(), r.summary().c_str());
    // Kept for inspection when a comparison fails.
    fs::path out = fs::path(RADIANT_TEST_OUTPUT) / "reference" / s.name;
    fs::create_directories(out);
    write_image(e.mean, out / "render.exr");
    write_image(r.p_values, out / "p_values.exr");
    write_image(r.difference, out / "difference.exr");
}

TEST_P(Reference, RejectsTwoPercentBias) {
    // Lights seen directly (where emitters are not hidden) are exact in both images; they
    // stay unscaled, so that they cannot decide the test.
    const RefScene &s = GetParam();
    Estimate e = render(s), ref = reference(s);
    for (size_t i = 0; i < e.mean.data.size(); ++i)
        if (ref.variance_of_mean[i] > 0) e.mean.data[i] *= 1.02f, e.variance_of_mean[i] *= 1.0404f;
    CompareResult r = compare(e, ref, suite_options());
    EXPECT_FALSE(r.passed()) << s.name << ": " << r.summary();
}

TEST_P(Reference, RejectsOneBounceLess) {
    const RefScene &s = GetParam();
    if (s.flags.count("own-integrator") && !s.defines.count("max_depth"))
        GTEST_SKIP() << "its integrator has no max_depth";
    ASSERT_TRUE(s.defines.count("max_depth")) << "list.txt must give max_depth for " << s.name;
    int depth = std::stoi(s.defines.at("max_depth"));
    CompareResult r = compare(render(s, {{"max_depth", std::to_string(depth - 1)}}), reference(s),
                              suite_options());
    EXPECT_FALSE(r.passed()) << s.name << ": " << r.summary();
}

TEST_P(Reference, RejectsNextEventEstimationWithoutMis) {
    const RefScene &s = GetParam();
    if (s.flags.count("mis-blind")) GTEST_SKIP() << "marked !mis-blind in list.txt";
    PluginRegistry::instance().set_search_path({RADIANT_TEST_PLUGINS "/broken"});
    std::string broken = fmt::format("<integrator type=\"{}_nomis\">", test::scene_integrator(s));
    CompareResult r =
        compare(render(s, {}, test::integrator_tag(s), broken), reference(s), suite_options());
    EXPECT_FALSE(r.passed()) << s.name << ": " << r.summary();
}

// !reject=PLUGIN:BROKEN: the scene's first PLUGIN is replaced by the test build BROKEN, a
// deliberate error that fits what the scene checks (a mesh's tangent turned by 90 degrees, a
// normal map's green channel flipped), and the comparison must reject it.
TEST_P(Reference, RejectsItsDeliberateErrors) {
    const RefScene &s = GetParam();
    std::vector<std::pair<std::string, std::string>> swaps;
    for (const std::string &f : s.flags)
        if (f.rfind("reject=", 0) == 0 && f.find(':') != std::string::npos)
            swaps.emplace_back(f.substr(7, f.find(':') - 7), f.substr(f.find(':') + 1));
    if (swaps.empty()) GTEST_SKIP() << "no !reject= in list.txt";
    PluginRegistry::instance().set_search_path({RADIANT_TEST_PLUGINS "/broken"});
    for (const auto &[plugin, broken] : swaps) {
        CompareResult r =
            compare(render(s, {}, "type=\"" + plugin + "\"", "type=\"" + broken + "\""),
                    reference(s), suite_options());
        EXPECT_FALSE(r.passed()) << s.name << " with " << broken << ": " << r.summary();
    }
}

/// Lines of a file under tests/data/mitsuba-criterion/ as name -> rest, '#' lines skipped.
std::map<std::string, std::string> read_table(const std::string &file) {
    std::ifstream in(Root / "tests/data/mitsuba-criterion" / file);
    std::map<std::string, std::string> table;
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream words(line);
        std::string name, rest;
        words >> name >> std::ws;
        std::getline(words, rest);
        table[name] = rest;
    }
    return table;
}

// Mitsuba's verdict as its test suite gives it (seed 0, the spp of a 2e6-sample budget, no
// correction over scenes). Where Mitsuba's own render passes (self-check.txt, made by
// tools/mitsuba_self_check.py), radiant's must too, or be listed with its reason in
// known-failures.txt (then it must still fail, so that a fix removes the line). Where
// Mitsuba's own render fails, radiant's share of passing pixel-channels may not fall below
// Mitsuba's by more than three standard deviations of the failure counts (as Poisson counts).
// The failing pair of test_compare's MitsubaCriterion tests shows the criterion can fail.
TEST_P(MitsubaCriterion, PassesMitsubasRenderTest) {
    const RefScene &s = GetParam();
    static const auto self = read_table("self-check.txt");
    static const auto known = read_table("known-failures.txt");
    const std::string ref_name = s.reference.empty() ? s.name : s.reference;
    Image ref = read_image((Root / "scenes/refs" / (ref_name + ".exr")).string());
    Image ref_var = read_image((Root / "scenes/refs" / (ref_name + "-var.exr")).string());
    const size_t pixels = size_t(ref.width) * ref.height;
    uint32_t spp = mitsuba_budget_spp(pixels);
    Estimate e = test::render_reference_scene(Root, s, {}, {}, {}, spp, 0, false);
    MitsubaVerdict v = mitsuba_criterion(e.mean, spp, ref, ref_var);
    std::printf("%s: %s\n", s.name.c_str(), v.summary().c_str());
    if (known.count(s.name)) {
        EXPECT_FALSE(v.passed) << s.name << " passes now: remove it from known-failures.txt";
        return;
    }
    auto it = self.find(ref_name);
    ASSERT_NE(it, self.end()) << "no Mitsuba self-check for " << s.name
                              << ": run tools/mitsuba_self_check.py";
    std::istringstream row(it->second);
    std::string verdict;
    double share = 0;
    row >> verdict >> share;
    if (verdict == "pass") {
        EXPECT_TRUE(v.passed) << s.name << ": " << v.summary();
        return;
    }
    const double n = 3.0 * double(pixels);
    double spread = std::sqrt((1 - v.pass_fraction) * n + (1 - share) * n) / n;
    EXPECT_GE(v.pass_fraction, share - 3 * spread)
        << s.name << ": " << v.summary() << "; Mitsuba's own render: " << share;
}

// Whitted's default min_weight (1e-3) leaves out the branches a sampled reference almost never
// draws (deep internal reflections, each about 4%); computed exactly, they are a non-zero mean
// where both renders of a path tracer have zero variance. The bias is below 0.1% of a pixel.
TEST_P(WhittedReference, WhittedMatchesMitsuba) {
    const RefScene &s = GetParam();
    CompareResult r = compare(render(s, {}, PathTag, "<integrator type=\"whitted\">"), reference(s),
                              suite_options());
    EXPECT_TRUE(r.passed()) << s.name << ": " << r.summary();
    std::printf("%s (whitted): %s\n", s.name.c_str(), r.summary().c_str());
}

TEST_P(WhittedReference, RejectsWhittedWithoutFresnelSplit) {
    const RefScene &s = GetParam();
    PluginRegistry::instance().set_search_path({RADIANT_TEST_PLUGINS "/broken"});
    CompareResult r = compare(render(s, {}, PathTag, "<integrator type=\"whitted_nofresnel\">"),
                              reference(s), suite_options());
    EXPECT_FALSE(r.passed()) << s.name << ": " << r.summary();
}

const auto SceneName = [](const auto &info) {
    std::string n = info.param.name;
    std::replace(n.begin(), n.end(), '-', '_');
    return n;
};
INSTANTIATE_TEST_SUITE_P(Scenes, Reference, ::testing::ValuesIn(read_list()), SceneName);
INSTANTIATE_TEST_SUITE_P(Scenes, MitsubaCriterion, ::testing::ValuesIn(mitsuba_list()), SceneName);
INSTANTIATE_TEST_SUITE_P(Scenes, WhittedReference, ::testing::ValuesIn(whitted_list()), SceneName);
