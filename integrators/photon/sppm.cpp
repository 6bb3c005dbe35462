// Stochastic progressive photon mapping (Hachisuka and Jensen 2009; parameters after Mitsuba
// 0.6's `sppm`). Each pass traces one camera path per pixel to its first smooth surface (a
// visible point), shoots photon_count photons, finds the visible points around each photon
// through a hash grid, and shrinks each pixel's radius while keeping its flux consistent:
// N' = N + alpha M, R'^2 = R^2 N' / (N + M), tau' = (tau + Phi) R'^2 / R^2. The estimate
// tau / (pi R^2 photons emitted) converges to the path-traced answer as passes grow.
// Through a BSSRDF's boundary the camera path goes on to an exit point that the BSSRDF
// samples and leaves its visible point there, with exit_bsdf() as its BSDF: the photons
// stored as they arrive at that surface then estimate what the BSSRDF sends out of it (the
// reasoning of photonmapper.cpp).
#include "kernels.h"
#include "photons.h"
#include "radiant/cluster.h"

#include "radiant/error.h"
#include "radiant/integrator.h"
#include "radiant/logging.h"
#include "radiant/plugin.h"
#include "radiant/scene.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <cmath>
#include <limits>

namespace radiant {

using namespace photon;

class SPPMIntegrator final : public Integrator {
public:
    explicit SPPMIntegrator(const Properties &props) {
        int64_t photons = props.get_int("photon_count", 250000);
        m_initial_radius = props.get_float("initial_radius", 0);
        m_alpha = props.get_float("alpha", 0.7f);
        int64_t passes = props.get_int("passes", 0);
        m_hide_emitters = props.get_bool("hide_emitters", false);
        if (photons < 1) throw props.error("photon_count", "photon_count must be at least 1");
        if (!(m_initial_radius >= 0) || !std::isfinite(m_initial_radius))
            throw props.error("initial_radius", "initial_radius must be finite and >= 0");
        if (!(m_alpha > 0 && m_alpha <= 1)) throw props.error("alpha", "alpha must be in (0, 1]");
        if (passes < 0) throw props.error("passes", "passes must be >= 0 (0: the sample count)");
        m_photons = uint64_t(photons);
        m_passes = uint32_t(passes);
        // Segments from the camera to the light, as in `path`.
        m_max_depth = read_max_depth(props);
        m_rr_depth = read_rr_depth(props);
    }

    bool supports_subsurface() const override { return true; }

    bool resumable() const override { return true; }
    bool distributed() const override { return true; }

    RenderStats render(const Scene &scene, const RenderOptions &opts) override {
        auto now = [&] { return opts.now(); };
        const double start = now();
        const Sensor &sensor = scene.sensor();
        Film &film = sensor.film();
        film.prepare(false);
        const int w = film.width(), h = film.height();
        const size_t n = size_t(w) * h;
        // passes = 0 follows the sampler: one camera sample per pixel and pass, so
        // `--spp` and `radiant converge` scale SPPM like the other integrators.
        const uint32_t passes = m_passes ? m_passes : sensor.sampler().sample_count();
        const float scene_radius = scene.bounding_sphere().radius;
        float r0 = m_initial_radius > 0 ? m_initial_radius
                                        : std::min(scene_radius / w, scene_radius / h) * 5;
        // Below this radius float positions no longer resolve distances; radii stop there
        // instead of underflowing to 0 (which would make tau / R^2 a 0 / 0).
        const double min_r2 = min_radius2(scene);
        if (double(r0) * r0 < min_r2) {
            warn("sppm: initial_radius {} is below the smallest usable radius; using {}", r0,
                 std::sqrt(min_r2));
            r0 = float(std::sqrt(min_r2));
        }
        m_pixels.assign(n, Pixel{double(r0) * r0});
        uint32_t done = 0;
        if (opts.resume) {
            // Pass k's random numbers depend on k alone: the saved pixels and pass count are
            // all a resumed render needs to go on as if it had not stopped.
            const std::vector<double> &saved = opts.resume->extra;
            if (saved.size() != n * PixelValues)
                fail("the saved state holds {} values, not the {} of sppm's {}x{} pixels",
                     saved.size(), n * PixelValues, w, h);
            for (size_t i = 0; i < n; ++i) m_pixels[i] = unpack_pixel(&saved[i * PixelValues]);
            done = std::min(opts.resume->spp, passes);
        }
        EmitterTable emitters(scene);
        Times t;

        RenderStats stats;
        RenderState state;
        auto report = [&](bool last, double now_s) {
            PassReport r;
            r.passes = stats.passes, r.spp = done;
            r.samples = uint64_t(stats.passes) * n, r.seconds = now_s - start;
            r.error = std::numeric_limits<double>::quiet_NaN();
            r.last = last;
            r.state = [&]() -> const RenderState & {
                state.spp = done;
                state.extra.resize(n * PixelValues);
                for (size_t i = 0; i < n; ++i)
                    pack_pixel(m_pixels[i], &state.extra[i * PixelValues]);
                return state;
            };
            return r;
        };
        const double budget = time_budget(opts);
        tbb::task_arena arena(opts.threads > 0 ? opts.threads : tbb::task_arena::automatic);
        Cluster &ranks = cluster();
        const bool root = ranks.is_root();
        auto cancelled = [&] { return opts.cancel && opts.cancel->load(); };
        arena.execute([&] {
            // Rank 0 decides each pass; the others follow it.
            auto another = [&] {
                if (done >= passes) return false;
                if (!cancelled()) return true;
                stats.cancelled = true;
                stats.stopped_by = StopReason::Interrupted;
                return false;
            };
            bool more = another();
            for (double pass_start = start; ranks.agree(more);) {
                more = false;
                run_pass(scene, emitters, done, t);
                ++done, ++stats.passes;
                if (!root) {
                    more = true;
                    continue;
                }
                if (opts.progress) opts.progress(double(done) / passes);
                const double t_end = now();
                if (opts.after_pass) {
                    develop(film, done);
                    if (!opts.after_pass(report(false, t_end))) {
                        stats.cancelled = true;
                        stats.stopped_by = StopReason::Interrupted;
                        continue;
                    }
                }
                // A time budget ends the render before a pass that would not fit.
                if (budget > 0 && done < passes && t_end - start + (t_end - pass_start) > budget) {
                    stats.stopped_by = StopReason::Time;
                    continue;
                }
                pass_start = t_end;
                more = another();
            }
        });
        stats.invalid_samples = develop(film, done);
        const double end = now();
        if (opts.after_pass) opts.after_pass(report(true, end));
        info("sppm: {} passes of {} photons; {:.0f} photons stored per pass (gathered "
             "{} at a time, never kept); camera {:.2f} s, grid {:.2f} s, photons and gather "
             "{:.2f} s, sums {:.2f} s",
             stats.passes, m_photons, stats.passes ? double(t.stored) / stats.passes : 0.0,
             PhotonChunk, t.camera, t.grid, t.photons, t.sums);
        stats.spp = done;
        stats.samples = uint64_t(stats.passes) * n;
        stats.seconds = end - start;
        return stats;
    }

private:
    using Clock = std::chrono::steady_clock;
    /// Photons per work item of a pass.
    static constexpr uint64_t PhotonChunk = 4096;

    /// What a pixel keeps across passes.
    struct Pixel {
        double r2 = 0;
        double n = 0;
        double tau[3] = {0, 0, 0};
        /// Emission seen along the camera paths, summed over passes.
        double le[3] = {0, 0, 0};
    };
    /// A pixel as a saved state holds it: r2, n, tau and le.
    static constexpr size_t PixelValues = 8;
    static void pack_pixel(const Pixel &px, double *out) {
        out[0] = px.r2, out[1] = px.n;
        for (int c = 0; c < 3; ++c) out[2 + c] = px.tau[c], out[5 + c] = px.le[c];
    }
    static Pixel unpack_pixel(const double *in) {
        Pixel px{in[0], in[1]};
        for (int c = 0; c < 3; ++c) px.tau[c] = in[2 + c], px.le[c] = in[5 + c];
        return px;
    }

    /// Writes the estimate after `done` passes into the film; returns how many pixels were
    /// left out as NaN or infinite.
    uint64_t develop(Film &film, uint32_t done) const {
        const int w = film.width(), h = film.height();
        auto block = film.create_block(0, 0, w, h);
        const double emitted = double(m_photons) * done;
        uint64_t invalid = 0;
        for (size_t i = 0; i < m_pixels.size(); ++i) {
            const Pixel &px = m_pixels[i];
            Color L;
            if (done > 0) {
                double k = uniform_kernel(0, float(px.r2)) / emitted;
                for (int c = 0; c < 3; ++c) L[c] = float(px.le[c] / done + px.tau[c] * k);
            }
            if (!L.is_finite()) {
                ++invalid;
                continue;
            }
            block->put({float(i % w) + 0.5f, float(i / w) + 0.5f}, L);
        }
        film.clear();
        film.put_block(*block);
        return invalid;
    }

    /// This pass's camera path end: the first smooth surface, with the path's throughput.
    struct VisiblePoint {
        SurfaceInteraction si;
        /// The BSDF that the photons around it are weighted with (the shape's own, or the
        /// exit term of its BSSRDF).
        const BSDF *bsdf = nullptr;
        Color beta;
        /// Geometric normal on the camera's side.
        Vector3f n;
        uint32_t depth = 0;
        bool valid = false;
    };

    struct Times {
        double camera = 0, grid = 0, photons = 0, sums = 0;
        uint64_t stored = 0;
    };

    void run_pass(const Scene &scene, const EmitterTable &emitters, uint32_t pass, Times &t) {
        const Sensor &sensor = scene.sensor();
        const int w = sensor.film().width(), h = sensor.film().height();
        const size_t n = size_t(w) * h;

        auto t0 = Clock::now();
        std::vector<VisiblePoint> vps(n);
        std::vector<Color> le(n);
        tbb::parallel_for(tbb::blocked_range<int>(0, h), [&](const tbb::blocked_range<int> &rows) {
            auto sampler = sensor.sampler().clone();
            for (int y = rows.begin(); y != rows.end(); ++y)
                for (int x = 0; x < w; ++x) {
                    size_t i = size_t(y) * w + x;
                    sampler->start(uint32_t(x), uint32_t(y), pass);
                    Point2f pos = Point2f(float(x), float(y)) + sampler->next_2d();
                    Point2f aperture = sampler->next_2d();
                    auto [ray, weight] =
                        sensor.sample_ray({pos.x / float(w), pos.y / float(h)}, aperture);
                    vps[i] = camera_path(scene, *sampler, ray, weight, le[i]);
                }
        });
        for (size_t i = 0; i < n; ++i)
            if (le[i].is_finite())
                for (int c = 0; c < 3; ++c) m_pixels[i].le[c] += le[i][c];

        auto t1 = Clock::now();
        Grid grid = build_grid(vps);

        auto t2 = Clock::now();
        TraceOptions topts;
        // A visible point is at least one segment from the camera.
        topts.max_depth = m_max_depth == UnboundedDepth ? m_max_depth : m_max_depth - 1;
        topts.rr_depth = m_rr_depth, topts.stream = 2, topts.pass = pass;
        // Chunks of photons, each traced and gathered by one work item on whichever rank takes
        // it; its hits come back in photon order.
        const uint64_t Chunk = PhotonChunk;
        const uint64_t total = m_max_depth >= 2 && !emitters.empty() ? m_photons : 0;
        const size_t chunks = size_t((total + Chunk - 1) / Chunk);
        std::vector<std::vector<Hit>> hits(chunks);
        std::vector<uint64_t> stored(chunks, 0);
        auto trace_and_gather = [&](size_t c, std::vector<Hit> &out) {
            std::vector<PhotonRecord> part;
            auto sampler = sensor.sampler().clone();
            for (uint64_t j = c * Chunk; j < std::min(total, (c + 1) * Chunk); ++j)
                trace_photon(scene, emitters, topts, *sampler, j, part);
            for (const PhotonRecord &ph : part) gather(grid, vps, ph, out);
            return uint64_t(part.size());
        };
        WorkItems items;
        items.count = chunks;
        items.run = [&](size_t c, const Bytes *, Bytes *out) {
            if (!out) {
                stored[c] = trace_and_gather(c, hits[c]);
                return;
            }
            std::vector<Hit> mine;
            const uint64_t kept = trace_and_gather(c, mine);
            pack(*out, mine);
            pack(*out, &kept, 1);
        };
        items.result = [&](size_t c, int, const Bytes &out) {
            size_t at = 0;
            hits[c] = unpack<Hit>(out, at);
            stored[c] = unpack<uint64_t>(out, at).at(0);
        };
        Cluster &ranks = cluster();
        ranks.run(items);

        auto t3 = Clock::now();
        // Summed in photon order on one thread of rank 0, which sends the sums to every rank:
        // no sum depends on scheduling or ranks, and every rank updates its pixels alike.
        std::vector<uint32_t> found(n, 0);
        std::vector<Color> phi(n);
        uint64_t kept = 0;
        if (ranks.is_root()) {
            for (const auto &part : hits)
                for (const Hit &hit : part) ++found[hit.pixel], phi[hit.pixel] += hit.value;
            for (uint64_t k : stored) kept += k;
        }
        if (ranks.size() > 1) {
            Bytes sums;
            if (ranks.is_root()) pack(sums, found), pack(sums, phi), pack(sums, &kept, 1);
            ranks.broadcast(sums);
            size_t at = 0;
            found = unpack<uint32_t>(sums, at), phi = unpack<Color>(sums, at);
            kept = unpack<uint64_t>(sums, at).at(0);
        }
        t.stored += kept;
        for (size_t i = 0; i < n; ++i) update(m_pixels[i], found[i], phi[i], scene);
        auto t4 = Clock::now();
        t.camera += seconds(t0, t1), t.grid += seconds(t1, t2), t.photons += seconds(t2, t3),
            t.sums += seconds(t3, t4);
    }

    static double seconds(Clock::time_point a, Clock::time_point b) {
        return std::chrono::duration<double>(b - a).count();
    }

    /// Follows a camera ray through delta lobes to its visible point, adding the emission
    /// it sees on the way to `le`.
    VisiblePoint camera_path(const Scene &scene, Sampler &sampler, Ray ray, Color beta,
                             Color &le) const {
        VisiblePoint vp;
        CameraPath path;
        path.ray = ray, path.beta = beta;
        for (uint32_t depth = 1; depth <= m_max_depth; ++depth) {
            SurfaceInteraction si =
                scene.ray_intersect(path.ray, camera_visibility(m_hide_emitters, depth == 1));
            if (!si.is_valid()) {
                if (!(m_hide_emitters && path.camera_ray))
                    le += path.beta * scene.eval_environment(path.ray);
                break;
            }
            if (const Emitter *em = si.emitter()) le += path.beta * em->eval(si);
            // Photons add at least one segment.
            if (depth + 1 > m_max_depth) break;
            const BSDF *bsdf = si.bsdf();
            bool smooth = bsdf->flags() & Smooth, delta = bsdf->flags() & Delta;
            if (smooth && delta) {
                // Half the paths end here for the smooth lobes, half go on for the delta
                // lobes (a sampled smooth lobe ends them: it is counted by the first half).
                if (sampler.next_1d() < 0.5f) return make_vp(si, *bsdf, path.beta * 2, depth);
                path.beta *= 2;
            } else if (smooth) {
                return make_vp(si, *bsdf, path.beta, depth);
            }
            Step step = continue_boundary(scene, *bsdf, si, sampler, depth, m_rr_depth, path);
            if (step == Step::Subsurface)
                return make_vp(si, bsdf->bssrdf()->exit_bsdf(), path.beta, depth);
            if (step != Step::Delta) break;
        }
        return vp;
    }

    static VisiblePoint make_vp(const SurfaceInteraction &si, const BSDF &bsdf, Color beta,
                                uint32_t depth) {
        VisiblePoint vp;
        vp.si = si, vp.bsdf = &bsdf, vp.beta = beta, vp.depth = depth, vp.valid = true;
        vp.n = normal_towards(si, si.to_world(si.wi));
        return vp;
    }

    /// Visible points hashed by the grid cells their spheres overlap (cell = largest
    /// diameter), in a compressed table built in pixel order.
    struct Grid {
        BoundingBox box;
        float cell = 0;
        int res[3] = {0, 0, 0};
        std::vector<uint32_t> start, items;
        size_t hash(int x, int y, int z) const {
            uint64_t h =
                (uint64_t(x) * 73856093u) ^ (uint64_t(y) * 19349663u) ^ (uint64_t(z) * 83492791u);
            return size_t(h % (start.size() - 1));
        }
        void clamped_cell(Point3f p, int c[3]) const {
            for (int a = 0; a < 3; ++a)
                c[a] = std::clamp(int(std::floor((p[a] - box.lo[a]) / cell)), 0, res[a] - 1);
        }
        bool cell_of(Point3f p, int c[3]) const {
            for (int a = 0; a < 3; ++a) {
                float f = (p[a] - box.lo[a]) / cell;
                if (!(f >= 0) || f >= float(res[a])) return false;
                c[a] = std::min(int(f), res[a] - 1);
            }
            return true;
        }
    };

    Grid build_grid(const std::vector<VisiblePoint> &vps) const {
        Grid g;
        double max_r2 = 0;
        for (size_t i = 0; i < vps.size(); ++i)
            if (vps[i].valid) g.box.expand(vps[i].si.p), max_r2 = std::max(max_r2, m_pixels[i].r2);
        if (!g.box.valid()) return g;
        float r = float(std::sqrt(max_r2));
        g.box.lo = g.box.lo - Vector3f(r), g.box.hi = g.box.hi + Vector3f(r);
        g.cell = 2 * r;
        for (int a = 0; a < 3; ++a)
            g.res[a] = std::clamp(int(std::ceil((g.box.hi[a] - g.box.lo[a]) / g.cell)), 1, 1 << 20);
        g.start.assign(vps.size() + 1, 0);
        std::vector<uint32_t> last(vps.size(), UINT32_MAX);
        // Two sweeps (count, then fill) over each point's cells; a point lands in a bucket
        // once even when several of its cells share the bucket.
        auto sweep = [&](auto &&visit) {
            std::fill(last.begin(), last.end(), UINT32_MAX);
            for (size_t i = 0; i < vps.size(); ++i) {
                if (!vps[i].valid) continue;
                float ri = float(std::sqrt(m_pixels[i].r2));
                int lo[3], hi[3];
                g.clamped_cell(vps[i].si.p - Vector3f(ri), lo);
                g.clamped_cell(vps[i].si.p + Vector3f(ri), hi);
                for (int z = lo[2]; z <= hi[2]; ++z)
                    for (int y = lo[1]; y <= hi[1]; ++y)
                        for (int x = lo[0]; x <= hi[0]; ++x) {
                            size_t b = g.hash(x, y, z);
                            if (last[b] == i) continue;
                            last[b] = uint32_t(i);
                            visit(b, uint32_t(i));
                        }
            }
        };
        sweep([&](size_t b, uint32_t) { ++g.start[b + 1]; });
        for (size_t b = 1; b < g.start.size(); ++b) g.start[b] += g.start[b - 1];
        g.items.resize(g.start.back());
        std::vector<uint32_t> fill(g.start.begin(), g.start.end() - 1);
        sweep([&](size_t b, uint32_t i) { g.items[fill[b]++] = i; });
        return g;
    }

    /// A photon's contribution to the visible point of a pixel.
    struct Hit {
        uint32_t pixel;
        Color value;
    };

    /// The visible points within their radius of photon `ph`, with ph's contribution to each.
    void gather(const Grid &g, const std::vector<VisiblePoint> &vps, const PhotonRecord &ph,
                std::vector<Hit> &out) const {
        int c[3];
        if (g.items.empty() || !g.cell_of(ph.p, c)) return;
        size_t b = g.hash(c[0], c[1], c[2]);
        Vector3f pn = ph.surface_normal();
        for (uint32_t k = g.start[b]; k < g.start[b + 1]; ++k) {
            uint32_t i = g.items[k];
            const VisiblePoint &vp = vps[i];
            if (squared_norm(ph.p - vp.si.p) >= float(m_pixels[i].r2)) continue;
            if (vp.depth + ph.depth > m_max_depth || dot(pn, vp.n) < 0.5f) continue;
            Color f = photon_bsdf(*vp.bsdf, vp.si, vp.n, ph);
            if (!f.is_black()) out.push_back({i, vp.beta * f * ph.power});
        }
    }

    /// The progressive radius and flux update of one pixel after a pass.
    void update(Pixel &px, uint32_t found, Color phi, const Scene &scene) const {
        if (found == 0) return;
        double n_new = px.n + m_alpha * found;
        double r2 = std::max(px.r2 * n_new / (px.n + found), min_radius2(scene));
        double ratio = r2 / px.r2;
        for (int c = 0; c < 3; ++c) px.tau[c] = (px.tau[c] + phi[c]) * ratio;
        px.n = n_new, px.r2 = r2;
    }

    static double min_radius2(const Scene &scene) {
        double r = scene.bounding_sphere().radius * 1e-6;
        return r * r;
    }

    uint64_t m_photons;
    float m_initial_radius, m_alpha;
    uint32_t m_passes, m_max_depth, m_rr_depth;
    bool m_hide_emitters;
    std::vector<Pixel> m_pixels;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::SPPMIntegrator, "Stochastic progressive photon mapping")
