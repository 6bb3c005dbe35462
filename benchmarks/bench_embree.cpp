// Embree's own rate for the rays of bench_rays.cpp, the limit of radiant's ray path: the
// scene's triangles in one Embree scene built with radiant's flags, traced one ray at a time
// (rtcIntersect1, rtcOccluded1) and as packets of 8 (rtcIntersect8, the batch a wavefront
// integrator would trace), without any surface interaction. Mesh scenes only (radiant's other
// shapes are Embree user geometry whose cost is their own).
#include "bench_scenes.h"
#include "radiant/mesh.h"

#include <benchmark/benchmark.h>
#include <embree3/rtcore.h>

#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>

using namespace radiant;

namespace {

struct Raw {
    RTCDevice device = rtcNewDevice(nullptr);
    RTCScene scene = rtcNewScene(device);
    ~Raw() { rtcReleaseScene(scene), rtcReleaseDevice(device); }
};

Raw &raw(const std::string &name) {
    static std::mutex mutex;
    std::lock_guard lock(mutex);
    static std::map<std::string, std::unique_ptr<Raw>> cache;
    auto &r = cache[name];
    if (r) return *r;
    r = std::make_unique<Raw>();
    rtcSetSceneFlags(r->scene, RTC_SCENE_FLAG_NONE);
    rtcSetSceneBuildQuality(r->scene, RTC_BUILD_QUALITY_HIGH);
    for (const auto &shape : bench::load(name).scene->shapes()) {
        const Mesh *mesh = shape->as_mesh();
        if (!mesh) throw std::runtime_error(name + " holds a shape that is not a mesh");
        if (mesh->triangle_count() == 0) continue;
        RTCGeometry g = rtcNewGeometry(r->device, RTC_GEOMETRY_TYPE_TRIANGLE);
        rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                   mesh->positions().data(), 0, sizeof(Point3f),
                                   mesh->positions().size());
        rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                   mesh->indices().data(), 0, 3 * sizeof(uint32_t),
                                   mesh->triangle_count());
        rtcCommitGeometry(g);
        rtcAttachGeometry(r->scene, g);
        rtcReleaseGeometry(g);
    }
    rtcCommitScene(r->scene);
    return *r;
}

RTCRay to_rtc(const Ray &r) {
    return {r.o.x, r.o.y, r.o.z, r.tmin, r.d.x, r.d.y, r.d.z, 0, r.tmax, ~0u, 0, 0};
}

void one(benchmark::State &state, const std::string &name, int kind) {
    const bench::Loaded &l = bench::load(name);
    const std::vector<Ray> &rays = kind == 0 ? l.camera : kind == 3 ? l.coherent : l.bounce;
    RTCScene scene = raw(name).scene;
    size_t i = 0;
    for (auto _ : state) {
        RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        RTCRayHit rh{};
        rh.ray = to_rtc(rays[i++ % rays.size()]);
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        if (kind == 2) {
            rtcOccluded1(scene, &ctx, &rh.ray);
            benchmark::DoNotOptimize(rh.ray.tfar);
        } else {
            rtcIntersect1(scene, &ctx, &rh);
            benchmark::DoNotOptimize(rh.hit.geomID);
        }
    }
    state.counters["rays/s"] =
        benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

void packet8(benchmark::State &state, const std::string &name, bool coherent) {
    const bench::Loaded &l = bench::load(name);
    const std::vector<Ray> &rays = coherent ? l.coherent : l.bounce;
    RTCScene scene = raw(name).scene;
    size_t i = 0;
    for (auto _ : state) {
        alignas(32) RTCRayHit8 rh{};
        alignas(32) int valid[8];
        for (int k = 0; k < 8; ++k) {
            const Ray &r = rays[i++ % rays.size()];
            rh.ray.org_x[k] = r.o.x, rh.ray.org_y[k] = r.o.y, rh.ray.org_z[k] = r.o.z;
            rh.ray.dir_x[k] = r.d.x, rh.ray.dir_y[k] = r.d.y, rh.ray.dir_z[k] = r.d.z;
            rh.ray.tnear[k] = r.tmin, rh.ray.tfar[k] = r.tmax, rh.ray.mask[k] = ~0u;
            rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID, valid[k] = -1;
        }
        RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        if (coherent) ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        rtcIntersect8(valid, scene, &ctx, &rh);
        benchmark::DoNotOptimize(rh.hit.geomID[0]);
    }
    state.counters["rays/s"] =
        benchmark::Counter(8.0 * double(state.iterations()), benchmark::Counter::kIsRate);
}

// Shadow rays from neighbouring pixels' first hits to light samples, as a pixel packet's
// next-event estimation would trace them, one at a time (packet false) or as packets of 8.
void shadow_coherent(benchmark::State &state, const std::string &name, bool packet) {
    const bench::Loaded &l = bench::load(name);
    static std::map<std::string, std::vector<Ray>> cache;
    static std::mutex mutex;
    std::vector<Ray> *rays;
    {
        std::lock_guard lock(mutex);
        rays = &cache[name];
        if (rays->empty()) {
            uint32_t i = 0;
            for (const Ray &r : l.coherent) {
                SurfaceInteraction si = l.scene->ray_intersect(r);
                if (!si.is_valid()) continue;
                float u = float(i++ % 64) / 64, v = float((i * 37) % 64) / 64;
                DirectionSample ds = l.scene->sample_emitter_direction(si, {u, v}, false).ds;
                if (ds.pdf > 0 && ds.dist < Inf) rays->push_back(si.spawn_ray_to(ds.p));
            }
        }
    }
    RTCScene scene = raw(name).scene;
    size_t i = 0;
    for (auto _ : state) {
        RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        if (!packet) {
            RTCRay r = to_rtc((*rays)[i++ % rays->size()]);
            rtcOccluded1(scene, &ctx, &r);
            benchmark::DoNotOptimize(r.tfar);
            continue;
        }
        alignas(32) RTCRay8 rp{};
        alignas(32) int valid[8];
        for (int k = 0; k < 8; ++k) {
            const Ray &r = (*rays)[i++ % rays->size()];
            rp.org_x[k] = r.o.x, rp.org_y[k] = r.o.y, rp.org_z[k] = r.o.z;
            rp.dir_x[k] = r.d.x, rp.dir_y[k] = r.d.y, rp.dir_z[k] = r.d.z;
            rp.tnear[k] = r.tmin, rp.tfar[k] = r.tmax, rp.mask[k] = ~0u, valid[k] = -1;
        }
        rtcOccluded8(valid, scene, &ctx, &rp);
        benchmark::DoNotOptimize(rp.tfar[0]);
    }
    state.counters["rays/s"] = benchmark::Counter((packet ? 8.0 : 1.0) * double(state.iterations()),
                                                  benchmark::Counter::kIsRate);
}

} // namespace

#define RADIANT_EMBREE_BENCH(name, id)                                                             \
    BENCHMARK_CAPTURE(one, embree_##id##_camera, name, 0)->ThreadRange(1, 2)->UseRealTime();       \
    BENCHMARK_CAPTURE(one, embree_##id##_bounce, name, 1)->ThreadRange(1, 2)->UseRealTime();       \
    BENCHMARK_CAPTURE(one, embree_##id##_shadow, name, 2)->ThreadRange(1, 2)->UseRealTime();       \
    BENCHMARK_CAPTURE(one, embree_##id##_scanline, name, 3);                                       \
    BENCHMARK_CAPTURE(packet8, embree_##id##_scanline_packet8, name, true);                        \
    BENCHMARK_CAPTURE(packet8, embree_##id##_bounce_packet8, name, false);                         \
    BENCHMARK_CAPTURE(shadow_coherent, embree_##id##_light_shadow, name, false);                   \
    BENCHMARK_CAPTURE(shadow_coherent, embree_##id##_light_shadow_packet8, name, true);

RADIANT_EMBREE_BENCH("cornell-box", cornell_box)
RADIANT_EMBREE_BENCH("indirect-room", indirect_room)
