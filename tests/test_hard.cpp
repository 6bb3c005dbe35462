// Hard cases (tests/hard/*.xml): every integrator plugin found renders every scene without a
// NaN, infinite or negative pixel, or refuses it with the error tests/hard/refusals.txt names.
// A new integrator is picked up by this test without being named here.
#include "common.h"
#include "radiant/integrator.h"
#include "radiant/plugin_registry.h"
#include "radiant/scene.h"
#include "radiant/sensor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using namespace radiant;

namespace {

const fs::path HardDir = fs::path(RADIANT_SOURCE_DIR) / "tests" / "hard";

struct HardCase {
    std::string scene, integrator;
};

/// Integrators whose output is not radiance (so it may be negative): only finiteness is checked.
bool outputs_radiance(const std::string &integrator) {
    return integrator != "aov";
}

std::vector<HardCase> all_cases() {
    std::vector<std::string> scenes, integrators;
    for (auto &e : fs::directory_iterator(HardDir))
        if (e.path().extension() == ".xml") scenes.push_back(e.path().stem().string());
    for (const PluginInfo &p : PluginRegistry::instance().list_all())
        if (p.kind == PluginKind::Integrator) integrators.push_back(p.name);
    std::sort(scenes.begin(), scenes.end());
    std::sort(integrators.begin(), integrators.end());
    std::vector<HardCase> cases;
    for (const std::string &s : scenes)
        for (const std::string &i : integrators) cases.push_back({s, i});
    return cases;
}

/// The refusal text listed for (scene, integrator), or empty when it must render.
std::string expected_refusal(const HardCase &c) {
    std::ifstream in(HardDir / "refusals.txt");
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream ss(line);
        std::string scene, integrator, text;
        ss >> scene >> integrator;
        std::getline(ss >> std::ws, text);
        if ((scene == "*" || scene == c.scene) && integrator == c.integrator) return text;
    }
    return {};
}

void PrintTo(const HardCase &c, std::ostream *os) {
    *os << c.scene << " with " << c.integrator;
}

class Hard : public ::testing::TestWithParam<HardCase> {};

} // namespace

TEST_P(Hard, RendersFiniteNonNegativeOrRefusesClearly) {
    const HardCase &c = GetParam();
    std::string refusal = expected_refusal(c);
    ParserOptions opts;
    opts.integrator = c.integrator;
    Image img;
    try {
        Scene scene(load_scene_file(HardDir / (c.scene + ".xml"), opts));
        RenderOptions ro;
        scene.integrator().preprocess(scene, ro);
        scene.integrator().render(scene, ro);
        img = scene.sensor().film().develop();
    } catch (const Error &e) {
        ASSERT_FALSE(refusal.empty()) << "unexpected error: " << e.what();
        EXPECT_NE(std::string(e.what()).find(refusal), std::string::npos) << e.what();
        return;
    }
    ASSERT_TRUE(refusal.empty()) << "rendered, but refusals.txt expects: " << refusal;
    size_t bad = 0, negative = 0;
    for (float v : img.data) {
        bad += !std::isfinite(v);
        negative += v < 0;
    }
    EXPECT_EQ(bad, 0u) << "non-finite values";
    if (outputs_radiance(c.integrator)) {
        EXPECT_EQ(negative, 0u) << "negative values";
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, Hard, ::testing::ValuesIn(all_cases()), [](const auto &info) {
    std::string n = info.param.scene + "_" + info.param.integrator;
    std::replace(n.begin(), n.end(), '-', '_');
    return n;
});
