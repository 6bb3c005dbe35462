// The radiant program: exit codes, one-line errors, outputs and their metadata.
#include "common.h"
#include "radiant/image_io.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>
#include <unistd.h>

using namespace radiant;

TEST(Cli, SceneErrorIsOneLineWithLocation) {
    std::string file = test::write_temp("bad.xml", R"(<scene version="3.0.0">
    <shape type="rectangle"><float name="radius" value="1"/></shape>
</scene>)");
    auto r = test::run_radiant("render " + file + " -q");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.output,
              "radiant: error: " + file + ":2:29: rectangle: unknown parameter 'radius'\n");
}

TEST(Cli, MissingSceneAndBadArguments) {
    auto r = test::run_radiant("render /nonexistent.xml -q");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("cannot read scene file"), std::string::npos);
    EXPECT_NE(test::run_radiant("render").exit_code, 0);
    EXPECT_NE(test::run_radiant("frobnicate").exit_code, 0);
}

TEST(Cli, RenderWritesEveryOutputWithMetadata) {
    std::string file = test::write_temp(
        "s.xml", test::scene_xml(R"(<shape type="sphere"/><emitter type="constant"/>)", 8, 2));
    std::string dir = std::filesystem::path(file).parent_path().string();
    auto r = test::run_radiant("render " + file + " -o " + dir + "/a.exr -o " + dir +
                               "/b.exr --spp 3 --seed 5 --threads 2 -q");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (const char *name : {"/a.exr", "/b.exr"}) {
        Image img = read_image(dir + name);
        EXPECT_EQ(img.width, 8);
        EXPECT_EQ(img.metadata["radiant:spp"], "3");
        EXPECT_EQ(img.metadata["radiant:seed"], "5");
        EXPECT_EQ(img.metadata["radiant:integrator"], "path");
        EXPECT_FALSE(img.metadata["radiant:seconds"].empty());
        EXPECT_FALSE(img.metadata["radiant:version"].empty());
    }
    // No temporary files are left behind by the atomic write.
    int files = 0;
    for (auto &e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file();
    EXPECT_EQ(files, 3);
    r = test::run_radiant("render " + file + " -o " + dir + "/c.bmp -q");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("the format must be .exr, .png or .jpg"), std::string::npos);
}

TEST(Cli, DefinesAndIntegratorOverride) {
    std::string file = test::write_temp("d.xml", R"(<scene version="3.0.0">
    <default name="res" value="4"/>
    <sensor type="perspective"><film type="hdrfilm"><integer name="width" value="$res"/>
    <integer name="height" value="$res"/></film></sensor>
</scene>)");
    std::string dir = std::filesystem::path(file).parent_path().string();
    auto r =
        test::run_radiant("render " + file + " -D res=6 --integrator path -o " + dir + "/d.exr -q");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(read_image(dir + "/d.exr").width, 6);
    r = test::run_radiant("render " + file + " --integrator nosuch -q");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("unknown plugin 'nosuch'"), std::string::npos) << r.output;
}

TEST(Cli, InfoListsLoadedPlugins) {
    std::string file = test::write_temp("i.xml", test::scene_xml(R"(<shape type="rectangle"/>)"));
    auto r = test::run_radiant("info " + file);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(
        r.output.find("plugins     path box hdrfilm independent perspective rectangle diffuse"),
        std::string::npos)
        << r.output;
}

TEST(Cli, InterruptStopsQuicklyAndWritesWhatWasRendered) {
    std::string file = test::write_temp(
        "slow.xml",
        test::scene_xml(R"(<shape type="sphere"/><emitter type="constant"/>)", 128, 1000000));
    std::string out = std::filesystem::path(file).parent_path() / "slow.exr";
    pid_t pid = test::start_rendering({"render", file, "-o", out, "-q"});
    ASSERT_GT(pid, 0);
    auto sent = std::chrono::steady_clock::now();
    kill(pid, SIGINT);
    int status = 0;
    waitpid(pid, &status, 0);
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
    EXPECT_LT(seconds, 1.0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 130);
    Image img = read_image(out);
    EXPECT_EQ(img.metadata["radiant:interrupted"], "true");
    EXPECT_EQ(img.metadata["radiant:stopped_by"], "interrupt");
    // The completed passes are kept: every pixel has the same 2^k - 1 samples.
    int spp = std::stoi(img.metadata["radiant:spp"]);
    EXPECT_GT(spp, 0);
    EXPECT_EQ((spp + 1) & spp, 0) << spp;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            float v = img.pixel(x, y)[0];
            EXPECT_TRUE(std::isfinite(v));
            EXPECT_GT(v, 0);
        }
}

TEST(Cli, InfoCountsShapesAndEmittersWithoutBuildingTheScene) {
    std::string file = test::write_temp(
        "info.xml", test::scene_xml(R"(<shape type="sphere"><emitter type="area"/></shape>
        <shape type="rectangle"/><emitter type="constant"/>)"));
    // LD_DEBUG=bindings names every symbol the program binds: Embree's rtcCommitScene only
    // when a scene is built.
    auto r = test::run_radiant("info " + file, "LD_DEBUG=bindings ");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("shapes      2 (2 triangles)"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("emitters    2"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("rtcCommitScene"), std::string::npos);
    auto render =
        test::run_radiant("render " + file + " -q -o " +
                              (std::filesystem::path(file).parent_path() / "i.exr").string(),
                          "LD_DEBUG=bindings ");
    EXPECT_NE(render.output.find("rtcCommitScene"), std::string::npos);
}
