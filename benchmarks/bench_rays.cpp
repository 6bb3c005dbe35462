// Rays per second through radiant's ray path (Scene::ray_intersect with its surface
// interaction, Scene::ray_test, and Scene::ray_intersect_packet on scanline-ordered camera
// rays, with and without the surface interaction) on reference scenes, with camera rays and with
// rays bounced once off the first hit; bench_embree.cpp traces the same rays through Embree alone.
#include "bench_scenes.h"

#include <benchmark/benchmark.h>

using namespace radiant;

namespace {

void intersect(benchmark::State &state, const std::string &name, bool bounce, bool shadow) {
    bench::Loaded &l = bench::load(name);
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

void packet(benchmark::State &state, const std::string &name, HitDetail detail) {
    bench::Loaded &l = bench::load(name);
    constexpr int P = Scene::PacketSize;
    const size_t packets = l.coherent.size() / P;
    SurfaceInteraction hits[P];
    size_t i = 0;
    for (auto _ : state) {
        l.scene->ray_intersect_packet(&l.coherent[P * (i++ % packets)], P, hits, RayVisibility::All,
                                      detail, true);
        benchmark::DoNotOptimize(hits[0].t);
    }
    state.counters["rays/s"] =
        benchmark::Counter(double(P) * double(state.iterations()), benchmark::Counter::kIsRate);
}

} // namespace

#define RADIANT_RAY_BENCH(name, id)                                                                \
    BENCHMARK_CAPTURE(intersect, id##_camera, name, false, false)                                  \
        ->ThreadRange(1, 2)                                                                        \
        ->UseRealTime();                                                                           \
    BENCHMARK_CAPTURE(intersect, id##_bounce, name, true, false)                                   \
        ->ThreadRange(1, 2)                                                                        \
        ->UseRealTime();                                                                           \
    BENCHMARK_CAPTURE(intersect, id##_shadow, name, true, true)->ThreadRange(1, 2)->UseRealTime(); \
    BENCHMARK_CAPTURE(packet, id##_scanline_packet8, name, HitDetail::Full);                       \
    BENCHMARK_CAPTURE(packet, id##_scanline_packet8_preliminary, name, HitDetail::Preliminary);

RADIANT_RAY_BENCH("cornell-box", cornell_box)
RADIANT_RAY_BENCH("constant-sphere", constant_sphere)
RADIANT_RAY_BENCH("indirect-room", indirect_room)
RADIANT_RAY_BENCH("textured", textured)
