// Rough conductor (Mitsuba 3 `roughconductor`): a microfacet BRDF with Beckmann or GGX
// normals, Smith shadowing and the conductor Fresnel term. Mitsuba's default distribution is
// Beckmann; alpha_u/alpha_v make it anisotropic.
#include "common/fresnel.h"
#include "common/ior.h"
#include "common/microfacet.h"
#include "radiant/bsdf.h"
#include "radiant/plugin.h"
#include "radiant/texture.h"

#include <optional>

namespace radiant {

class RoughConductor final : public BSDF {
public:
    explicit RoughConductor(const Properties &props) {
        std::string dist = props.get_string("distribution", "beckmann");
        if (dist != "beckmann" && dist != "ggx")
            throw props.error("distribution", "distribution must be beckmann or ggx");
        float au, av;
        if (props.has("alpha")) {
            if (props.has("alpha_u") || props.has("alpha_v"))
                throw props.error("alpha", "give either alpha or alpha_u and alpha_v");
            au = av = props.get_float("alpha");
        } else {
            au = props.get_float("alpha_u", 0.1f);
            av = props.get_float("alpha_v", au);
        }
        if (!(au > 0 && av > 0)) throw props.error("alpha", "roughness must be positive");
        // Below 1e-4 the lobe is narrower than float directions resolve.
        au = std::max(au, 1e-4f), av = std::max(av, 1e-4f);
        m_distr.emplace(dist == "ggx" ? MicrofacetDistribution::Type::GGX
                                      : MicrofacetDistribution::Type::Beckmann,
                        au, av, props.get_bool("sample_visible", true));
        read_conductor_ior(props, m_eta, m_k);
        m_specular = props.get_texture("specular_reflectance", Color(1.f));
        m_flags = GlossyReflection;
    }

    std::pair<BSDFSample, Color> sample(const BSDFContext &ctx, const SurfaceInteraction &si, float,
                                        Point2f u) const override {
        BSDFSample bs;
        if (si.wi.z <= 0) return {bs, {}};
        Vector3f m = m_distr->sample(si.wi, u);
        bs.wo = m * (2 * dot(si.wi, m)) - si.wi;
        if (bs.wo.z <= 0) return {bs, {}};
        bs.pdf = pdf(ctx, si, bs.wo);
        bs.sampled_flags = GlossyReflection;
        if (!(bs.pdf > 0)) return {bs, {}};
        return {bs, eval(ctx, si, bs.wo) / bs.pdf};
    }

    Color eval(const BSDFContext &, const SurfaceInteraction &si, Vector3f wo) const override {
        if (si.wi.z <= 0 || wo.z <= 0) return {};
        Vector3f m = normalize(si.wi + wo);
        float d = m_distr->D(m);
        if (d == 0) return {};
        // f cos(theta_o) = F D G / (4 cos(theta_i)).
        float g = m_distr->G(si.wi, wo, m);
        return m_specular->eval(si) * fresnel_conductor(dot(si.wi, m), m_eta, m_k) *
               (d * g / (4 * si.wi.z));
    }

    float pdf(const BSDFContext &, const SurfaceInteraction &si, Vector3f wo) const override {
        if (si.wi.z <= 0 || wo.z <= 0) return 0;
        Vector3f m = normalize(si.wi + wo);
        float dwo = dot(wo, m);
        if (dwo <= 0) return 0;
        // The reflection's Jacobian: d(omega_m) / d(omega_o) = 1 / (4 (wo . m)).
        return m_distr->pdf(si.wi, m) / (4 * dwo);
    }

private:
    std::optional<MicrofacetDistribution> m_distr;
    Color m_eta, m_k;
    std::shared_ptr<Texture> m_specular;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::RoughConductor, "Rough conductor (Beckmann or GGX microfacets)")
