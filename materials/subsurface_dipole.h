// The better dipole of d'Eon (2011): the radial reflectance profile of a semi-infinite,
// homogeneous, multiply scattering slab under a dielectric boundary, with Grosjean's diffusion
// coefficient D = (2 sigma_a + sigma_s') / (3 sigma_t'^2) and the exitance taken from fluence
// and flux together, R(r) = C_phi phi(r) + C_E E(r) (Jensen et al. 2001 use E alone with
// D = 1 / (3 sigma_t')). The boundary moments C1, C2 are integrated from the Fresnel equations
// (smooth boundary) or given (subsurface's rough boundary tabulates them).
#pragma once

#include "radiant/color.h"

namespace radiant {

/// The boundary's angular moments seen from inside, over mu in [0, 1]: of its reflectance,
/// C1 = int R mu dmu and C2 = int R mu^2 dmu (the boundary condition), and of its
/// transmittance, as the exitance's weights of fluence and flux, C_phi = (1/2) int T mu dmu and
/// C_E = (3/2) int T mu^2 dmu (with T = 1 - R: (1 - 2 C1) / 4 and (1 - 3 C2) / 2).
struct BoundaryMoments {
    double c1 = 0, c2 = 0, c_phi = 0, c_e = 0;
};

/// The moments of a smooth boundary's Fresnel reflectance (total internal reflection
/// included), for the relative IOR eta = n_inside / n_outside.
BoundaryMoments fresnel_moments(float eta);

class BetterDipole {
public:
    BetterDipole() = default;
    /// Reduced coefficients sigma_a and sigma_s' = sigma_s (1 - g) per channel, in scene units,
    /// and the boundary's moments.
    BetterDipole(Color sigma_a, Color sigma_s_reduced, const BoundaryMoments &boundary);
    /// The same under a smooth boundary of relative IOR eta = n_inside / n_outside.
    BetterDipole(Color sigma_a, Color sigma_s_reduced, float eta)
        : BetterDipole(sigma_a, sigma_s_reduced, fresnel_moments(eta)) {}

    /// R(r) per unit area.
    Color profile(float r) const;
    /// Its integral over the plane, in closed form.
    Color total_reflectance() const;

    /// Samples a radius for `channel` from a mixture of two areal exponentials, sigma^2
    /// exp(-sigma r) / (2 pi), at the transport and reduced extinction scales; `u` is
    /// uniform and reused (pbrt's remapping). Returns a negative radius beyond `max_radius`.
    float sample_radius(int channel, float u1, float u2) const;
    /// Areal density of `sample_radius` at radius r (zero beyond max_radius).
    float pdf_radius(int channel, float r) const;
    /// Where sampling stops: the 99.9% radius of the wider exponential.
    float max_radius(int channel) const { return m_rmax[channel]; }

private:
    Color m_alpha, m_d, m_sigma_tr, m_zr, m_zv, m_near, m_far, m_rmax;
    float m_cphi = 0, m_ce = 0;
};

} // namespace radiant
