#include "subsurface_boundary.h"

#include "common/fresnel.h"
#include "common/rough_albedo.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace radiant {

namespace {

/// Gauss-Legendre nodes per side of the visible-normal square: into a denser medium the
/// integrand is smooth; into a lighter one total internal reflection cuts it (roughplastic's
/// rule).
constexpr int CoarseNodes = 32, FineNodes = 128;
/// Gauss-Legendre nodes in cos(theta) for the internal moments, per side of the critical cosine.
constexpr int MomentNodes = 24;

Vector3f direction(float mu) {
    mu = std::max(mu, 1e-6f);
    return {std::sqrt(1 - mu * mu), 0, mu};
}

} // namespace

RoughBoundary::RoughBoundary(const MicrofacetDistribution &distr, float eta)
    : m_distr(distr), m_eta(eta), m_reflectance(TableSize), m_transmittance(TableSize) {
    const GaussLegendre coarse(CoarseNodes), fine(FineNodes), mu_rule(MomentNodes);
    MicrofacetDistribution visible = distr.visible();
    // Internal moments over [0, mu_c] and [mu_c, 1], mu_c the critical cosine seen from inside
    // (0 when the inside is the lighter medium), where R and T have their kink.
    float eta_in = 1 / eta, mu_c = eta_in < 1 ? std::sqrt(1 - eta_in * eta_in) : 0;
    std::vector<float> mus;
    std::vector<double> ws;
    for (int side = 0; side < 2; ++side) {
        double lo = side == 0 ? 0 : mu_c, hi = side == 0 ? mu_c : 1;
        for (int i = 0; i < MomentNodes && hi > lo; ++i) {
            mus.push_back(float(lo + (hi - lo) * mu_rule.nodes[i]));
            ws.push_back((hi - lo) * mu_rule.weights[i]);
        }
    }
    std::vector<RoughAlbedo> internal(mus.size());
    // One task per cosine, summed below in a fixed order (deterministic).
    int n_out = TableSize, n = n_out + int(mus.size());
    tbb::parallel_for(0, n, [&](int i) {
        if (i < n_out) {
            Vector3f wi = direction(float(i) / (TableSize - 1));
            RoughAlbedo a = rough_dielectric_albedo(visible, wi, eta, eta > 1 ? coarse : fine);
            m_reflectance[i] = float(a.reflect), m_transmittance[i] = float(a.transmit);
        } else {
            Vector3f wi = direction(mus[i - n_out]);
            internal[i - n_out] =
                rough_dielectric_albedo(visible, wi, eta_in, eta_in > 1 ? coarse : fine);
        }
    });
    double t1 = 0, t2 = 0;
    for (size_t i = 0; i < mus.size(); ++i) {
        double w1 = ws[i] * mus[i], w2 = w1 * mus[i];
        m_internal.c1 += w1 * internal[i].reflect, m_internal.c2 += w2 * internal[i].reflect;
        t1 += w1 * internal[i].transmit, t2 += w2 * internal[i].transmit;
    }
    m_internal.c_phi = t1 / 2, m_internal.c_e = 1.5 * t2;
}

float RoughBoundary::lookup(const std::vector<float> &table, float cos_theta) {
    float x = std::clamp(cos_theta, 0.f, 1.f) * (TableSize - 1);
    int i = std::min(int(x), TableSize - 2);
    float w = x - float(i);
    return (1 - w) * table[i] + w * table[i + 1];
}

float RoughBoundary::eval(Vector3f wi, Vector3f wo) const {
    if (!(wi.z > 0 && wo.z > 0)) return 0;
    Vector3f m = normalize(wi + wo);
    float d = m_distr.D(m);
    if (!(d > 0)) return 0;
    float f = fresnel_dielectric(dot(wi, m), m_eta).reflectance;
    return f * d * m_distr.G(wi, wo, m) / (4 * wi.z);
}

float RoughBoundary::pdf(Vector3f wi, Vector3f wo) const {
    if (!(wi.z > 0 && wo.z > 0)) return 0;
    Vector3f m = normalize(wi + wo);
    float dwo = dot(wo, m);
    if (!(dwo > 0)) return 0;
    return m_distr.for_sampling(wi.z).pdf(wi, m) / (4 * dwo);
}

Vector3f RoughBoundary::sample(Vector3f wi, Point2f u) const {
    Vector3f m = m_distr.for_sampling(wi.z).sample(wi, u);
    // Without visible normals m may face away from wi: its mirror direction's half vector is
    // then -m, which pdf() cannot account for.
    if (!(dot(wi, m) > 0)) return {0, 0, -1};
    return reflect(wi, m);
}

} // namespace radiant
