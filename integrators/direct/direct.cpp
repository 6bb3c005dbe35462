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
        Sampler *lane = &sampler;
        Color L;
        Li_hit_packet(scene, &lane, &ray, &si, 1, &L);
        return L;
    }

    /// The lanes' emitter samples, and then their BSDF samples, each traced as one packet.
    void Li_hit_packet(const Scene &scene, Sampler *const *samplers, const Ray *rays,
                       SurfaceInteraction *hits, int n, Color *L) const override {
        constexpr int P = Scene::PacketSize;
        const BSDF *bsdf[P];
        for (int k = 0; k < n; ++k) {
            const SurfaceInteraction &si = hits[k];
            L[k] = Color();
            bsdf[k] = nullptr;
            if (!si.is_valid()) {
                if (!m_hide_emitters) L[k] += scene.eval_environment(rays[k]);
                continue;
            }
            if (const Emitter *em = si.emitter()) L[k] += em->eval(si);
            bsdf[k] = si.bsdf();
        }
        const BSDFContext ctx;
        // Lanes with a sample to test, its ray and what it adds if nothing blocks it.
        int lane[P], m;
        Ray ray[P];
        Color add[P];

        for (uint32_t i = 0; i < m_emitter_samples; ++i) {
            m = 0;
            for (int k = 0; k < n; ++k) {
                if (!bsdf[k] || !(bsdf[k]->flags() & Smooth)) continue;
                const SurfaceInteraction &si = hits[k];
                auto [ds, em_weight] =
                    scene.sample_emitter_direction(si, samplers[k]->next_2d(), false);
                if (em_weight.is_black()) continue;
                Vector3f wo = si.to_local(ds.d);
                // Mitsuba 3.6 gives delta-light samples weight 1 instead of 1/emitter_samples,
                // which counts point lights emitter_samples times; radiant averages them.
                BSDFEvalPdf f = eval_for_light(*bsdf[k], ctx, si, wo, ds.delta || !NeeMis);
                float w = ds.delta || !NeeMis
                              ? 1.f
                              : mis_power_heuristic(ds.pdf * m_frac_lum, f.pdf * m_frac_bsdf);
                lane[m] = k, ray[m] = Scene::shadow_ray(si, ds);
                add[m++] = f.value * em_weight * (w / float(m_emitter_samples));
            }
            bool blocked[P];
            scene.ray_test_packet(ray, m, blocked);
            for (int j = 0; j < m; ++j)
                if (!blocked[j]) L[lane[j]] += add[j];
        }

        // A BSDF sample can only find emission that a ray can hit. Its numbers come last, so
        // leaving it out where there is none changes no other sample.
        const uint32_t bsdf_samples = scene.has_hittable_emitters() ? m_bsdf_samples : 0;
        for (uint32_t i = 0; i < bsdf_samples; ++i) {
            m = 0;
            BSDFSample bs[P];
            for (int k = 0; k < n; ++k) {
                if (!bsdf[k]) continue;
                const SurfaceInteraction &si = hits[k];
                float u1 = samplers[k]->next_1d();
                auto [sample, weight] = bsdf[k]->sample(ctx, si, u1, samplers[k]->next_2d());
                if (weight.is_black() || !(sample.pdf > 0)) continue;
                lane[m] = k, bs[m] = sample, add[m] = weight;
                ray[m++] = si.spawn_ray(si.to_world(sample.wo));
            }
            SurfaceInteraction found[P];
            scene.ray_intersect_packet(ray, m, found);
            for (int j = 0; j < m; ++j) {
                const SurfaceInteraction &si = hits[lane[j]], &hit = found[j];
                bool delta = bs[j].sampled_flags & Delta;
                Color Le;
                float em_pdf = 0;
                if (!hit.is_valid()) {
                    Le = scene.eval_environment(ray[j]);
                    if (!delta && !Le.is_black()) em_pdf = scene.pdf_environment(ray[j].d);
                } else if (const Emitter *em = hit.emitter()) {
                    Le = em->eval(hit);
                    if (!delta && !Le.is_black())
                        em_pdf = scene.pdf_emitter_direction(si, hit_direction_sample(si, hit), em);
                }
                if (Le.is_black()) continue;
                float w = mis_power_heuristic(bs[j].pdf * m_frac_bsdf, em_pdf * m_frac_lum);
                L[lane[j]] += add[j] * Le * (w / float(m_bsdf_samples));
            }
        }
    }

private:
    uint32_t m_emitter_samples, m_bsdf_samples;
    float m_frac_lum, m_frac_bsdf;
    bool m_hide_emitters;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::DirectIntegrator,
                      "Direct illumination: emitter and BSDF samples combined by MIS")
