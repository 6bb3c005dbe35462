#include "microfacet.h"

#include <cmath>

namespace radiant {

float MicrofacetDistribution::D(Vector3f m) const {
    if (m.z <= 0) return 0;
    float x = m.x / m_ax, y = m.y / m_ay, z2 = m.z * m.z;
    float r;
    if (m_type == Type::Beckmann) {
        r = std::exp(-(x * x + y * y) / z2) / (Pi * m_ax * m_ay * z2 * z2);
    } else {
        float t = x * x + y * y + z2;
        r = 1 / (Pi * m_ax * m_ay * t * t);
    }
    return std::isfinite(r) && r > 1e-20f ? r : 0;
}

float MicrofacetDistribution::G1(Vector3f v, Vector3f m) const {
    // Back-facing microfacets, as seen from v, shadow completely.
    if (dot(v, m) * v.z <= 0) return 0;
    float xy = (m_ax * v.x) * (m_ax * v.x) + (m_ay * v.y) * (m_ay * v.y);
    if (xy == 0) return 1;
    float tan2 = xy / (v.z * v.z);
    if (m_type == Type::GGX) return 2 / (1 + std::sqrt(1 + tan2));
    // Walter et al. 2007's rational fit of the Beckmann shadowing function.
    float a = 1 / std::sqrt(tan2);
    if (a >= 1.6f) return 1;
    return (3.535f * a + 2.181f * a * a) / (1 + 2.276f * a + 2.577f * a * a);
}

Vector3f MicrofacetDistribution::sample(Vector3f wi, Point2f u) const {
    if (m_type == Type::GGX && m_visible) {
        // Stretch the view direction to the unit-roughness configuration, sample the projected
        // hemisphere there, and unstretch (Heitz 2018).
        Vector3f vh = normalize(Vector3f(m_ax * wi.x, m_ay * wi.y, wi.z));
        float len2 = vh.x * vh.x + vh.y * vh.y;
        Vector3f t1 = len2 > 0 ? Vector3f(-vh.y, vh.x, 0) / std::sqrt(len2) : Vector3f(1, 0, 0);
        Vector3f t2 = cross(vh, t1);
        float r = std::sqrt(u.x), phi = 2 * Pi * u.y;
        float p1 = r * std::cos(phi), p2 = r * std::sin(phi);
        float s = 0.5f * (1 + vh.z);
        p2 = (1 - s) * safe_sqrt(1 - p1 * p1) + s * p2;
        Vector3f nh = t1 * p1 + t2 * p2 + vh * safe_sqrt(1 - p1 * p1 - p2 * p2);
        return normalize(Vector3f(m_ax * nh.x, m_ay * nh.y, std::max(nh.z, 1e-7f)));
    }
    // D(m) cos(theta_m): azimuth from the elliptical footprint, then the slope's radius.
    float phi = std::atan2(m_ay * std::sin(2 * Pi * u.y), m_ax * std::cos(2 * Pi * u.y));
    float c = std::cos(phi), s = std::sin(phi);
    float inv_a2 = c * c / (m_ax * m_ax) + s * s / (m_ay * m_ay);
    float tan2 = m_type == Type::Beckmann ? -std::log1p(-u.x) / inv_a2 : u.x / ((1 - u.x) * inv_a2);
    float cos_t = 1 / std::sqrt(1 + tan2), sin_t = safe_sqrt(1 - cos_t * cos_t);
    return {sin_t * c, sin_t * s, cos_t};
}

float MicrofacetDistribution::pdf(Vector3f wi, Vector3f m) const {
    if (m_type == Type::GGX && m_visible) {
        if (wi.z <= 0) return 0;
        return G1(wi, m) * std::max(dot(wi, m), 0.f) * D(m) / wi.z;
    }
    return D(m) * std::max(m.z, 0.f);
}

} // namespace radiant
