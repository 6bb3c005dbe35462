#include "converge.h"
#include "radiant/converge.h"
#include "radiant/logging.h"
#include "radiant/scene.h"

#include <fmt/ranges.h>

#include <cstdlib>
#include <fstream>

namespace fs = std::filesystem;

namespace radiant::cli {

namespace {

int run_python(const std::string &args) {
    const char *py = std::getenv("RADIANT_PYTHON");
    std::string python =
        py ? py : (fs::path(RADIANT_TOOLS_DIR).parent_path() / ".venv/bin/python").string();
    std::string cmd = python + " " + args;
    return std::system(cmd.c_str());
}

} // namespace

int converge(const ConvergeArgs &args) {
    set_quiet(true);
    Estimate ref = read_estimate(args.ref.string(), args.ref_var.string(), 0);
    if (ref.variance_of_mean.empty()) throw Error("the reference needs a variance (--ref-var)");
    fs::create_directories(args.out_dir);
    fs::path csv = args.out_dir / "radiant.csv";
    std::ofstream out(csv);
    out << "renderer,integrator,spp,seconds,relmse\n";
    std::vector<std::string> integrators = args.integrators;
    if (integrators.empty()) integrators.push_back("");
    std::vector<uint32_t> spps;
    for (size_t k = 0; k < integrators.size(); ++k) {
        ParserOptions opts = args.parser;
        opts.integrator = integrators[k];
        Scene scene(load_scene_file(args.scene, opts));
        std::string name = scene.integrator().plugin_name();
        RenderOptions ro;
        ro.threads = args.threads;
        converge_series(scene, ref, k, args.budget, args.max_spp, ro, [&](const ConvergePoint &p) {
            out << fmt::format("radiant,{},{},{:.4f},{:.6g}\n", name, p.spp, p.seconds, p.relmse);
            std::printf("radiant %-10s %6u spp %8.3f s  relMSE %.4g\n", name.c_str(), p.spp,
                        p.seconds, p.relmse);
            std::fflush(stdout);
            if (k == 0) spps.push_back(p.spp);
        });
    }
    out.close();
    std::vector<std::string> csvs = {csv.string()};
    if (args.mitsuba) {
        std::string defines;
        for (auto &[k, v] : args.parser.defines) defines += fmt::format(" -D {}={}", k, v);
        for (const std::string &variant : args.mitsuba_variants) {
            fs::path mcsv = args.out_dir / ("mitsuba-" + variant + ".csv");
            int rc = run_python(fmt::format("{}/converge_mitsuba.py {} --ref {} --ref-var {} "
                                            "--ref-spp {} --spp {} --variant {} "
                                            "-o {}{}",
                                            RADIANT_TOOLS_DIR, args.scene.string(),
                                            args.ref.string(), args.ref_var.string(), ref.spp,
                                            fmt::join(spps, ","), variant, mcsv.string(), defines));
            if (rc != 0)
                throw Error(fmt::format("the Mitsuba {} run failed (is the tools venv set up? "
                                        "bash tools/venv.sh)",
                                        variant));
            csvs.push_back(mcsv.string());
        }
    }
    int rc =
        run_python(fmt::format("{}/plot_converge.py -o {} {}", RADIANT_TOOLS_DIR,
                               (args.out_dir / "converge.png").string(), fmt::join(csvs, " ")));
    if (rc != 0)
        warn("no plot: the tools venv is missing (bash tools/venv.sh); the CSV is {}",
             csv.string());
    return 0;
}

} // namespace radiant::cli
