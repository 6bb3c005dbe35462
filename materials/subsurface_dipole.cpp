#include "subsurface_dipole.h"
#include "common/fresnel.h"

#include <cmath>

namespace radiant {

namespace {

/// Radius quantile 0.999 of the areal exponential: 1 - (1 + x) e^-x = 0.999.
constexpr float XMax = 9.23348f;

/// (e^-sa - e^-sb) / s, accurate for small s and equal to b - a at s = 0.
float exp_difference(float a, float b, float s) {
    if (s == 0) return b - a;
    return -std::exp(-s * a) * std::expm1(-s * (b - a)) / s;
}

/// Inverse of the radial CDF 1 - (1 + x) e^-x by Newton's method from a fit.
float gamma2_quantile(float u) {
    double l = -std::log1p(-double(u)), x = l + std::sqrt(2 * l) * 0.5;
    for (int i = 0; i < 12; ++i) {
        double f = -std::expm1(-x) - x * std::exp(-x) - u, df = x * std::exp(-x);
        if (!(df > 1e-300)) break;
        x = std::max(x - f / df, x * 0.1);
    }
    return float(x);
}

} // namespace

BoundaryMoments fresnel_moments(float eta) {
    // The midpoint rule over the Fresnel reflectance for light from inside.
    BoundaryMoments m;
    const int n = 4096;
    for (int i = 0; i < n; ++i) {
        double mu = (i + 0.5) / n, f = fresnel_dielectric(-float(mu), eta).reflectance;
        m.c1 += f * mu / n, m.c2 += f * mu * mu / n;
    }
    m.c_phi = 0.25 * (1 - 2 * m.c1), m.c_e = 0.5 * (1 - 3 * m.c2);
    return m;
}

BetterDipole::BetterDipole(Color sigma_a, Color sigma_sp, const BoundaryMoments &boundary) {
    const double c1 = boundary.c1, c2 = boundary.c2;
    m_cphi = float(boundary.c_phi);
    m_ce = float(boundary.c_e);
    const float A = float((1 + 3 * c2) / (1 - 2 * c1));
    for (int c = 0; c < 3; ++c) {
        float st = sigma_a[c] + sigma_sp[c];
        m_alpha[c] = st > 0 ? sigma_sp[c] / st : 0;
        m_d[c] = st > 0 ? (2 * sigma_a[c] + sigma_sp[c]) / (3 * st * st) : 0;
        m_sigma_tr[c] = m_d[c] > 0 ? std::sqrt(sigma_a[c] / m_d[c]) : 0;
        m_zr[c] = st > 0 ? 1 / st : 0;
        m_zv[c] = m_zr[c] + 4 * A * m_d[c];
        // Sampling scales: single-scattering near the entry, the transport length far away
        // (bounded, since without absorption the profile's tail is a power law).
        m_near[c] = st;
        m_far[c] = std::max(m_sigma_tr[c], st / 20);
        m_rmax[c] = m_far[c] > 0 ? XMax / m_far[c] : 0;
    }
}

Color BetterDipole::profile(float r) const {
    Color R;
    for (int c = 0; c < 3; ++c) {
        if (!(m_alpha[c] > 0)) continue;
        float s = m_sigma_tr[c], zr = m_zr[c], zv = m_zv[c];
        float dr = std::sqrt(r * r + zr * zr), dv = std::sqrt(r * r + zv * zv);
        float er = std::exp(-s * dr), ev = std::exp(-s * dv);
        // Fluence of the real source and the negative virtual one, and the flux through the
        // boundary (the virtual source sits at -zv, hence the sum).
        float phi = m_alpha[c] / (4 * Pi * m_d[c]) * (er / dr - ev / dv);
        float E =
            m_alpha[c] / (4 * Pi) *
            (zr * (1 + s * dr) * er / (dr * dr * dr) + zv * (1 + s * dv) * ev / (dv * dv * dv));
        R[c] = std::max(m_cphi * phi + m_ce * E, 0.f);
    }
    return R;
}

Color BetterDipole::total_reflectance() const {
    // int 2 pi r e^(-s d) / d dr = e^(-s z) / s and int 2 pi r z (1 + s d) e^(-s d) / d^3 dr
    // = 2 pi e^(-s z), with d = sqrt(r^2 + z^2).
    Color Rd;
    for (int c = 0; c < 3; ++c) {
        if (!(m_alpha[c] > 0)) continue;
        float s = m_sigma_tr[c], zr = m_zr[c], zv = m_zv[c];
        float phi = m_alpha[c] / (2 * m_d[c]) * exp_difference(zr, zv, s);
        float E = m_alpha[c] / 2 * (std::exp(-s * zr) + std::exp(-s * zv));
        Rd[c] = m_cphi * phi + m_ce * E;
    }
    return Rd;
}

float BetterDipole::sample_radius(int c, float u1, float u2) const {
    float sigma = u1 < 0.5f ? m_near[c] : m_far[c];
    if (!(sigma > 0)) return -1;
    float r = gamma2_quantile(u2) / sigma;
    return r < m_rmax[c] ? r : -1;
}

float BetterDipole::pdf_radius(int c, float r) const {
    if (!(r < m_rmax[c]) || !(m_far[c] > 0)) return 0;
    auto areal = [r](float s) { return s * s * std::exp(-s * r) / (2 * Pi); };
    return 0.5f * (areal(m_near[c]) + areal(m_far[c]));
}

} // namespace radiant
