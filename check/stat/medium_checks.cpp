#include "stat/medium_checks.h"

#include "radiant/parser.h"
#include "radiant/scene.h"
#include "radiant/warp.h"
#include "stat/chi2.h"

#include <boost/math/distributions/normal.hpp>
#include <fmt/format.h>

#include <cmath>
#include <random>

namespace radiant::test {

namespace {

std::string pass_fail(bool ok) {
    return ok ? "pass" : "FAIL";
}

/// Rays through the medium's bounds (or through the unit ball about the origin when it has
/// none): from a random point at distance 4 beyond its centre, towards a random point of it.
struct RayGenerator {
    explicit RayGenerator(const Medium &m) {
        Ray probe(Point3f(-1e4f, 0.5f, 0.5f), Vector3f(1, 0, 0));
        auto [hit, t0, t1] = m.intersect_aabb(probe);
        if (hit && std::isfinite(t0) && std::isfinite(t1)) {
            m_centre = probe(0.5f * (t0 + t1));
            m_radius = std::max(0.5f * (t1 - t0), 1e-3f);
        }
    }
    Ray operator()(std::mt19937_64 &rng) const {
        std::uniform_real_distribution<float> u(0, 1);
        Vector3f d = warp::square_to_uniform_sphere({u(rng), u(rng)});
        Vector3f inside = warp::square_to_uniform_sphere({u(rng), u(rng)}) * (0.5f * m_radius);
        Point3f o = m_centre + inside - d * (4 * m_radius);
        return Ray(o, d, 0, 8 * m_radius);
    }
    Point3f m_centre{0, 0, 0};
    float m_radius = 1;
};

/// Violations of sigma_t <= majorant, 0 <= sigma_s <= sigma_t and finiteness at `samples`
/// tentative collisions; the first one described in `what`.
int coefficient_violations(const Medium &m, int samples, std::string &what) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<float> u(0, 1);
    RayGenerator rays(m);
    int bad = 0;
    for (int i = 0; i < samples; ++i) {
        MediumInteraction mi = m.sample_interaction(rays(rng), u(rng), i % 3);
        if (!mi.is_valid()) continue;
        for (int c = 0; c < 3; ++c) {
            float tol = 1e-4f * mi.combined_extinction[c] + 1e-6f;
            bool ok = std::isfinite(mi.sigma_t[c]) && std::isfinite(mi.sigma_s[c]) &&
                      mi.sigma_t[c] <= mi.combined_extinction[c] + tol && mi.sigma_s[c] >= 0 &&
                      mi.sigma_s[c] <= mi.sigma_t[c] + tol && mi.sigma_n[c] >= -tol;
            if (!ok && bad++ == 0)
                what = fmt::format("at ({:.3g}, {:.3g}, {:.3g}), channel {}: sigma_t {:.4g}, "
                                   "sigma_s {:.4g}, sigma_n {:.4g}, majorant {:.4g}",
                                   mi.p.x, mi.p.y, mi.p.z, c, mi.sigma_t[c], mi.sigma_s[c],
                                   mi.sigma_n[c], mi.combined_extinction[c]);
        }
    }
    return bad;
}

/// One transmittance estimate of channel c along `ray`, tracking with channel c's majorant:
/// delta tracking (0 at the first real collision, 1 otherwise) or ratio tracking (the product
/// of sigma_n / majorant over the tentative collisions).
double track(const Medium &m, Ray ray, int c, bool ratio, std::mt19937_64 &rng) {
    std::uniform_real_distribution<float> u(0, 1);
    double tr = 1;
    for (int steps = 0; steps < 100000; ++steps) {
        MediumInteraction mi = m.sample_interaction(ray, u(rng), c);
        if (!mi.is_valid()) return tr;
        float maj = mi.combined_extinction[c];
        if (ratio)
            tr *= mi.sigma_n[c] / maj;
        else if (u(rng) < mi.sigma_t[c] / maj)
            return 0;
        ray.tmax -= mi.t - ray.tmin;
        ray.o = mi.p;
        ray.tmin = 0;
    }
    return tr;
}

} // namespace

std::vector<CheckResult> check_medium(const Medium &m, const PluginCheckOptions &o) {
    std::vector<CheckResult> out;
    std::string what;
    int bad = coefficient_violations(m, o.sample_count, what);
    out.push_back({"majorant >= sigma_t >= sigma_s >= 0, finite", pass_fail(bad == 0),
                   bad ? fmt::format("{} violation(s); first {}", bad, what)
                       : fmt::format("{} tentative collisions", o.sample_count)});
    // Both estimators are unbiased for the true transmittance only if the majorant bounds
    // sigma_t and the null coefficients are majorant - sigma_t.
    const int rays_n = 8, n = std::max(1000, o.sample_count / 10);
    const double level = sidak(o.alpha, rays_n * 3);
    std::mt19937_64 rng(11);
    RayGenerator rays(m);
    double worst_p = 1;
    std::string worst;
    for (int r = 0; r < rays_n; ++r) {
        Ray ray = rays(rng);
        for (int c = 0; c < 3; ++c) {
            double s[2] = {0, 0}, s2[2] = {0, 0};
            for (int k = 0; k < 2; ++k)
                for (int i = 0; i < n; ++i) {
                    double t = track(m, ray, c, k == 1, rng);
                    s[k] += t, s2[k] += t * t;
                }
            double mean[2], var = 0;
            for (int k = 0; k < 2; ++k) {
                mean[k] = s[k] / n;
                var += std::max(s2[k] / n - mean[k] * mean[k], 0.0) / n;
            }
            double z =
                var > 0 ? (mean[0] - mean[1]) / std::sqrt(var) : (mean[0] == mean[1] ? 0 : 1e9);
            double p =
                2 * boost::math::cdf(boost::math::complement(boost::math::normal(), std::abs(z)));
            if (p < worst_p || worst.empty())
                worst_p = p, worst = fmt::format("ray {} channel {}: delta {:.4f}, ratio {:.4f}", r,
                                                 c, mean[0], mean[1]);
        }
    }
    out.push_back({"delta and ratio tracking agree on the transmittance",
                   pass_fail(worst_p >= level),
                   fmt::format("smallest p {:.3g} (level {:.2g}), {}", worst_p, level, worst)});
    return out;
}

std::vector<CheckResult> check_medium_plugin(const std::string &name, const PluginCheckOptions &o) {
    Scene scene(load_scene_string(fmt::format(
        R"(<scene version="3.0.0"><shape type="sphere"><bsdf type="null"/>
            <medium type="{}" name="interior">{}</medium></shape></scene>)",
        name, o.params)));
    return check_medium(*scene.shapes().at(0)->interior_medium(), o);
}

std::vector<CheckResult> check_phase_plugin(const std::string &name, const PluginCheckOptions &o) {
    Scene scene(load_scene_string(fmt::format(
        R"(<scene version="3.0.0"><shape type="sphere"><bsdf type="null"/>
            <medium type="homogeneous" name="interior"><phase type="{}">{}</phase></medium>
            </shape></scene>)",
        name, o.params)));
    return check_phase(scene.shapes().at(0)->interior_medium()->phase_function(), o);
}

std::vector<CheckResult> check_phase(const PhaseFunction &phase, const PluginCheckOptions &o) {
    std::vector<CheckResult> out;
    const std::vector<Vector3f> wis = {{0.6f, 0, 0.8f}, {0.3f, -0.5f, 0.8f}, {-1, 0.2f, -0.1f}};
    const double level = sidak(o.alpha, int(wis.size()));
    SphereChi2Config cfg;
    cfg.sample_count = o.sample_count;
    // Peaked lobes (hg with g near 1) need fine integration of the pdf over each cell.
    cfg.sub_grid = 96;
    const PhaseFunctionContext ctx;
    for (Vector3f wi : wis) {
        MediumInteraction mi;
        mi.wi = normalize(wi);
        int bad = 0;
        // The lobe-selecting sample (blendphase) runs through [0, 1) as a Weyl sequence.
        double u1 = 0;
        auto sample = [&](Point2f u) -> std::optional<Vector3f> {
            u1 = std::fmod(u1 + 0.6180339887498949, 1.0);
            auto [wo, w, pdf] = phase.sample(ctx, mi, float(u1), u);
            auto [value, pdf2] = phase.eval_pdf(ctx, mi, wo);
            if (!(pdf > 0)) return std::nullopt;
            if (!(std::abs(w - value / pdf) <= 2e-3f * std::max(1.f, w)) ||
                !(std::abs(pdf2 - pdf) <= 2e-3f * pdf))
                ++bad;
            return wo;
        };
        auto pdf = [&](Vector3f wo) { return phase.eval_pdf(ctx, mi, wo).pdf; };
        Chi2Result r = sphere_chi2_test(sample, pdf, cfg);
        std::string where = fmt::format("wi ({:.2f}, {:.2f}, {:.2f})", mi.wi.x, mi.wi.y, mi.wi.z);
        out.push_back({"chi-square sample vs pdf, " + where, pass_fail(r.passes(level)),
                       r.message.empty()
                           ? fmt::format("p = {:.3g} (level {:.2g})", r.p_value, level)
                           : r.message});
        out.push_back({"weight = value / pdf, pdf = eval_pdf, " + where, pass_fail(bad == 0),
                       fmt::format("{} mismatch(es)", bad)});
    }
    return out;
}

} // namespace radiant::test
