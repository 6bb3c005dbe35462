// `radiant test-plugin` on every built-in plugin, one test each (as tests/test_hard.cpp runs
// every integrator): it must pass, with the parameters tests/test_plugin_cases.txt gives it,
// or end in the refusal that file lists for the plugin or its kind. A table in which no check
// passed is a failure, and the furnace check of an integrator that does not render per sample is
// shown to reject sppm made 0.5% too bright.
#include "common.h"
#include "radiant/plugin_registry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using namespace radiant;

namespace {

struct Plugin {
    std::string name, kind;
};

void PrintTo(const Plugin &p, std::ostream *os) {
    *os << p.name << " <" << p.kind << ">";
}

std::vector<Plugin> all_plugins() {
    std::vector<Plugin> out;
    for (const PluginInfo &p : PluginRegistry::instance().list_all())
        out.push_back({p.name, kind_tag(p.kind)});
    std::sort(out.begin(), out.end(),
              [](const Plugin &a, const Plugin &b) { return a.name < b.name; });
    return out;
}

/// What tests/test_plugin_cases.txt says of `p`: its parameters, and the text that
/// test-plugin's output must hold when it is refused (exit status 1; from the line naming the
/// plugin or, failing that, its <kind>; empty when it must pass).
struct Case {
    std::string params, refusal;
};

Case listed(const Plugin &p) {
    std::ifstream in(fs::path(RADIANT_SOURCE_DIR) / "tests" / "test_plugin_cases.txt");
    std::string line, by_kind;
    Case c;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream ss(line);
        std::string what, who, text;
        ss >> what >> who;
        std::getline(ss >> std::ws, text);
        if (what == "params" && who == p.name) c.params = text;
        if (what == "refuse" && who == p.name) c.refusal = text;
        if (what == "refuse" && who == "<" + p.kind + ">") by_kind = text;
    }
    if (c.refusal.empty()) c.refusal = by_kind;
    for (size_t at; (at = c.params.find("$SOURCE")) != std::string::npos;)
        c.params.replace(at, 7, RADIANT_SOURCE_DIR);
    return c;
}

class TestPlugin : public ::testing::TestWithParam<Plugin> {};

} // namespace

TEST_P(TestPlugin, PassesOrIsRefusedAsListed) {
    const Plugin &p = GetParam();
    // The reference scenes are the reference tests' (tests/test_reference.cpp).
    Case c = listed(p);
    std::string args = "test-plugin " + p.name + " --reference-spp 0";
    if (!c.params.empty()) args += " --params '" + c.params + "'";
    test::RunResult r = test::run_radiant(args);
    const std::string &refusal = c.refusal;
    if (refusal.empty()) {
        EXPECT_EQ(r.exit_code, 0) << r.output;
        EXPECT_NE(r.output.find(" 0 failed, "), std::string::npos) << r.output;
        return;
    }
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find(refusal), std::string::npos)
        << "test_plugin_cases.txt expects: " << refusal << "\n"
        << r.output;
}

INSTANTIATE_TEST_SUITE_P(Plugins, TestPlugin, ::testing::ValuesIn(all_plugins()),
                         [](const auto &info) { return info.param.name; });

TEST(TestPluginVerdict, NoPassedCheckIsAFailure) {
    using test::CheckResult;
    EXPECT_FALSE(test::summarise({}).ok());
    EXPECT_FALSE(test::summarise({{"a", "skip", ""}, {"b", "info", ""}}).ok());
    EXPECT_TRUE(test::summarise({{"a", "skip", ""}, {"b", "pass", ""}}).ok());
    EXPECT_FALSE(test::summarise({{"a", "FAIL", ""}, {"b", "pass", ""}}).ok());
}

namespace {

/// test-plugin's table for a deliberately broken build of tests/plugins/broken, printed.
std::vector<test::CheckResult> check_broken(const std::string &name, const std::string &params) {
    PluginRegistry::instance().set_search_path({RADIANT_TEST_PLUGINS "/broken"});
    test::PluginCheckOptions o;
    o.reference_spp = 0;
    o.params = params;
    std::vector<test::CheckResult> results = test::check_plugin(name, o);
    PluginRegistry::instance().set_search_path({});
    for (const test::CheckResult &r : results)
        std::printf("  %-55s %-5s %s\n", r.name.c_str(), r.status.c_str(), r.value.c_str());
    return results;
}

void expect_closed_furnace_fails(const std::vector<test::CheckResult> &results) {
    bool closed = false;
    for (const test::CheckResult &r : results) {
        if (r.name.rfind("furnace: inside an emitting sphere", 0) != 0) continue;
        closed = true;
        EXPECT_EQ(r.status, "FAIL") << r.name << ": " << r.value;
    }
    EXPECT_TRUE(closed);
    EXPECT_FALSE(test::summarise(results).ok());
}

} // namespace

TEST(TestPluginVerdict, FurnaceRejectsSppmHalfAPercentBright) {
    // sppm_kernel1pct: the density kernel 1% too large, which makes the closed sphere (half its
    // radiance is emission seen directly) 0.5% bright and the convex one (lit by photons only)
    // 1% bright. At the suite's budget the closed furnace rejects it (measured t = 8.4); the
    // convex one, four times noisier per run, has little power against 1% alone (t = 2.1) and
    // is only reported here.
    // The budget the suite checks sppm at (tests/test_plugin_cases.txt).
    const std::string params = listed({"sppm", "integrator"}).params;
    ASSERT_FALSE(params.empty());
    expect_closed_furnace_fails(check_broken("sppm_kernel1pct", params));
}

TEST(TestPluginVerdict, FurnaceRejectsPhotonmapperAQuarterPercentBright) {
    // photonmapper_kernel1pct: its density kernel 1% too large, which makes the closed sphere
    // (a quarter of its radiance read from the photon map) 0.25% bright. Every sample of a
    // render shares one photon map, so only the spread of independent renders measures its
    // error; the convex sphere's gathers escape to the sky and see no photons. Fewer direct
    // and gather samples per pixel sample: the render takes a quarter of the time, and the
    // error stays far beyond the noise (measured t = 45; 99 at the defaults).
    expect_closed_furnace_fails(check_broken(
        "photonmapper_kernel1pct",
        R"(<integer name="direct_samples" value="4"/><integer name="gather_samples" value="8"/>)"));
}

TEST(TestPluginVerdict, WhiteFurnaceRejectsATransmissionGain) {
    // roughdielectric_gain1pct: transmission 1% too strong in both modes. The bound is on
    // energy (radiance-mode refractions' 1/eta^2 undone), and from the air side, where most
    // light is transmitted, that gain takes the albedo over 1 (the correct plugin's is 1.0000
    // at cos 0.656 and 0.658); every other check must still pass.
    int furnace_failures = 0;
    for (const test::CheckResult &r : check_broken("roughdielectric_gain1pct", "")) {
        if (r.status != "FAIL") continue;
        EXPECT_EQ(r.name.rfind("white furnace: albedo <= 1, cos(theta_i) +", 0), 0u) << r.name;
        ++furnace_failures;
    }
    EXPECT_GE(furnace_failures, 2);
}
