// Volumetric path tracer with spectral MIS (Mitsuba 3 `volpathmis`; Miller, Georgiev and
// Jarosz 2019, "A null-scattering path integral formulation of light transport"). As in
// `volpath`, one colour channel per path draws the free-flight distances from its majorant,
// collisions are real (scatter) or null (go on), and emitters are sampled from surfaces and
// media through `null` boundaries. What differs is the weighting: instead of the throughput
// of the sampled channel, the path keeps, for every colour channel i and every channel j that
// could have drawn it, the ratio p_j / f_i of its density to its contribution, for the path as
// sampled and for the same path closed by next-event estimation at its last real vertex. A
// contribution in channel i is then f_i over the mean density of all channels and both
// techniques (the balance heuristic over 2 x 3 strategies), so a channel whose distances are
// badly matched to another's extinction no longer multiplies that channel's noise.
#include "../medium_walk.h"
#include "../nee_mis.h"
#include "radiant/integrator.h"
#include "radiant/plugin.h"
#include "radiant/sampler.h"

#include <cmath>

namespace radiant {

namespace {

/// p_j / f_i of a path for output channel i (rows) and sampling channel j (columns).
class ChannelRatios {
public:
    /// `spectral`: the mean over all channels' densities (Mitsuba's use_spectral_mis);
    /// otherwise only the sampled channel's, as `volpath` weights.
    ChannelRatios(int channel, bool spectral) : m_channel(channel), m_spectral(spectral) {
        for (auto &row : m_r)
            for (float &v : row) v = 1;
    }

    /// Multiplies by p_j / f_i for a new event of density p and contribution f; a ratio that
    /// is not finite (f_i = 0: nothing reaches channel i) becomes 0, which then stays.
    void update(Color p, Color f) {
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                float ratio = p[j] / f[i];
                float r = m_r[i][j] * (std::isfinite(ratio) ? ratio : 0.f);
                m_r[i][j] = std::isnan(r) ? 0.f : r;
            }
    }
    void update(float p, Color f) { update(Color(p), f); }

    /// The path's weight f_i / mean_j p_j per channel (0 where no channel can sample it).
    Color weight() const { return combined(nullptr); }
    /// The weight of the path under both techniques, this one's and `other`'s densities.
    Color weight(const ChannelRatios &other) const { return combined(&other); }

    bool is_zero() const { return weight().is_black(); }
    int channel() const { return m_channel; }

private:
    Color combined(const ChannelRatios *other) const {
        Color w;
        for (int i = 0; i < 3; ++i) {
            float sum = 0;
            for (int j = 0; j < 3; ++j)
                if (m_spectral || j == m_channel)
                    sum += (m_spectral ? 1.f : 3.f) * (m_r[i][j] + (other ? other->m_r[i][j] : 0));
            w[i] = sum > 0 ? 3 / sum : 0.f;
        }
        return w;
    }

    float m_r[3][3];
    int m_channel;
    bool m_spectral;
};

/// A sampled emitter with the ratios of the path closed there: by emitter sampling (`nee`)
/// and, for the same path, by the unidirectional technique (`uni`).
struct EmitterPath {
    DirectionSample ds;
    Color emitted;
    ChannelRatios nee, uni;
};

} // namespace

class VolPathMisIntegrator final : public MonteCarloIntegrator {
public:
    explicit VolPathMisIntegrator(const Properties &props)
        : MonteCarloIntegrator(props), m_spectral_mis(props.get_bool("use_spectral_mis", true)) {}

    Color Li(const Scene &scene, Sampler &sampler, const Ray &primary) const override {
        Ray ray(primary.o, normalize(primary.d));
        const Medium *medium = scene.sensor().medium();
        Color result;
        float eta = 1;
        // depth counts real scattering events; null boundaries and null collisions leave it.
        uint32_t depth = 0;
        bool specular_chain = !m_hide_emitters, needs_intersection = true, last_null = false;
        const int channel = std::min(int(sampler.next_1d() * 3), 2);
        ChannelRatios uni(channel, m_spectral_mis), nee = uni;
        SurfaceInteraction si, last;
        const BSDFContext ctx;
        const PhaseFunctionContext pctx;
        for (;;) {
            // Russian roulette on the path's weight (eta^2: radiance compression), not at the
            // null collisions, which do not change it in expectation. The survival probability
            // divides both techniques' ratios of what the path finds from here on: the MIS
            // weights of an emitter hit and of the shadow ray that found it (drawn before this
            // roulette) then still sum to one. Mitsuba 3.6 divides only the path's, which biases
            // the image once the roulette acts (docs/scene-format.md).
            float q = std::min(uni.weight().max_value() * eta * eta, 0.95f);
            float u_rr = sampler.next_1d();
            if (!last_null && depth > m_rr_depth) {
                if (u_rr >= q) break;
                uni.update(q, Color(1.f));
                nee.update(q, Color(1.f));
            }
            last_null = false;
            if (depth >= m_max_depth || uni.is_zero()) break;

            if (medium) {
                const bool analytic = media::analytic(*medium);
                MediumInteraction mei = media::sample_event(
                    scene, *medium, ray, si, needs_intersection, sampler.next_1d(), channel,
                    camera_visibility(m_hide_emitters, depth == 0));
                auto [tr, pdf] = medium->transmittance_eval_pdf(mei, si);
                uni.update(pdf, tr);
                // Next-event estimation takes a homogeneous medium's transmittance analytically
                // (density 1); elsewhere it tracks the same collisions as the path.
                nee.update(analytic ? Color(1.f) : pdf, tr);
                if (mei.is_valid()) {
                    const Color m = mei.combined_extinction;
                    const Color p_scatter = media::safe_ratio(mei.sigma_t, m);
                    if (sampler.next_1d() >= p_scatter[channel]) {
                        uni.update(media::safe_ratio(mei.sigma_n, m), mei.sigma_n);
                        nee.update(1.f, mei.sigma_n);
                        ray.o = mei.p;
                        si.t -= mei.t;
                        last_null = true;
                        continue;
                    }
                    if (++depth >= m_max_depth) break;
                    uni.update(p_scatter, mei.sigma_s);
                    const PhaseFunction &phase = mei.medium->phase_function();
                    last = mei.as_reference();
                    specular_chain = !mei.medium->use_emitter_sampling();
                    if (!specular_chain) {
                        EmitterPath e = sample_emitter(scene, sampler, last, medium, uni);
                        if (!e.emitted.is_black()) {
                            auto [value, pdf] = phase.eval_pdf(pctx, mei, e.ds.d);
                            result += e.emitted * close(e, Color(value), pdf);
                        }
                    }
                    nee = uni;
                    auto [wo, weight, pdf] =
                        phase.sample(pctx, mei, sampler.next_1d(), sampler.next_2d());
                    if (!(pdf > 0)) break;
                    uni.update(pdf, Color(weight * pdf));
                    nee.update(1.f, Color(weight * pdf));
                    ray = mei.spawn_ray(wo);
                    needs_intersection = true;
                    continue;
                }
                // No collision before the surface (or the medium's end): on to the surface.
            }

            // hide_emitters as in volpath.
            if (needs_intersection)
                si = scene.ray_intersect(ray, camera_visibility(m_hide_emitters, depth == 0));
            // Emission seen along the path, weighted against next-event estimation from the
            // last real vertex unless no shadow ray could have found it.
            const bool env_visible = !(depth == 0 && m_hide_emitters);
            const bool count_direct = depth == 0 || specular_chain;
            auto emission = [&](Color Le, float emitter_pdf) {
                if (Le.is_black()) return;
                if (count_direct) {
                    result += Le * uni.weight();
                    return;
                }
                ChannelRatios closed = nee;
                closed.update(emitter_pdf, Color(1.f));
                result += Le * uni.weight(closed);
            };
            if (!si.is_valid()) {
                if (env_visible)
                    emission(scene.eval_environment(ray), scene.pdf_environment(ray.d));
                break;
            }
            if (const Emitter *em = si.emitter())
                emission(em->eval(si), count_direct
                                           ? 0.f
                                           : scene.pdf_emitter_direction(
                                                 last, hit_direction_sample(last, si), em));

            const BSDF *bsdf = si.bsdf();
            if ((bsdf->flags() & Smooth) && depth + 1 < m_max_depth) {
                EmitterPath e = sample_emitter(scene, sampler, si, medium, uni);
                if (!e.emitted.is_black()) {
                    Vector3f wo = si.to_local(e.ds.d);
                    auto [f, pdf] = eval_for_light(*bsdf, ctx, si, wo, e.ds.delta);
                    result += e.emitted * close(e, f, pdf);
                }
            }
            float u1 = sampler.next_1d();
            auto [bs, weight] = bsdf->sample(ctx, si, u1, sampler.next_2d());
            if (weight.is_black() || !(bs.pdf > 0)) break;
            eta *= bs.eta;
            ray = si.spawn_ray(si.to_world(bs.wo));
            needs_intersection = true;
            const bool real = !(bs.sampled_flags & Null);
            if (real) {
                ++depth;
                last = si;
                nee = uni;
                if (bs.sampled_flags & Delta) specular_chain = true;
            }
            if (bs.sampled_flags & Smooth) specular_chain = false;
            uni.update(bs.pdf, weight * bs.pdf);
            if (real) nee.update(1.f, weight * bs.pdf);
            if (si.is_medium_transition()) medium = si.target_medium(ray.d);
        }
        return result;
    }

private:
    /// The weight of a sampled emitter's path after the last vertex's scattering `f` (BSDF or
    /// phase value, cosine included) and its density `pdf` for the emitter's direction.
    static Color close(EmitterPath &e, Color f, float pdf) {
        e.nee.update(1.f, f);
        e.uni.update(e.ds.delta ? 0.f : pdf, f);
        return NeeMis ? e.nee.weight(e.uni) : e.nee.weight();
    }

    /// Samples an emitter from `ref` and carries the path's ratios `path` along the shadow
    /// ray: null boundaries and media it crosses; `emitted` is zero when something blocks it.
    EmitterPath sample_emitter(const Scene &scene, Sampler &sampler, const SurfaceInteraction &ref,
                               const Medium *medium, const ChannelRatios &path) const {
        auto [ds, value] = scene.sample_emitter_direction(ref, sampler.next_2d(), false);
        if (!(ds.pdf > 0) || value.is_black()) return {ds, Color(), path, path};
        EmitterPath e{ds, value * ds.pdf, path, path};
        e.nee.update(ds.pdf, Color(1.f));
        const int channel = path.channel();
        bool blocked = false;
        media::walk_shadow_ray(
            scene, ref, ds, medium,
            [&](const Medium &m, const Ray &ray, float dist) {
                track(m, ray, dist, sampler, channel, e);
                return !(blocked = e.uni.is_zero() && e.nee.is_zero());
            },
            [&](Color transmission) {
                e.nee.update(1.f, transmission);
                e.uni.update(1.f, transmission);
                return !(blocked = e.uni.is_zero() && e.nee.is_zero());
            });
        if (blocked) e.emitted = Color();
        return e;
    }

    /// A shadow ray's stretch of `dist` along `ray` in `medium`: the analytic transmittance of
    /// a homogeneous medium (density 1 for next-event estimation, the free-flight density of
    /// passing for the path), otherwise ratio tracking, each tentative collision null for both
    /// techniques (density 1 for next-event estimation, sigma_n / majorant for the path).
    static void track(const Medium &medium, Ray ray, float dist, Sampler &sampler, int channel,
                      EmitterPath &e) {
        if (media::analytic(medium)) {
            Color tr = media::homogeneous_transmittance(medium, ray, dist);
            e.nee.update(1.f, tr);
            e.uni.update(tr, tr);
            return;
        }
        ray.tmax = dist;
        SurfaceInteraction end;
        for (;;) {
            MediumInteraction mei = medium.sample_interaction(ray, sampler.next_1d(), channel);
            end.t = ray.tmax;
            auto [tr, pdf] = medium.transmittance_eval_pdf(mei, end);
            e.nee.update(pdf, tr);
            e.uni.update(pdf, tr);
            if (!mei.is_valid()) return;
            e.nee.update(1.f, mei.sigma_n);
            e.uni.update(media::safe_ratio(mei.sigma_n, mei.combined_extinction), mei.sigma_n);
            if (e.uni.is_zero() && e.nee.is_zero()) return;
            ray.o = mei.p;
            ray.tmax -= mei.t;
        }
    }

    bool m_spectral_mis;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::VolPathMisIntegrator,
                      "Volumetric path tracer with spectral MIS (media, null boundaries)")
