// The rough boundary of `subsurface` (when alpha is given): Walter et al. 2007's rough
// dielectric, whose reflection lobe the BSDF reflects and whose directional albedos, for light
// from outside and from inside, are tabulated once at construction for the one roughness and
// IOR of the material. Its transmittance enters the diffusion profile, and its moments from
// inside are the dipole's boundary condition. As roughdielectric, it loses what Smith's model
// loses (light that would scatter between microfacets), so that `subsurface` with a rough
// boundary matches `roughdielectric` around a medium; seen from inside, in the range of total
// internal reflection, up to 14% at alpha 0.3.
#pragma once

#include "common/microfacet.h"
#include "subsurface_dipole.h"

#include <vector>

namespace radiant {

class RoughBoundary {
public:
    /// Tabulates the interface of relative IOR `eta` = n_inside / n_outside with normals `distr`
    /// (its sample_visible chooses how the reflection lobe is sampled).
    RoughBoundary(const MicrofacetDistribution &distr, float eta);

    /// The directional reflectance albedo R(cos) for light from outside, linear in the table.
    float reflectance(float cos_theta) const { return lookup(m_reflectance, cos_theta); }
    /// The directional transmittance albedo T(cos) for light from outside (R + T < 1).
    float transmittance(float cos_theta) const { return lookup(m_transmittance, cos_theta); }
    /// The moments seen from inside: the dipole's boundary condition and exitance weights.
    const BoundaryMoments &internal_moments() const { return m_internal; }

    /// The reflection lobe f cos(theta_o) = F D G / (4 cos(theta_i)), both directions outside.
    float eval(Vector3f wi, Vector3f wo) const;
    /// Density per solid angle with which `sample` gives `wo`.
    float pdf(Vector3f wi, Vector3f wo) const;
    /// Mirrors `wi` about a sampled microfacet normal; the result may lie below the horizon.
    Vector3f sample(Vector3f wi, Point2f u) const;

    /// Cosines in the table, uniformly spaced on [0, 1].
    static constexpr int TableSize = 128;

private:
    static float lookup(const std::vector<float> &table, float cos_theta);

    MicrofacetDistribution m_distr;
    float m_eta;
    std::vector<float> m_reflectance, m_transmittance;
    BoundaryMoments m_internal;
};

} // namespace radiant
