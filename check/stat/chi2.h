// Chi-square goodness-of-fit tests: do the samples a routine draws follow the density it claims?
// Used for warps now and for BSDF and emitter sampling later (directions over the full sphere).
#pragma once

#include "radiant/math.h"

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>

namespace radiant::test {

struct Chi2Result {
    double statistic = 0;
    int dof = 0;
    /// Probability of a statistic at least this large when the samples do follow the pdf; 0 when
    /// the test could not be run or found an outright error (the message says which).
    double p_value = 0;
    /// Numerical integral of the claimed pdf over the whole domain (sphere tests only). Below 1
    /// when the sampler may fail, as a BSDF that absorbs does.
    double pdf_integral = 0;
    std::string message;

    bool passes(double significance) const { return p_value >= significance; }
};

/// Pearson's test of observed against expected counts, cell by cell, with the same total.
/// Cells expecting fewer than `min_expected` are pooled, smallest first, since the chi-square
/// approximation needs about 5 per bin. Observations in cells expecting exactly 0 are an error
/// unless they are at most 1e-5 of the total (samples on a support boundary, rounded across it).
Chi2Result chi2_test(std::span<const double> observed, std::span<const double> expected,
                     double min_expected = 5);

struct SphereChi2Config {
    /// Cells are equal in solid angle: uniform in cos(theta) over [-1, 1] and phi over [0, 2 pi).
    int cos_theta_bins = 20, phi_bins = 40;
    int sample_count = 200000;
    /// Midpoints per cell and dimension when integrating the pdf; raise it for peaked lobes.
    int sub_grid = 8;
    std::uint64_t seed = 1;
    double min_expected = 5;
};

/// Returns a unit direction, or nothing when sampling fails (the pdf then integrates to < 1).
using DirectionSampler = std::function<std::optional<Vector3f>(Point2f u)>;
/// Density per unit solid angle of the directions `DirectionSampler` returns.
using DirectionPdf = std::function<float(Vector3f)>;

/// Bins `sample_count` samples drawn with independent uniform `u` over the sphere and compares
/// them with the integral of `pdf` over each cell; failed samples form one more category.
Chi2Result sphere_chi2_test(const DirectionSampler &sample, const DirectionPdf &pdf,
                            const SphereChi2Config &config = {});

/// Šidák-corrected significance per test so that `n_tests` tests together keep level `alpha`.
double sidak(double alpha, int n_tests);

} // namespace radiant::test
