// Direct illumination (Mitsuba 3 `direct`): emitters seen by the camera plus light reflected
// once, estimated with emitter_samples emitter samples and bsdf_samples BSDF samples per hit,
// combined by multiple importance sampling (power heuristic on the sample-count-weighted
// densities, as Mitsuba does).
#include "../nee_mis.h"
#include "radiant/bsdf.h"
#include "radiant/integrator.h"
#include "radiant/plugin.h"
#include "radiant/sampler.h"
#include "radiant/scene.h"

#include <cmath>

namespace radiant {

class DirectIntegrator final : public SamplingIntegrator {
public:
    explicit DirectIntegrator(const Properties &props) {
        if (props.has("shading_samples") &&
            (props.has("emitter_samples") || props.has("bsdf_samples")))
            throw props.error("shading_samples", "give shading_samples or emitter_samples / "
                                                 "bsdf_samples, not both");
        int64_t shading = props.get_int("shading_samples", 1);
        int64_t em = props.get_int("emitter_samples", shading);
        int64_t bs = props.get_int("bsdf_samples", shading);
        if (shading < 0 || em < 0 || bs < 0)
            throw props.error(em < 0 ? "emitter_samples" : "bsdf_samples",
                              "sample counts must not be negative");
        if (em + bs == 0)
            throw props.error("emitter_samples", "need at least one emitter or BSDF sample");
        m_emitter_samples = uint32_t(em), m_bsdf_samples = uint32_t(bs);
        m_frac_lum = float(em) / float(em + bs), m_frac_bsdf = float(bs) / float(em + bs);
        m_hide_emitters = props.get_bool("hide_emitters", false);
    }

    Transport transport() const override { return Transport::DirectOnly; }

    // As in Mitsuba 3.9, hide_emitters lets the camera ray pass through emitting shapes and
    // hides the environment behind it.
    std::optional<RayVisibility> camera_ray_visibility() const override {
        return camera_visibility(m_hide_emitters, true);
    }

    Color Li(const Scene &scene, Sampler &sampler, const Ray &ray) const override {
        return Li_hit(scene, sampler, ray, scene.ray_intersect(ray, *camera_ray_visibility()));
    }

    Color Li_hit(const Scene &scene, Sampler &sampler, const Ray &ray,
                 SurfaceInteraction si) const override {
        Color L;
        if (!si.is_valid()) {
            if (!m_hide_emitters) L += scene.eval_environment(ray);
        } else if (const Emitter *em = si.emitter()) {
            L += em->eval(si);
        }
        if (!si.is_valid()) return L;
        const BSDF *bsdf = si.bsdf();
        const BSDFContext ctx;

        if (bsdf->flags() & Smooth) {
            for (uint32_t i = 0; i < m_emitter_samples; ++i) {
                auto [ds, em_weight] = scene.sample_emitter_direction(si, sampler.next_2d(), true);
                if (em_weight.is_black()) continue;
                Vector3f wo = si.to_local(ds.d);
                // Mitsuba 3.6 gives delta-light samples weight 1 instead of 1/emitter_samples,
                // which counts point lights emitter_samples times; radiant averages them.
                BSDFEvalPdf f = eval_for_light(*bsdf, ctx, si, wo, ds.delta || !NeeMis);
                float w = ds.delta || !NeeMis
                              ? 1.f
                              : mis_power_heuristic(ds.pdf * m_frac_lum, f.pdf * m_frac_bsdf);
                L += f.value * em_weight * (w / float(m_emitter_samples));
            }
        }

        // A BSDF sample can only find emission that a ray can hit. Its numbers come last, so
        // leaving it out where there is none changes no other sample.
        const uint32_t bsdf_samples = scene.has_hittable_emitters() ? m_bsdf_samples : 0;
        for (uint32_t i = 0; i < bsdf_samples; ++i) {
            float u1 = sampler.next_1d();
            auto [bs, weight] = bsdf->sample(ctx, si, u1, sampler.next_2d());
            if (weight.is_black() || !(bs.pdf > 0)) continue;
            Ray r = si.spawn_ray(si.to_world(bs.wo));
            SurfaceInteraction hit = scene.ray_intersect(r);
            bool delta = bs.sampled_flags & Delta;
            Color Le;
            float em_pdf = 0;
            if (!hit.is_valid()) {
                Le = scene.eval_environment(r);
                if (!delta && !Le.is_black()) em_pdf = scene.pdf_environment(r.d);
            } else if (const Emitter *em = hit.emitter()) {
                Le = em->eval(hit);
                if (!delta && !Le.is_black())
                    em_pdf = scene.pdf_emitter_direction(si, hit_direction_sample(si, hit), em);
            }
            if (Le.is_black()) continue;
            float w = mis_power_heuristic(bs.pdf * m_frac_bsdf, em_pdf * m_frac_lum);
            L += weight * Le * (w / float(m_bsdf_samples));
        }
        return L;
    }

private:
    uint32_t m_emitter_samples, m_bsdf_samples;
    float m_frac_lum, m_frac_bsdf;
    bool m_hide_emitters;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::DirectIntegrator,
                      "Direct illumination: emitter and BSDF samples combined by MIS")
