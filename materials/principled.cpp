// Principled BSDF (Mitsuba 3 `principled`): Burley's Disney BSDF (2012, 2015) as Mitsuba 3
// implements it, lobe for lobe, so that images match Mitsuba's. From the front side:
//  - diffuse: Burley's Schlick-weighted Lambertian with retro-reflection, blended by `flatness`
//    with his fake subsurface term, weighted by brdf = (1 - metallic)(1 - spec_trans);
//  - sheen, (1 - metallic) sheen (Schlick weight at the half angle), tinted by sheen_tint;
//  - main specular: anisotropic GGX whose Fresnel mixes the exact dielectric term with Schlick
//    terms for the metallic part (towards base_color) and the spec_tint part;
//  - clearcoat: GTR1 with Schlick (R0 = 0.04) and GGX shadowing at a fixed 0.25;
//  - rough transmission, weighted by bsdf = (1 - metallic) spec_trans and tinted sqrt(base_color).
// From inside (only when spec_trans is used) it is a rough dielectric scaled by `bsdf`.
#include "common/fresnel.h"
#include "common/microfacet.h"
#include "principled_lobes.h"
#include "radiant/bsdf.h"
#include "radiant/plugin.h"
#include "radiant/texture.h"
#include "radiant/warp.h"

namespace radiant {

namespace {

using namespace principled;

/// The parameters at one shading point.
struct Params {
    Color base;
    float roughness, anisotropic, metallic, spec_trans, spec_tint, sheen, sheen_tint, flatness,
        clearcoat, clearcoat_gloss;
    /// Weights of the diffuse (BRDF) and transmitting (BSDF) major lobes.
    float brdf() const { return (1 - metallic) * (1 - spec_trans); }
    float bsdf() const { return (1 - metallic) * spec_trans; }
};

/// Normalized probabilities of the lobes `sample` picks from, in its order.
struct LobeProbs {
    float diffuse = 0, clearcoat = 0, transmit = 0, reflect = 0;
};

/// The half vector of a pair of directions, pointing out of the surface (+Z), with the relative
/// IOR along the path; for a refraction it is the generalized one, wi + eta wo.
struct HalfVector {
    Vector3f wh;
    float eta_path = 1;
    bool reflect = false, refract = false;
};

/// Mitsuba's test that `wi` and `wo` lie on the sides of the microfacet `m` that a reflection
/// (or a refraction) through it needs, with `m` flipped to the side of `wi`.
bool compatible(Vector3f m, Vector3f wi, Vector3f wo, bool reflection) {
    if (wi.z < 0) m = -m;
    float o = dot(wo, m);
    return dot(wi, m) > 0 && (reflection ? o > 0 : o < 0);
}

/// m (dot(wi, m) eta_ti + cos_theta_t) - wi eta_ti: refraction through the microfacet `m`.
Vector3f refract_about(Vector3f wi, Vector3f m, float cos_theta_t, float eta_ti) {
    return m * (dot(wi, m) * eta_ti + cos_theta_t) - wi * eta_ti;
}

} // namespace

class Principled final : public BSDF {
public:
    explicit Principled(const Properties &props) {
        m_base_color = props.get_texture("base_color", Color(0.5f));
        m_roughness = read_weight(props, "roughness", 0.5f, 0, 1);
        m_anisotropic = read_weight(props, "anisotropic", 0, 0, 1);
        m_metallic = read_weight(props, "metallic", 0, 0, 1);
        m_spec_trans = read_weight(props, "spec_trans", 0, 0, 1);
        m_spec_tint = read_weight(props, "spec_tint", 0, 0, 1);
        m_sheen = read_weight(props, "sheen", 0, 0, 1);
        m_sheen_tint = read_weight(props, "sheen_tint", 0, 0, 1);
        m_flatness = read_weight(props, "flatness", 0, 0, 1);
        m_clearcoat = read_weight(props, "clearcoat", 0, 0, 1);
        m_clearcoat_gloss = read_weight(props, "clearcoat_gloss", 0, 0, 1);
        m_spec_rate = read_rate(props, "main_specular_sampling_rate");
        m_clearcoat_rate = read_rate(props, "clearcoat_sampling_rate");
        m_diffuse_rate = read_rate(props, "diffuse_reflectance_sampling_rate");
        // Mitsuba enables transmission (and the inside view) when spec_trans is given as
        // anything but the number 0, a texture included.
        m_has_trans = props.type_of("spec_trans") == PropertyType::Object ||
                      (props.has("spec_trans") && props.get_float("spec_trans") != 0);
        if (props.has("eta")) {
            if (props.has("specular"))
                throw props.error("specular", "give either eta or specular, not both");
            m_eta = props.get_float("eta");
            if (!(m_eta > 0)) throw props.error("eta", "eta must be positive");
            // An index-matched interface cannot refract; Mitsuba nudges it.
            if (m_has_trans && m_eta == 1) m_eta = 1.001f;
        } else {
            float specular = props.get_float("specular", 0.5f);
            if (!(specular >= 0 && specular < 12.5f))
                throw props.error("specular", "specular must lie in [0, 12.5)");
            if (m_has_trans && specular == 0) specular = 1e-3f;
            // Inverts Schlick's R0 = 0.08 specular = ((eta - 1) / (eta + 1))^2.
            m_eta = 2 / (1 - std::sqrt(0.08f * specular)) - 1;
        }
        m_flags = DiffuseReflection | GlossyReflection |
                  (m_has_trans ? uint32_t(GlossyTransmission) : 0u);
    }

    WeightedBSDFSample sample(const BSDFContext &ctx, const SurfaceInteraction &si, float u1,
                              Point2f u2) const override {
        BSDFSample bs;
        const Vector3f wi = si.wi;
        const bool front = wi.z > 0;
        Params p = params(si);
        // Seen from inside, only a transmitting surface responds.
        if (wi.z == 0 || (!front && !(p.bsdf() > 0))) return {bs, {}};
        // The main specular microfacet comes first: its Fresnel term splits reflection from
        // transmission; the other lobes ignore it and reuse u2.
        Vector3f m = distribution(p).sample(front ? wi : -wi, u2);
        DielectricFresnel f = fresnel_dielectric(dot(wi, m), m_eta);
        LobeProbs prob = probabilities(p, front, f.reflectance);
        if (u1 < prob.diffuse) {
            bs.wo = warp::square_to_cosine_hemisphere(u2);
            bs.sampled_flags = DiffuseReflection;
            if (!(bs.wo.z > 0)) return {bs, {}};
        } else if (u1 < prob.diffuse + prob.clearcoat) {
            Vector3f mc = GTR1(clearcoat_alpha(p)).sample(u2);
            bs.wo = reflect_about(wi, mc);
            bs.sampled_flags = GlossyReflection;
            if (!(bs.wo.z * wi.z > 0 && compatible(mc, wi, bs.wo, true))) return {bs, {}};
        } else if (u1 < prob.diffuse + prob.clearcoat + prob.transmit) {
            bs.wo = refract_about(wi, m, f.cos_theta_t, f.eta_ti);
            bs.eta = f.eta_it;
            bs.sampled_flags = GlossyTransmission;
            if (!(bs.wo.z * wi.z < 0 && compatible(m, wi, bs.wo, false))) return {bs, {}};
        } else {
            bs.wo = reflect_about(wi, m);
            bs.sampled_flags = GlossyReflection;
            if (!(bs.wo.z * wi.z > 0 && compatible(m, wi, bs.wo, true))) return {bs, {}};
        }
        // One evaluation of the (possibly textured) parameters serves sampling, pdf and eval.
        HalfVector h;
        if (!half_vector(wi, bs.wo, h)) return {bs, {}};
        bs.pdf = pdf_with(p, h, wi, bs.wo);
        if (!(bs.pdf > 0)) return {bs, {}};
        return {bs, eval_with(p, h, ctx, wi, bs.wo) / bs.pdf};
    }

    Color eval(const BSDFContext &ctx, const SurfaceInteraction &si, Vector3f wo) const override {
        HalfVector h;
        if (!half_vector(si.wi, wo, h)) return {};
        return eval_with(params(si), h, ctx, si.wi, wo);
    }

    float pdf(const BSDFContext &, const SurfaceInteraction &si, Vector3f wo) const override {
        HalfVector h;
        if (!half_vector(si.wi, wo, h)) return 0;
        return pdf_with(params(si), h, si.wi, wo);
    }

    BSDFEvalPdf eval_pdf(const BSDFContext &ctx, const SurfaceInteraction &si,
                         Vector3f wo) const override {
        HalfVector h;
        if (!half_vector(si.wi, wo, h)) return {};
        Params p = params(si);
        return {eval_with(p, h, ctx, si.wi, wo), pdf_with(p, h, si.wi, wo)};
    }

private:
    /// eval with the parameters at the hit and the half vector of (wi, wo).
    Color eval_with(const Params &p, const HalfVector &h, const BSDFContext &ctx, Vector3f wi,
                    Vector3f wo) const {
        const Vector3f wh = h.wh;
        const bool front = wi.z > 0;
        const float brdf = p.brdf(), bsdf = p.bsdf();
        MicrofacetDistribution distr = distribution(p);
        DielectricFresnel f = fresnel_dielectric(dot(wi, wh), m_eta);
        const float d = distr.D(wh), g = distr.G(wi, wo, wh);
        Color value;
        if (h.reflect && compatible(wh, wi, wo, true) && f.reflectance > 0) {
            // Seen from inside there is neither tint nor metal: the plain dielectric term.
            Color fr =
                front ? front_fresnel(p, f.reflectance, dot(wi, wh)) : Color(bsdf * f.reflectance);
            value += fr * (d * g / (4 * std::abs(wi.z)));
        }
        if (h.refract && m_has_trans && bsdf > 0 && compatible(wh, wi, wo, false) &&
            f.reflectance < 1) {
            // Radiance is compressed into the smaller solid angle of the denser side.
            float eta = h.eta_path, dwi = dot(wi, wh), dwo = dot(wo, wh), den = dwi + eta * dwo;
            float scale = ctx.mode == TransportMode::Radiance ? 1 / (eta * eta) : 1.f;
            float t =
                scale * (1 - f.reflectance) * d * g * eta * eta * dwi * dwo / (wi.z * den * den);
            value += Color(std::sqrt(p.base.r), std::sqrt(p.base.g), std::sqrt(p.base.b)) *
                     (bsdf * std::abs(t));
        }
        if (!front || !h.reflect) return value;
        const float cos_o = wo.z;
        if (p.clearcoat > 0 && compatible(wh, wi, wo, true)) {
            // As Mitsuba: D G F without Burley's 1 / (4 cos_i cos_o), times cos_o.
            float fc = schlick_fresnel(Color(0.04f), dot(wi, wh), m_eta).r;
            float gc = smith_ggx1(wi, wh, 0.25f) * smith_ggx1(wo, wh, 0.25f);
            value += Color(0.25f * p.clearcoat * fc * GTR1(clearcoat_alpha(p)).D(wh) * gc * cos_o);
        }
        if (brdf > 0) value += diffuse_and_sheen(p, wi, wo, wh);
        return value;
    }

    /// pdf with the parameters at the hit and the half vector of (wi, wo).
    float pdf_with(const Params &p, const HalfVector &h, Vector3f wi, Vector3f wo) const {
        const Vector3f wh = h.wh;
        const bool front = wi.z > 0;
        // `sample` gives nothing from inside an opaque surface (Mitsuba's pdf still does).
        if (!front && !(p.bsdf() > 0)) return 0;
        DielectricFresnel f = fresnel_dielectric(dot(wi, wh), m_eta);
        LobeProbs prob = probabilities(p, front, f.reflectance);
        // d(omega_h) / d(omega_o) of the reflection, or of the refraction.
        float dwo = dot(wo, wh), dwh_dwo;
        if (h.reflect) {
            dwh_dwo = 1 / (4 * std::abs(dwo));
        } else {
            float den = dot(wi, wh) + h.eta_path * dwo;
            dwh_dwo = std::abs(h.eta_path * h.eta_path * dwo / (den * den));
        }
        MicrofacetDistribution distr = distribution(p);
        const Vector3f wi_up = front ? wi : -wi;
        float pdf = 0;
        if (h.reflect) {
            if (compatible(wh, wi, wo, true)) {
                pdf += prob.reflect * distr.pdf(wi_up, wh) * dwh_dwo;
                if (prob.clearcoat > 0)
                    pdf += prob.clearcoat * GTR1(clearcoat_alpha(p)).pdf(wh) * dwh_dwo;
            }
            pdf += prob.diffuse * warp::square_to_cosine_hemisphere_pdf(wo);
        } else if (compatible(wh, wi, wo, false)) {
            pdf += prob.transmit * distr.pdf(wi_up, wh) * dwh_dwo;
        }
        return std::isfinite(pdf) ? pdf : 0;
    }

    Params params(const SurfaceInteraction &si) const {
        return {m_base_color->eval(si),  m_roughness->eval_1(si),      m_anisotropic->eval_1(si),
                m_metallic->eval_1(si),  m_spec_trans->eval_1(si),     m_spec_tint->eval_1(si),
                m_sheen->eval_1(si),     m_sheen_tint->eval_1(si),     m_flatness->eval_1(si),
                m_clearcoat->eval_1(si), m_clearcoat_gloss->eval_1(si)};
    }

    /// The main specular lobe: Burley's GGX mapping of roughness and anisotropic.
    static MicrofacetDistribution distribution(const Params &p) {
        return ggx(p.roughness, p.anisotropic);
    }
    /// GTR1 roughness: 0.1 at clearcoat_gloss 0, down to 0.001 at 1.
    static float clearcoat_alpha(const Params &p) {
        return 0.1f + (0.001f - 0.1f) * p.clearcoat_gloss;
    }

    /// Mitsuba's lobe choice. From the front: the main specular lobe at its sampling rate, split
    /// between reflection and transmission by the dielectric Fresnel term `fr`; clearcoat at a
    /// quarter of its weight; diffuse by its weight. From inside: reflection or transmission by
    /// `fr` alone.
    LobeProbs probabilities(const Params &p, bool front, float fr) const {
        LobeProbs q;
        if (front) {
            float split = p.bsdf() * (1 - fr);
            q = {p.brdf() * m_diffuse_rate, 0.25f * p.clearcoat * m_clearcoat_rate,
                 m_has_trans ? m_spec_rate * split : 0, m_spec_rate * (1 - split)};
        } else {
            q = {0, 0, m_has_trans ? 1 - fr : 0, fr};
        }
        float total = q.diffuse + q.clearcoat + q.transmit + q.reflect;
        if (!(total > 0)) return {};
        return {q.diffuse / total, q.clearcoat / total, q.transmit / total, q.reflect / total};
    }

    bool half_vector(Vector3f wi, Vector3f wo, HalfVector &h) const {
        if (wi.z == 0) return false;
        h.reflect = wi.z * wo.z > 0, h.refract = wi.z * wo.z < 0;
        if (!h.reflect && !h.refract) return false;
        h.eta_path = wi.z > 0 ? m_eta : 1 / m_eta;
        Vector3f v = wi + wo * (h.reflect ? 1.f : h.eta_path);
        float len = std::sqrt(dot(v, v));
        if (!(len > 0) || !std::isfinite(len)) return false;
        h.wh = v.z < 0 ? -v / len : v / len;
        return true;
    }

    /// The main specular Fresnel term seen from outside: dielectric for the untinted part,
    /// Schlick towards base_color for the metal and towards base_color / luminance for spec_tint.
    Color front_fresnel(const Params &p, float f_dielectric, float cos_ih) const {
        Color f = Color((1 - p.metallic) * (1 - p.spec_tint) * f_dielectric);
        if (p.metallic > 0) f += p.metallic * schlick_fresnel(p.base, cos_ih, m_eta);
        if (p.spec_tint > 0) {
            float eta_it = cos_ih >= 0 ? m_eta : 1 / m_eta;
            Color tint = hue(p.base);
            f += (1 - p.metallic) * p.spec_tint *
                 schlick_fresnel(tint * schlick_r0(eta_it), cos_ih, m_eta);
        }
        return f;
    }

    /// Burley's diffuse with retro-reflection, blended with the fake subsurface term by
    /// `flatness`, plus sheen; all times cos_o (front-side reflection only).
    static Color diffuse_and_sheen(const Params &p, Vector3f wi, Vector3f wo, Vector3f wh) {
        float ci = std::abs(wi.z), co = std::abs(wo.z), cos_d = dot(wh, wo);
        float shape = diffuse_shape(p.roughness, p.flatness, ci, co, cos_d);
        Color value = p.base * (p.brdf() * co * InvPi * shape);
        if (p.sheen > 0 && p.metallic < 1)
            value += sheen_color(p.base, p.sheen_tint) *
                     (p.sheen * (1 - p.metallic) * schlick_weight(std::abs(cos_d)) * co);
        return value;
    }

    std::shared_ptr<Texture> m_base_color, m_roughness, m_anisotropic, m_metallic, m_spec_trans,
        m_spec_tint, m_sheen, m_sheen_tint, m_flatness, m_clearcoat, m_clearcoat_gloss;
    float m_eta, m_spec_rate, m_clearcoat_rate, m_diffuse_rate;
    bool m_has_trans;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::Principled, "Disney principled BSDF (Burley 2015, as Mitsuba 3)")
