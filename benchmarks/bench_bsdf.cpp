// Nanoseconds per BSDF sample, eval, pdf and eval_pdf, through the plugin interface.
#include "radiant/bsdf.h"
#include "radiant/plugin_registry.h"

#include <benchmark/benchmark.h>

#include <random>

using namespace radiant;

namespace {

void bsdf(benchmark::State &state, const std::string &plugin, int op) {
    auto b = std::static_pointer_cast<BSDF>(
        PluginRegistry::instance().create(plugin, PluginKind::BSDF, Properties(plugin, {})));
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(0, 1);
    std::vector<SurfaceInteraction> sis(1024);
    std::vector<Vector3f> wos(1024);
    for (size_t i = 0; i < sis.size(); ++i) {
        float z = u(rng), phi = 2 * Pi * u(rng), r = std::sqrt(1 - z * z);
        sis[i].wi = {r * std::cos(phi), r * std::sin(phi), z};
        wos[i] = {sis[i].wi.y, -sis[i].wi.x, sis[i].wi.z};
    }
    BSDFContext ctx;
    size_t i = 0;
    for (auto _ : state) {
        const SurfaceInteraction &si = sis[i % sis.size()];
        if (op == 0)
            benchmark::DoNotOptimize(b->sample(ctx, si, 0.3f, {0.6f, float(i % 97) / 97}));
        else if (op == 1)
            benchmark::DoNotOptimize(b->eval(ctx, si, wos[i % wos.size()]));
        else if (op == 2)
            benchmark::DoNotOptimize(b->pdf(ctx, si, wos[i % wos.size()]));
        else
            benchmark::DoNotOptimize(b->eval_pdf(ctx, si, wos[i % wos.size()]));
        ++i;
    }
}

} // namespace

BENCHMARK_CAPTURE(bsdf, diffuse_sample, "diffuse", 0);
BENCHMARK_CAPTURE(bsdf, diffuse_eval, "diffuse", 1);
BENCHMARK_CAPTURE(bsdf, diffuse_pdf, "diffuse", 2);
BENCHMARK_CAPTURE(bsdf, diffuse_eval_pdf, "diffuse", 3);
BENCHMARK_CAPTURE(bsdf, roughconductor_eval, "roughconductor", 1);
BENCHMARK_CAPTURE(bsdf, roughconductor_pdf, "roughconductor", 2);
BENCHMARK_CAPTURE(bsdf, roughconductor_eval_pdf, "roughconductor", 3);
BENCHMARK_CAPTURE(bsdf, principled_eval, "principled", 1);
BENCHMARK_CAPTURE(bsdf, principled_pdf, "principled", 2);
BENCHMARK_CAPTURE(bsdf, principled_eval_pdf, "principled", 3);
