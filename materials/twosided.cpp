// Two-sided adapter (Mitsuba 3 `twosided`): one reflecting BSDF on both sides of a surface, or
// one per side (the first nested BSDF on the front, the second on the back).
#include "radiant/bsdf.h"
#include "radiant/plugin.h"

#include <cmath>

namespace radiant {

class TwoSided final : public BSDF {
public:
    explicit TwoSided(const Properties &props) {
        auto bsdfs = props.take_objects_by_name(PluginKind::BSDF);
        if (bsdfs.empty() || bsdfs.size() > 2)
            throw props.error("", "twosided takes one or two nested <bsdf>");
        m_front = std::static_pointer_cast<BSDF>(bsdfs.front());
        m_back = std::static_pointer_cast<BSDF>(bsdfs.back());
        m_flags = m_front->flags() | m_back->flags();
        if (m_flags & (DiffuseTransmission | GlossyTransmission | DeltaTransmission))
            throw props.error("", "twosided only takes BSDFs without transmission");
    }

    // The back side is the nested BSDF seen in a frame mirrored through the surface: wi and wo
    // have their z flipped on the way in and out.
    WeightedBSDFSample sample(const BSDFContext &ctx, const SurfaceInteraction &si, float u1,
                              Point2f u2) const override {
        const BSDF *b = side(si.wi.z);
        if (!b) return {{}, {}};
        SurfaceInteraction s = si;
        s.wi.z = std::abs(si.wi.z);
        auto result = b->sample(ctx, s, u1, u2);
        if (std::signbit(si.wi.z)) result.bs.wo.z = -result.bs.wo.z;
        return result;
    }

    Color eval(const BSDFContext &ctx, const SurfaceInteraction &si, Vector3f wo) const override {
        const BSDF *b = side(si.wi.z);
        if (!b) return {};
        SurfaceInteraction s = si;
        mirror(s, wo);
        return b->eval(ctx, s, wo);
    }

    float pdf(const BSDFContext &ctx, const SurfaceInteraction &si, Vector3f wo) const override {
        const BSDF *b = side(si.wi.z);
        if (!b) return 0;
        SurfaceInteraction s = si;
        mirror(s, wo);
        return b->pdf(ctx, s, wo);
    }

    BSDFEvalPdf eval_pdf(const BSDFContext &ctx, const SurfaceInteraction &si,
                         Vector3f wo) const override {
        const BSDF *b = side(si.wi.z);
        if (!b) return {};
        SurfaceInteraction s = si;
        mirror(s, wo);
        return b->eval_pdf(ctx, s, wo);
    }

private:
    /// The BSDF for light arriving with cosine `cos_wi`. A single BSDF serves both sides, wi on
    /// the surface included; with two, wi on the surface gets nothing (as in Mitsuba).
    const BSDF *side(float cos_wi) const {
        if (m_front == m_back) return m_front.get();
        return cos_wi > 0 ? m_front.get() : cos_wi < 0 ? m_back.get() : nullptr;
    }

    /// Moves wi into the upper hemisphere, and wo along with it.
    static void mirror(SurfaceInteraction &si, Vector3f &wo) {
        if (std::signbit(si.wi.z)) wo.z = -wo.z;
        si.wi.z = std::abs(si.wi.z);
    }

    std::shared_ptr<BSDF> m_front, m_back;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::TwoSided, "Two-sided adapter: a reflecting BSDF on both sides")
