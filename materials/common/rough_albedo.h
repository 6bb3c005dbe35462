// Directional albedos of a rough dielectric interface (Walter et al. 2007 with Smith's
// shadowing, single scattering only), by a product Gauss-Legendre rule over the visible-normal
// sample square, as Mitsuba does. For the BSDFs that tabulate their rough interface once at
// construction: roughplastic's coating and subsurface's rough boundary.
#pragma once

#include "common/microfacet.h"

#include <vector>

namespace radiant {

/// Gauss-Legendre nodes on [0, 1] and weights summing to 1.
struct GaussLegendre {
    explicit GaussLegendre(int n);
    std::vector<double> nodes, weights;
};

struct RoughAlbedo {
    /// Fractions of the incident energy reflected and transmitted; the rest, Smith's model's
    /// loss (light that would scatter between microfacets), is lost.
    double reflect = 0, transmit = 0;
};

/// The fractions of light arriving along `wi` (wi.z > 0) that the interface reflects and
/// transmits, where `eta` is the relative IOR across it in the direction of travel: the rule's
/// sum over visible normals m of G1(wo, m) times the microfacet's Fresnel reflectance or
/// transmittance (directions on the wrong side lost). `distr` must sample visible normals.
RoughAlbedo rough_dielectric_albedo(const MicrofacetDistribution &distr, Vector3f wi, float eta,
                                    const GaussLegendre &rule);

} // namespace radiant
