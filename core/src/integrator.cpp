#include "radiant/integrator.h"
#include "error_estimate.h"
#include "radiant/cluster.h"
#include "radiant/error.h"
#include "radiant/scene.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <mutex>

namespace radiant {

static constexpr int TileSize = 32;

namespace {

/// A deliberate error for the tests that show the distributed render's check has power
/// (RADIANT_TEST_MPI_FAULT=drop:R or twice:R, read only with several ranks): the colour a pass
/// adds to the tiles rank R renders is dropped (their weights kept, so they are divided by the
/// full sample count) or merged twice.
struct TestFault {
    int rank = -1;
    bool twice = false;
    void apply(const std::vector<double> &before, std::vector<double> &after, int channels) const {
        for (size_t k = 0; k < after.size() && k < before.size(); ++k)
            if (k % size_t(channels) != 3) after[k] = twice ? 2 * after[k] - before[k] : before[k];
    }
};

TestFault test_fault(const Cluster &ranks) {
    TestFault f;
    const char *v = std::getenv("RADIANT_TEST_MPI_FAULT");
    if (!v || ranks.size() == 1) return f;
    std::string s = v;
    size_t colon = s.find(':');
    if (colon == std::string::npos) return f;
    f.twice = s.substr(0, colon) == "twice";
    f.rank = std::atoi(s.c_str() + colon + 1);
    return f;
}

} // namespace

uint32_t PassSchedule::next_end(uint32_t begin, uint32_t spp, uint64_t pixels) const {
    uint64_t size = fixed_spp;
    if (size == 0) {
        // Doubling: the pass that starts at 2^k - 1 has 2^k samples, up to the cap.
        uint64_t cap = 1;
        while (2 * cap * std::max<uint64_t>(pixels, 1) <= max_pass_samples) cap *= 2;
        size = std::min<uint64_t>(uint64_t(begin) + 1, cap);
    }
    return uint32_t(std::min<uint64_t>(uint64_t(begin) + size, spp));
}

const char *stop_reason_name(StopReason reason) {
    switch (reason) {
    case StopReason::Samples:
        return "spp";
    case StopReason::Time:
        return "time";
    case StopReason::Error:
        return "error";
    case StopReason::Interrupted:
        return "interrupt";
    }
    return "?";
}

double RenderOptions::now() const {
    if (clock) return clock();
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

double Integrator::time_budget(const RenderOptions &opts) const {
    double budget = opts.time_budget;
    if (m_timeout > 0 && (budget <= 0 || m_timeout < budget)) budget = m_timeout;
    return budget > 0 ? std::max(budget - opts.elapsed, 1e-9) : 0.0;
}

RenderStats SamplingIntegrator::render(const Scene &scene, const RenderOptions &opts) {
    auto now = [&] { return opts.now(); };
    const double start = now();
    const Sensor &sensor = scene.sensor();
    Film &film = sensor.film();
    const Sampler &proto = sensor.sampler();
    const std::vector<std::string> aovs = aov_names();
    const bool estimate = opts.target_error > 0;
    film.prepare(wants_moments(), aovs);

    const int w = film.width(), h = film.height();
    const int tx = (w + TileSize - 1) / TileSize, ty = (h + TileSize - 1) / TileSize;
    const size_t tiles = size_t(tx) * ty;
    const uint64_t pixels = uint64_t(w) * h;
    const uint32_t spp = proto.sample_count();
    const double budget = time_budget(opts);

    RenderState state;
    std::vector<std::unique_ptr<ImageBlock>> blocks(tiles);
    std::vector<ErrorTile> errors;
    for (size_t t = 0; t < tiles; ++t) {
        int ox = int(t % tx) * TileSize, oy = int(t / tx) * TileSize;
        int bw = std::min(TileSize, w - ox), bh = std::min(TileSize, h - oy);
        blocks[t] = film.create_block(ox, oy, bw, bh);
        if (estimate) errors.emplace_back(bw, bh);
    }
    if (opts.resume) {
        const RenderState &r = *opts.resume;
        if (r.tiles.size() != tiles)
            fail("the saved state has {} tiles, this film {}", r.tiles.size(), tiles);
        for (size_t t = 0; t < tiles; ++t)
            if (!blocks[t]->set_sums(r.tiles[t]))
                fail("the saved state's tile {} does not fit this film", t);
        if (estimate && r.moments.size() != tiles)
            fail("the saved state has no error estimate (it was rendered without a target "
                 "error)");
        for (size_t t = 0; t < errors.size(); ++t) {
            if (r.moments[t].size() != errors[t].sums().size())
                fail("the saved state's tile {} does not fit this film", t);
            errors[t].sums() = r.moments[t];
        }
        state.spp = std::min(r.spp, spp);
    }
    // Each tile's sums at the start of the pass, restored when an interrupt cuts the pass.
    std::vector<std::vector<double>> snapshot(tiles), error_snapshot(errors.size());
    std::vector<char> touched(tiles);

    auto stop = [&] { return opts.cancel && opts.cancel->load(std::memory_order_relaxed); };
    std::atomic<uint64_t> invalid{0}, samples{0};
    const uint64_t resumed = pixels * state.spp, wanted = pixels * spp;
    // Progress is paced by the steady clock, so that `opts.clock` is read once per pass only.
    std::mutex progress_mutex;
    auto last_progress = std::chrono::steady_clock::now();
    auto report_progress = [&](bool force) {
        if (!opts.progress) return;
        std::unique_lock lock(progress_mutex, std::try_to_lock);
        if (!lock && !force) return;
        if (!lock) lock.lock();
        auto t = std::chrono::steady_clock::now();
        if (!force && t - last_progress < std::chrono::milliseconds(100)) return;
        last_progress = t;
        opts.progress(wanted ? double(resumed + samples.load()) / double(wanted) : 1.0);
    };

    // Renders samples [s0, s1) of `tile` into `block` (and `error`); returns the samples
    // taken and those left out as non-finite.
    auto render_tile = [&](ImageBlock &block, ErrorTile *error, size_t tile, uint32_t s0,
                           uint32_t s1) {
        int ox = int(tile % tx) * TileSize, oy = int(tile / tx) * TileSize;
        int bw = std::min(TileSize, w - ox), bh = std::min(TileSize, h - oy);
        std::vector<float> aov(aovs.size());
        uint64_t bad = 0, total = 0, taken = 0;
        auto splat = [&](int x, int y, uint32_t s, Point2f pos, Color L) {
            ++taken;
            if (!L.is_finite()) {
                ++bad;
                return;
            }
            block.put(pos, L, aov.data());
            if (error) error->add(x - ox, y - oy, s, L);
        };
        // A pixel's camera rays traced as packets, one sampler per lane, each splatted in
        // sample order: the same numbers and sums as one sample at a time.
        const std::optional<RayVisibility> packets =
            aovs.empty() ? camera_ray_visibility() : std::nullopt;
        const HitDetail detail = camera_hit_detail();
        constexpr int P = Scene::PacketSize;
        // One sampler a lane with packets, one for the whole tile without.
        std::unique_ptr<Sampler> sampler = packets ? nullptr : proto.clone();
        std::vector<std::unique_ptr<Sampler>> lanes(packets ? P : 0);
        Sampler *lane_samplers[P];
        for (size_t k = 0; k < lanes.size(); ++k)
            lanes[k] = proto.clone(), lane_samplers[k] = lanes[k].get();
        // A packet's camera samples, rays, hits and radiance (written before they are read).
        Point2f pos[P];
        Color weight[P], L[P];
        Ray rays[P];
        SurfaceInteraction hits[P];
        auto camera_sample = [&](Sampler &smp, int x, int y, uint32_t s, Point2f &pos) {
            smp.start(uint32_t(x), uint32_t(y), s);
            pos = Point2f(float(x), float(y)) + smp.next_2d();
            Point2f aperture = smp.next_2d();
            // In double, whose quotient rounds to the float one exactly (53 >= 2 * 24 + 2
            // bits): GCC paired the two float divisions into one `divps` over two stale lanes
            // of the register, on which a profile of `depth` put a tenth of the frame.
            return sensor.sample_ray({float(double(pos.x) / w), float(double(pos.y) / h)},
                                     aperture);
        };
        // Checked every sample (every packet) so that an interrupt stops within a fraction of a
        // second.
        for (int y = oy; y < oy + bh && !stop(); ++y) {
            taken = 0;
            for (int x = ox; x < ox + bw && !stop(); ++x) {
                if (packets) {
                    for (uint32_t s = s0; s < s1 && !stop(); s += P) {
                        const int n = int(std::min<uint32_t>(P, s1 - s));
                        for (int k = 0; k < n; ++k) {
                            auto [ray, wk] = camera_sample(*lanes[k], x, y, s + k, pos[k]);
                            rays[k] = ray, weight[k] = wk;
                        }
                        scene.ray_intersect_packet(rays, n, hits, *packets, detail, true);
                        Li_hit_packet(scene, lane_samplers, rays, hits, n, L);
                        for (int k = 0; k < n; ++k) splat(x, y, s + k, pos[k], weight[k] * L[k]);
                    }
                    continue;
                }
                for (uint32_t s = s0; s < s1 && !stop(); ++s) {
                    auto [ray, wk] = camera_sample(*sampler, x, y, s, pos[0]);
                    splat(x, y, s, pos[0],
                          wk * (aov.empty() ? Li(scene, *sampler, ray)
                                            : sample(scene, *sampler, ray, aov.data())));
                }
            }
            samples += taken, total += taken;
            report_progress(false);
        }
        invalid += bad;
        return std::pair{total, bad};
    };
    // Rank 0 keeps every tile's sums; another rank gets a tile's sums with the item, renders
    // the pass into them, as rank 0 would, and sends them back: the same bits at any rank count.
    Cluster &ranks = cluster();
    const bool root = ranks.is_root();
    const TestFault fault = test_fault(ranks);
    uint32_t s0 = 0, s1 = 0;
    WorkItems pass_items;
    pass_items.count = tiles;
    auto keep_snapshot = [&](size_t t) {
        snapshot[t] = blocks[t]->sums();
        if (estimate) error_snapshot[t] = errors[t].sums();
        touched[t] = 1;
    };
    pass_items.input = [&](size_t t, Bytes &in) {
        keep_snapshot(t);
        pack(in, blocks[t]->sums());
        if (estimate) pack(in, errors[t].sums());
    };
    pass_items.run = [&](size_t t, const Bytes *in, Bytes *out) {
        ErrorTile *error = estimate ? &errors[t] : nullptr;
        if (!in) {
            keep_snapshot(t);
            render_tile(*blocks[t], error, t, s0, s1);
            return;
        }
        size_t at = 0;
        if (!blocks[t]->set_sums(unpack<double>(*in, at)))
            fail("rank 0 sent a tile of another film");
        if (error) error->sums() = unpack<double>(*in, at);
        auto [taken, bad] = render_tile(*blocks[t], error, t, s0, s1);
        pack(*out, blocks[t]->sums());
        if (error) pack(*out, error->sums());
        const uint64_t counts[2] = {taken, bad};
        pack(*out, counts, 2);
    };
    pass_items.result = [&](size_t t, int from, const Bytes &out) {
        size_t at = 0;
        std::vector<double> sums = unpack<double>(out, at);
        if (from == fault.rank) fault.apply(blocks[t]->sums(), sums, blocks[t]->channels());
        blocks[t]->set_sums(sums);
        if (estimate) errors[t].sums() = unpack<double>(out, at);
        std::vector<uint64_t> counts = unpack<uint64_t>(out, at);
        samples += counts.at(0), invalid += counts.at(1);
        report_progress(false);
    };

    RenderStats stats;
    stats.error_estimate = std::numeric_limits<double>::quiet_NaN();
    stats.stopped_by = StopReason::Samples;
    // The state of the completed passes, for the after-pass hook, copied only when it asks.
    auto report = [&](bool last, double seconds) {
        PassReport r;
        r.passes = stats.passes, r.spp = state.spp;
        r.samples = samples.load(), r.seconds = seconds;
        r.error = stats.error_estimate;
        r.last = last;
        r.state = [&, copied = false]() mutable -> const RenderState & {
            if (copied) return state;
            copied = true;
            state.tiles.resize(tiles);
            for (size_t k = 0; k < tiles; ++k) state.tiles[k] = blocks[k]->sums();
            state.moments.resize(errors.size());
            for (size_t k = 0; k < errors.size(); ++k) state.moments[k] = errors[k].sums();
            state.extra = preprocess_state();
            return state;
        };
        return r;
    };
    double last_pass_rate = 0, pass_start = start; // seconds per sample of the last pass
    tbb::task_arena arena(opts.threads > 0 ? opts.threads : tbb::task_arena::automatic);
    // Rank 0 takes every decision between passes; the others follow it.
    bool more = state.spp < spp;
    while (ranks.agree(more)) {
        s0 = state.spp, s1 = opts.passes.next_end(s0, spp, pixels);
        std::fill(touched.begin(), touched.end(), 0);
        arena.execute([&] { ranks.run(pass_items); });
        more = false;
        if (!root) {
            state.spp = s1;
            continue;
        }
        if (stop()) {
            // Keep the completed passes only: every pixel then has the same samples.
            for (size_t t = 0; t < tiles; ++t)
                if (touched[t]) {
                    blocks[t]->set_sums(snapshot[t]);
                    if (estimate) errors[t].sums() = error_snapshot[t];
                }
            stats.stopped_by = StopReason::Interrupted;
            stats.cancelled = true;
            continue;
        }
        state.spp = s1;
        ++stats.passes;
        const double t = now();
        last_pass_rate = (t - pass_start) / double(uint64_t(s1 - s0) * pixels);
        pass_start = t;
        // Merge in tile order, whatever order the tiles finished in: the sums are then the same
        // at every thread count.
        film.clear();
        for (const auto &b : blocks) film.put_block(*b);
        if (estimate) {
            double sum = 0;
            uint64_t count = 0;
            for (const ErrorTile &e : errors) sum += e.relmse_sum(count);
            stats.error_estimate =
                count ? sum / double(count) : std::numeric_limits<double>::quiet_NaN();
        }
        if (opts.after_pass && !opts.after_pass(report(false, t - start))) {
            stats.stopped_by = StopReason::Interrupted;
            stats.cancelled = true;
            continue;
        }
        if (state.spp >= spp) continue;
        if (estimate && stats.error_estimate <= opts.target_error) {
            stats.stopped_by = StopReason::Error;
            continue;
        }
        const uint32_t next = opts.passes.next_end(state.spp, spp, pixels) - state.spp;
        if (budget > 0 && t - start + last_pass_rate * double(uint64_t(next) * pixels) > budget) {
            stats.stopped_by = StopReason::Time;
            continue;
        }
        more = true;
    }
    if (stats.cancelled || stats.passes == 0) {
        film.clear();
        for (const auto &b : blocks) film.put_block(*b);
    }
    const double end = now();
    if (opts.after_pass) opts.after_pass(report(true, end - start));
    report_progress(true);

    stats.spp = state.spp;
    stats.samples = samples;
    stats.invalid_samples = invalid;
    stats.seconds = end - start;
    return stats;
}

uint32_t read_max_depth(const Properties &props, int64_t fallback) {
    int64_t max_depth = props.get_int("max_depth", fallback);
    if (max_depth < -1) throw props.error("max_depth", "max_depth must be -1 or at least 0");
    return max_depth < 0 ? UnboundedDepth : uint32_t(max_depth);
}

uint32_t read_rr_depth(const Properties &props) {
    int64_t rr_depth = props.get_int("rr_depth", 5);
    if (rr_depth <= 0) throw props.error("rr_depth", "rr_depth must be positive");
    return uint32_t(rr_depth);
}

MonteCarloIntegrator::MonteCarloIntegrator(const Properties &props) {
    m_max_depth = read_max_depth(props);
    m_rr_depth = read_rr_depth(props);
    m_hide_emitters = props.get_bool("hide_emitters", false);
}

} // namespace radiant
