// Shading-frame perturbation shared by `bumpmap` and `normalmap`: a BSDF that evaluates its
// nested BSDF in another shading frame at the same point, as Mitsuba 3 does.
#pragma once

#include "radiant/bsdf.h"
#include "radiant/properties.h"

#include <memory>

namespace radiant {

class PerturbedFrameBSDF : public BSDF {
public:
    WeightedBSDFSample sample(const BSDFContext &ctx, const SurfaceInteraction &si, float u1,
                              Point2f u2) const override;
    Color eval(const BSDFContext &ctx, const SurfaceInteraction &si, Vector3f wo) const override;
    float pdf(const BSDFContext &ctx, const SurfaceInteraction &si, Vector3f wo) const override;
    BSDFEvalPdf eval_pdf(const BSDFContext &ctx, const SurfaceInteraction &si,
                         Vector3f wo) const override;

protected:
    /// The perturbed normal, in `si`'s shading frame and not necessarily of unit length, and
    /// the world-space direction that the perturbed frame's first axis follows.
    struct Perturbation {
        Vector3f n_local;
        Vector3f tangent;
    };

    /// Takes the one nested BSDF (an error unless there is exactly one) and copies its flags;
    /// reads Mitsuba's `flip_invalid_normals` and `use_shadowing_function` (both true).
    explicit PerturbedFrameBSDF(const Properties &props);
    /// The perturbation at `si`.
    virtual Perturbation perturbation(const SurfaceInteraction &si) const = 0;

private:
    /// A copy of `si` with the perturbed frame and wi expressed in it.
    SurfaceInteraction perturbed(const SurfaceInteraction &si) const;
    /// The terminator shadowing of a direction at cos_o to the unperturbed normal, for the
    /// perturbed interaction `p` of `si` (1 when switched off).
    float shadowing(float cos_o, const SurfaceInteraction &p, const SurfaceInteraction &si) const;

    std::shared_ptr<BSDF> m_nested;
    bool m_flip_invalid = true, m_shadowing = true;
};

} // namespace radiant
