// Integrator interface, and the tiled, deterministic render loop that most integrators use by
// implementing only `Li`.
#pragma once

#include "radiant/color.h"
#include "radiant/interaction.h"
#include "radiant/object.h"
#include "radiant/properties.h"
#include "radiant/ray.h"
#include "radiant/ray_query.h"

#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace radiant {

class Scene;
class Sensor;
class Sampler;

/// Which part of light transport an integrator solves; generic tests pick checks by it.
enum class Transport { Full, DirectOnly, Whitted, DiffuseOnly };

/// The sample ranges a render takes in turn: every pixel gets the samples [begin, end) of a
/// pass before any pixel starts the next, so an interrupted or budgeted render stops with the
/// same number of samples in every pixel.
struct PassSchedule {
    /// 0: doubling passes (1, 2, 4, ... spp) up to `max_pass_samples`; N: passes of N spp.
    uint32_t fixed_spp = 0;
    /// The largest doubling pass, in samples over the whole image (rounded down to a power of
    /// two spp, at least 1 spp): about 6 s on two cores of this project's machine.
    uint64_t max_pass_samples = uint64_t(1) << 23;
    /// The end of the pass that starts at sample `begin` of an image of `pixels` pixels, at
    /// most `spp`. A function of `begin` only, so a resumed render continues the schedule.
    uint32_t next_end(uint32_t begin, uint32_t spp, uint64_t pixels) const;
};

/// Which budget ended a render.
enum class StopReason { Samples, Time, Error, Interrupted };
/// "spp", "time", "error" or "interrupt", as the EXR metadata records it.
const char *stop_reason_name(StopReason reason);

/// What a render has accumulated: each tile's block sums (in tile order, as
/// `ImageBlock::sums` gives them), each tile's sums for the error estimate (with a target
/// error; empty otherwise) and the samples every pixel has. A checkpoint saves it; a render
/// given one continues from it.
struct RenderState {
    uint32_t spp = 0;
    std::vector<std::vector<double>> tiles, moments;
    /// What the integrator keeps beyond the tiles: the statistics of one that does not use the
    /// tiled loop (sppm's pixels, the light tracer's sums), or what its preprocess needs to
    /// rebuild the same (radiosity's solver iterations, `Integrator::preprocess_state`).
    std::vector<double> extra;
};

/// What the render loop reports after each pass.
struct PassReport {
    /// Passes completed in this call, and the samples every pixel has (resumed ones included).
    uint32_t passes = 0, spp = 0;
    /// Samples taken in this call, and its seconds by `RenderOptions::clock`.
    uint64_t samples = 0;
    double seconds = 0;
    /// The estimated relMSE of the image (with `target_error`); NaN otherwise.
    double error = 0;
    /// The accumulated sums (the film already holds them merged), copied on the first call:
    /// only a hook that saves them pays for the copy.
    std::function<const RenderState &()> state;
    /// The call after the render has ended (its return value is ignored), with the state of
    /// the completed passes.
    bool last = false;
};

struct RenderOptions {
    /// 0 uses every core.
    int threads = 0;
    /// Set by SIGINT handling (or a test) to stop early. A sample-based render then keeps the
    /// passes it completed; the others keep what they took.
    const std::atomic<bool> *cancel = nullptr;
    /// Called with the fraction done (of the samples the spp cap asks for), from one thread at
    /// a time, at least ten times a second while samples are taken.
    std::function<void(double)> progress;
    PassSchedule passes;
    /// Seconds after which no further pass starts (0: none; the integrator's `timeout`
    /// parameter, when smaller, wins): the render stops after the last pass predicted to fit.
    double time_budget = 0;
    /// Stop after the pass at which the estimated relMSE of the image falls below this (0:
    /// none); allocates per-pixel sums of the samples and their squares (112 bytes a pixel).
    double target_error = 0;
    /// Seconds from an arbitrary origin; the steady clock when empty (tests replace it).
    std::function<double()> clock;
    /// The time by `clock` (the steady clock when it is empty), which budgets are judged by.
    double now() const;
    /// Called after each pass (checkpoints, previews), returning false to stop the render,
    /// and once more when it has ended.
    std::function<bool(const PassReport &)> after_pass;
    /// Continue from this state (same scene, seed and film) instead of from no samples.
    const RenderState *resume = nullptr;
    /// Seconds this render spent before `render` (in `preprocess`): the time budget counts
    /// them.
    double elapsed = 0;
};

struct RenderStats {
    uint32_t spp = 0;
    double seconds = 0;
    uint64_t samples = 0;
    /// Samples whose radiance was NaN or infinite; they are not splatted.
    uint64_t invalid_samples = 0;
    bool cancelled = false;
    StopReason stopped_by = StopReason::Samples;
    /// Passes completed, and the last estimated relMSE (NaN when not estimated).
    uint32_t passes = 0;
    double error_estimate = 0;
};

class Integrator : public Object {
public:
    static constexpr PluginKind Kind = PluginKind::Integrator;
    PluginKind kind() const override { return Kind; }

    virtual Transport transport() const { return Transport::Full; }
    /// Whether it renders materials with a BSSRDF (`BSDF::bssrdf()`) by their subsurface
    /// transport. False by default: an integrator that ignores the BSSRDF would render such a
    /// material as its bare boundary (a clear dielectric), so the parser refuses the scene.
    virtual bool supports_subsurface() const { return false; }
    /// Work done once before rendering (photon maps, radiosity solutions); nothing by default.
    /// `opts` carries the budgets and the interrupt flag a long preprocess may honour, and the
    /// state a resumed render continues from (`preprocess_state` of the saved one).
    virtual void preprocess(const Scene &scene, const RenderOptions &opts) {}
    /// What a saved render state must keep for `preprocess` to rebuild the same result on
    /// resume (radiosity: how many solver iterations a budget let it finish); empty by default.
    virtual std::vector<double> preprocess_state() const { return {}; }
    /// Renders the scene's sensor into its film.
    virtual RenderStats render(const Scene &scene, const RenderOptions &opts) = 0;
    /// Whether `render` calls `RenderOptions::after_pass` with a state it can continue from
    /// (`RenderOptions::resume`) and the film developed so far: checkpoints and previews need
    /// it. False by default.
    virtual bool resumable() const { return false; }
    /// Whether `preprocess` and `render` share their work over the ranks of `cluster()` (every
    /// rank then calls them; the image on rank 0 is the one a single process renders). False
    /// by default: under MPI such an integrator renders on rank 0 alone.
    virtual bool distributed() const { return false; }
    /// Mitsuba's `timeout` (seconds, read for every integrator; 0: none): like
    /// `RenderOptions::time_budget`.
    float timeout() const { return m_timeout; }
    void set_timeout(float seconds) { m_timeout = seconds; }
    /// The seconds left of the time budget of a render with `opts`: the smaller of
    /// `opts.time_budget` and `timeout()` where set, less `opts.elapsed` (at least a nanosecond,
    /// which leaves one pass); 0 for none.
    double time_budget(const RenderOptions &opts) const;

    /// Whether `render` can keep second moments in the film itself, for integrators that do not
    /// render per camera sample (a light tracer): `moment` then wraps them by asking for it
    /// with `set_record_moments`. Per-sample integrators get moments from the tiled loop.
    virtual bool can_record_moments() const { return false; }
    void set_record_moments(bool on) { m_record_moments = on; }

protected:
    bool m_record_moments = false;
    float m_timeout = 0;
};

class SamplingIntegrator : public Integrator {
public:
    /// Passes of (sample range) x (tile) over TBB; each pixel sample calls `Li`. Each tile's
    /// sums grow in sample order and merge into the film in tile order, so the image depends
    /// on neither the thread count nor, with a box filter, the pass schedule.
    /// Across MPI ranks, rank 0 hands out the (pass, tile) items and keeps every tile's sums.
    RenderStats render(const Scene &scene, const RenderOptions &opts) override;
    bool resumable() const override { return true; }
    bool distributed() const override { return true; }
    /// Radiance arriving along `ray`.
    virtual Color Li(const Scene &scene, Sampler &sampler, const Ray &ray) const = 0;
    /// An integrator whose `Li` begins with `scene.ray_intersect(ray, v)` may return v here and
    /// implement `Li_hit`: the loop then traces a pixel's camera rays together, as Embree
    /// packets (`Scene::ray_intersect_packet`), and calls `Li_hit` with each ray's hit. Empty
    /// (the default): the loop calls `Li`.
    virtual std::optional<RayVisibility> camera_ray_visibility() const { return {}; }
    /// How much of the camera rays' hits `Li_hit` reads (all by default).
    virtual HitDetail camera_hit_detail() const { return HitDetail::Full; }
    /// `Li` of a ray whose closest hit `si` under `camera_ray_visibility()` is already traced,
    /// with the detail `camera_hit_detail()` asks for. The default traces it again.
    virtual Color Li_hit(const Scene &scene, Sampler &sampler, const Ray &ray,
                         SurfaceInteraction si) const {
        return Li(scene, sampler, ray);
    }
    /// `Li_hit` of the `n` <= Scene::PacketSize camera rays of a packet, lane i with
    /// `samplers[i]` and hit `hits[i]` (which it may overwrite), into `out[i]`; the loop calls
    /// it for each packet. An integrator may trace
    /// its lanes' later rays together here (`direct`: their shadow rays), as long as each lane
    /// draws the numbers and gets the value `Li_hit` would give it. The default calls `Li_hit`
    /// lane by lane.
    virtual void Li_hit_packet(const Scene &scene, Sampler *const *samplers, const Ray *rays,
                               SurfaceInteraction *hits, int n, Color *out) const {
        for (int i = 0; i < n; ++i) out[i] = Li_hit(scene, *samplers[i], rays[i], hits[i]);
    }
    /// Whether the film keeps second moments of the samples (the `moment` integrator).
    virtual bool wants_moments() const { return false; }
    /// Names of the extra film channels that `sample` fills (arbitrary output values, as the
    /// `aov` integrator writes them); none by default.
    virtual std::vector<std::string> aov_names() const { return {}; }
    /// `Li`, and the sample's AOV values in `aovs` (one per name of `aov_names`). The tiled
    /// loop calls it instead of `Li` when there are AOVs.
    virtual Color sample(const Scene &scene, Sampler &sampler, const Ray &ray, float *aovs) const {
        return Li(scene, sampler, ray);
    }
};

/// `max_depth` when unbounded (-1 in the scene file).
constexpr uint32_t UnboundedDepth = UINT32_MAX;
/// Mitsuba's `max_depth`: the longest path in segments from the camera (1 shows only emitters
/// seen directly, 2 adds direct light), `fallback` when absent; -1 gives `UnboundedDepth` and
/// other negative values are errors.
uint32_t read_max_depth(const Properties &props, int64_t fallback = -1);
/// Mitsuba's `rr_depth` (default 5), the depth from which Russian roulette may end paths; it
/// must be positive.
uint32_t read_rr_depth(const Properties &props);

/// Mitsuba 3's MonteCarloIntegrator: the parameters every path tracer reads, max_depth (-1:
/// unbounded; 1 shows only emitters seen directly, 2 adds direct light), rr_depth (5) and
/// hide_emitters (false).
class MonteCarloIntegrator : public SamplingIntegrator {
protected:
    explicit MonteCarloIntegrator(const Properties &props);
    uint32_t m_max_depth, m_rr_depth;
    bool m_hide_emitters;
};

/// Power heuristic a^2 / (a^2 + b^2), from the ratio so that huge pdfs (a sample towards an
/// emitter's own plane) cannot overflow into inf / inf: 1 for an infinite `a` against a finite
/// `b`, and 0 where the weight is undefined (both infinite), as Mitsuba 3 zeroes a weight that
/// is not finite. Inline: it runs at every light sample and emitter hit of every path.
inline float mis_power_heuristic(float a, float b) {
    if (!(a > 0)) return 0;
    if (!std::isfinite(a)) return std::isfinite(b) ? 1.f : 0.f;
    float r = b / a;
    return 1 / (1 + r * r);
}

} // namespace radiant
