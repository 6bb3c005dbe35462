// radiant command line: render, plugins, info.
#include "commands.h"
#include "converge.h"
#include "radiant/cluster.h"
#include "radiant/logging.h"
#include "radiant/plugin_registry.h"
#include "test_plugin.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>

using namespace radiant;

static void add_defines(CLI::App &cmd, std::vector<std::string> &defines) {
    cmd.add_option("-D,--define", defines, "Override a scene <default>: name=value");
}

static ParserOptions parse_defines(const std::vector<std::string> &defines, ParserOptions o) {
    for (const std::string &d : defines) {
        size_t eq = d.find('=');
        if (eq == std::string::npos || eq == 0)
            throw Error(fmt::format("-D expects name=value, got '{}'", d));
        std::string name = d.substr(0, eq), value = d.substr(eq + 1);
        auto [it, inserted] = o.defines.emplace(name, value);
        if (!inserted && it->second != value)
            throw Error(fmt::format("-D {} is given twice with different values ('{}' and '{}')",
                                    name, it->second, value));
    }
    return o;
}

int main(int argc, char **argv) {
    CLI::App app{"radiant: a global-illumination research renderer for Mitsuba 3 scenes"};
    app.require_subcommand(1);
    std::vector<std::string> plugin_path;
    bool lenient = false;
    app.add_option("--plugin-path", plugin_path, "Extra plugin folder, searched first")->take_all();

    cli::RenderArgs ra;
    std::vector<std::string> defines;
    std::vector<std::string> outputs;
    auto *render = app.add_subcommand("render", "Render a scene file");
    render->add_option("scene", ra.scene, "Mitsuba 3 XML scene")->required();
    render->add_option("-o,--output", outputs, "Output image (.exr, .png, .jpg); may be repeated");
    render->add_option("--view", ra.view, "Display view for .png/.jpg: sRGB (default) or filmic");
    render->add_option("--spp", ra.parser.spp, "Samples per pixel (overrides the scene)");
    render->add_option("--threads", ra.threads, "Worker threads (default: all cores)");
    render->add_option("--seed", ra.parser.seed, "Sampler seed (overrides the scene)");
    render->add_option("--sensor", ra.parser.sensor,
                       "Which of the scene's sensors renders, from 0 in file order (default 0)");
    render->add_option("--integrator", ra.parser.integrator, "Integrator plugin to use instead");
    render->add_flag("--lenient", lenient, "Unknown scene parameters warn instead of failing");
    render->add_flag("-q,--quiet", ra.quiet, "No progress or information on stderr");
    render->add_option("--time", ra.time,
                       "Seconds: start no pass that would end later (sppm: photon passes; "
                       "ptracer: windows of light-path chunks; radiosity also stops its solver)");
    render->add_option("--target-error", ra.target_error,
                       "Stop once the estimated relMSE of the image is below this (integrators "
                       "that render per camera sample)");
    render->add_option("--pass-spp", ra.pass_spp,
                       "Samples per pass (default: doubling, 1, 2, 4, ...)");
    render->add_option("--checkpoint", ra.checkpoint_every,
                       "Seconds between saves of a resumable state to OUT.state (also on "
                       "Ctrl-C and SIGTERM)");
    render->add_option("--resume", ra.resume, "Continue from a state saved by --checkpoint");
    render->add_option("--preview", ra.preview, "PNG written during the render");
    render->add_option("--preview-every", ra.preview_every,
                       "Seconds between previews (default 10)");
    add_defines(*render, defines);
    for (CLI::App *sub : {render}) sub->add_option("--plugin-path", plugin_path)->take_all();

    auto *plugins = app.add_subcommand("plugins", "List the plugins found");
    plugins->add_option("--plugin-path", plugin_path)->take_all();

    std::filesystem::path info_scene;
    std::vector<std::string> info_defines;
    auto *info = app.add_subcommand("info", "Show what a scene contains and loads");
    info->add_option("scene", info_scene, "Mitsuba 3 XML scene")->required();
    info->add_option("--plugin-path", plugin_path)->take_all();
    info->add_flag("--lenient", lenient, "Unknown scene parameters warn instead of failing");
    add_defines(*info, info_defines);

    cli::CompareArgs ca;
    auto *compare =
        app.add_subcommand("compare", "Compare a render with a reference, statistically");
    compare->add_option("test", ca.test, "Render: moment EXR, or mean EXR with --test-var")
        ->required();
    compare->add_option("ref", ca.ref, "Reference: moment EXR, or mean EXR with --ref-var")
        ->required();
    compare->add_option("--test-var", ca.test_var, "Per-sample variance EXR of the render");
    compare->add_option("--ref-var", ca.ref_var, "Per-sample variance EXR of the reference");
    compare->add_option("--spp-test", ca.spp_test,
                        "Samples per pixel of the render (default: metadata)");
    compare->add_option("--spp-ref", ca.spp_ref,
                        "Samples per pixel of the reference (default: metadata)");
    compare->add_option("-o,--output", ca.out_dir, "Folder for p_values.exr and difference.exr");
    compare->add_flag("--mitsuba-criterion", ca.mitsuba_criterion,
                      "Judge as Mitsuba 3's render tests do: XYZ, Z-test on the reference's "
                      "variance (floored at 1e-4), Sidak 0.01, 99.75% of pixel-channels");

    cli::ConvergeArgs cv;
    std::vector<std::string> cv_defines;
    std::string cv_integrators;
    auto *converge = app.add_subcommand("converge", "Error against time at doubling sample counts");
    converge->add_option("scene", cv.scene, "Mitsuba 3 XML scene")->required();
    converge->add_option("--ref", cv.ref, "Reference mean EXR (or moment EXR)")->required();
    converge->add_option("--ref-var", cv.ref_var, "Reference per-sample variance EXR");
    converge->add_option("--integrators", cv_integrators,
                         "Comma-separated integrator plugins (default: the scene's)");
    converge->add_option("--budget", cv.budget, "Seconds of rendering per integrator (default 60)");
    converge->add_option("--max-spp", cv.max_spp, "Largest sample count (default 65536)");
    converge->add_option("--threads", cv.threads, "Worker threads (default: all cores)");
    converge->add_flag("--mitsuba", cv.mitsuba,
                       "Also time Mitsuba 3 (tools venv) at the same counts");
    converge
        ->add_option("--mitsuba-variants", cv.mitsuba_variants,
                     "Mitsuba variants for --mitsuba (default scalar_rgb; llvm_ad_rgb uses "
                     "Debian's libLLVM)")
        ->delimiter(',');
    converge->add_option("-o,--output", cv.out_dir, "Folder for the CSVs and converge.png");
    converge->add_option("--plugin-path", plugin_path)->take_all();
    add_defines(*converge, cv_defines);

    cli::TestPluginArgs tp;
    auto *test_plugin = app.add_subcommand(
        "test-plugin", "Run the project's statistical checks on one plugin (exit 1 on failure)");
    test_plugin->add_option("name", tp.name, "Plugin name")->required();
    test_plugin->add_option("--params", tp.params,
                            "The plugin's parameters as XML, e.g. '<float name=\"alpha\" "
                            "value=\"0.3\"/>'");
    test_plugin->add_option("--samples", tp.samples, "Samples per statistical test (default 1e5)");
    test_plugin->add_option("--reference-spp", tp.reference_spp,
                            "Integrators: spp of the reference scenes (default 256, 0 skips)");
    test_plugin->add_option("--plugin-path", plugin_path)->take_all();

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp &e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp &e) {
        return app.exit(e);
    } catch (const CLI::ParseError &e) {
        std::fprintf(stderr, "radiant: error: %s (see radiant --help)\n", e.what());
        return 1;
    }
    try {
        std::vector<std::filesystem::path> paths(plugin_path.begin(), plugin_path.end());
        PluginRegistry::instance().set_search_path(paths);
        PluginRegistry::instance().set_lenient(lenient);
        if (render->parsed()) {
            start_cluster();
            if (render->count("--spp") && ra.parser.spp < 1)
                throw Error(fmt::format("--spp must be at least 1, got {}", ra.parser.spp));
            if (render->count("--seed") && ra.parser.seed < 0)
                throw Error(fmt::format("--seed must be 0 or more, got {}", ra.parser.seed));
            if (ra.threads < 0)
                throw Error(
                    fmt::format("--threads must be 0 (every core) or more, got {}", ra.threads));
            auto positive = [](const char *name, double v) {
                if (!(v >= 0) || !std::isfinite(v))
                    throw Error(fmt::format("{} must be a positive number, got {}", name, v));
            };
            positive("--time", ra.time);
            positive("--target-error", ra.target_error);
            positive("--checkpoint", ra.checkpoint_every);
            positive("--preview-every", ra.preview_every);
            if (render->count("--preview-every") && ra.preview.empty())
                throw Error("--preview-every needs --preview FILE.png");
            if (!ra.preview.empty() && ra.preview.extension() != ".png")
                throw Error(fmt::format("--preview '{}' must be a .png", ra.preview.string()));
            ra.parser = parse_defines(defines, ra.parser);
            ra.outputs.assign(outputs.begin(), outputs.end());
            return cli::render(ra);
        }
        if (plugins->parsed()) return cli::plugins();
        if (compare->parsed()) return cli::compare(ca);
        if (test_plugin->parsed()) return cli::test_plugin(tp);
        if (converge->parsed()) {
            cv.parser = parse_defines(cv_defines, {});
            for (size_t start = 0; start < cv_integrators.size();) {
                size_t end = cv_integrators.find(',', start);
                if (end == std::string::npos) end = cv_integrators.size();
                if (end > start)
                    cv.integrators.push_back(cv_integrators.substr(start, end - start));
                start = end + 1;
            }
            return cli::converge(cv);
        }
        return cli::info(info_scene, parse_defines(info_defines, {}));
    } catch (const std::exception &e) {
        // Under MPI the first rank to fail ends every rank, and rank 0 prints its line.
        cluster().fail(e.what());
        std::fprintf(stderr, "radiant: error: %s\n", e.what());
        return 1;
    }
}
