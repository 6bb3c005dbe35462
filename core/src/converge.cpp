#include "radiant/converge.h"

#include <fmt/format.h>
#include <tbb/task_arena.h>

#include <chrono>

namespace radiant {

std::vector<ConvergePoint>
converge_series(Scene &scene, const Estimate &ref, size_t series, double budget, uint32_t max_spp,
                const RenderOptions &opts,
                const std::function<void(const ConvergePoint &)> &on_point) {
    std::vector<ConvergePoint> points;
    double total = 0;
    for (uint32_t spp = 1, step = 0; total < budget && spp <= max_spp; spp *= 2, ++step) {
        Sampler &sampler = scene.sensor().sampler();
        sampler.set_sample_count(spp);
        sampler.set_seed(1000 * series + step + 1);
        // A preprocess (photon maps, radiosity) depends on the seed and is part of the cost.
        auto start = std::chrono::steady_clock::now();
        tbb::task_arena(opts.threads > 0 ? opts.threads : tbb::task_arena::automatic).execute([&] {
            scene.integrator().preprocess(scene, opts);
        });
        RenderStats stats = scene.integrator().render(scene, opts);
        if (stats.cancelled) break;
        ConvergePoint p;
        p.spp = spp;
        p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        Image img = scene.sensor().film().develop();
        if (img.width != ref.mean.width || img.height != ref.mean.height)
            throw Error(fmt::format("the render is {}x{} but the reference {}x{}", img.width,
                                    img.height, ref.mean.width, ref.mean.height));
        p.relmse = relmse_corrected(img, ref);
        points.push_back(p);
        if (on_point) on_point(p);
        total += p.seconds;
    }
    return points;
}

} // namespace radiant
