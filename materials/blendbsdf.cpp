// Blend of two BSDFs (Mitsuba 3 `blendbsdf`): (1 - weight) * first + weight * second.
#include "radiant/bsdf.h"
#include "radiant/plugin.h"
#include "radiant/texture.h"

#include <algorithm>

namespace radiant {

/// The largest float below 1: a rescaled sample that rounds up to 1 is moved back into [0, 1).
constexpr float OneMinusEpsilon = 0x1.fffffep-1f;

class BlendBSDF final : public BSDF {
public:
    explicit BlendBSDF(const Properties &props) {
        // Mitsuba's documented default; Mitsuba 3.6.4 itself requires the parameter.
        m_weight = props.get_float_texture("weight", 0.5f);
        // Mitsuba orders the two by name (unnamed ones in file order).
        auto bsdfs = props.take_objects_by_name(PluginKind::BSDF);
        if (bsdfs.size() != 2) throw props.error("", "blendbsdf takes exactly two nested <bsdf>");
        m_nested[0] = std::static_pointer_cast<BSDF>(bsdfs[0]);
        m_nested[1] = std::static_pointer_cast<BSDF>(bsdfs[1]);
        m_flags = m_nested[0]->flags() | m_nested[1]->flags();
    }

    /// Picks a BSDF with probability equal to its share, as Mitsuba does. A smooth sample then
    /// gets the density and value of the whole blend, so that its weight is eval / pdf and its
    /// pdf what `pdf` says (MIS needs both; Mitsuba 3.6.4 returned the chosen BSDF's own pdf
    /// and weight, which is unbiased alone but biases MIS, fixed in Mitsuba after 3.6.4). A
    /// delta sample keeps its weight: share and probability cancel.
    WeightedBSDFSample sample(const BSDFContext &ctx, const SurfaceInteraction &si, float u1,
                              Point2f u2) const override {
        float w = weight_at(si);
        bool second = u1 < w;
        float share = second ? w : 1 - w;
        float u = second ? u1 / w : (u1 - w) / (1 - w);
        auto [bs, weight] = m_nested[second]->sample(ctx, si, std::min(u, OneMinusEpsilon), u2);
        if (weight.is_black()) return {bs, {}};
        if (bs.sampled_flags & Delta) {
            bs.pdf *= share;
            return {bs, weight};
        }
        auto [f, pdf] = blend(w, ctx, si, bs.wo);
        bs.pdf = pdf;
        if (!(bs.pdf > 0)) return {bs, {}};
        return {bs, f / bs.pdf};
    }

    Color eval(const BSDFContext &ctx, const SurfaceInteraction &si, Vector3f wo) const override {
        return mix(weight_at(si), m_nested[0]->eval(ctx, si, wo), m_nested[1]->eval(ctx, si, wo));
    }

    float pdf(const BSDFContext &ctx, const SurfaceInteraction &si, Vector3f wo) const override {
        return mix(weight_at(si), m_nested[0]->pdf(ctx, si, wo), m_nested[1]->pdf(ctx, si, wo));
    }

    BSDFEvalPdf eval_pdf(const BSDFContext &ctx, const SurfaceInteraction &si,
                         Vector3f wo) const override {
        return blend(weight_at(si), ctx, si, wo);
    }

private:
    BSDFEvalPdf blend(float w, const BSDFContext &ctx, const SurfaceInteraction &si,
                      Vector3f wo) const {
        BSDFEvalPdf a = m_nested[0]->eval_pdf(ctx, si, wo), b = m_nested[1]->eval_pdf(ctx, si, wo);
        return {mix(w, a.value, b.value), mix(w, a.pdf, b.pdf)};
    }

    float weight_at(const SurfaceInteraction &si) const {
        return std::clamp(m_weight->eval_1(si), 0.f, 1.f);
    }

    template <typename T>
    static T mix(float w, T a, T b) {
        return a * (1 - w) + b * w;
    }

    std::shared_ptr<Texture> m_weight;
    std::shared_ptr<BSDF> m_nested[2];
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::BlendBSDF, "Blend of two BSDFs by a weight or a weight texture")
