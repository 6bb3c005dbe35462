// Statistical comparison of a render against a reference, both with per-pixel variances:
// what `radiant compare` prints and what the reference tests assert.
#pragma once

#include "radiant/film.h"

#include <string>

namespace radiant {

/// A mean image with the variance of each pixel's mean (per-sample variance / spp).
struct Estimate {
    Image mean;
    /// Same size as `mean` (RGB); empty when unknown (then the test uses a Z-test on the
    /// reference's variance alone, as Mitsuba's test_renders.py does).
    std::vector<float> variance_of_mean;
    /// Samples per pixel behind the mean (for Welch's degrees of freedom).
    uint32_t spp = 0;
};

/// Builds an Estimate from a moment EXR (R,G,B,m2.R,m2.G,m2.B) or from a mean image and a
/// per-sample variance image, with `spp` samples per pixel.
Estimate make_estimate(const Image &mean_or_moment, const Image *per_sample_variance, uint32_t spp);
/// Reads a moment or mean EXR (and optional variance EXR); spp 0 takes the count from the
/// file's metadata (radiant:spp or mitsuba:spp).
Estimate read_estimate(const std::string &file, const std::string &variance_file, uint32_t spp);

struct CompareOptions {
    /// Significance of each test, before the Šidák correction of the per-pixel test.
    double alpha = 0.01;
    /// Fraction of pixel-channels that must pass the per-pixel test (Mitsuba's rule).
    double min_pass_fraction = 0.9975;
};

struct CompareResult {
    double mse = 0, relmse = 0;
    /// Whole-image relative bias sum(x - r) / sum(r), with its standard error.
    double bias = 0, bias_stderr = 0;
    /// Per-pixel test: fraction of pixel-channels with p above the Šidák-corrected level.
    double pass_fraction = 0;
    /// Pixel-channels with zero variance in both images that differ: each fails the pixel test.
    size_t exact_mismatches = 0;
    /// Global test: p-value of the mean difference over its standard error.
    double global_p = 0;
    bool pixels_ok = false, global_ok = false;
    /// How the render's noise was counted: its own variance, the reference's per-sample
    /// variance at the render's sample count (no variance given), or not at all (no count).
    enum class TestNoise { Own, FromReference, Ignored } test_noise = TestNoise::Own;
    /// Per pixel: smallest p over the channels; and the signed difference test - ref.
    Image p_values, difference;
    bool passed() const { return pixels_ok && global_ok; }
    /// One line: verdict and the numbers above.
    std::string summary() const;
};

/// Compares `test` against `ref`; throws when the sizes differ. The render's variance is
/// taken as the larger of its own estimate and the reference's per-sample variance scaled to
/// the render's sample count (heavy-tailed pixels are otherwise underestimated at low counts).
/// A render without a variance but with a known sample count gets the latter alone (the same
/// estimator's noise, under the hypothesis tested); without a count its noise is left out.
CompareResult compare(const Estimate &test, const Estimate &ref, const CompareOptions &opts = {});

/// relMSE = mean over pixels and channels of (x - r)^2 / (r + 0.01)^2.
double relmse(const Image &x, const Image &ref);
/// relMSE with the reference's own variance of the mean subtracted from each squared error,
/// so that a noisy reference does not read as error of the render (it can be slightly
/// negative for a render closer to the truth than the reference's noise). Throws when the
/// reference has no variance or the sizes differ.
double relmse_corrected(const Image &x, const Estimate &ref);

} // namespace radiant
