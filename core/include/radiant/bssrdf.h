// BSSRDF interface: subsurface scattering as a separable BSSRDF (Jensen et al. 2001; pbrt-v3),
// S(po, wo; pi, wi) = [entry transmission] * Sp(po, pi) * Sw(wi). A material that has one returns
// it from `BSDF::bssrdf()`; its BSDF describes the boundary, and when a path samples the
// boundary's transmission the integrator asks the BSSRDF for an exit point found by a probe ray
// (so it works on any shape), then continues from there with `exit_bsdf()`. Integrators use
// any subsurface plugin through this header alone.
#pragma once

#include "radiant/bsdf.h"
#include "radiant/color.h"
#include "radiant/interaction.h"

namespace radiant {

class Scene;

struct BSSRDFSample {
    /// The exit point, on the entry point's shape (its `wi` is left for the integrator).
    SurfaceInteraction si;
    /// Sp(po, pi) / pdf, the choice among the probe's hits included; zero when sampling failed.
    Color weight;
    /// Area density of the exit point, the choice among the probe's hits included.
    float pdf = 0;
};

class BSSRDF {
public:
    virtual ~BSSRDF() = default;

    /// Samples an exit point for light that entered at `po`: a radius from the profile, a
    /// probe segment through the disc of that radius about one axis of po's shading frame, and
    /// one of the probe's hits on po's shape chosen uniformly. `u1` picks the axis, channel and
    /// hit; `u2` the radius and angle.
    virtual BSSRDFSample sample(const Scene &scene, const SurfaceInteraction &po, float u1,
                                Point2f u2) const = 0;
    /// The spatial term Sp(po, pi), per unit area of exit.
    virtual Color eval(const SurfaceInteraction &po, const SurfaceInteraction &pi) const = 0;
    /// Area density with which `sample` proposes the exit point `pi` (before the hit choice).
    virtual float pdf(const SurfaceInteraction &po, const SurfaceInteraction &pi) const = 0;
    /// The directional term at the exit point as a BSDF in its shading frame (Sw * cos, with
    /// sampling and pdf), for next-event estimation and for continuing the path.
    virtual const BSDF &exit_bsdf() const = 0;

    /// The radial profile R(r) of a flat, semi-infinite slab, per unit area (Sp = R(|pi - po|)).
    virtual Color profile(float r) const = 0;
    /// The model's total diffuse reflectance R_d, the integral of 2 pi r R(r) over r.
    virtual Color total_reflectance() const = 0;
};

} // namespace radiant
