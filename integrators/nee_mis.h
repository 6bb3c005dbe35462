// Next-event estimation's shared pieces: the switch behind the integrators' `NAME_nomis` test
// builds (RADIANT_TEST_DROP_NEE_MIS), next-event estimation without its MIS weight, a small
// error that the reference tests must catch (each integrator tests `NeeMis` where it weights
// its emitter samples); and the BSDF's side of a light sample.
#pragma once

#include "radiant/bsdf.h"

namespace radiant {

#ifdef RADIANT_TEST_DROP_NEE_MIS
constexpr bool NeeMis = false;
#else
constexpr bool NeeMis = true;
#endif

/// The BSDF's value for the direction `wo` of a light sample and, unless the light is a delta
/// one (whose samples MIS does not weigh), its pdf, from one `eval_pdf` call.
inline BSDFEvalPdf eval_for_light(const BSDF &bsdf, const BSDFContext &ctx,
                                  const SurfaceInteraction &si, Vector3f wo, bool delta_light) {
    if (delta_light) return {bsdf.eval(ctx, si, wo), 0};
    return bsdf.eval_pdf(ctx, si, wo);
}

} // namespace radiant
