#include "radiant/compare.h"
#include "radiant/error.h"
#include "radiant/image_io.h"

#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>

#include <cmath>

namespace radiant {

namespace {

/// Index of the RGB channels of a mean image, and of m2 channels when present.
struct Layout {
    int rgb[3] = {-1, -1, -1}, m2[3] = {-1, -1, -1};
};

Layout layout(const Image &img) {
    Layout l;
    const char *names[3] = {"R", "G", "B"};
    for (size_t i = 0; i < img.channels.size(); ++i)
        for (int c = 0; c < 3; ++c) {
            if (img.channels[i] == names[c]) l.rgb[c] = int(i);
            if (img.channels[i] == std::string("m2.") + names[c]) l.m2[c] = int(i);
        }
    for (int c = 0; c < 3; ++c)
        if (l.rgb[c] < 0) fail("image has no {} channel", names[c]);
    return l;
}

double two_sided_normal(double z) {
    static const boost::math::normal n;
    return 2 * boost::math::cdf(boost::math::complement(n, std::abs(z)));
}

} // namespace

Estimate make_estimate(const Image &src, const Image *variance, uint32_t spp) {
    Layout l = layout(src);
    bool moments = l.m2[0] >= 0 && l.m2[1] >= 0 && l.m2[2] >= 0;
    if ((moments || variance) && spp == 0) fail("the sample count is unknown; give it");
    Estimate e;
    e.spp = spp;
    e.mean.width = src.width, e.mean.height = src.height;
    e.mean.channels = {"R", "G", "B"};
    e.mean.metadata = src.metadata;
    size_t n = size_t(src.width) * src.height;
    e.mean.data.resize(n * 3);
    Layout lv;
    if (variance) {
        if (variance->width != src.width || variance->height != src.height)
            fail("the variance image is {}x{}, the mean {}x{}", variance->width, variance->height,
                 src.width, src.height);
        lv = layout(*variance);
    }
    if (moments || variance) e.variance_of_mean.resize(n * 3);
    for (size_t i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c) {
            float m = src.data[i * src.channels.size() + l.rgb[c]];
            e.mean.data[i * 3 + c] = m;
            if (e.variance_of_mean.empty()) continue;
            double var = variance ? variance->data[i * variance->channels.size() + lv.rgb[c]]
                                  : src.data[i * src.channels.size() + l.m2[c]] - double(m) * m;
            e.variance_of_mean[i * 3 + c] = float(std::max(var, 0.0) / spp);
        }
    return e;
}

Estimate read_estimate(const std::string &file, const std::string &variance_file, uint32_t spp) {
    Image img = read_image(file);
    if (spp == 0)
        for (const char *key : {"radiant:spp", "mitsuba:spp"})
            if (img.metadata.count(key)) spp = uint32_t(std::stoul(img.metadata[key]));
    if (variance_file.empty()) return make_estimate(img, nullptr, spp);
    Image var = read_image(variance_file);
    return make_estimate(img, &var, spp);
}

double relmse(const Image &x, const Image &ref) {
    double sum = 0;
    for (size_t i = 0; i < ref.data.size(); ++i) {
        double d = double(x.data[i]) - ref.data[i], r = ref.data[i] + 0.01;
        sum += d * d / (r * r);
    }
    return sum / double(ref.data.size());
}

double relmse_corrected(const Image &x, const Estimate &ref) {
    if (ref.variance_of_mean.empty()) fail("the reference has no variance");
    if (x.data.size() != ref.mean.data.size())
        fail("image sizes differ: {}x{} against a {}x{} reference", x.width, x.height,
             ref.mean.width, ref.mean.height);
    double sum = 0;
    for (size_t i = 0; i < ref.mean.data.size(); ++i) {
        double r = ref.mean.data[i], d = double(x.data[i]) - r;
        sum += (d * d - ref.variance_of_mean[i]) / ((r + 0.01) * (r + 0.01));
    }
    return sum / double(ref.mean.data.size());
}

CompareResult compare(const Estimate &test, const Estimate &ref, const CompareOptions &opts) {
    const Image &x = test.mean, &r = ref.mean;
    if (x.width != r.width || x.height != r.height)
        fail("image sizes differ: {}x{} against a {}x{} reference", x.width, x.height, r.width,
             r.height);
    if (ref.variance_of_mean.empty()) fail("the reference has no variance");
    const size_t n = x.data.size();
    const bool welch = !test.variance_of_mean.empty();
    const double level = 1 - std::pow(1 - opts.alpha, 1.0 / double(n));

    CompareResult res;
    if (!welch)
        res.test_noise = test.spp > 0 && ref.spp > 0 ? CompareResult::TestNoise::FromReference
                                                     : CompareResult::TestNoise::Ignored;
    res.p_values.width = res.difference.width = x.width;
    res.p_values.height = res.difference.height = x.height;
    res.p_values.channels = {"p"};
    res.difference.channels = {"R", "G", "B"};
    res.p_values.data.assign(n / 3, 1.f);
    res.difference.data.resize(n);

    size_t passed = 0;
    double sum_d = 0, sum_var = 0, sum_r = 0, sq = 0, pixel_sd = 0;
    for (size_t i = 0; i < n; ++i) {
        double d = double(x.data[i]) - r.data[i];
        double vr = ref.variance_of_mean[i], vx = welch ? test.variance_of_mean[i] : 0;
        // A render's own variance estimate misses the rare large samples it has not drawn yet;
        // the reference, from many more samples, knows them. Both estimate the same per-sample
        // variance, so the larger of the two, scaled to the render's count, is used.
        if (test.spp > 0 && ref.spp > 0) vx = std::max(vx, vr * double(ref.spp) / double(test.spp));
        double var = vx + vr, p;
        if (var <= 0) {
            // Exact in both (a light seen directly or in a mirror): equal up to float rounding.
            p = std::abs(d) <= 1e-5 * std::max(1.0, std::abs(double(r.data[i]))) ? 1 : 0;
            // Not a statistical outcome: a mismatch here is a certain difference.
            res.exact_mismatches += p == 0;
        } else if (welch && vx > 0 && vr > 0) {
            // Welch's t-test with the Welch-Satterthwaite degrees of freedom.
            double nx = std::max(2.0, double(test.spp)), nr = std::max(2.0, double(ref.spp));
            double dof = var * var / (vx * vx / (nx - 1) + vr * vr / (nr - 1));
            boost::math::students_t t(std::max(dof, 1.0));
            p = 2 * boost::math::cdf(boost::math::complement(t, std::abs(d) / std::sqrt(var)));
        } else {
            p = two_sided_normal(d / std::sqrt(var));
        }
        passed += p > level;
        res.p_values.data[i / 3] = std::min(res.p_values.data[i / 3], float(p));
        res.difference.data[i] = float(d);
        sum_d += d, sum_r += r.data[i], sq += d * d;
        // A pixel's channels come from the same paths and are positively correlated, and only
        // their own variances are known: the pixel's sum gets the bound of full correlation,
        // (sum of standard deviations)^2, so that the global test keeps its level.
        pixel_sd += std::sqrt(std::max(var, 0.0));
        if (i % 3 == 2) sum_var += pixel_sd * pixel_sd, pixel_sd = 0;
    }
    res.mse = sq / double(n);
    res.relmse = relmse(x, r);
    res.pass_fraction = double(passed) / double(n);
    res.pixels_ok = res.pass_fraction >= opts.min_pass_fraction && res.exact_mismatches == 0;
    res.global_p = sum_var > 0 ? two_sided_normal(sum_d / std::sqrt(sum_var))
                               : (std::abs(sum_d) <= 1e-5 * std::max(1.0, sum_r) ? 1.0 : 0.0);
    res.global_ok = res.global_p > opts.alpha;
    res.bias = sum_r > 0 ? sum_d / sum_r : 0;
    res.bias_stderr = sum_r > 0 ? std::sqrt(sum_var) / sum_r : 0;
    return res;
}

std::string CompareResult::summary() const {
    return fmt::format("{}: MSE {:.4g}, relMSE {:.4g}, bias {:+.3f}% +- {:.3f}%, pixel test {} "
                       "({:.2f}% pass, {} exact mismatches), global test {} (p {:.3g})",
                       passed() ? "PASS" : "FAIL", mse, relmse, 100 * bias, 100 * bias_stderr,
                       pixels_ok ? "ok" : "FAILED", 100 * pass_fraction, exact_mismatches,
                       global_ok ? "ok" : "FAILED", global_p) +
           (test_noise == TestNoise::FromReference
                ? "; no render variance: the reference's at the render's spp"
            : test_noise == TestNoise::Ignored
                ? "; render noise not counted (no variance or sample count): give --test-var, "
                  "a moment EXR or --spp-test"
                : "");
}

} // namespace radiant
