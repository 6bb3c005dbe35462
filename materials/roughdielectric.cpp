// Rough dielectric (Mitsuba 3 `roughdielectric`): Walter et al. 2007's microfacet model of a
// rough interface between two dielectrics, with Beckmann (default) or GGX normals and Smith
// shadowing. As in Mitsuba 3, a sample draws a microfacet normal and picks reflection or
// refraction by that microfacet's Fresnel reflectance, and transmitted radiance is scaled by
// 1/eta^2 in radiance mode only (the solid-angle compression across the interface), so the
// importance-mode BSDF is the adjoint of the radiance-mode one.
#include "common/fresnel.h"
#include "common/ior.h"
#include "common/roughness.h"
#include "radiant/bsdf.h"
#include "radiant/plugin.h"
#include "radiant/texture.h"

#include <cmath>

namespace radiant {

#ifdef RADIANT_TEST_TRANSMISSION_SCALE
// Built only into the test plugin `roughdielectric_gain1pct`: transmission that creates
// energy, which test-plugin's white furnace must reject (tests/test_plugin_checks.cpp).
constexpr float TransmissionScale = RADIANT_TEST_TRANSMISSION_SCALE;
#else
constexpr float TransmissionScale = 1;
#endif

class RoughDielectric final : public BSDF {
public:
    explicit RoughDielectric(const Properties &props) : m_roughness(props) {
        float int_ior = read_ior(props, "int_ior", "bk7");
        float ext_ior = read_ior(props, "ext_ior", "air");
        m_eta = int_ior / ext_ior;
        m_reflectance = props.get_texture("specular_reflectance", Color(1.f));
        m_transmittance = props.get_texture("specular_transmittance", Color(1.f));
        // Mitsuba refuses equal IORs. Here an index-matched interface refracts nothing and
        // reflects nothing, whatever the microfacet: all light goes straight through.
        m_flags = m_eta == 1 ? DeltaTransmission : GlossyReflection | GlossyTransmission;
    }

    WeightedBSDFSample sample(const BSDFContext &ctx, const SurfaceInteraction &si, float u1,
                              Point2f u) const override {
        BSDFSample bs;
        float cos_i = si.wi.z;
        if (cos_i == 0) return {bs, {}};
        if (m_eta == 1) {
            bs.wo = -si.wi;
            bs.pdf = 1;
            bs.sampled_flags = DeltaTransmission;
            return {bs, m_transmittance->eval(si)};
        }
        // Sample the normals visible from wi's side; the microfacets face the macro normal.
        // One lookup of the (possibly textured) roughness serves sampling, pdf and eval.
        MicrofacetDistribution distr = m_roughness.at(si);
        MicrofacetDistribution sampling = distr.for_sampling(cos_i);
        Vector3f m = sampling.sample(cos_i > 0 ? si.wi : -si.wi, u);
        DielectricFresnel f = fresnel_dielectric(dot(si.wi, m), m_eta);
        if (u1 < f.reflectance) {
            bs.wo = reflect(si.wi, m);
            bs.sampled_flags = GlossyReflection;
            if (bs.wo.z * cos_i <= 0) return {bs, {}};
        } else {
            bs.wo = refract(si.wi, m, f.cos_theta_t, f.eta_ti);
            bs.eta = f.eta_it;
            bs.sampled_flags = GlossyTransmission;
            if (bs.wo.z * cos_i >= 0) return {bs, {}};
        }
        bs.pdf = pdf_with(sampling, si, bs.wo);
        if (!(bs.pdf > 0)) return {bs, {}};
        return {bs, eval_with(distr, ctx, si, bs.wo) / bs.pdf};
    }

    Color eval(const BSDFContext &ctx, const SurfaceInteraction &si, Vector3f wo) const override {
        if (si.wi.z == 0 || m_eta == 1) return {};
        return eval_with(m_roughness.at(si), ctx, si, wo);
    }

    float pdf(const BSDFContext &, const SurfaceInteraction &si, Vector3f wo) const override {
        if (si.wi.z == 0 || m_eta == 1) return 0;
        return pdf_with(m_roughness.at(si).for_sampling(si.wi.z), si, wo);
    }

    BSDFEvalPdf eval_pdf(const BSDFContext &ctx, const SurfaceInteraction &si,
                         Vector3f wo) const override {
        if (si.wi.z == 0 || m_eta == 1) return {};
        MicrofacetDistribution distr = m_roughness.at(si);
        return {eval_with(distr, ctx, si, wo), pdf_with(distr.for_sampling(si.wi.z), si, wo)};
    }

private:
    /// eval with the distribution at `si` (cos(theta_i) non-zero, eta not 1).
    Color eval_with(const MicrofacetDistribution &distr, const BSDFContext &ctx,
                    const SurfaceInteraction &si, Vector3f wo) const {
        float cos_i = si.wi.z, cos_o = wo.z;
        bool reflected = cos_i * cos_o > 0;
        float eta = cos_i > 0 ? m_eta : 1 / m_eta;
        Vector3f m = half_vector(si.wi, wo, reflected, eta);
        float d = distr.D(m), g = distr.G(si.wi, wo, m);
        if (d == 0 || g == 0) return {};
        float fr = fresnel_dielectric(dot(si.wi, m), m_eta).reflectance;
        // f cos(theta_o) = F D G / (4 |cos(theta_i)|).
        if (reflected) return m_reflectance->eval(si) * (fr * d * g / (4 * std::abs(cos_i)));
        // Walter's transmission term; its eta^2 cancels against the radiance scaling 1/eta^2.
        float dwi = dot(si.wi, m), dwo = dot(wo, m), denom = dwi + eta * dwo;
        float scale = TransmissionScale * (ctx.mode == TransportMode::Radiance ? 1 : eta * eta);
        float value = scale * (1 - fr) * d * g * dwi * dwo / (cos_i * denom * denom);
        return m_transmittance->eval(si) * std::abs(value);
    }

    /// pdf with the sampling distribution at `si` (cos(theta_i) non-zero, eta not 1): for
    /// sampling without visible normals, Walter's trick widens the distribution by
    /// 1.2 - 0.2 sqrt|cos(theta_i)| to lower the sample weights, as Mitsuba does.
    float pdf_with(const MicrofacetDistribution &sampling, const SurfaceInteraction &si,
                   Vector3f wo) const {
        float cos_i = si.wi.z, cos_o = wo.z;
        bool reflected = cos_i * cos_o > 0;
        float eta = cos_i > 0 ? m_eta : 1 / m_eta;
        Vector3f m = half_vector(si.wi, wo, reflected, eta);
        float dwi = dot(si.wi, m), dwo = dot(wo, m);
        // Microfacets seen from the wrong side (which Smith's G1 zeroes) are never sampled.
        if (dwi * cos_i <= 0 || dwo * cos_o <= 0) return 0;
        // Jacobians of the half-vector maps: 1 / (4 wo.m) for reflection, Walter's
        // eta^2 |wo.m| / (wi.m + eta wo.m)^2 for refraction.
        float denom = dwi + eta * dwo;
        float jacobian = reflected ? 1 / (4 * dwo) : eta * eta * dwo / (denom * denom);
        float fr = fresnel_dielectric(dwi, m_eta).reflectance;
        float p = sampling.pdf(cos_i > 0 ? si.wi : -si.wi, m);
        return p * (reflected ? fr : 1 - fr) * std::abs(jacobian);
    }

    /// Walter's generalized half vector wi + eta wo (wi + wo for reflection), on the side of
    /// the macro normal.
    static Vector3f half_vector(Vector3f wi, Vector3f wo, bool reflected, float eta) {
        Vector3f m = normalize(wi + wo * (reflected ? 1 : eta));
        return m.z < 0 ? -m : m;
    }

    Roughness m_roughness;
    std::shared_ptr<Texture> m_reflectance, m_transmittance;
    float m_eta;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::RoughDielectric,
                      "Rough dielectric (Walter et al. 2007, Beckmann or GGX microfacets)")
