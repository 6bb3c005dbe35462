// Light tracer (Mitsuba 3 `ptracer`): paths start on the emitters and every vertex is
// connected to the sensor, its contribution splatted where the sensor sees it. Emitters are
// connected too (what the camera sees of them directly) unless hide_emitters. Light paths are
// cut into fixed chunks; each renders into its own film-sized block and the blocks merge in
// chunk order, so the image does not depend on the thread count (a few chunks per thread are
// in flight at once). The spread of the chunk
// images gives each pixel's variance, which is how `moment` gets it from this integrator.
#include "radiant/bsdf.h"
#include "radiant/integrator.h"
#include "radiant/plugin.h"
#include "radiant/sampler.h"
#include "radiant/scene.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <array>
#include <chrono>
#include <cmath>
#include <mutex>
#include <unordered_map>

namespace radiant {

class ParticleTracer final : public Integrator {
public:
    explicit ParticleTracer(const Properties &props) {
        m_max_depth = read_max_depth(props);
        m_rr_depth = read_rr_depth(props);
        m_hide_emitters = props.get_bool("hide_emitters", false);
        // Mitsuba splits the light paths into passes to bound its memory; the image does not
        // depend on it, and radiant's chunks already bound memory.
        props.ignore({"samples_per_pass"});
    }

    bool can_record_moments() const override { return true; }

    RenderStats render(const Scene &scene, const RenderOptions &opts) override {
        auto start = std::chrono::steady_clock::now();
        const Sensor &sensor = scene.sensor();
        Film &film = sensor.film();
        const Sampler &proto = sensor.sampler();
        film.prepare(m_record_moments);
        const int w = film.width(), h = film.height();
        const uint64_t npix = uint64_t(w) * h, spp = proto.sample_count(), total = npix * spp;
        // At least 64 chunks (for the variance), at most 2^20 paths each (for parallelism).
        const uint64_t chunks =
            std::max<uint64_t>(std::min<uint64_t>(64, total), (total + (1u << 20) - 1) >> 20);
        std::unordered_map<const Emitter *, const Shape *> shape_of;
        for (const auto &shape : scene.shapes())
            if (shape->emitter()) shape_of[shape->emitter()] = shape.get();

        std::vector<double> sum(npix * 3, 0.0), sum2(npix * 3, 0.0);
        std::vector<std::unique_ptr<ImageBlock>> finished(chunks);
        std::vector<uint64_t> finished_paths(chunks);
        size_t next_merge = 0;
        std::mutex merge_mutex;
        std::atomic<uint64_t> invalid{0}, traced{0};
        std::atomic<bool> cancelled{false};
        auto stop = [&] { return opts.cancel && opts.cancel->load(std::memory_order_relaxed); };

        auto render_chunk = [&](uint64_t c) {
            uint64_t first = c * total / chunks, last = (c + 1) * total / chunks, done = 0;
            auto block = film.create_block(0, 0, w, h);
            auto sampler = proto.clone();
            uint64_t bad = 0;
            for (uint64_t i = first; i < last && !stop(); ++i, ++done) {
                // Light path i uses the random numbers of camera sample i / npix of pixel i % npix.
                sampler->start(uint32_t(i % npix % w), uint32_t(i % npix / w), uint32_t(i / npix));
                bad += trace(scene, sensor, shape_of, *sampler, *block, w, h);
            }
            invalid += bad, traced += done;
            if (stop()) cancelled = true;
            std::lock_guard lock(merge_mutex);
            finished[c] = std::move(block);
            finished_paths[c] = done;
            while (next_merge < chunks && finished[next_merge]) {
                ImageBlock &b = *finished[next_merge];
                double scale = finished_paths[next_merge] > 0
                                   ? double(npix) / double(finished_paths[next_merge])
                                   : 0.0;
                for (int y = 0; y < h; ++y)
                    for (int x = 0; x < w; ++x) {
                        std::array<double, 3> s = b.color_sum(x, y);
                        size_t k = (size_t(y) * w + x) * 3;
                        for (int j = 0; j < 3; ++j)
                            sum[k + j] += s[j], sum2[k + j] += (s[j] * scale) * (s[j] * scale);
                    }
                finished[next_merge].reset();
                ++next_merge;
                if (opts.progress) opts.progress(double(next_merge) / double(chunks));
            }
        };

        tbb::task_arena arena(opts.threads > 0 ? opts.threads : tbb::task_arena::automatic);
        // Chunks run in windows of twice the thread count: a block waits for every earlier one
        // to merge, so this bounds the film-sized blocks alive at once.
        const uint64_t window = 2 * uint64_t(std::max(1, arena.max_concurrency()));
        // A time budget ends the render before a window that would not fit; the image is
        // normalised by the paths traced, so it stays unbiased.
        const double budget = time_budget(opts);
        bool over_time = false;
        arena.execute([&] {
            auto window_start = std::chrono::steady_clock::now();
            for (uint64_t c0 = 0; c0 < chunks && !stop() && !over_time; c0 += window) {
                tbb::parallel_for(
                    tbb::blocked_range<uint64_t>(c0, std::min(chunks, c0 + window), 1),
                    [&](const tbb::blocked_range<uint64_t> &r) {
                        for (uint64_t c = r.begin(); c != r.end(); ++c) render_chunk(c);
                    },
                    tbb::simple_partitioner());
                auto now = std::chrono::steady_clock::now();
                over_time =
                    budget > 0 && c0 + window < chunks &&
                    std::chrono::duration<double>((now - start) + (now - window_start)).count() >
                        budget;
                window_start = now;
            }
        });
        // A stop between windows leaves the later chunks unrendered.
        if (traced.load() < total && stop()) cancelled = true;

        // Pixel value: npix / paths * the sum of its splats. With moments, m2 is set so that
        // (m2 - mean^2) / spp is the variance of the mean that the chunk images show.
        const uint64_t paths = traced.load();
        auto out = film.create_block(0, 0, w, h);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                std::array<double, 3> px, m2{};
                size_t k = (size_t(y) * w + x) * 3;
                for (int j = 0; j < 3; ++j) {
                    double mean = paths ? sum[k + j] * double(npix) / double(paths) : 0.0;
                    px[j] = mean;
                    if (!m_record_moments) continue;
                    // A single chunk (fewer than 2 light paths) shows no spread.
                    double K = double(chunks);
                    double var_chunk =
                        K > 1 ? std::max(sum2[k + j] / K - mean * mean, 0.0) * K / (K - 1) : 0.0;
                    m2[j] = mean * mean + double(spp) * var_chunk / K;
                }
                out->set_pixel(x, y, px, m2);
            }
        film.put_block(*out);

        RenderStats stats;
        stats.spp = uint32_t(spp);
        stats.samples = paths;
        stats.invalid_samples = invalid;
        stats.cancelled = cancelled;
        if (cancelled) stats.stopped_by = StopReason::Interrupted;
        if (over_time) stats.stopped_by = StopReason::Time;
        stats.seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return stats;
    }

private:
    /// Traces one light path into `block`; returns the number of non-finite contributions.
    uint64_t trace(const Scene &scene, const Sensor &sensor,
                   const std::unordered_map<const Emitter *, const Shape *> &shape_of,
                   Sampler &sampler, ImageBlock &block, int w, int h) const {
        if (m_max_depth == 0) return 0;
        uint64_t bad = 0;
        auto splat = [&](const SensorDirectionSample &s, Color value) {
            if (!value.is_finite()) {
                ++bad;
                return;
            }
            block.splat({s.film_pos.x * float(w), s.film_pos.y * float(h)}, value);
        };
        EmitterChoice pick = scene.sample_emitter(sampler.next_1d());
        if (!pick.emitter || !(pick.pmf > 0)) return 0;

        // The emitter seen directly (one path segment): a point on a surface emitter.
        Point2f u_pos = sampler.next_2d(), u_lens = sampler.next_2d();
        auto it = shape_of.find(pick.emitter);
        if (!m_hide_emitters && it != shape_of.end()) {
            PositionSample ps = it->second->sample_position(u_pos);
            if (ps.pdf > 0) {
                SurfaceInteraction at;
                at.p = ps.p, at.n = ps.n, at.uv = ps.uv, at.shape = it->second;
                at.sh_frame = Frame(ps.n);
                at.p_error = abs(ps.p) * gamma_bound(8);
                auto [s, importance] = sensor.sample_direction(at, u_lens);
                if (!importance.is_black()) {
                    at.wi = at.to_local(s.d);
                    Color Le = pick.emitter->eval(at);
                    if (!Le.is_black() && !scene.ray_test(at.spawn_ray_to(s.p)))
                        splat(s,
                              Le * importance * (std::abs(dot(ps.n, s.d)) / (ps.pdf * pick.pmf)));
                }
            }
        }

        Point2f u1 = sampler.next_2d(), u2 = sampler.next_2d();
        auto [ray, power] = pick.emitter->sample_ray(u1, u2);
        Color beta = power / pick.pmf;
        if (beta.is_black() || !beta.is_finite()) return bad;
        BSDFContext ctx;
        ctx.mode = TransportMode::Importance;
        // depth: path segments from the sensor to the current vertex, counted as `path` does.
        for (uint32_t depth = 1;; ++depth) {
            SurfaceInteraction si = scene.ray_intersect(ray);
            if (!si.is_valid() || depth + 1 > m_max_depth) break;
            const BSDF *bsdf = si.bsdf();
            Vector3f wi_world = -ray.d;

            if (bsdf->flags() & Smooth) {
                auto [s, importance] = sensor.sample_direction(si, sampler.next_2d());
                if (!importance.is_black()) {
                    Vector3f wo = si.to_local(s.d);
                    Color f = bsdf->eval(ctx, si, wo) * shading_correction(si, wi_world, s.d);
                    if (!f.is_black() && !scene.ray_test(si.spawn_ray_to(s.p)))
                        splat(s, beta * f * importance);
                }
            }
            if (depth + 2 > m_max_depth) break;

            float uc = sampler.next_1d();
            auto [bs, weight] = bsdf->sample(ctx, si, uc, sampler.next_2d());
            if (weight.is_black() || !(bs.pdf > 0)) break;
            Vector3f wo_world = si.to_world(bs.wo);
            beta *= weight * shading_correction(si, wi_world, wo_world);
            ray = si.spawn_ray(wo_world);
            if (depth >= m_rr_depth) {
                float q = std::min(beta.max_value(), 0.95f);
                if (sampler.next_1d() >= q) break;
                beta = beta / q;
            }
        }
        return bad;
    }

    /// Veach's correction that makes shading normals symmetric for importance transport:
    /// |wi.ns| |wo.ng| / (|wi.ng| |wo.ns|), with wi towards the light and wo the new direction.
    static float shading_correction(const SurfaceInteraction &si, Vector3f wi, Vector3f wo) {
        float num = std::abs(dot(wi, si.sh_frame.n) * dot(wo, si.n));
        float den = std::abs(dot(wi, si.n) * dot(wo, si.sh_frame.n));
        return den > 0 ? num / den : 0.f;
    }

    uint32_t m_max_depth, m_rr_depth;
    bool m_hide_emitters;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::ParticleTracer, "Light tracer splatting every vertex to the sensor")
