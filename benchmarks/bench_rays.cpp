// Rays per second through the scene BVH (closest hit and shadow queries) on the reference
// scenes, with camera rays and with rays bounced once off the first hit.
#include "radiant/parser.h"
#include "radiant/scene.h"

#include <benchmark/benchmark.h>

#include <fstream>
#include <random>
#include <sstream>

namespace fs = std::filesystem;
using namespace radiant;

namespace {

const fs::path Root = RADIANT_SOURCE_DIR;

struct Loaded {
    std::unique_ptr<Scene> scene;
    std::vector<Ray> camera, bounce;
};

/// Loads a reference scene from scenes/validation/list.txt and prepares rays.
Loaded &load(const std::string &name) {
    static std::map<std::string, Loaded> cache;
    auto it = cache.find(name);
    if (it != cache.end()) return it->second;
    std::ifstream in(Root / "scenes/validation/list.txt");
    ParserOptions opts;
    std::string line, file;
    while (std::getline(in, line)) {
        std::istringstream words(line.substr(0, line.find('#')));
        std::string n;
        if (!(words >> n >> file) || n != name) continue;
        for (std::string kv; words >> kv;)
            if (kv[0] != '!')
                opts.defines[kv.substr(0, kv.find('='))] = kv.substr(kv.find('=') + 1);
        break;
    }
    Loaded &l = cache[name];
    l.scene = std::make_unique<Scene>(load_scene_file(Root / file, opts));
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0, 1);
    for (int i = 0; i < 1 << 16; ++i) {
        auto [ray, w] = l.scene->sensor().sample_ray({u(rng), u(rng)}, {u(rng), u(rng)});
        l.camera.push_back(ray);
        SurfaceInteraction si = l.scene->ray_intersect(ray);
        if (!si.is_valid()) continue;
        Vector3f d = si.to_world(Vector3f(u(rng) - 0.5f, u(rng) - 0.5f, 0.6f));
        l.bounce.push_back(si.spawn_ray(normalize(d)));
    }
    return l;
}

void intersect(benchmark::State &state, const std::string &name, bool bounce, bool shadow) {
    Loaded &l = load(name);
    const std::vector<Ray> &rays = bounce ? l.bounce : l.camera;
    size_t i = 0;
    for (auto _ : state) {
        const Ray &r = rays[i++ % rays.size()];
        if (shadow)
            benchmark::DoNotOptimize(l.scene->ray_test(r));
        else
            benchmark::DoNotOptimize(l.scene->ray_intersect(r));
    }
    state.counters["rays/s"] =
        benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

} // namespace

#define RADIANT_RAY_BENCH(name, id)                                                                \
    BENCHMARK_CAPTURE(intersect, id##_camera, name, false, false);                                 \
    BENCHMARK_CAPTURE(intersect, id##_bounce, name, true, false);                                  \
    BENCHMARK_CAPTURE(intersect, id##_shadow, name, true, true);

RADIANT_RAY_BENCH("cornell-box", cornell_box)
RADIANT_RAY_BENCH("constant-sphere", constant_sphere)
RADIANT_RAY_BENCH("indirect-room", indirect_room)
RADIANT_RAY_BENCH("textured", textured)
