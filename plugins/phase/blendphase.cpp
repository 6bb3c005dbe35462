// Blend of two phase functions (Mitsuba 3 `blendphase`): (1 - w) p0 + w p1, w = `weight` (a
// number or a volume, evaluated where the light scatters and clamped to [0, 1]; default 0.5),
// the nested phase functions ordered by name as Mitsuba orders them. Sampling picks p1 with
// probability w and reports the blend's own value and density, so that the weight is value /
// pdf of the mixture as eval_pdf gives it (Mitsuba returns the picked lobe's density, which
// differs from its eval_pdf where the lobes differ; both are unbiased, this one keeps MIS
// consistent).
#include "radiant/medium.h"
#include "radiant/phase.h"
#include "radiant/plugin.h"
#include "radiant/volume.h"

#include <algorithm>

namespace radiant {

class BlendPhase final : public PhaseFunction {
public:
    explicit BlendPhase(const Properties &props) {
        m_weight = props.get_volume("weight", Color(0.5f));
        auto nested = props.take_objects_by_name(PluginKind::PhaseFunction);
        if (nested.size() != 2)
            throw props.error("", fmt::format("blendphase needs exactly two nested phase "
                                              "functions, not {}",
                                              nested.size()));
        for (int k = 0; k < 2; ++k) {
            m_phase[k] = std::static_pointer_cast<PhaseFunction>(nested[k]);
            m_flags |= m_phase[k]->flags();
        }
    }

    PhaseFunctionSample sample(const PhaseFunctionContext &ctx, const MediumInteraction &mi,
                               float u1, Point2f u2) const override {
        const float w = weight(mi);
        // As Mitsuba: u1 above w picks the first lobe, the rest of u1 is reused by it.
        const bool first = w <= 0 || u1 > w;
        const float u = first ? (w < 1 ? (u1 - w) / (1 - w) : 0.f) : u1 / w;
        // The largest float below 1: u1 == w would otherwise hand the lobe a 1.
        const float below_one = 0x1.fffffep-1f;
        PhaseFunctionSample s = m_phase[first ? 0 : 1]->sample(ctx, mi, std::min(u, below_one), u2);
        if (!(s.pdf > 0)) return {};
        PhaseFunctionEval e = blend(ctx, mi, s.wo, w);
        if (!(e.pdf > 0)) return {};
        return {s.wo, e.value / e.pdf, e.pdf};
    }

    PhaseFunctionEval eval_pdf(const PhaseFunctionContext &ctx, const MediumInteraction &mi,
                               Vector3f wo) const override {
        return blend(ctx, mi, wo, weight(mi));
    }

private:
    float weight(const MediumInteraction &mi) const {
        return std::clamp(m_weight->eval_1(mi.p), 0.f, 1.f);
    }

    PhaseFunctionEval blend(const PhaseFunctionContext &ctx, const MediumInteraction &mi,
                            Vector3f wo, float w) const {
        PhaseFunctionEval e0 = m_phase[0]->eval_pdf(ctx, mi, wo);
        PhaseFunctionEval e1 = m_phase[1]->eval_pdf(ctx, mi, wo);
        return {(1 - w) * e0.value + w * e1.value, (1 - w) * e0.pdf + w * e1.pdf};
    }

    std::shared_ptr<Volume> m_weight;
    std::shared_ptr<PhaseFunction> m_phase[2];
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::BlendPhase, "Blend of two phase functions")
