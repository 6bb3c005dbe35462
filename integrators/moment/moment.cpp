// Moment integrator (Mitsuba 3 `moment`): renders with a nested integrator and also keeps the
// second moment of the per-sample estimates, so every render carries its own variance.
// Output channels: R,G,B (mean) and m2.R,m2.G,m2.B; the per-sample variance is m2 - mean^2
// (exactly so with a box filter, where each sample lands in one pixel with weight 1).
// Integrators that do not render per camera sample (the light tracer) record the moments
// themselves when they can.
#include "radiant/integrator.h"
#include "radiant/plugin.h"

namespace radiant {

class MomentIntegrator final : public SamplingIntegrator {
public:
    explicit MomentIntegrator(const Properties &props) {
        for (auto &obj : props.take_objects(PluginKind::Integrator)) {
            if (m_any) throw props.error("", "moment takes exactly one nested <integrator>");
            m_any = std::static_pointer_cast<Integrator>(obj);
            m_nested = std::dynamic_pointer_cast<SamplingIntegrator>(obj);
            if (!m_nested && !m_any->can_record_moments())
                throw props.error("", fmt::format("integrator '{}' does not render per sample, "
                                                  "so moment cannot wrap it",
                                                  obj->plugin_name()));
        }
        if (!m_any) throw props.error("", "moment needs a nested <integrator>");
    }

    Transport transport() const override { return m_any->transport(); }
    bool supports_subsurface() const override { return m_any->supports_subsurface(); }
    void preprocess(const Scene &scene, const RenderOptions &opts) override {
        m_any->preprocess(scene, opts);
    }
    std::vector<double> preprocess_state() const override { return m_any->preprocess_state(); }
    bool distributed() const override { return m_any->distributed(); }
    RenderStats render(const Scene &scene, const RenderOptions &opts) override {
        if (m_nested) return SamplingIntegrator::render(scene, opts);
        m_any->set_record_moments(true);
        return m_any->render(scene, opts);
    }
    bool wants_moments() const override { return true; }
    std::vector<std::string> aov_names() const override { return m_nested->aov_names(); }
    Color Li(const Scene &scene, Sampler &sampler, const Ray &ray) const override {
        return m_nested->Li(scene, sampler, ray);
    }
    Color sample(const Scene &scene, Sampler &sampler, const Ray &ray, float *aovs) const override {
        return m_nested->sample(scene, sampler, ray, aovs);
    }

private:
    std::shared_ptr<Integrator> m_any;
    std::shared_ptr<SamplingIntegrator> m_nested;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::MomentIntegrator, "Mean and second moment of a nested integrator")
