#include "common.h"
#include "radiant/compare.h"
#include "radiant/scene.h"
#include "stat/reference_scenes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace fs = std::filesystem;

namespace radiant::test {

Image render_string(const std::string &xml, int threads, const ParserOptions &opts) {
    Scene scene(load_scene_string(xml, opts));
    RenderOptions ro;
    ro.threads = threads;
    scene.integrator().preprocess(scene, ro);
    scene.integrator().render(scene, ro);
    return scene.sensor().film().develop();
}

std::string scene_xml(const std::string &body, int res, int spp, const std::string &integrator) {
    return fmt::format(R"(<scene version="3.0.0">
    {}
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, 0, 4" target="0, 0, 0" up="0, 1, 0"/></transform>
        <film type="hdrfilm">
            <integer name="width" value="{}"/><integer name="height" value="{}"/>
            <rfilter type="box"/>
        </film>
        <sampler type="independent"><integer name="sample_count" value="{}"/></sampler>
    </sensor>
    {}
</scene>)",
                       integrator, res, res, spp, body);
}

void expect_passes(const std::vector<CheckResult> &results, const std::vector<std::string> &skips) {
    for (const CheckResult &r : results) {
        if (r.status == "info") continue;
        bool skip = std::find(skips.begin(), skips.end(), r.name) != skips.end();
        EXPECT_EQ(r.status, skip ? "skip" : "pass") << r.name << ": " << r.value;
    }
    EXPECT_GT(summarise(results).passed, 0) << "no check passed";
}

std::string in_scene(const std::string &xml) {
    return "<scene version=\"3.0.0\">" + xml + "</scene>";
}

std::shared_ptr<Shape> shape(const std::string &xml) {
    return load_scene_string(in_scene(xml)).shapes.at(0);
}

SurfaceInteraction hit(const Scene &scene, Point3f o, Vector3f d) {
    return scene.ray_intersect(Ray(o, normalize(d)));
}

SurfaceInteraction hit(const std::string &xml, Point3f o, Vector3f d) {
    Scene scene(load_scene_string(in_scene(xml)));
    return hit(scene, o, d);
}

RunResult run_radiant(const std::string &args, const std::string &env) {
    // RADIANT_TEST_BINARY runs another build of the program (the sanitized one, for
    // fuzz.sanitized_bad_inputs).
    const char *program = std::getenv("RADIANT_TEST_BINARY");
    std::string cmd = env + (program ? program : RADIANT_BINARY) + " " + args + " 2>&1";
    FILE *pipe = popen(cmd.c_str(), "r");
    RunResult r{-1, {}};
    if (!pipe) return r;
    std::array<char, 4096> buf;
    size_t n;
    while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
    int status = pclose(pipe);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

std::pair<double, double> channel_mean(const Image &img, int c) {
    double s = 0, s2 = 0;
    size_t n = 0, nc = img.channels.size();
    for (size_t i = c; i < img.data.size(); i += nc, ++n)
        s += img.data[i], s2 += img.data[i] * img.data[i];
    double m = s / n;
    return {m, std::sqrt(std::max(s2 / n - m * m, 0.0) / n)};
}

int start_rendering(const std::vector<std::string> &args) {
    pid_t pid = fork();
    if (pid == 0) {
        std::vector<char *> argv{const_cast<char *>(RADIANT_BINARY)};
        for (const std::string &a : args) argv.push_back(const_cast<char *>(a.c_str()));
        argv.push_back(nullptr);
        execv(RADIANT_BINARY, argv.data());
        _exit(127);
    }
    if (pid < 0) return pid;
    auto threads = [pid] {
        std::ifstream status("/proc/" + std::to_string(pid) + "/status");
        for (std::string line; std::getline(status, line);)
            if (line.starts_with("Threads:")) return std::stoi(line.substr(8));
        return 0;
    };
    for (int i = 0; i < 600 && threads() < 2; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::this_thread::sleep_for(std::chrono::milliseconds(1000));
    return pid;
}

std::string write_temp(const std::string &name, const std::string &text) {
    const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
    fs::path dir = fs::temp_directory_path() / fmt::format("radiant-test-{}-{}-{}", getpid(),
                                                           info->test_suite_name(), info->name());
    fs::path file = dir / name;
    fs::create_directories(file.parent_path());
    std::ofstream(file) << text;
    return file.string();
}

CompareResult compare_with_reference(const std::string &name,
                                     const std::map<std::string, std::string> &defines,
                                     const std::string &from, const std::string &to) {
    const fs::path root = RADIANT_SOURCE_DIR;
    auto list = read_reference_list(root);
    auto it = std::find_if(list.begin(), list.end(), [&](auto &s) { return s.name == name; });
    if (it == list.end()) throw Error(fmt::format("no scene '{}' in list.txt", name));
    // As test_reference corrects: one comparison per scene, and one more per !whitted scene.
    double comparisons = double(list.size());
    for (const RefScene &s : list) comparisons += double(s.flags.count("whitted"));
    CompareOptions o;
    o.alpha = 1 - std::pow(0.99, 1.0 / comparisons);
    Estimate e =
        render_reference_scene(root, *it, defines, from, to, it->test_spp ? it->test_spp : 1024, 1);
    return compare(e, read_reference(root, *it), o);
}

} // namespace radiant::test
