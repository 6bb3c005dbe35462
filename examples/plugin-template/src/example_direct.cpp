// A direct-lighting integrator, as a starting point for your own: emitted light seen by the
// camera plus one emitter sample with a shadow ray at the first hit. It declares the part of
// light transport it solves, so that `radiant test-plugin` runs only the checks valid for it.
#include <radiant/bsdf.h>
#include <radiant/integrator.h>
#include <radiant/plugin.h>
#include <radiant/sampler.h>
#include <radiant/scene.h>

namespace example {

using namespace radiant;

class ExampleDirect final : public SamplingIntegrator {
public:
    explicit ExampleDirect(const Properties &props) {
        m_samples = props.get_int("emitter_samples", 1);
        if (m_samples < 1) throw props.error("emitter_samples", "emitter_samples must be >= 1");
    }

    Transport transport() const override { return Transport::DirectOnly; }

    Color Li(const Scene &scene, Sampler &sampler, const Ray &ray) const override {
        SurfaceInteraction si = scene.ray_intersect(ray);
        if (!si.is_valid()) return scene.eval_environment(ray);
        Color L;
        if (const Emitter *em = si.emitter()) L += em->eval(si);
        const BSDF *bsdf = si.bsdf();
        if (!(bsdf->flags() & Smooth)) return L;
        for (int64_t i = 0; i < m_samples; ++i) {
            // Picks an emitter, samples a point on it and tests visibility.
            auto [ds, weight] = scene.sample_emitter_direction(si, sampler.next_2d(), true);
            if (weight.is_black()) continue;
            L += bsdf->eval({}, si, si.to_local(ds.d)) * weight / float(m_samples);
        }
        return L;
    }

private:
    int64_t m_samples;
};

} // namespace example

RADIANT_EXPORT_PLUGIN(example::ExampleDirect, "Template: direct lighting by emitter sampling")
