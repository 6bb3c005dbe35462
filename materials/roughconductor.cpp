// Rough conductor (Mitsuba 3 `roughconductor`): a microfacet BRDF with Beckmann or GGX
// normals, Smith shadowing and the conductor Fresnel term. Mitsuba's default distribution is
// Beckmann; alpha_u/alpha_v make it anisotropic.
#include "common/fresnel.h"
#include "common/ior.h"
#include "common/roughness.h"
#include "radiant/bsdf.h"
#include "radiant/plugin.h"
#include "radiant/texture.h"

namespace radiant {

class RoughConductor final : public BSDF {
public:
    explicit RoughConductor(const Properties &props) : m_roughness(props) {
        read_conductor_ior(props, m_eta, m_k);
        m_specular = props.get_texture("specular_reflectance", Color(1.f));
        m_flags = GlossyReflection;
    }

    WeightedBSDFSample sample(const BSDFContext &, const SurfaceInteraction &si, float,
                              Point2f u) const override {
        BSDFSample bs;
        if (si.wi.z <= 0) return {bs, {}};
        // One lookup of the (possibly textured) roughness serves sampling, pdf and eval.
        MicrofacetDistribution distr = m_roughness.at(si);
        Vector3f m = distr.sample(si.wi, u);
        bs.wo = m * (2 * dot(si.wi, m)) - si.wi;
        if (bs.wo.z <= 0) return {bs, {}};
        bs.pdf = pdf_with(distr, si, bs.wo);
        bs.sampled_flags = GlossyReflection;
        if (!(bs.pdf > 0)) return {bs, {}};
        return {bs, eval_with(distr, si, bs.wo) / bs.pdf};
    }

    Color eval(const BSDFContext &, const SurfaceInteraction &si, Vector3f wo) const override {
        return eval_with(m_roughness.at(si), si, wo);
    }

    float pdf(const BSDFContext &, const SurfaceInteraction &si, Vector3f wo) const override {
        return pdf_with(m_roughness.at(si), si, wo);
    }

    BSDFEvalPdf eval_pdf(const BSDFContext &, const SurfaceInteraction &si,
                         Vector3f wo) const override {
        MicrofacetDistribution distr = m_roughness.at(si);
        return {eval_with(distr, si, wo), pdf_with(distr, si, wo)};
    }

private:
    Color eval_with(const MicrofacetDistribution &distr, const SurfaceInteraction &si,
                    Vector3f wo) const {
        if (si.wi.z <= 0 || wo.z <= 0) return {};
        Vector3f m = normalize(si.wi + wo);
        float d = distr.D(m);
        if (d == 0) return {};
        // f cos(theta_o) = F D G / (4 cos(theta_i)).
        float g = distr.G(si.wi, wo, m);
        return m_specular->eval(si) *
               fresnel_conductor(dot(si.wi, m), m_eta->eval(si), m_k->eval(si)) *
               (d * g / (4 * si.wi.z));
    }

    float pdf_with(const MicrofacetDistribution &distr, const SurfaceInteraction &si,
                   Vector3f wo) const {
        if (si.wi.z <= 0 || wo.z <= 0) return 0;
        Vector3f m = normalize(si.wi + wo);
        float dwo = dot(wo, m);
        if (dwo <= 0) return 0;
        // The reflection's Jacobian: d(omega_m) / d(omega_o) = 1 / (4 (wo . m)).
        return distr.pdf(si.wi, m) / (4 * dwo);
    }

    Roughness m_roughness;
    std::shared_ptr<Texture> m_eta, m_k;
    std::shared_ptr<Texture> m_specular;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::RoughConductor, "Rough conductor (Beckmann or GGX microfacets)")
