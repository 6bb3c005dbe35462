// Mitsuba's roughness parameters of microfacet BSDFs: `distribution`, `alpha` or
// `alpha_u`/`alpha_v`, and `sample_visible`. Roughness may be a texture, so the distribution
// is made per shading point.
#pragma once

#include "common/microfacet.h"

#include "radiant/interaction.h"
#include "radiant/properties.h"

#include <memory>

namespace radiant {

class Texture;

class Roughness {
public:
    /// Reads the parameters (alpha_u defaults to `default_alpha`, alpha_v to alpha_u); plain
    /// values must be positive, and alpha excludes alpha_u/alpha_v.
    explicit Roughness(const Properties &props, float default_alpha = 0.1f);

    /// The distribution at `si`. Roughness is clamped to 1e-4, below which the lobe is
    /// narrower than float directions resolve (textures may reach 0).
    MicrofacetDistribution at(const SurfaceInteraction &si) const;

private:
    MicrofacetDistribution::Type m_type;
    std::shared_ptr<Texture> m_alpha_u, m_alpha_v;
    bool m_visible = true;
};

/// The same parameters as plain numbers, for BSDFs that tabulate their interface at
/// construction for one roughness (roughplastic, subsurface): `distribution`, `alpha` (default
/// `default_alpha`) or equal `alpha_u` and `alpha_v` (`who` is named in the error for
/// anisotropic ones), clamped to 1e-4, and `sample_visible`.
MicrofacetDistribution read_isotropic_roughness(const Properties &props, float default_alpha,
                                                const char *who);

} // namespace radiant
