// Volumetric path tracer (Mitsuba 3 `volpath`): the path tracer extended to participating
// media bounded by the shapes that carry them. Free-flight distances are drawn with the
// majorant of one colour channel per path (chosen at random, as Mitsuba does) and weighted by
// the spectral free-flight pdf; next-event estimation from surfaces and media crosses null
// boundaries (index-matched shapes) and attenuates by the media it passes, and is combined
// with BSDF and phase-function sampling by MIS (power heuristic). Emission reached by
// specular chains (a dielectric boundary, which shadow rays cannot cross) counts in full.
#include "../medium_walk.h"
#include "../nee_mis.h"
#include "radiant/integrator.h"
#include "radiant/plugin.h"
#include "radiant/sampler.h"

namespace radiant {

class VolPathIntegrator final : public MonteCarloIntegrator {
public:
    explicit VolPathIntegrator(const Properties &props) : MonteCarloIntegrator(props) {}

    Color Li(const Scene &scene, Sampler &sampler, const Ray &primary) const override {
        Ray ray(primary.o, normalize(primary.d));
        const Medium *medium = scene.sensor().medium();
        Color throughput(1.f), result;
        float eta = 1, last_pdf = 1;
        // depth counts real scattering events; null boundaries and null collisions leave it.
        uint32_t depth = 0;
        // Emission found along a chain of delta lobes (or by the camera) counts in full: no
        // shadow ray can have found it.
        bool specular_chain = !m_hide_emitters, needs_intersection = true;
        const int channel = std::min(int(sampler.next_1d() * 3), 2);
        SurfaceInteraction si, last;
        const BSDFContext ctx;
        const PhaseFunctionContext pctx;
        for (;;) {
            // Russian roulette keeps path weights near one (eta^2: radiance compression).
            if (throughput.is_black()) break;
            float q = std::min(throughput.max_value() * eta * eta, 0.95f);
            float u_rr = sampler.next_1d();
            if (depth > m_rr_depth) {
                if (u_rr >= q) break;
                throughput = throughput / q;
            }
            if (depth >= m_max_depth) break;

            if (medium) {
                MediumInteraction mei = media::sample_event(
                    scene, *medium, ray, si, needs_intersection, sampler.next_1d(), channel,
                    camera_visibility(m_hide_emitters, depth == 0));
                const bool spectral = medium->has_spectral_extinction();
                if (spectral) {
                    auto [tr, pdf] = medium->transmittance_eval_pdf(mei, si);
                    throughput = pdf[channel] > 0 ? throughput * tr / pdf[channel] : Color();
                }
                if (mei.is_valid()) {
                    float m = mei.combined_extinction[channel];
                    if (sampler.next_1d() >= mei.sigma_t[channel] / m) {
                        // A null collision: tracking goes on from it.
                        if (spectral) throughput *= mei.sigma_n * (m / mei.sigma_n[channel]);
                        ray.o = mei.p;
                        si.t -= mei.t;
                        continue;
                    }
                    if (++depth >= m_max_depth) break;
                    throughput *= spectral ? mei.sigma_s * (m / mei.sigma_t[channel])
                                           : media::safe_ratio(mei.sigma_s, mei.sigma_t);
                    const PhaseFunction &phase = mei.medium->phase_function();
                    SurfaceInteraction ref = mei.as_reference();
                    specular_chain = !mei.medium->use_emitter_sampling();
                    if (!specular_chain) {
                        auto [ds, emitted] = sample_emitter(scene, sampler, ref, medium, channel);
                        if (!emitted.is_black()) {
                            auto [value, pdf] = phase.eval_pdf(pctx, mei, ds.d);
                            result += throughput * emitted *
                                      (value * nee_mis(ds.pdf, ds.delta ? 0 : pdf));
                        }
                    }
                    auto [wo, weight, pdf] =
                        phase.sample(pctx, mei, sampler.next_1d(), sampler.next_2d());
                    if (!(pdf > 0)) break;
                    throughput *= weight;
                    ray = mei.spawn_ray(wo);
                    needs_intersection = true;
                    last = ref, last_pdf = pdf;
                    continue;
                }
                // No collision before the surface (or the medium's end): on to the surface.
            }

            if (needs_intersection)
                si = scene.ray_intersect(ray, camera_visibility(m_hide_emitters, depth == 0));
            // Emission seen along the path. As in Mitsuba 3.9, hide_emitters hides every
            // emitter that the camera sees through null boundaries only: its rays pass
            // through emitting shapes, and the environment behind them is dark.
            const bool env_visible = !(depth == 0 && m_hide_emitters);
            const bool count_direct = depth == 0 || specular_chain;
            if (!si.is_valid()) {
                Color Le = env_visible ? scene.eval_environment(ray) : Color();
                if (!Le.is_black())
                    result += throughput * Le *
                              (count_direct
                                   ? 1.f
                                   : mis_power_heuristic(last_pdf, scene.pdf_environment(ray.d)));
                break;
            }
            if (const Emitter *em = si.emitter()) {
                Color Le = em->eval(si);
                if (!Le.is_black()) {
                    float w = 1;
                    if (!count_direct)
                        w = mis_power_heuristic(
                            last_pdf,
                            scene.pdf_emitter_direction(last, hit_direction_sample(last, si), em));
                    result += throughput * Le * w;
                }
            }

            const BSDF *bsdf = si.bsdf();
            if ((bsdf->flags() & Smooth) && depth + 1 < m_max_depth) {
                auto [ds, emitted] = sample_emitter(scene, sampler, si, medium, channel);
                if (!emitted.is_black()) {
                    Vector3f wo = si.to_local(ds.d);
                    auto [f, pdf] = eval_for_light(*bsdf, ctx, si, wo, ds.delta);
                    result += throughput * f * emitted * nee_mis(ds.pdf, pdf);
                }
            }
            float u1 = sampler.next_1d();
            auto [bs, weight] = bsdf->sample(ctx, si, u1, sampler.next_2d());
            if (weight.is_black() || !(bs.pdf > 0)) break;
            throughput *= weight;
            eta *= bs.eta;
            ray = si.spawn_ray(si.to_world(bs.wo));
            needs_intersection = true;
            if (!(bs.sampled_flags & Null)) {
                ++depth;
                last = si, last_pdf = bs.pdf;
                if (bs.sampled_flags & Delta) specular_chain = true;
            }
            if (bs.sampled_flags & Smooth) specular_chain = false;
            if (si.is_medium_transition()) medium = si.target_medium(ray.d);
        }
        return result;
    }

private:
    /// Transmittance over `dist` along `ray` (unit direction) inside `medium`: analytic for a
    /// homogeneous medium, otherwise Mitsuba's ratio tracking (each tentative collision
    /// multiplies by sigma_n / majorant, per channel when the extinction is spectral).
    static Color transmittance(const Medium &medium, Ray ray, float dist, Sampler &sampler,
                               int channel) {
        if (media::analytic(medium)) return media::homogeneous_transmittance(medium, ray, dist);
        ray.tmax = dist;
        Color tr(1.f);
        SurfaceInteraction end;
        for (;;) {
            MediumInteraction mei = medium.sample_interaction(ray, sampler.next_1d(), channel);
            if (medium.has_spectral_extinction()) {
                end.t = ray.tmax;
                auto [t, pdf] = medium.transmittance_eval_pdf(mei, end);
                tr = pdf[channel] > 0 ? tr * t / pdf[channel] : Color();
            }
            if (!mei.is_valid()) return tr;
            tr *= medium.has_spectral_extinction()
                      ? mei.sigma_n
                      : media::safe_ratio(mei.sigma_n, mei.combined_extinction);
            if (tr.is_black()) return tr;
            ray.o = mei.p;
            ray.tmax -= mei.t;
        }
    }

    /// Samples an emitter from `ref` and returns the sample with radiance/pdf attenuated by
    /// the media and null boundaries on the way (zero when anything else blocks it).
    WeightedDirectionSample sample_emitter(const Scene &scene, Sampler &sampler,
                                           const SurfaceInteraction &ref, const Medium *medium,
                                           int channel) const {
        WeightedDirectionSample s = scene.sample_emitter_direction(ref, sampler.next_2d(), false);
        if (!(s.ds.pdf > 0) || s.weight.is_black()) return {s.ds, Color()};
        media::walk_shadow_ray(
            scene, ref, s.ds, medium,
            [&](const Medium &m, const Ray &ray, float dist) {
                s.weight *= transmittance(m, ray, dist, sampler, channel);
                return !s.weight.is_black();
            },
            [&](Color transmission) {
                s.weight *= transmission;
                return !s.weight.is_black();
            });
        return s;
    }

    static float nee_mis(float a, float b) { return NeeMis ? mis_power_heuristic(a, b) : 1.f; }
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::VolPathIntegrator, "Volumetric path tracer (media, null boundaries)")
