// Pieces of Mitsuba 3's `principled` BSDF (Burley 2012, 2015) that are not general microfacet
// machinery: Schlick's Fresnel terms as Mitsuba applies them, and the GTR1 distribution of the
// clearcoat lobe with its fixed-roughness GGX shadowing.
#pragma once

#include "radiant/color.h"
#include "radiant/math.h"

#include <algorithm>
#include <cmath>

namespace radiant::principled {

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
