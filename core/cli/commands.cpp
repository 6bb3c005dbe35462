#include "commands.h"
#include "progress.h"
#include "radiant/checkpoint.h"
#include "radiant/cluster.h"
#include "radiant/compare.h"
#include "radiant/image_io.h"
#include "radiant/logging.h"
#include "radiant/mesh.h"
#include "radiant/mitsuba_criterion.h"
#include "radiant/plugin_registry.h"

#include <fmt/ranges.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <mutex>
#include <thread>
#include <unistd.h>

namespace fs = std::filesystem;

namespace radiant::cli {

static std::atomic<bool> g_interrupted{false};
static std::atomic<int> g_signal{0};

extern "C" void on_stop_signal(int sig) {
    g_signal = sig;
    g_interrupted = true;
}

/// A render state as rank 0 sends it to the other ranks on resume.
static Bytes state_bytes(const RenderState &s) {
    Bytes out;
    pack(out, &s.spp, 1);
    for (const auto *part : {&s.tiles, &s.moments}) {
        const uint64_t n = part->size();
        pack(out, &n, 1);
        for (const std::vector<double> &v : *part) pack(out, v);
    }
    pack(out, s.extra);
    return out;
}
static RenderState state_from(const Bytes &in) {
    RenderState s;
    size_t at = 0;
    s.spp = unpack<uint32_t>(in, at).at(0);
    for (auto *part : {&s.tiles, &s.moments}) {
        part->resize(unpack<uint64_t>(in, at).at(0));
        for (std::vector<double> &v : *part) v = unpack<double>(in, at);
    }
    s.extra = unpack<double>(in, at);
    return s;
}

static void stop_ticker(std::thread &ticker, std::mutex &m, std::condition_variable &wake,
                        bool &running) {
    {
        std::lock_guard lock(m);
        running = false;
    }
    wake.notify_all();
    ticker.join();
}

int render(const RenderArgs &args) {
    // Under MPI every rank loads the scene and renders its share; rank 0 alone reports, saves
    // and writes.
    Cluster &ranks = cluster();
    const bool root = ranks.is_root();
    set_quiet(args.quiet);
    set_silent(!root);
    std::vector<fs::path> inputs;
    Scene scene(load_scene_file(args.scene, args.parser, &inputs));
    std::vector<fs::path> outputs = args.outputs;
    if (outputs.empty()) outputs.push_back(args.scene.stem().string() + ".exr");
    // Check outputs and view before spending time on the render.
    bool display = !args.preview.empty();
    std::vector<fs::path> written = outputs;
    if (!args.preview.empty()) written.push_back(args.preview);
    for (const fs::path &out : root ? written : std::vector<fs::path>{}) {
        std::string ext = out.extension().string();
        if (ext != ".exr" && ext != ".png" && ext != ".jpg" && ext != ".jpeg")
            throw Error(fmt::format("cannot write '{}': the format must be .exr, .png or .jpg",
                                    out.string()));
        display |= ext != ".exr";
        fs::path folder = out.parent_path().empty() ? fs::path(".") : out.parent_path();
        if (!fs::is_directory(folder))
            throw Error(fmt::format("cannot write '{}': folder '{}' does not exist", out.string(),
                                    folder.string()));
        if (access(folder.c_str(), W_OK) != 0)
            throw Error(fmt::format("cannot write '{}': folder '{}' is not writable", out.string(),
                                    folder.string()));
    }
    auto views = display ? display_views() : std::vector<std::string>{args.view};
    if (std::find(views.begin(), views.end(), args.view) == views.end())
        throw Error(fmt::format("unknown --view '{}'; choose one of: {}", args.view,
                                fmt::join(views, ", ")));

    Film &film = scene.sensor().film();
    const Sampler &sampler = scene.sensor().sampler();
    Integrator &integrator = scene.integrator();
    const bool sample_based = dynamic_cast<SamplingIntegrator *>(&integrator) != nullptr;
    const bool want_state = args.checkpoint_every > 0 || !args.resume.empty();
    if ((want_state || !args.preview.empty()) && !integrator.resumable())
        throw Error(fmt::format("--checkpoint, --resume and --preview need an integrator that "
                                "renders in resumable passes; '{}' does not",
                                integrator.plugin_name()));
    if (args.target_error > 0 && !sample_based)
        throw Error(fmt::format("--target-error needs a sample-based integrator; '{}' is not one",
                                integrator.plugin_name()));
    CheckpointKey key;
    RenderState resumed;
    fs::path state_file = outputs.front().string() + ".state";
    if (want_state) key = checkpoint_key(inputs, args.parser, sampler.seed());
    if (!args.resume.empty()) {
        Bytes saved;
        if (root) {
            resumed = read_checkpoint(args.resume, key);
            if (ranks.size() > 1) saved = state_bytes(resumed);
        }
        ranks.broadcast(saved);
        if (!root) resumed = state_from(saved);
    }

    const uint64_t pixels = uint64_t(film.width()) * film.height();
    ProgressBar bar(!args.quiet && root && isatty(STDERR_FILENO), pixels * sampler.sample_count());
    bar.set_budgets(sampler.sample_count(), args.time, args.target_error);
    RenderOptions opts;
    opts.threads = args.threads;
    opts.cancel = ranks.cancel_flag(g_interrupted);
    // The render's threads report progress as they go; a ticker redraws the bar twice a second
    // whatever the integrator does (a preprocess that reports nothing, long passes).
    std::mutex bar_mutex;
    std::condition_variable bar_wake;
    double fraction = 0;
    bool rendering = true;
    opts.progress = [&](double f) {
        std::lock_guard lock(bar_mutex);
        fraction = f;
        bar.update(f);
    };
    opts.passes.fixed_spp = args.pass_spp;
    opts.time_budget = args.time;
    opts.target_error = args.target_error;
    if (!args.resume.empty()) opts.resume = &resumed;
    const auto start = std::chrono::steady_clock::now();
    auto since_start = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    double last_checkpoint = 0, last_preview = 0;
    if (root)
        opts.after_pass = [&](const PassReport &r) {
            {
                std::lock_guard lock(bar_mutex);
                bar.set_pass(r.passes, r.spp, r.error);
            }
            double t = since_start();
            // The last call saves the completed passes, also after an interrupt.
            if (args.checkpoint_every > 0 &&
                (r.last || t - last_checkpoint >= args.checkpoint_every)) {
                write_checkpoint(state_file, key, r.state());
                last_checkpoint = t;
            }
            if (!args.preview.empty() && !r.last && t - last_preview >= args.preview_every) {
                write_image(film.develop(), args.preview, args.view);
                last_preview = t;
            }
            return true;
        };
    std::signal(SIGINT, on_stop_signal);
    std::signal(SIGTERM, on_stop_signal);

    std::thread ticker([&] {
        std::unique_lock lock(bar_mutex);
        while (!bar_wake.wait_for(lock, std::chrono::milliseconds(500), [&] { return !rendering; }))
            bar.update(fraction);
    });
    RenderStats stats;
    // An integrator that cannot share its work renders on rank 0 alone.
    const bool renders = root || integrator.distributed();
    if (!integrator.distributed() && ranks.size() > 1)
        radiant::info("{} does not render across ranks: rank 0 renders alone",
                      integrator.plugin_name());
    try {
        if (renders) {
            // --threads holds for a preprocess too (photon maps, radiosity's solver).
            tbb::task_arena(opts.threads > 0 ? opts.threads : tbb::task_arena::automatic)
                .execute([&] { integrator.preprocess(scene, opts); });
            opts.elapsed = since_start();
            stats = integrator.render(scene, opts);
        }
    } catch (...) {
        stop_ticker(ticker, bar_mutex, bar_wake, rendering);
        throw;
    }
    stop_ticker(ticker, bar_mutex, bar_wake, rendering);
    bar.finish();
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    // Every rank has finished before rank 0 writes: when one dies or hangs, the job ends with
    // no file at the output path.
    ranks.finish();
    if (!root) return 0;

    Image img = film.develop();
    img.metadata["radiant:version"] = RADIANT_VERSION;
    img.metadata["radiant:integrator"] = integrator.plugin_name();
    img.metadata["radiant:spp"] = std::to_string(stats.spp);
    img.metadata["radiant:seed"] = std::to_string(sampler.seed());
    img.metadata["radiant:seconds"] = fmt::format("{:.3f}", stats.seconds);
    img.metadata["radiant:invalid_samples"] = std::to_string(stats.invalid_samples);
    img.metadata["radiant:interrupted"] = stats.cancelled ? "true" : "false";
    img.metadata["radiant:stopped_by"] = stop_reason_name(stats.stopped_by);
    if (integrator.resumable()) img.metadata["radiant:passes"] = std::to_string(stats.passes);
    if (std::isfinite(stats.error_estimate))
        img.metadata["radiant:error_estimate"] = fmt::format("{:.6g}", stats.error_estimate);
    for (const fs::path &out : outputs) write_image(img, out, args.view);

    if (stats.invalid_samples > 0)
        warn("{} sample(s) were NaN or infinite and were left out", stats.invalid_samples);
    radiant::info("{}x{}, {} spp, {:.2f} s, {:.3g} samples/s{} -> {}", film.width(), film.height(),
                  stats.spp, stats.seconds, double(stats.samples) / std::max(stats.seconds, 1e-9),
                  stats.cancelled ? " (interrupted)" : "", outputs.front().string());
    if (!stats.cancelled) return 0;
    return g_signal == SIGTERM ? 143 : 130;
}

int compare(const CompareArgs &args) {
    if (args.mitsuba_criterion) {
        if (args.ref_var.empty()) throw Error("--mitsuba-criterion needs --ref-var");
        Estimate test = read_estimate(args.test, "", args.spp_test);
        if (test.spp == 0) throw Error("the render's sample count is unknown; give --spp-test");
        MitsubaVerdict v =
            mitsuba_criterion(test.mean, test.spp, read_image(args.ref), read_image(args.ref_var));
        std::printf("%s\n", v.summary().c_str());
        return v.passed ? 0 : 1;
    }
    Estimate test = read_estimate(args.test, args.test_var, args.spp_test);
    Estimate ref = read_estimate(args.ref, args.ref_var, args.spp_ref);
    CompareResult res = radiant::compare(test, ref);
    if (!args.out_dir.empty()) {
        fs::create_directories(args.out_dir);
        write_image(res.p_values, args.out_dir / "p_values.exr");
        write_image(res.difference, args.out_dir / "difference.exr");
    }
    std::printf("%s\n", res.summary().c_str());
    return res.passed() ? 0 : 1;
}

int plugins() {
    auto &reg = PluginRegistry::instance();
    auto all = reg.list_all();
    for (const PluginInfo &p : all)
        std::printf("%-16s %-11s %s\n", p.name, kind_tag(p.kind), p.description);
    std::printf("(%zu plugins; searched", all.size());
    for (const auto &dir : reg.search_path()) std::printf(" %s", dir.c_str());
    std::printf(")\n");
    return 0;
}

int info(const fs::path &file, const ParserOptions &opts) {
    // The parsed objects alone: what a scene holds needs no acceleration structure.
    SceneObjects obj = load_scene_file(file, opts);
    const Sensor &sensor = *obj.sensor;
    const Film &film = sensor.film();
    std::printf("scene       %s\n", file.c_str());
    std::printf("integrator  %s\n", obj.integrator->plugin_name().c_str());
    std::printf("sensor      %s, film %s %dx%d, sampler %s %u spp\n", sensor.plugin_name().c_str(),
                film.plugin_name().c_str(), film.width(), film.height(),
                sensor.sampler().plugin_name().c_str(), sensor.sampler().sample_count());
    uint64_t tris = 0;
    size_t emitters = obj.emitters.size();
    for (const auto &s : obj.shapes) {
        if (const Mesh *m = s->as_mesh()) tris += m->triangle_count();
        emitters += s->emitter() != nullptr;
    }
    std::printf("shapes      %zu (%llu triangles)\n", obj.shapes.size(), (unsigned long long)tris);
    std::printf("emitters    %zu\n", emitters);
    std::printf("plugins    ");
    for (const std::string &name : PluginRegistry::instance().loaded())
        std::printf(" %s", name.c_str());
    std::printf("\n");
    return 0;
}

} // namespace radiant::cli
