// Microfacet distributions (Beckmann and GGX, anisotropic) with Smith shadowing, in the local
// shading frame (+Z is the macro-surface normal).
#pragma once

#include "radiant/math.h"

#include <cmath>

namespace radiant {

class MicrofacetDistribution {
public:
    enum class Type { Beckmann, GGX };

    MicrofacetDistribution(Type type, float alpha_u, float alpha_v, bool sample_visible)
        : m_type(type), m_ax(alpha_u), m_ay(alpha_v), m_visible(sample_visible) {}

    /// Microfacet normal density D(m), normalized so that the projected area integrates to 1.
    float D(Vector3f m) const;
    /// Smith's shadowing-masking for one direction `v` and microfacet normal `m`.
    float G1(Vector3f v, Vector3f m) const;
    /// Separable shadowing-masking G1(wi) G1(wo).
    float G(Vector3f wi, Vector3f wo, Vector3f m) const { return G1(wi, m) * G1(wo, m); }

    /// Samples a microfacet normal seen from `wi`: with sample_visible the distribution of
    /// visible normals (GGX: Heitz 2018; Beckmann: Jakob 2014), otherwise D(m) cos(theta_m).
    Vector3f sample(Vector3f wi, Point2f u) const;
    /// Density of `sample` producing `m` (per unit solid angle of m).
    float pdf(Vector3f wi, Vector3f m) const;

    bool sample_visible() const { return m_visible; }
    /// The same distribution sampling visible normals.
    MicrofacetDistribution visible() const { return {m_type, m_ax, m_ay, true}; }
    /// The distribution that samples for incident cosine `cos_theta_i`: itself with visible
    /// normals, otherwise widened by Walter's 1.2 - 0.2 sqrt|cos| to lower the sample weights.
    MicrofacetDistribution for_sampling(float cos_theta_i) const {
        return m_visible ? *this : scaled(1.2f - 0.2f * std::sqrt(std::abs(cos_theta_i)));
    }
    /// The same distribution with both roughnesses multiplied by `s`.
    MicrofacetDistribution scaled(float s) const { return {m_type, m_ax * s, m_ay * s, m_visible}; }

private:
    Type m_type;
    float m_ax, m_ay;
    bool m_visible;
};

} // namespace radiant
