// Progressive rendering: passes of sample ranges, the same bits at any thread count (and with a
// box filter any pass schedule), interrupts that keep the completed passes, time and error
// budgets.
#include "common.h"
#include "radiant/compare.h"
#include "radiant/image_io.h"
#include "radiant/integrator.h"
#include "radiant/plugin_registry.h"
#include "stat/reference_scenes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace radiant;

namespace {

const fs::path Root = RADIANT_SOURCE_DIR;

test::RefScene cornell_box() {
    for (const test::RefScene &s : test::read_reference_list(Root))
        if (s.name == "cornell-box") return s;
    throw Error("cornell-box is not in the reference list");
}

/// The Cornell box at its list settings (64x64, box filter, max_depth 6), or as `edit` makes
/// it, wrapped in `moment` when asked.
Scene cornell(uint32_t spp, uint32_t seed, bool moments = false,
              const std::map<std::string, std::string> &defines = {}) {
    test::RefScene s = cornell_box();
    std::ifstream in(Root / s.file);
    std::string xml((std::istreambuf_iterator<char>(in)), {});
    ParserOptions opts;
    opts.defines = s.defines;
    for (auto &[k, v] : defines) opts.defines[k] = v;
    opts.spp = spp, opts.seed = seed;
    SceneObjects objs = load_scene_string(xml, opts, s.file, (Root / s.file).parent_path());
    if (moments) {
        Properties props("moment", {});
        props.set_object("", objs.integrator, {});
        objs.integrator = std::static_pointer_cast<Integrator>(
            PluginRegistry::instance().create("moment", PluginKind::Integrator, props));
    }
    return Scene(std::move(objs));
}

struct Rendered {
    Image image;
    RenderStats stats;
};

Rendered render(Scene &scene, RenderOptions opts) {
    scene.integrator().preprocess(scene, opts);
    RenderStats stats = scene.integrator().render(scene, opts);
    return {scene.sensor().film().develop(), stats};
}

RenderOptions with(int threads, uint32_t fixed_spp = 0) {
    RenderOptions o;
    o.threads = threads;
    o.passes.fixed_spp = fixed_spp;
    return o;
}

/// A clock that advances one second at every read: each pass then takes one second.
std::function<double()> ticking_clock() {
    auto t = std::make_shared<double>(-1);
    return [t] { return *t += 1; };
}

} // namespace

TEST(Passes, ScheduleDoublesUpToItsCapOrIsFixed) {
    PassSchedule doubling;
    doubling.max_pass_samples = 64 * 100;
    std::vector<uint32_t> ends;
    for (uint32_t s = 0; s < 200; s = doubling.next_end(s, 200, 100)) ends.push_back(s);
    // 1, 2, 4, ... up to 64 spp a pass (64 x 100 pixels), then passes of 64.
    EXPECT_EQ(ends, (std::vector<uint32_t>{0, 1, 3, 7, 15, 31, 63, 127, 191}));
    EXPECT_EQ(doubling.next_end(191, 200, 100), 200u);
    // A pass is at least 1 spp however large the image.
    EXPECT_EQ(doubling.next_end(5, 200, uint64_t(1) << 40), 6u);
    PassSchedule fixed;
    fixed.fixed_spp = 7;
    EXPECT_EQ(fixed.next_end(0, 20, 100), 7u);
    EXPECT_EQ(fixed.next_end(14, 20, 100), 20u);
}

TEST(Passes, SameBitsAtAnyThreadCountAndWithABoxFilterAnySchedule) {
    auto image = [](int threads, uint32_t fixed) {
        Scene scene = cornell(40, 3);
        return render(scene, with(threads, fixed));
    };
    Rendered one = image(1, 0);
    EXPECT_EQ(one.stats.spp, 40u);
    EXPECT_EQ(one.stats.passes, 6u); // 1 + 2 + 4 + 8 + 16 + 9
    EXPECT_EQ(one.image.data, image(2, 0).image.data);
    EXPECT_EQ(one.image.data, image(2, 7).image.data);
    EXPECT_EQ(one.image.data, image(2, 40).image.data);
    // The control: another seed changes the bits.
    Scene other = cornell(40, 4);
    EXPECT_NE(one.image.data, render(other, with(2)).image.data);
}

TEST(Passes, WiderFilterSameBitsAtAnyThreadCountAndAgreesAcrossSchedules) {
    // A Gaussian filter spreads a sample over neighbouring pixels, whose sums then grow in
    // another order with another schedule: the same bits are guaranteed for the same schedule.
    const std::map<std::string, std::string> gaussian{{"filter", "gaussian"}};
    Scene a = cornell(64, 5, true, gaussian), b = cornell(64, 5, true, gaussian);
    Rendered one = render(a, with(1)), two = render(b, with(2));
    EXPECT_EQ(one.image.data, two.image.data);
    // Another schedule adds the same samples in another order: equal up to rounding (here
    // the double sums of float samples are exact, so the bits agree too, but that is not
    // guaranteed for every scene).
    Scene c = cornell(64, 5, true, gaussian);
    Rendered single = render(c, with(2, 64));
    double worst = 0;
    for (size_t i = 0; i < one.image.data.size(); i += one.image.channels.size())
        for (int k = 0; k < 3; ++k)
            worst =
                std::max(worst, std::abs(double(one.image.data[i + k]) - single.image.data[i + k]) /
                                    (std::abs(double(single.image.data[i + k])) + 1e-3));
    EXPECT_LT(worst, 1e-5);
}

TEST(Passes, InterruptKeepsTheCompletedPassesOnly) {
    // Cancelled from inside a pass: the image is the render of the passes before it, bit for
    // bit, and says how many samples every pixel has.
    std::atomic<bool> cancel{false};
    Scene scene = cornell(1024, 7);
    RenderOptions opts = with(2);
    opts.cancel = &cancel;
    opts.progress = [&](double f) {
        if (f > 0.1) cancel = true;
    };
    Rendered cut = render(scene, opts);
    EXPECT_TRUE(cut.stats.cancelled);
    EXPECT_EQ(cut.stats.stopped_by, StopReason::Interrupted);
    ASSERT_GT(cut.stats.spp, 0u);
    ASSERT_LT(cut.stats.spp, 1024u);
    EXPECT_EQ((cut.stats.spp + 1) & cut.stats.spp, 0u) << "a whole number of doubling passes";
    Scene whole = cornell(cut.stats.spp, 7);
    EXPECT_EQ(cut.image.data, render(whole, with(2)).image.data);
}

TEST(Passes, InterruptedRenderPassesCompareAndTheRequestedSppFails) {
    // Stopped after 6 of the passes of 1024 spp: 63 spp in every pixel.
    Scene scene = cornell(1024, 11, true);
    RenderOptions opts = with(2);
    opts.after_pass = [](const PassReport &r) { return r.passes < 6; };
    Rendered cut = render(scene, opts);
    ASSERT_EQ(cut.stats.spp, 63u);
    Estimate ref = test::read_reference(Root, cornell_box());
    CompareResult ok = compare(make_estimate(cut.image, nullptr, cut.stats.spp), ref);
    EXPECT_TRUE(ok.passed()) << ok.summary();
    // The deliberate error: normalised by the 1024 samples asked for, not the 63 taken.
    Image wrong = cut.image;
    const size_t c = wrong.channels.size();
    for (size_t i = 0; i < wrong.data.size(); i += c)
        for (int k = 0; k < 3; ++k) {
            float s = 63.f / 1024.f;
            wrong.data[i + k] *= s, wrong.data[i + 3 + k] *= s * s;
        }
    CompareResult bad = compare(make_estimate(wrong, nullptr, 1024), ref);
    EXPECT_FALSE(bad.passed()) << bad.summary();
}

TEST(Budgets, TimeEndsAfterThePassTheScheduleArrivesAt) {
    // Each pass takes one second by the test's clock; a pass starts only when the last pass's
    // seconds per sample say it ends within the budget. Doubling passes: after pass k the
    // next is predicted to take 2 s, so 5.5 s ends after pass 4 (4 + 2 > 5.5): 15 spp.
    Scene scene = cornell(1024, 1);
    RenderOptions opts = with(2);
    opts.clock = ticking_clock();
    opts.time_budget = 5.5;
    Rendered r = render(scene, opts);
    EXPECT_EQ(r.stats.stopped_by, StopReason::Time);
    EXPECT_EQ(r.stats.passes, 4u);
    EXPECT_EQ(r.stats.spp, 15u);
    // Fixed passes of 4 spp are predicted to take 1 s: 5 passes (5 + 1 > 5.5), 20 spp.
    Scene fixed = cornell(1024, 1);
    opts = with(2, 4);
    opts.clock = ticking_clock();
    opts.time_budget = 5.5;
    r = render(fixed, opts);
    EXPECT_EQ(r.stats.spp, 20u);
    // Mitsuba's `timeout` parameter means the same.
    test::RefScene s = cornell_box();
    std::ifstream in(Root / s.file);
    std::string xml((std::istreambuf_iterator<char>(in)), {});
    const std::string tag = "<integrator type=\"path\">";
    ASSERT_NE(xml.find(tag), std::string::npos);
    xml.replace(xml.find(tag), tag.size(), tag + "<float name=\"timeout\" value=\"5.5\"/>");
    ParserOptions po;
    po.defines = s.defines, po.spp = 1024;
    Scene timed(load_scene_string(xml, po, s.file, (Root / s.file).parent_path()));
    EXPECT_FLOAT_EQ(timed.integrator().timeout(), 5.5f);
    opts = with(2);
    opts.clock = ticking_clock();
    r = render(timed, opts);
    EXPECT_EQ(r.stats.stopped_by, StopReason::Time);
    EXPECT_EQ(r.stats.spp, 15u);
}

TEST(Budgets, TargetErrorIsReachedOverEightSeedsAndAHalvedEstimateIsNot) {
    // Fixed passes of 4 spp, so that the render stops close to where the estimate crosses E.
    // Over 8 seeds the relMSE against the reference (its own variance removed) must be at most
    // E plus three standard errors of the 8 values. A variance estimate halved is the same as
    // a target of 2E: that render stops at about half the samples, with about twice the error.
    const double E = 0.02;
    Estimate ref = test::read_reference(Root, cornell_box());
    auto mean_error = [&](double target, double &stderr_out) {
        std::vector<double> errors;
        for (uint32_t seed = 0; seed < 8; ++seed) {
            Scene scene = cornell(4096, 100 + seed);
            RenderOptions opts = with(2, 4);
            opts.target_error = target;
            Rendered r = render(scene, opts);
            EXPECT_EQ(r.stats.stopped_by, StopReason::Error);
            EXPECT_LE(r.stats.error_estimate, target);
            EXPECT_EQ(r.image.channels.size(), 3u) << "the moments stay out of the image";
            errors.push_back(relmse_corrected(r.image, ref));
        }
        double m = 0, v = 0;
        for (double e : errors) m += e / 8;
        for (double e : errors) v += (e - m) * (e - m) / 7;
        stderr_out = std::sqrt(v / 8);
        return m;
    };
    double se = 0, m = mean_error(E, se);
    EXPECT_LE(m, E + 3 * se) << "mean relMSE " << m << " +- " << se;
    EXPECT_GT(m, 0.5 * E) << "the render stopped far later than it had to";
    double se_half = 0, m_half = mean_error(2 * E, se_half);
    EXPECT_GT(m_half, E + 3 * se_half) << "a halved estimate must be caught: " << m_half;
}

namespace {

std::string slurp(const std::string &file) {
    std::ifstream in(file, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), {});
}

void spill(const std::string &file, const std::string &text) {
    std::ofstream(file, std::ios::binary) << text;
}

/// A small scene with a mesh file beside it, so that an edited input can be told apart; `dir`
/// receives their folder.
std::string checkpoint_scene(std::string &dir) {
    std::string scene = test::write_temp(
        "ckpt.xml",
        test::scene_xml(R"(<shape type="obj"><string name="filename" value="tri.obj"/></shape>
    <shape type="sphere"><point name="center" value="0, 0, -2"/></shape>
    <emitter type="constant"/>)",
                        16, 12));
    dir = fs::path(scene).parent_path().string();
    spill(dir + "/tri.obj", "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n");
    return scene;
}

} // namespace

TEST(Checkpoint, ResumedRenderEqualsTheUninterruptedOne) {
    std::string dir;
    std::string scene = checkpoint_scene(dir);
    auto r = test::run_radiant("render " + scene + " -q --pass-spp 4 --checkpoint 0.000001 -o " +
                               dir + "/a.exr");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    ASSERT_TRUE(fs::exists(dir + "/a.exr.state"));
    r = test::run_radiant("render " + scene + " -q --pass-spp 4 --spp 40 --resume " + dir +
                          "/a.exr.state -o " + dir + "/b.exr");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    r = test::run_radiant("render " + scene + " -q --pass-spp 4 --spp 40 -o " + dir + "/c.exr");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    Image b = read_image(dir + "/b.exr"), c = read_image(dir + "/c.exr");
    EXPECT_EQ(b.metadata["radiant:spp"], "40");
    EXPECT_EQ(b.data, c.data);
    // The control: the 12-spp render differs from the 40-spp one.
    EXPECT_NE(read_image(dir + "/a.exr").data, c.data);
}

TEST(Checkpoint, RefusesAnotherSceneInputSeedParametersOrVersion) {
    std::string dir;
    std::string scene = checkpoint_scene(dir);
    std::string state = dir + "/a.exr.state";
    auto r = test::run_radiant("render " + scene + " -q --checkpoint 1000 -o " + dir + "/a.exr");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    auto resume = [&](const std::string &extra) {
        return test::run_radiant("render " + scene + " -q --resume " + state + " -o " + dir +
                                 "/b.exr " + extra);
    };
    auto refused = [](const test::RunResult &r, const std::string &why) {
        EXPECT_EQ(r.exit_code, 1) << r.output;
        EXPECT_NE(r.output.find("cannot resume from"), std::string::npos) << r.output;
        EXPECT_NE(r.output.find(why), std::string::npos) << r.output;
        EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    };
    ASSERT_EQ(resume("--spp 24").exit_code, 0) << "the unchanged scene must resume";
    refused(resume("--seed 9"), "seed");
    refused(resume("--integrator direct"), "other parameters");
    std::string mesh = slurp(dir + "/tri.obj");
    spill(dir + "/tri.obj", mesh + "v 0 0 0\n");
    refused(resume(""), "a file the scene names");
    spill(dir + "/tri.obj", mesh);
    std::string xml = slurp(scene);
    spill(scene, xml + "<!-- edited -->\n");
    refused(resume(""), "another scene file");
    spill(scene, xml);
    std::string saved = slurp(state), version = RADIANT_VERSION;
    size_t at = saved.find(version);
    ASSERT_NE(at, std::string::npos);
    std::string other = saved;
    other[at] = other[at] == '9' ? '8' : char(other[at] + 1);
    spill(state, other);
    refused(resume(""), "saved by radiant");
    spill(state, "not a state");
    refused(resume(""), "not a radiant render state");
}

TEST(Checkpoint, SigtermWritesTheImageAndTheStateAndExits143) {
    std::string file = test::write_temp(
        "slow.xml",
        test::scene_xml(R"(<shape type="sphere"/><emitter type="constant"/>)", 64, 1000000));
    std::string dir = fs::path(file).parent_path().string(), out = dir + "/slow.exr";
    pid_t pid = test::start_rendering({"render", file, "-o", out, "-q", "--checkpoint", "1000"});
    ASSERT_GT(pid, 0);
    kill(pid, SIGTERM);
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 143);
    Image img = read_image(out);
    EXPECT_EQ(img.metadata["radiant:stopped_by"], "interrupt");
    int spp = std::stoi(img.metadata["radiant:spp"]);
    auto r = test::run_radiant("render " + file + " -q --resume " + out + ".state --spp " +
                               std::to_string(spp + 1) + " -o " + dir + "/more.exr");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(read_image(dir + "/more.exr").metadata["radiant:spp"], std::to_string(spp + 1));
}

TEST(Cli, PreviewIsWrittenDuringTheRender) {
    std::string file = test::write_temp(
        "s.xml", test::scene_xml(R"(<shape type="sphere"/><emitter type="constant"/>)"));
    std::string dir = fs::path(file).parent_path().string();
    auto r = test::run_radiant("render " + file + " -q --preview " + dir +
                               "/p.png --preview-every 0 -o " + dir + "/s.exr");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    Image p = read_image(dir + "/p.png");
    EXPECT_EQ(p.width, 16);
    r = test::run_radiant("render " + file + " -q --preview " + dir + "/p.jpg");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("must be a .png"), std::string::npos) << r.output;
}

TEST(Budgets, LightTracerAndSppmStopOnTime) {
    // Integrators with their own loops honour the time budget between their windows or
    // passes: asked for far more work than 0.5 s allows, each ends early, by time.
    for (const char *integrator : {"ptracer", "sppm"}) {
        std::string file = test::write_temp(
            std::string(integrator) + ".xml",
            test::scene_xml(R"(<shape type="sphere"/><emitter type="constant"/>)", 16, 1 << 20,
                            fmt::format(R"(<integrator type="{}"/>)", integrator)));
        std::string out = fs::path(file).parent_path() / (std::string(integrator) + ".exr");
        auto start = std::chrono::steady_clock::now();
        auto r = test::run_radiant("render " + file + " -q --time 0.5 -o " + out);
        double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        ASSERT_EQ(r.exit_code, 0) << r.output;
        Image img = read_image(out);
        EXPECT_EQ(img.metadata["radiant:stopped_by"], "time") << integrator;
        EXPECT_LT(seconds, 30) << integrator;
        r = test::run_radiant("render " + file + " -q --target-error 0.1 -o " + out);
        EXPECT_EQ(r.exit_code, 1) << integrator;
        EXPECT_NE(r.output.find("needs a sample-based integrator"), std::string::npos) << r.output;
    }
}

namespace {

/// A diffuse floor lit by a small area light off to the side (what every integrator renders,
/// radiosity included), with `integrator`.
std::string area_light_scene(const std::string &name, const std::string &integrator) {
    return test::write_temp(
        name + "-ckpt.xml",
        test::scene_xml(R"(<shape type="rectangle"><bsdf type="diffuse"/></shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.3"/><rotate x="1" angle="180"/>
            <translate x="0.8" z="1.5"/></transform>
        <emitter type="area"><rgb name="radiance" value="20"/></emitter>
    </shape>)",
                        12, 4, integrator));
}

} // namespace

TEST(Checkpoint, IntegratorsWithTheirOwnLoopsResumeBitForBit) {
    // sppm saves its pixels' statistics after whole passes, photonmapper and radiosity rebuild
    // their photon map or solution from the seed and go on with the tiled passes, and the light
    // tracer saves the sums of its merged chunks (it resumes at its own spp, so it is stopped
    // by a time budget here).
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"sppm",
         R"(<integrator type="sppm"><integer name="photon_count" value="2000"/></integrator>)"},
        {"photonmapper",
         R"(<integrator type="photonmapper"><integer name="global_photons" value="2000"/><integer name="caustic_photons" value="0"/></integrator>)"},
        {"radiosity",
         R"(<integrator type="radiosity"><float name="max_edge" value="0.5"/></integrator>)"},
        {"ptracer", R"(<integrator type="ptracer"/>)"}};
    for (const auto &[name, integrator] : cases) {
        SCOPED_TRACE(name);
        std::string file = area_light_scene(name, integrator);
        std::string dir = fs::path(file).parent_path().string() + "/" + name;
        fs::create_directories(dir);
        const bool ptracer = name == "ptracer";
        auto r = test::run_radiant("render " + file + " -q --threads 1 --pass-spp 2 " +
                                   (ptracer ? "--spp 64 --time 0.000001" : "--spp 4") +
                                   " --checkpoint 0.000001 -o " + dir + "/a.exr");
        ASSERT_EQ(r.exit_code, 0) << r.output;
        ASSERT_TRUE(fs::exists(dir + "/a.exr.state"));
        if (ptracer) {
            EXPECT_EQ(read_image(dir + "/a.exr").metadata["radiant:stopped_by"], "time");
        }
        r = test::run_radiant("render " + file + " -q --pass-spp 2 " +
                              (ptracer ? "--spp 64" : "--spp 8") + " --resume " + dir +
                              "/a.exr.state -o " + dir + "/b.exr");
        ASSERT_EQ(r.exit_code, 0) << r.output;
        r = test::run_radiant("render " + file + " -q --pass-spp 2 " +
                              (ptracer ? "--spp 64" : "--spp 8") + " -o " + dir + "/c.exr");
        ASSERT_EQ(r.exit_code, 0) << r.output;
        Image a = read_image(dir + "/a.exr"), b = read_image(dir + "/b.exr"),
              c = read_image(dir + "/c.exr");
        EXPECT_EQ(b.data, c.data);
        EXPECT_NE(a.data, c.data) << "the saved render must hold fewer samples";
        double sum = 0;
        for (float v : c.data) sum += v;
        EXPECT_GT(sum, 0) << "the scene must be lit";
    }
    // The light tracer's chunks are cut from its total: another spp is refused in one line.
    std::string file = area_light_scene("ptracer", R"(<integrator type="ptracer"/>)");
    std::string dir = fs::path(file).parent_path().string() + "/ptracer";
    auto r = test::run_radiant("render " + file + " -q --spp 128 --resume " + dir +
                               "/a.exr.state -o " + dir + "/d.exr");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("resumes at the spp it was started with"), std::string::npos)
        << r.output;
}

TEST(Budgets, RadiosityStopsItsSolveOnTimeAndResumesAtTheSameIteration) {
    // A budget spent within the solve stops it after an iteration and renders the solution so
    // far in one pass; the state records the iterations, so a resumed render solves to the same
    // point: two resumes agree, and differ from one whose solve ran to the end.
    std::string file = area_light_scene(
        "radiosity-time",
        R"(<integrator type="radiosity"><string name="solver" value="progressive"/><string name="display" value="direct"/><float name="max_edge" value="0.2"/><float name="residual" value="1e-9"/></integrator>)");
    std::string dir = fs::path(file).parent_path().string() + "/radiosity-time";
    fs::create_directories(dir);
    auto r = test::run_radiant("render " + file + " --time 0.000001 --checkpoint 1000 -o " + dir +
                               "/cut.exr");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("stopped the solve after 1 shots"), std::string::npos) << r.output;
    Image cut = read_image(dir + "/cut.exr");
    EXPECT_EQ(cut.metadata["radiant:stopped_by"], "time");
    EXPECT_EQ(cut.metadata["radiant:spp"], "1");
    std::vector<Image> resumed;
    for (const char *out : {"r1.exr", "r2.exr"}) {
        r = test::run_radiant("render " + file + " -q --spp 4 --resume " + dir + "/cut.exr.state" +
                              " -o " + dir + "/" + out);
        ASSERT_EQ(r.exit_code, 0) << r.output;
        resumed.push_back(read_image(dir + "/" + out));
    }
    r = test::run_radiant("render " + file + " -q --spp 4 -o " + dir + "/full.exr");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(resumed[0].data, resumed[1].data);
    EXPECT_NE(resumed[0].data, read_image(dir + "/full.exr").data);
}
