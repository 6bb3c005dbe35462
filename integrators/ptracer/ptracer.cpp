// Light tracer (Mitsuba 3 `ptracer`): paths start on the emitters and every vertex is
// connected to the sensor, its contribution splatted where the sensor sees it. Emitters are
// connected too (what the camera sees of them directly) unless hide_emitters. Light paths are
// cut into fixed chunks; each renders into its own film-sized block and the blocks merge in
// chunk order, so the image does not depend on the thread count (a few chunks per thread are
// in flight at once). Across MPI ranks the chunks are handed out the same way and rank 0
// merges their images in the same order. The spread of the chunk
// images gives each pixel's variance, which is how `moment` gets it from this integrator.
#include "radiant/bsdf.h"
#include "radiant/cluster.h"
#include "radiant/error.h"
#include "radiant/integrator.h"
#include "radiant/plugin.h"
#include "radiant/sampler.h"
#include "radiant/scene.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <array>
#include <cmath>
#include <limits>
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
    bool resumable() const override { return true; }
    bool distributed() const override { return true; }

    RenderStats render(const Scene &scene, const RenderOptions &opts) override {
        auto now = [&] { return opts.now(); };
        const double start = now();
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

        // The merged chunks' sums (and sums of squares) per pixel and channel. Only whole
        // chunks merge, in chunk order: the first chunk an interrupt cuts ends the image.
        std::vector<double> sum(npix * 3, 0.0), sum2(npix * 3, 0.0);
        uint64_t merged = 0, invalid = 0;
        if (opts.resume) {
            // The chunks are cut from the total, so a state resumes at the spp it started with.
            const std::vector<double> &saved = opts.resume->extra;
            if (saved.size() != 3 + 6 * npix || saved[0] != double(total))
                fail("the saved state is not a light tracer's at {}x{} and {} spp (its chunks "
                     "are cut from the total, so it resumes at the spp it was started with)",
                     w, h, spp);
            merged = uint64_t(saved[1]), invalid = uint64_t(saved[2]);
            std::copy(saved.begin() + 3, saved.begin() + 3 + 3 * npix, sum.begin());
            std::copy(saved.begin() + 3 + 3 * npix, saved.end(), sum2.begin());
        }
        const uint64_t resumed = merged;
        auto first_path = [&](uint64_t c) { return c * total / chunks; };
        struct Finished {
            /// The chunk's colour sums per pixel and channel.
            std::vector<double> color;
            uint64_t invalid = 0;
            bool whole = false;
        };
        std::vector<Finished> finished(chunks);
        std::mutex merge_mutex;
        auto stop = [&] { return opts.cancel && opts.cancel->load(std::memory_order_relaxed); };

        // Traces chunk c: its colour sums, its non-finite contributions, whether it is whole.
        auto trace_chunk = [&](uint64_t c) {
            const uint64_t first = first_path(c), last = first_path(c + 1);
            auto block = film.create_block(0, 0, w, h);
            auto sampler = proto.clone();
            Finished f;
            uint64_t i = first;
            for (; i < last && !stop(); ++i) {
                // Light path i uses the random numbers of camera sample i / npix of pixel i % npix.
                sampler->start(uint32_t(i % npix % w), uint32_t(i % npix / w), uint32_t(i / npix));
                f.invalid += trace(scene, sensor, shape_of, *sampler, *block, w, h);
            }
            f.whole = i == last;
            f.color.resize(npix * 3);
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) {
                    std::array<double, 3> s = block->color_sum(x, y);
                    std::copy(s.begin(), s.end(), f.color.begin() + (size_t(y) * w + x) * 3);
                }
            return f;
        };
        // Rank 0: keeps chunk c and merges the finished chunks that follow the merged ones, in
        // chunk order. Another rank's chunk is only kept (on the message thread, which must
        // not stall); rank 0's threads and the end of the window merge it.
        auto merge = [&](uint64_t c, Finished f, bool keep_only) {
            std::lock_guard lock(merge_mutex);
            if (c < chunks) finished[c] = std::move(f);
            if (keep_only) return;
            while (merged < chunks && finished[merged].whole) {
                const std::vector<double> &color = finished[merged].color;
                // This chunk's own estimate of a pixel is npix / its paths times its splats.
                const double scale =
                    double(npix) / double(first_path(merged + 1) - first_path(merged));
                for (size_t k = 0; k < npix * 3; ++k)
                    sum[k] += color[k], sum2[k] += (color[k] * scale) * (color[k] * scale);
                invalid += finished[merged].invalid;
                finished[merged] = {};
                ++merged;
                if (opts.progress) opts.progress(double(merged) / double(chunks));
            }
        };
        uint64_t c0 = merged, c1 = merged;
        WorkItems window_items;
        window_items.run = [&](size_t k, const Bytes *in, Bytes *out) {
            Finished f = trace_chunk(c0 + k);
            if (!out) return merge(c0 + k, std::move(f), false);
            pack(*out, f.color);
            const uint64_t counts[2] = {f.invalid, uint64_t(f.whole)};
            pack(*out, counts, 2);
        };
        window_items.result = [&](size_t k, int, const Bytes &out) {
            size_t at = 0;
            Finished f;
            f.color = unpack<double>(out, at);
            std::vector<uint64_t> counts = unpack<uint64_t>(out, at);
            f.invalid = counts.at(0), f.whole = counts.at(1) != 0;
            merge(c0 + k, std::move(f), true);
        };

        RenderStats stats;
        RenderState state;
        auto report = [&](bool last, double now_s) {
            PassReport r;
            r.passes = stats.passes, r.spp = uint32_t(spp);
            r.samples = first_path(merged) - first_path(resumed), r.seconds = now_s - start;
            r.error = std::numeric_limits<double>::quiet_NaN();
            r.last = last;
            r.state = [&]() -> const RenderState & {
                state.spp = uint32_t(spp);
                state.extra = {double(total), double(merged), double(invalid)};
                state.extra.insert(state.extra.end(), sum.begin(), sum.end());
                state.extra.insert(state.extra.end(), sum2.begin(), sum2.end());
                return state;
            };
            return r;
        };

        tbb::task_arena arena(opts.threads > 0 ? opts.threads : tbb::task_arena::automatic);
        Cluster &ranks = cluster();
        const bool root = ranks.is_root();
        // Chunks run in windows of twice the threads (of every rank): a chunk waits for every
        // earlier one to merge, so this bounds the film-sized images alive at once. A window
        // is the pass of this integrator: budgets, checkpoints and previews come between
        // windows. Rank 0 decides each window, and the others follow.
        // Across ranks the window also stays within 2 GiB of chunk images on rank 0.
        const uint64_t threads = uint64_t(std::max(1, arena.max_concurrency())),
                       chunk_bytes = npix * 3 * sizeof(double);
        const uint64_t window = std::max(
            2 * threads, std::min(2 * threads * uint64_t(ranks.size()),
                                  (uint64_t(2) << 30) / std::max<uint64_t>(chunk_bytes, 1)));
        // A time budget ends the render before a window that would not fit; the image is
        // normalised by the paths traced, so it stays unbiased.
        const double budget = time_budget(opts);
        arena.execute([&] {
            double window_start = start;
            for (bool more = c0 < chunks;;) {
                uint64_t next[2] = {c0, more ? std::min(chunks, c0 + window) : c0};
                Bytes decision;
                pack(decision, next, 2);
                ranks.broadcast(decision);
                size_t at = 0;
                std::vector<uint64_t> agreed = unpack<uint64_t>(decision, at);
                c0 = agreed.at(0), c1 = agreed.at(1);
                if (c1 == c0) break;
                window_items.count = c1 - c0;
                ranks.run(window_items);
                more = false;
                if (!root) {
                    c0 = c1, more = true;
                    continue;
                }
                merge(chunks, {}, false);
                if (merged < c1) {
                    stats.cancelled = true;
                    stats.stopped_by = StopReason::Interrupted;
                    continue;
                }
                ++stats.passes;
                c0 = c1;
                const double t = now();
                if (opts.after_pass) {
                    develop(film, sum, sum2, merged, chunks, total, spp);
                    if (!opts.after_pass(report(false, t))) {
                        stats.cancelled = true;
                        stats.stopped_by = StopReason::Interrupted;
                        continue;
                    }
                }
                if (budget > 0 && c0 < chunks && t - start + (t - window_start) > budget) {
                    stats.stopped_by = StopReason::Time;
                    continue;
                }
                window_start = t;
                more = c0 < chunks;
            }
        });
        develop(film, sum, sum2, merged, chunks, total, spp);
        const double end = now();
        if (opts.after_pass) opts.after_pass(report(true, end));

        stats.spp = uint32_t(spp);
        stats.samples = first_path(merged) - first_path(resumed);
        stats.invalid_samples = invalid;
        stats.seconds = end - start;
        return stats;
    }

private:
    /// Writes the image of the first `merged` of `chunks` chunks into the film: each pixel
    /// npix / paths times the sum of its splats. With moments, m2 is set so that
    /// (m2 - mean^2) / spp is the variance of the mean that the chunk images show.
    void develop(Film &film, const std::vector<double> &sum, const std::vector<double> &sum2,
                 uint64_t merged, uint64_t chunks, uint64_t total, uint64_t spp) const {
        const int w = film.width(), h = film.height();
        const uint64_t npix = uint64_t(w) * h, paths = merged * total / chunks;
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
                    double K = double(merged);
                    double var_chunk =
                        K > 1 ? std::max(sum2[k + j] / K - mean * mean, 0.0) * K / (K - 1) : 0.0;
                    m2[j] = mean * mean + double(spp) * var_chunk / K;
                }
                out->set_pixel(x, y, px, m2);
            }
        film.clear();
        film.put_block(*out);
    }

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
