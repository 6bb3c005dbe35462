#include "common/rough_albedo.h"

#include "common/fresnel.h"

#include <cmath>

namespace radiant {

GaussLegendre::GaussLegendre(int n) {
    nodes.resize(n), weights.resize(n);
    for (int i = 0; i < n; ++i) {
        double x = std::cos(Pi * (i + 0.75) / (n + 0.5)), dp = 1;
        for (int it = 0; it < 100; ++it) {
            double p0 = 1, p1 = x;
            for (int k = 2; k <= n; ++k) {
                double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
                p0 = p1, p1 = p2;
            }
            dp = n * (x * p1 - p0) / (x * x - 1);
            double dx = p1 / dp;
            x -= dx;
            if (std::abs(dx) < 1e-15) break;
        }
        nodes[i] = 0.5 * (x + 1);
        weights[i] = 1 / ((1 - x * x) * dp * dp);
    }
}

RoughAlbedo rough_dielectric_albedo(const MicrofacetDistribution &distr, Vector3f wi, float eta,
                                    const GaussLegendre &rule) {
    const std::vector<double> &nodes = rule.nodes, &weights = rule.weights;
    RoughAlbedo sum;
    for (size_t a = 0; a < nodes.size(); ++a)
        for (size_t b = 0; b < nodes.size(); ++b) {
            Vector3f m = distr.sample(wi, {float(nodes[b]), float(nodes[a])});
            float cos_im = dot(wi, m);
            DielectricFresnel f = fresnel_dielectric(cos_im, eta);
            if (f.reflectance < 1) {
                Vector3f wo = refract(wi, m, f.cos_theta_t, f.eta_ti);
                if (wo.z * wi.z < 0)
                    sum.transmit += weights[a] * weights[b] * distr.G1(wo, m) * (1 - f.reflectance);
            }
            Vector3f wo = reflect(wi, m);
            if (wo.z > 0) sum.reflect += weights[a] * weights[b] * distr.G1(wo, m) * f.reflectance;
        }
    return sum;
}

} // namespace radiant
