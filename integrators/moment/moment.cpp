// Moment integrator (Mitsuba 3 `moment`): renders with a nested integrator and also keeps the
// second moment of the per-sample estimates, so every render carries its own variance.
// Output channels: R,G,B (mean) and m2.R,m2.G,m2.B; the per-sample variance is m2 - mean^2
// (exactly so with a box filter, where each sample lands in one pixel with weight 1).
#include "radiant/integrator.h"
#include "radiant/plugin.h"

namespace radiant {

class MomentIntegrator final : public SamplingIntegrator {
public:
    explicit MomentIntegrator(const Properties &props) {
        for (auto &obj : props.take_objects(PluginKind::Integrator)) {
            if (m_nested) throw props.error("", "moment takes exactly one nested <integrator>");
            m_nested = std::dynamic_pointer_cast<SamplingIntegrator>(obj);
            if (!m_nested)
                throw props.error("", fmt::format("integrator '{}' does not render per sample, "
                                                  "so moment cannot wrap it",
                                                  obj->plugin_name()));
        }
        if (!m_nested) throw props.error("", "moment needs a nested <integrator>");
    }

    Transport transport() const override { return m_nested->transport(); }
    void preprocess(const Scene &scene) override { m_nested->preprocess(scene); }
    bool wants_moments() const override { return true; }
    Color Li(const Scene &scene, Sampler &sampler, const Ray &ray) const override {
        return m_nested->Li(scene, sampler, ray);
    }

private:
    std::shared_ptr<SamplingIntegrator> m_nested;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::MomentIntegrator, "Mean and second moment of a nested integrator")
