// The checks every BSDF must pass, as reusable pieces: chi-square of `sample` against `pdf`,
// sample weight against eval / pdf, directional albedo (white furnace), reciprocity, and the
// absence of NaN, Inf and negative values in hard configurations.
#pragma once

#include "radiant/bsdf.h"
#include "stat/chi2.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace radiant::test {

/// A BSDF made through the plugin registry from its type and XML children.
std::shared_ptr<BSDF> make_bsdf(const std::string &type, const std::string &params = "");

/// A shading point whose incident direction has cosine `cos_theta` and azimuth `phi`.
SurfaceInteraction local_interaction(float cos_theta, float phi = 0.3f, Point2f uv = {0.3f, 0.6f});

/// The BSDF checks' incident directions: five cosines drawn from `seed` in (0.05, 0.95) and
/// one at 89°.
std::vector<float> test_cosines(std::uint64_t seed = 5);

struct BSDFChi2Check {
    Chi2Result chi2;
    /// Non-delta samples whose weight differs from eval / pdf (relative 1e-3), and samples with
    /// NaN, Inf or negative weights; both must be zero.
    int weight_mismatches = 0, bad_values = 0;
    std::string first_problem;
};

/// Chi-square of the non-delta directions that `sample` draws against `pdf` (or `pdf_override`,
/// to show that a wrong density is caught). Delta samples count as failures: the pdf then
/// integrates to the non-delta lobes' probability. u1 comes from the same random stream.
BSDFChi2Check check_sampling(const BSDF &bsdf, const SurfaceInteraction &si,
                             const SphereChi2Config &config = {},
                             const DirectionPdf &pdf_override = {}, const BSDFContext &ctx = {});

/// Mean sample weight (per channel) over `n` samples: the directional albedo. `bad_values`
/// receives the count of NaN, Inf or negative weights.
Color directional_albedo(const BSDF &bsdf, const SurfaceInteraction &si, int n, int &bad_values,
                         std::uint64_t seed = 3, const BSDFContext &ctx = {});

/// The fraction of the energy arriving along si.wi that the BSDF scatters, which must not
/// exceed 1: the mean sample weight in importance mode (f*(wi, wo) = f(wo, wi) carries light
/// from wi to wo). In radiance mode a refraction's weight carries 1/eta^2 (radiance is
/// compressed across the interface, energy is not), which this undoes with each sample's eta.
Color energy_albedo(const BSDF &bsdf, const SurfaceInteraction &si, int n, int &bad_values,
                    std::uint64_t seed = 3, const BSDFContext &ctx = {});

/// Largest relative difference between f(wi, wo) and f(wo, wi) (eval without its cosine) over
/// `pairs` random pairs of directions on the upper hemisphere (both sides if `transmission`).
double reciprocity_error(const BSDF &bsdf, int pairs, bool transmission = false,
                         std::uint64_t seed = 9);

/// Compares `eval_pdf` with `eval` and `pdf`, bit for bit, at `n` random directions over the
/// sphere for each incident direction of test_cosines() (both sides) and two grazing ones;
/// returns a description of the first difference, or "".
std::string eval_pdf_mismatch(const BSDF &bsdf, int n = 200, const BSDFContext &ctx = {});

/// Evaluates, samples and takes pdfs at grazing (cos 0 and 1e-7), back-facing, normal and
/// random directions; returns a description of the first NaN, Inf or negative value, or "".
std::string find_bad_values(const BSDF &bsdf, const BSDFContext &ctx = {});

} // namespace radiant::test
