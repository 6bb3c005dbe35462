#include "stat/chi2.h"

#include <boost/math/distributions/chi_squared.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

namespace radiant::test {

namespace {

constexpr std::size_t NoCell = std::numeric_limits<std::size_t>::max();

// The test proper; `worst` receives the unpooled cell that contributes most, to point at the
// part of a distribution that is wrong.
Chi2Result pearson(std::span<const double> observed, std::span<const double> expected,
                   double min_expected, std::size_t &worst) {
    if (observed.size() != expected.size())
        throw std::invalid_argument("chi2_test: observed and expected counts differ in length");
    Chi2Result r;
    double total = 0, stray = 0;
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < observed.size(); ++i) {
        total += observed[i];
        if (!(expected[i] >= 0 && std::isfinite(expected[i]))) {
            r.message = fmt::format("expected count of cell {} is {}", i, expected[i]);
            return r;
        }
        if (expected[i] > 0)
            order.push_back(i);
        else
            stray += observed[i];
    }
    if (stray > 1e-5 * total) {
        r.message = fmt::format("{} of {} samples fell where the pdf is 0", stray, total);
        return r;
    }

    // Pool from the smallest expectation up, so that sparse cells join each other rather than
    // diluting well-populated ones; a remainder too small to stand alone joins the largest bin.
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return expected[a] < expected[b]; });
    std::vector<std::pair<double, double>> bins;
    double pool_obs = 0, pool_exp = 0;
    for (std::size_t i : order) {
        pool_obs += observed[i], pool_exp += expected[i];
        if (pool_exp < min_expected) continue;
        bins.emplace_back(pool_obs, pool_exp);
        pool_obs = pool_exp = 0;
    }
    if (pool_exp > 0) {
        if (bins.empty())
            bins.emplace_back(pool_obs, pool_exp);
        else
            bins.back().first += pool_obs, bins.back().second += pool_exp;
    }

    double worst_term = -1;
    for (std::size_t i : order) {
        double d = observed[i] - expected[i], term = d * d / expected[i];
        if (expected[i] >= min_expected && term > worst_term) worst_term = term, worst = i;
    }

    for (auto [o, e] : bins) r.statistic += (o - e) * (o - e) / e;
    // Counts share a fixed total, which takes one degree of freedom.
    r.dof = int(bins.size()) - 1;
    if (r.dof < 1) {
        r.message = fmt::format("only {} bin(s) expect {} or more samples; nothing to test",
                                bins.size(), min_expected);
        return r;
    }
    namespace bm = boost::math;
    r.p_value = bm::cdf(bm::complement(bm::chi_squared(r.dof), r.statistic));
    r.message = fmt::format("chi2 = {:.1f}, dof = {}, p = {:.3g}", r.statistic, r.dof, r.p_value);
    return r;
}

} // namespace

Chi2Result chi2_test(std::span<const double> observed, std::span<const double> expected,
                     double min_expected) {
    std::size_t worst = NoCell;
    Chi2Result r = pearson(observed, expected, min_expected, worst);
    if (worst != NoCell)
        r.message += fmt::format("; largest deviation in cell {}: {} observed, {:.1f} expected",
                                 worst, observed[worst], expected[worst]);
    return r;
}

Chi2Result sphere_chi2_test(const DirectionSampler &sample, const DirectionPdf &pdf,
                            const SphereChi2Config &c) {
    constexpr double TwoPi = 2 * std::numbers::pi;
    const int nt = c.cos_theta_bins, np = c.phi_bins, k = c.sub_grid;
    const std::size_t cells = std::size_t(nt) * np, failed = cells;
    const double dz = 2.0 / nt, dphi = TwoPi / np;
    std::vector<double> observed(cells + 1), expected(cells + 1);

    // Independent samples rather than low-discrepancy ones: stratified points make the counts
    // far less variable than the multinomial that the chi-square distribution assumes, so p would
    // no longer mean anything. mt19937_64 is fully specified by the standard, and the float
    // conversion is ours (std's distributions differ between libraries), so runs are reproducible.
    std::mt19937_64 rng(c.seed);
    auto uniform = [&] { return float(rng() >> 40) * 0x1p-24f; };
    for (int n = 0; n < c.sample_count; ++n) {
        float u1 = uniform(), u2 = uniform();
        std::optional<Vector3f> d = sample({u1, u2});
        if (!d) {
            ++observed[failed];
            continue;
        }
        if (!all_finite(*d) || std::abs(norm(*d) - 1) > 1e-3f) {
            Chi2Result r;
            r.message = fmt::format("sample({}, {}) returned ({}, {}, {}), not a unit vector", u1,
                                    u2, d->x, d->y, d->z);
            return r;
        }
        double phi = std::atan2(double(d->y), double(d->x));
        if (phi < 0) phi += TwoPi;
        int i = std::clamp(int((d->z + 1.0) / dz), 0, nt - 1);
        int j = std::min(int(phi / dphi), np - 1);
        ++observed[std::size_t(i) * np + j];
    }

    // (cos theta, phi) preserves solid angle, so a cell's probability is the plain mean of the
    // pdf over its midpoints times the cell's area in that plane.
    double integral = 0;
    for (int i = 0; i < nt; ++i)
        for (int j = 0; j < np; ++j) {
            double sum = 0;
            for (int a = 0; a < k; ++a)
                for (int b = 0; b < k; ++b) {
                    double z = -1 + (i + (a + 0.5) / k) * dz, phi = (j + (b + 0.5) / k) * dphi;
                    double r = std::sqrt(std::max(0.0, 1 - z * z));
                    Vector3f w(float(r * std::cos(phi)), float(r * std::sin(phi)), float(z));
                    float p = pdf(w);
                    if (!(p >= 0 && std::isfinite(p))) {
                        Chi2Result res;
                        res.message = fmt::format("pdf({}, {}, {}) = {}", w.x, w.y, w.z, p);
                        return res;
                    }
                    sum += p;
                }
            double prob = sum * dz * dphi / (k * k);
            integral += prob;
            expected[std::size_t(i) * np + j] = prob * c.sample_count;
        }
    expected[failed] = std::max(0.0, 1 - integral) * c.sample_count;

    std::size_t worst = NoCell;
    Chi2Result r = pearson(observed, expected, c.min_expected, worst);
    r.pdf_integral = integral;
    r.message += fmt::format("; pdf integrates to {:.5f}; {} of {} samples failed", integral,
                             observed[failed], c.sample_count);
    if (worst == failed) {
        r.message += fmt::format("; largest deviation in failed samples ({:.1f} expected)",
                                 expected[failed]);
    } else if (worst != NoCell) {
        double z0 = -1 + double(worst / np) * dz, phi0 = double(worst % np) * dphi;
        r.message += fmt::format("; largest deviation at cos(theta) in [{:.3f}, {:.3f}], phi in "
                                 "[{:.3f}, {:.3f}]: {} observed, {:.1f} expected",
                                 z0, z0 + dz, phi0, phi0 + dphi, observed[worst], expected[worst]);
    }
    return r;
}

double sidak(double alpha, int n_tests) {
    return 1 - std::pow(1 - alpha, 1.0 / n_tests);
}

} // namespace radiant::test
