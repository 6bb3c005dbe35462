#include "bench_scenes.h"
#include "radiant/parser.h"

#include <fstream>
#include <map>
#include <mutex>
#include <random>
#include <sstream>

namespace fs = std::filesystem;

namespace radiant::bench {

Loaded &load(const std::string &name) {
    // Benchmarks with two threads call this from both.
    static std::mutex mutex;
    std::lock_guard lock(mutex);
    static std::map<std::string, Loaded> cache;
    auto it = cache.find(name);
    if (it != cache.end()) return it->second;
    const fs::path root = RADIANT_SOURCE_DIR;
    std::ifstream in(root / "scenes/validation/list.txt");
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
    l.scene = std::make_unique<Scene>(load_scene_file(root / file, opts));
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0, 1);
    const Sensor &sensor = l.scene->sensor();
    for (int i = 0; i < 1 << 16; ++i) {
        auto [ray, w] = sensor.sample_ray({u(rng), u(rng)}, {u(rng), u(rng)});
        l.camera.push_back(ray);
        SurfaceInteraction si = l.scene->ray_intersect(ray);
        if (!si.is_valid()) continue;
        Vector3f d = si.to_world(Vector3f(u(rng) - 0.5f, u(rng) - 0.5f, 0.6f));
        l.bounce.push_back(si.spawn_ray(normalize(d)));
    }
    for (int y = 0; y < 256; ++y)
        for (int x = 0; x < 256; ++x)
            l.coherent.push_back(
                sensor.sample_ray({(x + u(rng)) / 256, (y + u(rng)) / 256}, {0.5f, 0.5f}).ray);
    return l;
}

} // namespace radiant::bench
