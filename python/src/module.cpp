// radiant._radiant: the C++ half of the Python module. Scenes, renders, images, comparison and
// convergence through the same core calls as the program; python/radiant/__init__.py checks
// the arguments and gives the functions Mitsuba 3's names.
#include "radiant/compare.h"
#include "radiant/converge.h"
#include "radiant/image_io.h"
#include "radiant/parser.h"
#include "radiant/plugin_registry.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <tbb/task_arena.h>

#include <dlfcn.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <fstream>
#include <map>
#include <mutex>
#include <thread>

namespace py = pybind11;
namespace fs = std::filesystem;
using namespace radiant;

namespace {

/// Becomes radiant.SceneError: a scene that does not load, with the program's one line.
struct SceneLoadError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// Where a scene came from, so that it can be loaded again with another integrator: the
/// replacement keeps the parameters it reads, as with `radiant render --integrator`.
struct SceneSource {
    std::string file;
    std::string xml, name;
    fs::path base_dir;
    ParserOptions opts;
};

class PyScene {
public:
    explicit PyScene(SceneSource src) : m_src(std::move(src)) { get(""); }

    /// The scene as loaded with `integrator` replacing its own ("": its own) and rendering
    /// its sensor number `sensor`, loaded once.
    Scene &get(const std::string &integrator, int64_t sensor = 0) {
        const auto key = std::pair(integrator, sensor);
        std::unique_ptr<Scene> &scene = m_scenes[key];
        if (!scene) {
            ParserOptions opts = m_src.opts;
            opts.integrator = integrator;
            opts.sensor = sensor;
            try {
                scene = std::make_unique<Scene>(
                    m_src.file.empty()
                        ? load_scene_string(m_src.xml, opts, m_src.name, m_src.base_dir)
                        : load_scene_file(m_src.file, opts));
            } catch (const Error &e) {
                m_scenes.erase(key);
                throw SceneLoadError(e.what());
            }
        }
        return *scene;
    }
    const Scene &own() const { return *m_scenes.at({"", 0}); }
    const SceneSource &source() const { return m_src; }
    /// A scene's sampler and film serve one render at a time.
    std::mutex busy;

private:
    SceneSource m_src;
    std::map<std::pair<std::string, int64_t>, std::unique_ptr<Scene>> m_scenes;
};

/// Sample count and seed put back after a render, which sets them on the scene's sampler.
struct SamplerRestore {
    Sampler &sampler;
    uint32_t spp = sampler.sample_count();
    uint64_t seed = sampler.seed();
    ~SamplerRestore() {
        sampler.set_sample_count(spp);
        sampler.set_seed(seed);
    }
};

using Work = std::function<void(const std::atomic<bool> &cancel, std::atomic<double> &fraction)>;

/// Runs `work` on a thread of its own without the GIL. This thread wakes every 50 ms to run
/// Python's signal handlers (Ctrl-C cancels the work and raises KeyboardInterrupt) and to give
/// `progress` the fraction done; returns true when `progress` returned False, which cancels
/// the work and keeps what it did.
bool run_interruptible(const Work &work, const py::object &progress) {
    std::atomic<bool> cancel{false};
    std::atomic<double> fraction{0};
    std::mutex m;
    std::condition_variable cv;
    bool done = false;
    std::exception_ptr error;
    std::thread worker([&] {
        try {
            work(cancel, fraction);
        } catch (...) {
            error = std::current_exception();
        }
        std::lock_guard lock(m);
        done = true;
        cv.notify_all();
    });
    auto stop = [&] {
        cancel = true;
        py::gil_scoped_release release;
        worker.join();
    };
    bool stopped = false;
    double reported = -1;
    for (bool finished = false; !finished;) {
        {
            py::gil_scoped_release release;
            std::unique_lock lock(m);
            finished = cv.wait_for(lock, std::chrono::milliseconds(50), [&] { return done; });
        }
        if (PyErr_CheckSignals() != 0) {
            py::error_already_set e;
            stop();
            throw e;
        }
        double f = fraction.load();
        if (progress.is_none() || stopped || f == reported) continue;
        reported = f;
        try {
            if (progress(f).is(py::bool_(false))) stopped = cancel = true;
        } catch (...) {
            stop();
            throw;
        }
    }
    worker.join();
    if (error) std::rethrow_exception(error);
    return stopped;
}

std::shared_ptr<Image> render(PyScene &ps, uint32_t spp, uint64_t seed, int threads,
                              const std::string &integrator, int64_t sensor,
                              std::optional<double> time, std::optional<double> target_error,
                              const py::object &progress) {
    std::unique_lock lock(ps.busy, std::defer_lock);
    {
        py::gil_scoped_release release;
        lock.lock();
    }
    Scene *scene;
    {
        py::gil_scoped_release release;
        scene = &ps.get(integrator, sensor);
    }
    SamplerRestore restore{scene->sensor().sampler()};
    if (spp > 0) scene->sensor().sampler().set_sample_count(spp);
    scene->sensor().sampler().set_seed(seed);
    RenderStats stats;
    auto img = std::make_shared<Image>();
    bool stopped = run_interruptible(
        [&](const std::atomic<bool> &cancel, std::atomic<double> &fraction) {
            RenderOptions opts;
            opts.threads = threads;
            opts.cancel = &cancel;
            opts.progress = [&](double f) { fraction = f; };
            opts.time_budget = time.value_or(0);
            opts.target_error = target_error.value_or(0);
            const auto start = std::chrono::steady_clock::now();
            tbb::task_arena(threads > 0 ? threads : tbb::task_arena::automatic).execute([&] {
                scene->integrator().preprocess(*scene, opts);
            });
            opts.elapsed =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            stats = scene->integrator().render(*scene, opts);
            *img = scene->sensor().film().develop();
            // Integrators that do not report progress still end at 1.
            if (!cancel) fraction = 1;
        },
        progress);
    img->metadata["radiant:version"] = RADIANT_VERSION;
    img->metadata["radiant:integrator"] = scene->integrator().plugin_name();
    img->metadata["radiant:spp"] = std::to_string(stats.spp);
    img->metadata["radiant:seed"] = std::to_string(seed);
    img->metadata["radiant:seconds"] = fmt::format("{:.3f}", stats.seconds);
    img->metadata["radiant:invalid_samples"] = std::to_string(stats.invalid_samples);
    img->metadata["radiant:interrupted"] = stopped || stats.cancelled ? "true" : "false";
    img->metadata["radiant:stopped_by"] = stop_reason_name(stats.stopped_by);
    if (std::isfinite(stats.error_estimate))
        img->metadata["radiant:error_estimate"] = fmt::format("{:.6g}", stats.error_estimate);
    return img;
}

/// The samples per pixel behind an image, from its metadata as `radiant compare` reads it.
uint32_t metadata_spp(const Image &img) {
    for (const char *key : {"radiant:spp", "mitsuba:spp"}) {
        auto it = img.metadata.find(key);
        if (it != img.metadata.end()) return uint32_t(std::stoul(it->second));
    }
    return 0;
}

Estimate estimate(const Image &img, const Image *var, uint32_t spp) {
    return make_estimate(img, var, spp ? spp : metadata_spp(img));
}

/// Per integrator: its name and (spp, seconds, relMSE) at each doubling, as `radiant converge`
/// measures them (the same seeds), and whether `progress` stopped the study early.
py::tuple converge(PyScene &ps, const Image &ref, const Image &ref_var,
                   const std::vector<std::string> &integrators, double budget, uint32_t max_spp,
                   int threads, const py::object &progress) {
    Estimate reference = estimate(ref, &ref_var, 0);
    std::vector<std::pair<std::string, std::vector<ConvergePoint>>> series;
    std::unique_lock lock(ps.busy, std::defer_lock);
    {
        py::gil_scoped_release release;
        lock.lock();
    }
    bool stopped = run_interruptible(
        [&](const std::atomic<bool> &cancel, std::atomic<double> &fraction) {
            for (size_t k = 0; k < integrators.size() && !cancel; ++k) {
                Scene &scene = ps.get(integrators[k]);
                SamplerRestore restore{scene.sensor().sampler()};
                RenderOptions opts;
                opts.threads = threads;
                opts.cancel = &cancel;
                double spent = 0;
                auto points = converge_series(
                    scene, reference, k, budget, max_spp, opts, [&](const ConvergePoint &p) {
                        spent += p.seconds;
                        fraction = (double(k) + std::min(1.0, spent / budget)) /
                                   double(integrators.size());
                    });
                series.emplace_back(scene.integrator().plugin_name(), std::move(points));
            }
        },
        progress);
    py::list out;
    for (auto &[name, points] : series) {
        py::list rows;
        for (const ConvergePoint &p : points)
            rows.append(py::make_tuple(p.spp, p.seconds, p.relmse));
        out.append(py::make_tuple(name, rows));
    }
    return py::make_tuple(out, stopped);
}

std::shared_ptr<Image>
image_from_array(py::array_t<float, py::array::c_style | py::array::forcecast> a,
                 std::optional<std::vector<std::string>> channels,
                 std::map<std::string, std::string> metadata) {
    if (a.ndim() != 3 && a.ndim() != 2)
        throw py::value_error(fmt::format("Image: expected an array of shape (height, width) or "
                                          "(height, width, channels), got {} dimensions",
                                          a.ndim()));
    auto img = std::make_shared<Image>();
    img->height = int(a.shape(0));
    img->width = int(a.shape(1));
    size_t c = a.ndim() == 3 ? size_t(a.shape(2)) : 1;
    if (channels) {
        if (channels->size() != c)
            throw py::value_error(
                fmt::format("Image: {} channel names for {} channels", channels->size(), c));
        img->channels = *channels;
    } else if (c == 1 || c == 3 || c == 4) {
        img->channels = c == 1   ? std::vector<std::string>{"Y"}
                        : c == 3 ? std::vector<std::string>{"R", "G", "B"}
                                 : std::vector<std::string>{"R", "G", "B", "A"};
    } else {
        throw py::value_error(fmt::format("Image: name the {} channels (channels=[...])", c));
    }
    if (img->width == 0 || img->height == 0 || c == 0) throw py::value_error("Image: empty array");
    img->data.assign(a.data(), a.data() + a.size());
    img->metadata = std::move(metadata);
    return img;
}

py::bytes png_bytes(const Image &img, const std::string &view) {
    fs::path file = fs::temp_directory_path() /
                    fmt::format("radiant-{}-{}.png", getpid(), reinterpret_cast<uintptr_t>(&img));
    write_image(img, file, view);
    std::ifstream in(file, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    fs::remove(file);
    return py::bytes(bytes);
}

} // namespace

PYBIND11_MODULE(_radiant, m) {
    // Python opens extension modules with RTLD_LOCAL, which hides the core from the image
    // module (libradiant-images.so takes radiant::Error from the core that loads it, as the
    // program's core is global): make the already loaded core global.
    Dl_info core{};
    if (dladdr(reinterpret_cast<void *>(&read_image), &core) && core.dli_fname)
        dlopen(core.dli_fname, RTLD_NOW | RTLD_NOLOAD | RTLD_GLOBAL);
    m.attr("__version__") = RADIANT_VERSION;
    auto error = py::register_exception<Error>(m, "Error", PyExc_RuntimeError);
    py::register_exception<SceneLoadError>(m, "SceneError", error.ptr());

    py::class_<PyScene, std::shared_ptr<PyScene>>(m, "Scene")
        .def_property_readonly("width",
                               [](const PyScene &s) { return s.own().sensor().film().width(); })
        .def_property_readonly("height",
                               [](const PyScene &s) { return s.own().sensor().film().height(); })
        .def_property_readonly(
            "spp", [](const PyScene &s) { return s.own().sensor().sampler().sample_count(); })
        .def_property_readonly("integrator",
                               [](const PyScene &s) { return s.own().integrator().plugin_name(); })
        .def("__repr__", [](const PyScene &s) {
            const Scene &sc = s.own();
            return fmt::format("<radiant.Scene {}: {}x{}, {} spp, integrator {}>",
                               s.source().file.empty() ? s.source().name : s.source().file,
                               sc.sensor().film().width(), sc.sensor().film().height(),
                               sc.sensor().sampler().sample_count(), sc.integrator().plugin_name());
        });

    m.def(
        "load_file",
        [](const std::string &file, std::map<std::string, std::string> defines) {
            SceneSource src;
            src.file = file;
            src.opts.defines = std::move(defines);
            py::gil_scoped_release release;
            return std::make_shared<PyScene>(std::move(src));
        },
        py::arg("path"), py::arg("defines"));
    m.def(
        "load_string",
        [](const std::string &xml, const std::string &name, const std::string &base_dir,
           std::map<std::string, std::string> defines) {
            SceneSource src;
            src.xml = xml, src.name = name, src.base_dir = base_dir;
            src.opts.defines = std::move(defines);
            py::gil_scoped_release release;
            return std::make_shared<PyScene>(std::move(src));
        },
        py::arg("xml"), py::arg("name"), py::arg("base_dir"), py::arg("defines"));

    py::class_<Image, std::shared_ptr<Image>>(m, "Image", py::buffer_protocol())
        .def(py::init(&image_from_array), py::arg("array"), py::arg("channels") = py::none(),
             py::arg("metadata") = std::map<std::string, std::string>{})
        .def_buffer([](Image &img) {
            size_t c = img.channels.size();
            return py::buffer_info(
                img.data.data(), sizeof(float), py::format_descriptor<float>::format(), 3,
                {size_t(img.height), size_t(img.width), c},
                {sizeof(float) * c * img.width, sizeof(float) * c, sizeof(float)});
        })
        .def_readonly("width", &Image::width)
        .def_readonly("height", &Image::height)
        .def_readonly("channels", &Image::channels)
        .def_readwrite("metadata", &Image::metadata)
        .def("_png", &png_bytes, py::arg("view"));

    m.def("render", &render, py::arg("scene"), py::arg("spp"), py::arg("seed"), py::arg("threads"),
          py::arg("integrator"), py::arg("sensor"), py::arg("time"), py::arg("target_error"),
          py::arg("progress"));
    m.def(
        "write",
        [](const std::string &file, const Image &img, const std::string &view) {
            py::gil_scoped_release release;
            write_image(img, file, view);
        },
        py::arg("path"), py::arg("image"), py::arg("view"));
    m.def(
        "read",
        [](const std::string &file) {
            py::gil_scoped_release release;
            return std::make_shared<Image>(read_image(file));
        },
        py::arg("path"));

    py::class_<CompareResult>(m, "CompareResult")
        .def_property_readonly("passed", &CompareResult::passed)
        .def_readonly("mse", &CompareResult::mse)
        .def_readonly("relmse", &CompareResult::relmse)
        .def_readonly("bias", &CompareResult::bias)
        .def_readonly("bias_stderr", &CompareResult::bias_stderr)
        .def_readonly("pass_fraction", &CompareResult::pass_fraction)
        .def_readonly("exact_mismatches", &CompareResult::exact_mismatches)
        .def_readonly("global_p", &CompareResult::global_p)
        .def_readonly("pixels_ok", &CompareResult::pixels_ok)
        .def_readonly("global_ok", &CompareResult::global_ok)
        .def_property_readonly("test_noise",
                               [](const CompareResult &r) {
                                   switch (r.test_noise) {
                                   case CompareResult::TestNoise::Own:
                                       return "own";
                                   case CompareResult::TestNoise::FromReference:
                                       return "from_reference";
                                   default:
                                       return "ignored";
                                   }
                               })
        .def_property_readonly(
            "p_values", [](const CompareResult &r) { return std::make_shared<Image>(r.p_values); })
        .def_property_readonly(
            "difference",
            [](const CompareResult &r) { return std::make_shared<Image>(r.difference); })
        .def_property_readonly("summary", &CompareResult::summary)
        .def("__repr__",
             [](const CompareResult &r) { return "<radiant.CompareResult " + r.summary() + ">"; });
    m.def(
        "compare",
        [](const Image &test, const Image *test_var, const Image &ref, const Image *ref_var,
           uint32_t test_spp, uint32_t ref_spp) {
            py::gil_scoped_release release;
            return radiant::compare(estimate(test, test_var, test_spp),
                                    estimate(ref, ref_var, ref_spp));
        },
        py::arg("test"), py::arg("test_var").none(true), py::arg("ref"),
        py::arg("ref_var").none(true), py::arg("test_spp"), py::arg("ref_spp"));
    m.def("converge", &converge, py::arg("scene"), py::arg("ref"), py::arg("ref_var"),
          py::arg("integrators"), py::arg("budget"), py::arg("max_spp"), py::arg("threads"),
          py::arg("progress"));
    m.def("plugins", [] {
        py::list out;
        for (const PluginInfo &p : PluginRegistry::instance().list_all())
            out.append(py::make_tuple(p.name, kind_tag(p.kind), p.description));
        return out;
    });
    m.def("plugin_path", [] {
        std::vector<std::string> out;
        for (const fs::path &p : PluginRegistry::instance().search_path()) out.push_back(p);
        return out;
    });
    m.def(
        "plugin_kind",
        [](const std::string &name) {
            try {
                return std::string(kind_tag(PluginRegistry::instance().find(name).kind));
            } catch (const Error &e) {
                throw SceneLoadError(e.what());
            }
        },
        py::arg("name"));
}
