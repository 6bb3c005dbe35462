// Plugin loading: on demand, unknown names, wrong kinds, ABI mismatch and search order; the
// table of Mitsuba 3 plugins in docs/scene-format.md against the plugins built.
#include "common.h"
#include "radiant/plugin_registry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>

using namespace radiant;

static const std::string TestPlugins = RADIANT_TEST_PLUGINS;

TEST(Plugins, OpenedOnlyWhenNamed) {
    auto &reg = PluginRegistry::instance();
    load_scene_string(test::scene_xml(R"(<shape type="rectangle"/>)"));
    auto loaded = reg.loaded();
    auto has = [&](const char *n) {
        return std::find(loaded.begin(), loaded.end(), n) != loaded.end();
    };
    EXPECT_TRUE(has("rectangle"));
    EXPECT_TRUE(has("path"));
    EXPECT_FALSE(has("sphere"));
    EXPECT_FALSE(has("bitmap"));
}

TEST(Plugins, UnknownNameListsFoldersAndCloseNames) {
    try {
        PluginRegistry::instance().get("rectangel", PluginKind::Shape);
        FAIL();
    } catch (const Error &e) {
        std::string msg = e.what();
        EXPECT_NE(msg.find("unknown plugin 'rectangel'; did you mean 'rectangle'?"),
                  std::string::npos)
            << msg;
        EXPECT_NE(msg.find("lib/radiant/plugins"), std::string::npos) << msg;
    }
}

TEST(Plugins, WrongKind) {
    try {
        PluginRegistry::instance().get("diffuse", PluginKind::Emitter);
        FAIL();
    } catch (const Error &e) {
        EXPECT_STREQ(e.what(),
                     "plugin 'diffuse' is a bsdf plugin and cannot be used as a <emitter>");
    }
}

TEST(Plugins, AbiMismatchIsAClearError) {
    auto &reg = PluginRegistry::instance();
    reg.set_search_path({TestPlugins + "/abi"});
    try {
        reg.get("badabi", PluginKind::BSDF);
        FAIL();
    } catch (const Error &e) {
        std::string msg = e.what();
        EXPECT_NE(msg.find("was built for plugin ABI"), std::string::npos) << msg;
        EXPECT_NE(msg.find("rebuild the plugin"), std::string::npos) << msg;
    }
    reg.set_search_path({});
}

// The registry keeps a plugin once opened, so search order is checked through the program.
TEST(Plugins, SearchOrderPluginPathThenEnvironmentThenDefault) {
    const std::string first = TestPlugins + "/first", second = TestPlugins + "/second";
    auto r = test::run_radiant("plugins --plugin-path " + first + " --plugin-path " + second);
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_NE(r.output.find("probe from first"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("probe from second"), std::string::npos) << r.output;
    r = test::run_radiant("plugins --plugin-path " + second + " --plugin-path " + first);
    EXPECT_NE(r.output.find("probe from second"), std::string::npos) << r.output;
    r = test::run_radiant("plugins");
    EXPECT_EQ(r.output.find("probe"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("diffuse"), std::string::npos) << r.output;
    r = test::run_radiant("plugins --plugin-path " + first);
    EXPECT_NE(r.output.find("probe from first"), std::string::npos);
    // RADIANT_PLUGIN_PATH comes after --plugin-path and before the default folder.
    std::string env = "RADIANT_PLUGIN_PATH=" + second + " ";
    r = test::run_radiant("plugins --plugin-path " + first, env);
    EXPECT_NE(r.output.find("probe from first"), std::string::npos) << r.output;
    r = test::run_radiant("plugins", env);
    EXPECT_NE(r.output.find("probe from second"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("diffuse"), std::string::npos) << r.output;
}

TEST(MitsubaPlugins, TheDocsTableTellsWhatRadiantHas) {
    // docs/scene-format.md lists every Mitsuba 3 plugin: each one marked "not yet" must stop a
    // scene with the error that names it and the page; every other one must be a built plugin.
    namespace fs = std::filesystem;
    std::ifstream in(fs::path(RADIANT_SOURCE_DIR) / "docs/scene-format.md");
    std::string text((std::istreambuf_iterator<char>(in)), {});
    size_t start = text.find("## Mitsuba 3 plugins");
    ASSERT_NE(start, std::string::npos);
    fs::path plugins =
        fs::path(RADIANT_TEST_PLUGINS).parent_path().parent_path() / "lib/radiant/plugins";
    std::regex row(R"(\| (\w+) \| ([^|]+) \| ([^|\n]+) \|)"), name("`(\\w+)`");
    int missing = 0, present = 0;
    std::string table = text.substr(start);
    for (std::sregex_iterator r(table.begin(), table.end(), row), end; r != end; ++r) {
        std::string tag = (*r)[1], names = (*r)[2], status = (*r)[3];
        if (tag == "kind") continue;
        bool not_yet = status.rfind("not yet", 0) == 0;
        for (std::sregex_iterator n(names.begin(), names.end(), name); n != end; ++n) {
            std::string type = (*n)[1];
            std::string body =
                tag == "spectrum"
                    ? R"(<shape type="sphere"><bsdf type="diffuse"><spectrum type=")" + type +
                          R"(" name="reflectance"/></bsdf></shape>)"
                    : "<" + tag + " type=\"" + type + "\"/>";
            std::string msg;
            if (not_yet || tag == "spectrum") {
                try {
                    load_scene_string(test::scene_xml(body));
                } catch (const Error &e) {
                    msg = e.what();
                }
            }
            if (!not_yet) {
                // Spectra are colours that the parser makes, not plugins: a supported one may
                // lack its required parameters here, but it is known.
                if (tag == "spectrum")
                    EXPECT_EQ(msg.find("not supported by radiant yet"), std::string::npos) << msg;
                else
                    EXPECT_TRUE(fs::exists(plugins / (type + ".so")))
                        << type << " is marked " << status;
                ++present;
                continue;
            }
            ++missing;
            EXPECT_NE(msg.find("the Mitsuba 3 " + tag + " plugin '" + type + "'"),
                      std::string::npos)
                << msg;
            EXPECT_NE(msg.find("docs/scene-format.md"), std::string::npos) << msg;
        }
    }
    // Mitsuba 3.6.4 has 95 plugins in its plugins folder and 5 Python integrators, and 3.9.1
    // adds rawconstant; the table names them all (each once).
    EXPECT_EQ(present + missing, 101);
}
