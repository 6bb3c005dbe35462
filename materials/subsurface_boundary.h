// The rough boundary of `subsurface` (when alpha is given): Walter et al. 2007's rough
// dielectric, whose reflection lobe the BSDF reflects and whose directional albedos are
// tabulated once at construction for the one roughness and IOR of the material. Light it does
// not reflect enters the diffusion profile: the rough interface's energy loss (Smith's model
// drops the multiple scattering between microfacets) goes into the interior, so that the
// boundary neither creates nor loses energy.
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
    float reflectance(float cos_theta) const;
    /// The reflectance moments seen from inside, the dipole's boundary condition.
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
    MicrofacetDistribution m_distr;
    float m_eta;
    std::vector<float> m_reflectance;
    BoundaryMoments m_internal;
};

} // namespace radiant
