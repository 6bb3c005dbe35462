// Opacity mask (Mitsuba 3 `mask`): a nested BSDF where the surface is opaque, and a straight
// pass-through with probability 1 - opacity (cut-outs such as leaves).
#include "radiant/bsdf.h"
#include "radiant/plugin.h"
#include "radiant/texture.h"

#include <algorithm>

namespace radiant {

class Mask final : public BSDF {
public:
    explicit Mask(const Properties &props) {
        m_opacity = props.get_float_texture("opacity", 0.5f);
        auto bsdfs = props.take_objects(PluginKind::BSDF);
        if (bsdfs.size() != 1) throw props.error("", "mask takes exactly one nested <bsdf>");
        m_nested = std::static_pointer_cast<BSDF>(bsdfs[0]);
        // The pass-through is a Null interaction (no scattering: wo = -wi, eta 1, weight 1), as
        // in Mitsuba: it counts towards max_depth, carries MIS weight 1 to an emitter found
        // behind it, and keeps a hidden environment hidden. The path tracer's shadow rays see
        // masked surfaces as opaque (light through the holes comes by BSDF sampling); volpath's
        // cross them with eval_null_transmission, as Mitsuba's volpath does.
        m_flags = m_nested->flags() | Null;
    }

    WeightedBSDFSample sample(const BSDFContext &ctx, const SurfaceInteraction &si, float u1,
                              Point2f u2) const override {
        float opacity = opacity_at(si);
        if (u1 < opacity) {
            // The nested BSDF scaled by opacity, chosen with probability opacity: its weight
            // stands, its density scales.
            auto [bs, weight] = m_nested->sample(ctx, si, u1 / opacity, u2);
            bs.pdf *= opacity;
            return {bs, weight};
        }
        BSDFSample bs;
        bs.wo = -si.wi;
        bs.eta = 1;
        bs.pdf = 1 - opacity;
        bs.sampled_flags = Null;
        return {bs, Color(1.f)};
    }

    Color eval(const BSDFContext &ctx, const SurfaceInteraction &si, Vector3f wo) const override {
        return m_nested->eval(ctx, si, wo) * opacity_at(si);
    }

    float pdf(const BSDFContext &ctx, const SurfaceInteraction &si, Vector3f wo) const override {
        return m_nested->pdf(ctx, si, wo) * opacity_at(si);
    }

    BSDFEvalPdf eval_pdf(const BSDFContext &ctx, const SurfaceInteraction &si,
                         Vector3f wo) const override {
        float opacity = opacity_at(si);
        auto [value, pdf] = m_nested->eval_pdf(ctx, si, wo);
        return {value * opacity, pdf * opacity};
    }

    /// What a volumetric shadow ray lets through: the holes, and the nested BSDF's own null
    /// transmission where the surface is opaque.
    Color eval_null_transmission(const SurfaceInteraction &si) const override {
        float opacity = opacity_at(si);
        return Color(1.f) - (Color(1.f) - m_nested->eval_null_transmission(si)) * opacity;
    }

private:
    float opacity_at(const SurfaceInteraction &si) const {
        return std::clamp(m_opacity->eval_1(si), 0.f, 1.f);
    }

    std::shared_ptr<Texture> m_opacity;
    std::shared_ptr<BSDF> m_nested;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::Mask, "Opacity mask: a nested BSDF or a straight pass-through")
