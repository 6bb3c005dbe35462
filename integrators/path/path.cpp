// Unidirectional path tracer (Mitsuba 3 `path`): next-event estimation and BSDF sampling
// combined by multiple importance sampling (power heuristic), with Russian roulette. Materials
// with a BSSRDF (radiant/bssrdf.h) are entered where their boundary transmits and left at an
// exit point that the BSSRDF samples.
#include "../nee_mis.h"
#include "radiant/bsdf.h"
#include "radiant/bssrdf.h"
#include "radiant/integrator.h"
#include "radiant/plugin.h"
#include "radiant/sampler.h"
#include "radiant/scene.h"
#include "radiant/warp.h"

#include <cmath>

namespace radiant {

#ifdef RADIANT_TEST_COSINE_SAMPLING
// Built only as `path_cosine`: paths continue in cosine-weighted directions weighted by eval,
// and MIS uses that density, so the BSDFs' own sample and pdf are never called. A second
// estimator of the same image for reflecting, non-delta BSDFs: it makes the references of the
// scenes Mitsuba cannot render (tools/make_radiant_refs.sh).
constexpr bool CosineSampling = true;
#else
constexpr bool CosineSampling = false;
#endif

class PathIntegrator final : public MonteCarloIntegrator {
public:
    explicit PathIntegrator(const Properties &props) : MonteCarloIntegrator(props) {}

    bool supports_subsurface() const override { return true; }

    // As in Mitsuba 3.9, hide_emitters lets the first ray pass through emitting shapes (it sees
    // what lies behind a light), and hides the environment behind camera rays that escape, also
    // through null lobes.
    std::optional<RayVisibility> camera_ray_visibility() const override {
        return camera_visibility(m_hide_emitters, true);
    }

    Color Li(const Scene &scene, Sampler &sampler, const Ray &primary) const override {
        return Li_hit(scene, sampler, primary,
                      scene.ray_intersect(primary, *camera_ray_visibility()));
    }

    Color Li_hit(const Scene &scene, Sampler &sampler, const Ray &primary,
                 SurfaceInteraction si) const override {
        if (m_max_depth == 0) return {};
        Ray ray = primary;
        Color L, beta(1.f);
        float eta = 1, prev_pdf = 1;
        // Until the path leaves a vertex other than by a null lobe (a thin pane), it is still
        // the camera ray as far as hide_emitters hides the environment (Mitsuba 3's
        // `valid_ray`).
        bool prev_delta = true, camera_ray = true;
        SurfaceInteraction prev;
        for (uint32_t depth = 0;; ++depth) {
            if (depth > 0) si = scene.ray_intersect(ray);

            // Emission found by the previous BSDF sample.
            if (!si.is_valid()) {
                Color Le = m_hide_emitters && camera_ray ? Color() : scene.eval_environment(ray);
                if (!Le.is_black()) {
                    float w = prev_delta
                                  ? 1
                                  : mis_power_heuristic(prev_pdf, scene.pdf_environment(ray.d));
                    L += beta * Le * w;
                }
            } else if (const Emitter *em = si.emitter()) {
                Color Le = em->eval(si);
                if (!Le.is_black()) {
                    float w = 1;
                    if (!prev_delta)
                        w = mis_power_heuristic(
                            prev_pdf,
                            scene.pdf_emitter_direction(prev, hit_direction_sample(prev, si), em));
                    L += beta * Le * w;
                }
            }
            if (!si.is_valid() || depth + 1 >= m_max_depth) break;
            const BSDF *bsdf = si.bsdf();
            next_event(scene, sampler, si, *bsdf, beta, L);

            // Continue the path by sampling the BSDF.
            float u1 = sampler.next_1d();
            auto bsw = sample_bsdf(*bsdf, si, u1, sampler.next_2d());
            if (bsw.weight.is_black() || bsw.bs.pdf <= 0) break;
            beta *= bsw.weight;
            const BSSRDF *sss = bsdf->bssrdf();
            if (sss && (bsw.bs.sampled_flags & Transmission)) {
                // Subsurface scattering: the light leaves again at a sampled exit point, with
                // the BSSRDF's directional term as the BSDF there.
                BSSRDFSample exit = sss->sample(scene, si, sampler.next_1d(), sampler.next_2d());
                if (exit.weight.is_black()) break;
                beta *= exit.weight;
                si = exit.si;
                si.wi = Vector3f(0, 0, 1);
                bsdf = &sss->exit_bsdf();
                next_event(scene, sampler, si, *bsdf, beta, L);
                u1 = sampler.next_1d();
                bsw = sample_bsdf(*bsdf, si, u1, sampler.next_2d());
                if (bsw.weight.is_black() || bsw.bs.pdf <= 0) break;
                beta *= bsw.weight;
            }
            const BSDFSample &bs = bsw.bs;
            eta *= bs.eta;
            prev = si;
            prev_pdf = bs.pdf;
            prev_delta = bs.sampled_flags & Delta;
            camera_ray = camera_ray && (bs.sampled_flags & Null);
            ray = si.spawn_ray(si.to_world(bs.wo));

            if (depth + 1 >= m_rr_depth) {
                float q = std::min(beta.max_value() * eta * eta, 0.95f);
                if (sampler.next_1d() >= q) break;
                beta = beta / q;
            }
        }
        return L;
    }

private:
    static constexpr uint32_t Transmission =
        DiffuseTransmission | GlossyTransmission | DeltaTransmission;

    /// Next-event estimation at `si` with `bsdf`, MIS-weighted against BSDF sampling.
    void next_event(const Scene &scene, Sampler &sampler, const SurfaceInteraction &si,
                    const BSDF &bsdf, Color beta, Color &L) const {
        if (!(bsdf.flags() & Smooth)) return;
        auto [ds, em_weight] = scene.sample_emitter_direction(si, sampler.next_2d(), true);
        if (em_weight.is_black()) return;
        Vector3f wo = si.to_local(ds.d);
        if (ds.delta || !NeeMis) {
            L += beta * bsdf.eval({}, si, wo) * em_weight;
            return;
        }
        auto [f, pdf] = eval_pdf(bsdf, si, wo);
        L += beta * f * em_weight * mis_power_heuristic(ds.pdf, pdf);
    }

    static WeightedBSDFSample sample_bsdf(const BSDF &bsdf, const SurfaceInteraction &si, float u1,
                                          Point2f u2) {
        if (!CosineSampling) return bsdf.sample({}, si, u1, u2);
        BSDFSample bs;
        bs.wo = warp::square_to_cosine_hemisphere(u2);
        bs.pdf = warp::square_to_cosine_hemisphere_pdf(bs.wo);
        bs.sampled_flags = bsdf.flags() & Smooth;
        if (!(bs.pdf > 0)) return {bs, {}};
        return {bs, bsdf.eval({}, si, bs.wo) / bs.pdf};
    }

    static BSDFEvalPdf eval_pdf(const BSDF &bsdf, const SurfaceInteraction &si, Vector3f wo) {
        if (!CosineSampling) return bsdf.eval_pdf({}, si, wo);
        return {bsdf.eval({}, si, wo), warp::square_to_cosine_hemisphere_pdf(wo)};
    }
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::PathIntegrator, "Path tracer with MIS and Russian roulette")
