// Thin principled BSDF (Mitsuba 3 `principledthin`): Burley's thin-surface extension of the
// Disney BSDF (2015) as Mitsuba 3 implements it, lobe for lobe. The surface has no inside: both
// sides answer alike (directions are mirrored to the side of wi), and light leaves it unbent.
//  - specular reflection: GGX with a Fresnel term blending the exact dielectric one (eta) with
//    a Schlick term tinted by spec_tint, weighted by spec_trans;
//  - specular transmission: the same microfacet reflection mirrored through the surface, with
//    Burley's IOR-scaled roughness (0.65 eta - 0.35) roughness, tinted by base_color;
//  - diffuse reflection: Burley's diffuse with retro-reflection, blended with the fake
//    subsurface term by flatness, plus sheen, weighted by (1 - spec_trans)(1 - diff_trans / 2);
//  - diffuse transmission: Lambertian, weighted by (1 - spec_trans) diff_trans / 2.
#include "common/fresnel.h"
#include "principled_lobes.h"
#include "radiant/bsdf.h"
#include "radiant/plugin.h"
#include "radiant/warp.h"

namespace radiant {

namespace {

using namespace principled;

/// The parameters at one shading point; those of lobes the scene does not give are 0.
struct ThinParams {
    Color base;
    float roughness, anisotropic, spec_trans, spec_tint, sheen, sheen_tint, flatness, eta;
    /// diff_trans / 2, the share of the diffuse lobes that is transmitted.
    float diff_trans;
};

/// Normalized probabilities of the lobes `sample` picks from, in its order.
struct ThinProbs {
    float spec_reflect = 0, spec_trans = 0, diffuse_reflect = 0, diffuse_trans = 0;
};

/// Mitsuba's test that a reflection (or, mirrored, a transmission) through the microfacet `m`
/// leaves `wi` (above the surface) and `wo` on the sides that it needs.
bool compatible(Vector3f m, Vector3f wi, Vector3f wo, bool reflection) {
    float o = dot(wo, m);
    return dot(wi, m) > 0 && (reflection ? o > 0 : o < 0);
}

} // namespace

class PrincipledThin final : public BSDF {
public:
    explicit PrincipledThin(const Properties &props) {
        m_base_color = props.get_texture("base_color", Color(0.5f));
        m_roughness = read_weight(props, "roughness", 0.5f, 0, 1);
        m_anisotropic = optional(props, "anisotropic", 1);
        m_spec_trans = optional(props, "spec_trans", 1);
        m_spec_tint = optional(props, "spec_tint", 1);
        m_sheen = optional(props, "sheen", 1);
        m_sheen_tint = optional(props, "sheen_tint", 1);
        m_flatness = optional(props, "flatness", 1);
        m_diff_trans = optional(props, "diff_trans", 2);
        if (props.has("eta") && props.type_of("eta") != PropertyType::Object &&
            !(props.get_float("eta") > 0))
            throw props.error("eta", "eta must be positive");
        m_eta = props.get_float_texture("eta", 1.5f);
        m_spec_reflect_rate = read_rate(props, "specular_reflectance_sampling_rate");
        m_spec_trans_rate = read_rate(props, "specular_transmittance_sampling_rate");
        m_diffuse_reflect_rate = read_rate(props, "diffuse_reflectance_sampling_rate");
        m_diffuse_trans_rate = read_rate(props, "diffuse_transmittance_sampling_rate");
        m_flags = DiffuseReflection | DiffuseTransmission | GlossyReflection |
                  (m_spec_trans ? uint32_t(GlossyTransmission) : 0u);
    }

    WeightedBSDFSample sample(const BSDFContext &ctx, const SurfaceInteraction &si, float u1,
                              Point2f u2) const override {
        BSDFSample bs;
        if (si.wi.z == 0) return {bs, {}};
        const float side = si.wi.z > 0 ? 1.f : -1.f;
        const Vector3f wi = si.wi * side;
        ThinParams p = params(si);
        ThinProbs prob = probabilities(p);
        Vector3f wo;
        if (u1 < prob.spec_reflect) {
            Vector3f m = ggx(p.roughness, p.anisotropic).sample(wi, u2);
            wo = reflect_about(wi, m);
            bs.sampled_flags = GlossyReflection;
            if (!(wo.z > 0 && compatible(m, wi, wo, true))) return {bs, {}};
        } else if (u1 < prob.spec_reflect + prob.spec_trans) {
            Vector3f m = ggx(scaled_roughness(p), p.anisotropic).sample(wi, u2);
            wo = reflect_about(wi, m);
            wo.z = -wo.z;
            bs.sampled_flags = GlossyTransmission;
            if (!(wo.z < 0 && compatible(m, wi, wo, false))) return {bs, {}};
        } else if (u1 < prob.spec_reflect + prob.spec_trans + prob.diffuse_reflect) {
            wo = warp::square_to_cosine_hemisphere(u2);
            bs.sampled_flags = DiffuseReflection;
        } else {
            wo = -warp::square_to_cosine_hemisphere(u2);
            bs.sampled_flags = DiffuseTransmission;
        }
        bs.wo = wo * side;
        // One evaluation of the (possibly textured) parameters serves sampling, pdf and eval.
        bs.pdf = pdf_with(p, si, bs.wo);
        if (!(bs.pdf > 0)) return {bs, {}};
        return {bs, eval_with(p, si, bs.wo) / bs.pdf};
    }

    Color eval(const BSDFContext &, const SurfaceInteraction &si, Vector3f wo) const override {
        if (si.wi.z == 0) return {};
        return eval_with(params(si), si, wo);
    }

    float pdf(const BSDFContext &, const SurfaceInteraction &si, Vector3f wo) const override {
        if (si.wi.z == 0) return 0;
        return pdf_with(params(si), si, wo);
    }

    BSDFEvalPdf eval_pdf(const BSDFContext &, const SurfaceInteraction &si,
                         Vector3f wo) const override {
        if (si.wi.z == 0) return {};
        ThinParams p = params(si);
        return {eval_with(p, si, wo), pdf_with(p, si, wo)};
    }

private:
    /// eval with the parameters at `si` (cos(theta_i) non-zero).
    Color eval_with(const ThinParams &p, const SurfaceInteraction &si, Vector3f wo) const {
        const float side = si.wi.z > 0 ? 1.f : -1.f;
        const Vector3f wi = si.wi * side, wo_t = wo * side;
        const float ci = wi.z, co = wo_t.z;
        if (co == 0) return {};
        const Vector3f wh = half_vector(wi, wo_t);
        Color value;
        if (p.spec_trans > 0) {
            float f = fresnel_dielectric(dot(wi, wh), p.eta).reflectance;
            if (co > 0 && compatible(wh, wi, wo_t, true)) {
                MicrofacetDistribution distr = ggx(p.roughness, p.anisotropic);
                value += thin_fresnel(p, f, dot(wi, wh)) *
                         (p.spec_trans * distr.D(wh) * distr.G(wi, wo_t, wh) / (4 * ci));
            }
            if (co < 0 && compatible(wh, wi, wo_t, false)) {
                MicrofacetDistribution distr = ggx(scaled_roughness(p), p.anisotropic);
                value += p.base *
                         (p.spec_trans * (1 - f) * distr.D(wh) * distr.G(wi, wo_t, wh) / (4 * ci));
            }
        }
        if (co > 0 && p.spec_trans < 1 && p.diff_trans < 1) {
            float cos_d = dot(wh, wo_t), w = (1 - p.spec_trans) * (1 - p.diff_trans);
            float shape = diffuse_shape(p.roughness, p.flatness, ci, co, cos_d);
            value += p.base * (w * co * InvPi * shape);
            if (p.sheen > 0)
                value += sheen_color(p.base, p.sheen_tint) *
                         (w * p.sheen * schlick_weight(std::abs(cos_d)) * co);
        }
        if (co < 0 && p.spec_trans < 1 && p.diff_trans > 0)
            value += p.base * ((1 - p.spec_trans) * p.diff_trans * InvPi * -co);
        return value;
    }

    /// pdf with the parameters at `si` (cos(theta_i) non-zero).
    float pdf_with(const ThinParams &p, const SurfaceInteraction &si, Vector3f wo) const {
        const float side = si.wi.z > 0 ? 1.f : -1.f;
        const Vector3f wi = si.wi * side, wo_t = wo * side;
        const float co = wo_t.z;
        if (co == 0) return 0;
        ThinProbs prob = probabilities(p);
        float pdf = 0;
        if (m_spec_trans) {
            // Both specular lobes are reflections (the transmission mirrored afterwards), so
            // the Jacobian is the reflection's, at the direction mirrored back up.
            const Vector3f wh = half_vector(wi, wo_t);
            float dwh_dwo = 1 / (4 * std::abs(dot(Vector3f(wo_t.x, wo_t.y, std::abs(co)), wh)));
            if (co > 0 && compatible(wh, wi, wo_t, true))
                pdf += prob.spec_reflect * ggx(p.roughness, p.anisotropic).pdf(wi, wh) * dwh_dwo;
            if (co < 0 && compatible(wh, wi, wo_t, false))
                pdf +=
                    prob.spec_trans * ggx(scaled_roughness(p), p.anisotropic).pdf(wi, wh) * dwh_dwo;
        }
        if (co > 0) pdf += prob.diffuse_reflect * warp::square_to_cosine_hemisphere_pdf(wo_t);
        if (co < 0) pdf += prob.diffuse_trans * warp::square_to_cosine_hemisphere_pdf(-wo_t);
        return std::isfinite(pdf) ? pdf : 0;
    }

    /// A lobe parameter in [0, hi] that Mitsuba switches on only where the scene gives it as a
    /// texture or as a number other than 0; null otherwise.
    static std::shared_ptr<Texture> optional(const Properties &props, const char *name, float hi) {
        if (!props.has(name)) return nullptr;
        std::shared_ptr<Texture> t = read_weight(props, name, 0, 0, hi);
        if (props.type_of(name) != PropertyType::Object && props.get_float(name) == 0)
            return nullptr;
        return t;
    }
    static float value_of(const std::shared_ptr<Texture> &t, const SurfaceInteraction &si) {
        return t ? t->eval_1(si) : 0.f;
    }

    ThinParams params(const SurfaceInteraction &si) const {
        return {m_base_color->eval(si),      m_roughness->eval_1(si),
                value_of(m_anisotropic, si), value_of(m_spec_trans, si),
                value_of(m_spec_tint, si),   value_of(m_sheen, si),
                value_of(m_sheen_tint, si),  value_of(m_flatness, si),
                m_eta->eval_1(si),           value_of(m_diff_trans, si) / 2};
    }

    /// Burley's roughness of thin transmission, scaled by the IOR (2015, figure 15).
    static float scaled_roughness(const ThinParams &p) {
        return (0.65f * p.eta - 0.35f) * p.roughness;
    }

    /// The half vector of wi and wo mirrored to wi's side: both specular lobes reflect.
    static Vector3f half_vector(Vector3f wi, Vector3f wo) {
        return normalize(wi + Vector3f(wo.x, wo.y, std::abs(wo.z)));
    }

    /// The dielectric Fresnel term `f` blended by spec_tint with Schlick's towards the hue of
    /// base_color (R0 from eta).
    static Color thin_fresnel(const ThinParams &p, float f, float cos_ih) {
        if (!(p.spec_tint > 0)) return Color(f);
        Color tinted = schlick_fresnel(hue(p.base) * schlick_r0(p.eta), cos_ih, p.eta);
        return Color(f) + (tinted - Color(f)) * p.spec_tint;
    }

    /// Mitsuba's lobe choice: each specular lobe at half of spec_trans times its rate, the
    /// diffuse ones by their weights and rates.
    ThinProbs probabilities(const ThinParams &p) const {
        ThinProbs q{0.5f * p.spec_trans * m_spec_reflect_rate,
                    0.5f * p.spec_trans * m_spec_trans_rate,
                    (1 - p.spec_trans) * (1 - p.diff_trans) * m_diffuse_reflect_rate,
                    (1 - p.spec_trans) * p.diff_trans * m_diffuse_trans_rate};
        float total = q.spec_reflect + q.spec_trans + q.diffuse_reflect + q.diffuse_trans;
        if (!(total > 0)) return {};
        return {q.spec_reflect / total, q.spec_trans / total, q.diffuse_reflect / total,
                q.diffuse_trans / total};
    }

    std::shared_ptr<Texture> m_base_color, m_roughness, m_anisotropic, m_spec_trans, m_spec_tint,
        m_sheen, m_sheen_tint, m_flatness, m_diff_trans, m_eta;
    float m_spec_reflect_rate, m_spec_trans_rate, m_diffuse_reflect_rate, m_diffuse_trans_rate;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::PrincipledThin,
                      "Thin principled BSDF (Burley 2015's thin surface, as Mitsuba 3)")
