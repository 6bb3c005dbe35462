// BSDF interface. Directions are in the local shading frame (+Z is the shading normal); `si.wi`
// points towards the viewer (or, in importance mode, towards the light path's origin).
//
// Convention (as Mitsuba 3 and Nori): `eval` returns f(wi, wo) * |cos(theta_o)|, and `sample`
// returns the weight f(wi, wo) * |cos(theta_o)| / pdf(wo). Keep to it in every plugin.
#pragma once

#include "radiant/color.h"
#include "radiant/interaction.h"
#include "radiant/object.h"

namespace radiant {

class BSSRDF;

enum BSDFFlags : uint32_t {
    BSDFNone = 0,
    DiffuseReflection = 1u << 0,
    DiffuseTransmission = 1u << 1,
    GlossyReflection = 1u << 2,
    GlossyTransmission = 1u << 3,
    DeltaReflection = 1u << 4,
    DeltaTransmission = 1u << 5,
    /// Light passes on undeflected (wo = -wi), as through a thin pane: Mitsuba's null lobe, a
    /// delta lobe after which a path tracer that hides emitters still treats the ray as the
    /// camera's.
    Null = 1u << 6,
    Diffuse = DiffuseReflection | DiffuseTransmission,
    Glossy = GlossyReflection | GlossyTransmission,
    Delta = DeltaReflection | DeltaTransmission | Null,
    Smooth = Diffuse | Glossy,
};

/// Radiance: paths traced from the camera. Importance: paths traced from lights (the adjoint).
enum class TransportMode { Radiance, Importance };

struct BSDFContext {
    TransportMode mode = TransportMode::Radiance;
};

struct BSDFSample {
    Vector3f wo;
    float pdf = 0;
    /// Relative index of refraction along the sampled direction (1 for reflection).
    float eta = 1;
    uint32_t sampled_flags = BSDFNone;
};

/// What `BSDF::sample` returns: the sample and its weight f * |cos(theta_o)| / pdf.
struct WeightedBSDFSample {
    BSDFSample bs;
    /// Zero when sampling failed.
    Color weight;
};

/// What `BSDF::eval_pdf` returns: `eval` and `pdf` of one direction.
struct BSDFEvalPdf {
    /// f(wi, wo) * |cos(theta_o)|.
    Color value;
    float pdf = 0;
};

class BSDF : public Object {
public:
    static constexpr PluginKind Kind = PluginKind::BSDF;
    PluginKind kind() const override { return Kind; }

    /// Samples an outgoing direction; returns it with f*|cos|/pdf, or a zero weight on failure.
    virtual WeightedBSDFSample sample(const BSDFContext &ctx, const SurfaceInteraction &si,
                                      float u1, Point2f u2) const = 0;
    /// f(wi, wo) * |cos(theta_o)|; zero for delta lobes.
    virtual Color eval(const BSDFContext &ctx, const SurfaceInteraction &si, Vector3f wo) const = 0;
    /// Solid-angle density of `sample` producing `wo`; zero for delta lobes.
    virtual float pdf(const BSDFContext &ctx, const SurfaceInteraction &si, Vector3f wo) const = 0;
    /// `eval` and `pdf` of the same direction in one call (Mitsuba's eval_pdf), as next-event
    /// estimation needs both. The default makes the two calls; a plugin overrides it where they
    /// share work (texture lookups, a copied or perturbed interaction), and must return what
    /// they return, bit for bit.
    virtual BSDFEvalPdf eval_pdf(const BSDFContext &ctx, const SurfaceInteraction &si,
                                 Vector3f wo) const {
        return {eval(ctx, si, wo), pdf(ctx, si, wo)};
    }
    /// The fraction of light that passes straight on (wo = -wi) through the null lobe, which
    /// shadow rays of volumetric integrators cross (Mitsuba's eval_null_transmission); zero
    /// for BSDFs without one.
    virtual Color eval_null_transmission(const SurfaceInteraction &si) const { return {}; }
    /// The subsurface scattering behind this boundary, or null. When a path samples this BSDF's
    /// transmission, integrators that support it move to an exit point that the BSSRDF samples
    /// instead of following the refracted ray.
    virtual const BSSRDF *bssrdf() const { return nullptr; }
    /// Union of the lobes this BSDF has.
    uint32_t flags() const { return m_flags; }

protected:
    uint32_t m_flags = BSDFNone;
};

} // namespace radiant
