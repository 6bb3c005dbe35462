// Rayleigh phase function (Mitsuba 3 `rayleigh`): scattering by particles much smaller than the
// wavelength, p(cos) = 3 (1 + cos^2) / (16 pi), symmetric between forward and backward. No
// parameters. Sampled exactly: the CDF in cos, (cos^3 + 3 cos + 4) / 8, is inverted in closed
// form (Cardano's formula for a cubic with a single real root).
#include "radiant/medium.h"
#include "radiant/phase.h"
#include "radiant/plugin.h"

#include <cmath>

namespace radiant {

class RayleighPhase final : public PhaseFunction {
public:
    explicit RayleighPhase(const Properties &) { m_flags = PhaseAnisotropic; }

    PhaseFunctionSample sample(const PhaseFunctionContext &, const MediumInteraction &mi, float,
                               Point2f u) const override {
        // cos^3 + 3 cos - 2a = 0 with a = 2 (2u - 1): cos = A - 1 / A, A = cbrt(a + sqrt(a^2 + 1)).
        // Evaluated for |a| and mirrored, so that A - 1 / A never cancels to noise.
        float a = 2 * (2 * u.x - 1);
        float A = std::cbrt(std::abs(a) + std::sqrt(a * a + 1));
        float cos = std::clamp(std::copysign(A - 1 / A, a), -1.f, 1.f);
        float sin = safe_sqrt(1 - cos * cos), phi = 2 * Pi * u.y;
        Vector3f wo = Frame(-mi.wi).to_world({sin * std::cos(phi), sin * std::sin(phi), cos});
        return {wo, 1.f, rayleigh(cos)};
    }

    PhaseFunctionEval eval_pdf(const PhaseFunctionContext &, const MediumInteraction &mi,
                               Vector3f wo) const override {
        float p = rayleigh(dot(wo, mi.wi));
        return {p, p};
    }

private:
    static float rayleigh(float cos) { return 3.f / (16 * Pi) * (1 + cos * cos); }
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::RayleighPhase, "Rayleigh phase function")
