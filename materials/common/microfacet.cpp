#include "microfacet.h"

#include <algorithm>
#include <cmath>

namespace radiant {

namespace {

constexpr float InvSqrtPi = 0.56418958354775628695f;

/// Inverse error function in single precision: Giles' polynomial approximation ("Approximating
/// the erfinv function", GPU Computing Gems, 2011), relative error below 3e-7 over (-1, 1)
/// against Boost.Math in double. The Newton-refined double-precision version it replaced took
/// half the render time of rough plastics (erfinv, exp and erf).
float erfinv(float x) {
    x = std::clamp(x, -0.99999994f, 0.99999994f);
    float w = -std::log((1 - x) * (1 + x)), p;
    if (w < 5) {
        w -= 2.5f;
        p = 2.81022636e-08f;
        p = 3.43273939e-07f + p * w;
        p = -3.5233877e-06f + p * w;
        p = -4.39150654e-06f + p * w;
        p = 0.00021858087f + p * w;
        p = -0.00125372503f + p * w;
        p = -0.00417768164f + p * w;
        p = 0.246640727f + p * w;
        p = 1.50140941f + p * w;
    } else {
        w = std::sqrt(w) - 3;
        p = -0.000200214257f;
        p = 0.000100950558f + p * w;
        p = 0.00134934322f + p * w;
        p = -0.00367342844f + p * w;
        p = 0.00573950773f + p * w;
        p = -0.0076224613f + p * w;
        p = 0.00943887047f + p * w;
        p = 1.00167406f + p * w;
        p = 2.83297682f + p * w;
    }
    return p * x;
}

/// Exact Smith shadowing of the unit-roughness Beckmann distribution for a direction at
/// cot(theta) = a; the visible-normal pdf must use it to match the sampling routine.
float beckmann_g1_exact(float a) {
    if (a > 6) return 1;
    float lambda = 0.5f * (std::erf(a) - 1) + std::exp(-a * a) * InvSqrtPi / (2 * a);
    return 1 / (1 + lambda);
}

/// Slopes of a visible normal of the unit-roughness Beckmann distribution seen at
/// `cos_theta` (Jakob 2014, after Heitz and d'Eon 2014): the x slope by inverting its CDF with
/// Newton steps safeguarded by bisection, the y slope from a Gaussian.
Point2f beckmann_visible_slopes(float cos_theta, Point2f u) {
    if (cos_theta > 0.99999f) {
        float r = std::sqrt(-std::log1p(-u.x)), phi = 2 * Pi * u.y;
        return {r * std::cos(phi), r * std::sin(phi)};
    }
    float sin_theta = safe_sqrt(1 - cos_theta * cos_theta), tan_theta = sin_theta / cos_theta;
    float cot = 1 / tan_theta;
    float a = -1, c = std::erf(cot);
    float ux = std::max(u.x, 1e-6f);
    float theta = std::acos(cos_theta);
    float fit = 1 + theta * (-0.876f + theta * (0.4265f - 0.0594f * theta));
    float b = c - (1 + c) * std::pow(1 - ux, fit);
    float norm = 1 / (1 + c + InvSqrtPi * tan_theta * std::exp(-cot * cot));
    for (int i = 0; i < 20; ++i) {
        if (!(b >= a && b <= c)) b = 0.5f * (a + c);
        float x = erfinv(b);
        float value = norm * (1 + b + InvSqrtPi * tan_theta * std::exp(-x * x)) - ux;
        if (std::abs(value) < 1e-6f) break;
        if (value > 0)
            c = b;
        else
            a = b;
        b -= value / (norm * (1 - x * tan_theta));
    }
    return {erfinv(b), erfinv(2 * std::max(u.y, 1e-6f) - 1)};
}

} // namespace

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
    if (m_visible) {
        // Stretch the view direction to the unit-roughness configuration, sample a visible
        // normal there, and unstretch.
        Vector3f vh = normalize(Vector3f(m_ax * wi.x, m_ay * wi.y, wi.z));
        if (m_type == Type::GGX) {
            // Heitz 2018: a point on the projected hemisphere.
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
        Point2f slope = beckmann_visible_slopes(vh.z, u);
        float len = std::sqrt(vh.x * vh.x + vh.y * vh.y);
        float c = len > 0 ? vh.x / len : 1, s = len > 0 ? vh.y / len : 0;
        float sx = m_ax * (c * slope.x - s * slope.y), sy = m_ay * (s * slope.x + c * slope.y);
        return normalize(Vector3f(-sx, -sy, 1));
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
    if (m_visible) {
        if (wi.z <= 0 || dot(wi, m) <= 0) return 0;
        float g1 = G1(wi, m);
        if (m_type == Type::Beckmann) {
            // The sampling routine draws exactly D_wi; its normalization needs the exact G1.
            float xy = (m_ax * wi.x) * (m_ax * wi.x) + (m_ay * wi.y) * (m_ay * wi.y);
            g1 = xy > 0 ? beckmann_g1_exact(wi.z / std::sqrt(xy)) : 1.f;
        }
        return g1 * dot(wi, m) * D(m) / wi.z;
    }
    return D(m) * std::max(m.z, 0.f);
}

} // namespace radiant
