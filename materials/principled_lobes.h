// Pieces of Mitsuba 3's `principled` and `principledthin` BSDFs (Burley 2012, 2015) that are
// not general microfacet machinery: their parameters, Schlick's Fresnel terms as Mitsuba
// applies them, Burley's diffuse shape and sheen tint, the roughness mapping, and the GTR1
// distribution of the clearcoat lobe with its fixed-roughness GGX shadowing.
#pragma once

#include "common/microfacet.h"
#include "radiant/color.h"
#include "radiant/math.h"
#include "radiant/properties.h"
#include "radiant/texture.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace radiant::principled {

/// A float parameter or texture; a plain number must lie in [lo, hi].
inline std::shared_ptr<Texture> read_weight(const Properties &props, const char *name, float def,
                                            float lo, float hi) {
    if (props.has(name) && props.type_of(name) != PropertyType::Object) {
        float v = props.get_float(name);
        if (!(v >= lo && v <= hi))
            throw props.error(name, fmt::format("{} must lie in [{}, {}]", name, lo, hi));
    }
    return props.get_float_texture(name, def);
}

/// A lobe sampling rate, which must not be negative.
inline float read_rate(const Properties &props, const char *name) {
    float v = props.get_float(name, 1.f);
    if (!(v >= 0)) throw props.error(name, fmt::format("{} must not be negative", name));
    return v;
}

/// Burley's mapping of roughness and anisotropic to GGX: alpha = roughness^2, stretched by
/// aspect = sqrt(1 - 0.9 anisotropic); Mitsuba keeps both at least 0.001.
inline MicrofacetDistribution ggx(float roughness, float anisotropic) {
    float r2 = roughness * roughness, aspect = std::sqrt(1 - 0.9f * anisotropic);
    return MicrofacetDistribution(MicrofacetDistribution::Type::GGX, std::max(0.001f, r2 / aspect),
                                  std::max(0.001f, r2 * aspect), true);
}

/// base / luminance(base): the hue that spec_tint and sheen_tint tint towards (white for black).
inline Color hue(const Color &base) {
    float lum = base.luminance();
    return lum > 0 ? base / lum : Color(1.f);
}

/// The mirror direction of `wi` about the microfacet normal `m`.
inline Vector3f reflect_about(Vector3f wi, Vector3f m) {
    return m * (2 * dot(wi, m)) - wi;
}

/// Schlick's weight (1 - cos)^5, with the cosine clamped to [0, 1].
inline float schlick_weight(float cos_theta) {
    float m = std::clamp(1 - cos_theta, 0.f, 1.f);
    return (m * m) * (m * m) * m;
}

/// Schlick's reflectance at normal incidence for a relative IOR.
inline float schlick_r0(float eta) {
    float r = (eta - 1) / (eta + 1);
    return r * r;
}

/// Schlick's approximation r0 + (1 - r0) w at the microfacet cosine `cos_i`. Schlick's weight is
/// only valid on the denser side, so, leaving towards a less dense medium, Mitsuba takes it at
/// the refracted cosine (0, so reflectance 1, under total internal reflection).
inline Color schlick_fresnel(const Color &r0, float cos_i, float eta) {
    float eta_it = cos_i >= 0 ? eta : 1 / eta, eta_ti = 1 / eta_it;
    float cos_t = safe_sqrt(1 - (1 - cos_i * cos_i) * eta_ti * eta_ti);
    float w = schlick_weight(eta_it > 1 ? std::abs(cos_i) : cos_t);
    return r0 * (1 - w) + Color(w);
}

/// Smith's GGX shadowing for one direction at roughness `alpha`, evaluated with the macro
/// normal's angle (as Mitsuba's clearcoat does); 0 where `v` sees the back of `m`.
inline float smith_ggx1(Vector3f v, Vector3f m, float alpha) {
    if (dot(v, m) * v.z <= 0) return 0;
    if (v.z == 1) return 1;
    float c2 = v.z * v.z, tan2 = (1 - c2) / c2;
    return 2 / (1 + std::sqrt(1 + alpha * alpha * tan2));
}

/// Burley's diffuse with retro-reflection at the cosines `ci`, `co` (absolute) and cos_d
/// between the half vector and wo, blended with his fake subsurface term by `flatness`.
inline float diffuse_shape(float roughness, float flatness, float ci, float co, float cos_d) {
    float fo = schlick_weight(co), fi = schlick_weight(ci);
    float f_diff = (1 - 0.5f * fi) * (1 - 0.5f * fo);
    float rr = 2 * roughness * cos_d * cos_d;
    float shape = f_diff + rr * (fo + fi + fo * fi * (rr - 1));
    if (flatness > 0) {
        // Hanrahan-Krueger-like: Fss90 "flattens" the retro-reflection with roughness.
        float fss90 = rr / 2;
        float fss = (1 + (fss90 - 1) * fo) * (1 + (fss90 - 1) * fi);
        float f_ss = 1.25f * (fss * (1 / (co + ci) - 0.5f) + 0.5f);
        shape += (f_ss - shape) * flatness;
    }
    return shape;
}

/// The sheen's colour: white tinted towards the hue of `base` by `sheen_tint`.
inline Color sheen_color(const Color &base, float sheen_tint) {
    return sheen_tint > 0 ? Color(1.f) + (hue(base) - Color(1.f)) * sheen_tint : Color(1.f);
}

/// Burley's GTR1 ("generalized Trowbridge-Reitz", gamma = 1) normal distribution, isotropic,
/// sampled in proportion to D(m) cos(theta_m) as Mitsuba does (no visible-normal sampling: the
/// lobe is faint and long-tailed).
class GTR1 {
public:
    explicit GTR1(float alpha) : m_a2(alpha * alpha) {}

    /// D(m), normalized so that D(m) cos(theta_m) integrates to 1.
    float D(Vector3f m) const {
        float r = (m_a2 - 1) / (Pi * std::log(m_a2) * (1 + (m_a2 - 1) * m.z * m.z));
        return r * m.z > 1e-20f ? r : 0;
    }
    float pdf(Vector3f m) const { return m.z < 0 ? 0 : m.z * D(m); }
    Vector3f sample(Point2f u) const {
        float phi = 2 * Pi * u.x;
        float cos2 = (1 - std::pow(m_a2, 1 - u.y)) / (1 - m_a2);
        float sin_t = safe_sqrt(1 - cos2), cos_t = safe_sqrt(cos2);
        return {std::cos(phi) * sin_t, std::sin(phi) * sin_t, cos_t};
    }

private:
    float m_a2;
};

} // namespace radiant::principled
