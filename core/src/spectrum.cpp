#include "spectrum.h"

#include <cmath>

namespace radiant {

namespace {

// CIE 1931 matching functions: the multi-lobe Gaussian fit of Wyman, Sloan and Shirley 2013,
// "Simple Analytic Approximations to the CIE XYZ Color Matching Functions".
double lobe(double l, double mu, double s1, double s2) {
    double t = (l - mu) / (l < mu ? s1 : s2);
    return std::exp(-0.5 * t * t);
}
double cie_x(double l) {
    return 1.056 * lobe(l, 599.8, 37.9, 31.0) + 0.362 * lobe(l, 442.0, 16.0, 26.7) -
           0.065 * lobe(l, 501.1, 20.4, 26.2);
}
double cie_y(double l) {
    return 0.821 * lobe(l, 568.8, 46.9, 40.5) + 0.286 * lobe(l, 530.9, 16.3, 31.1);
}
double cie_z(double l) {
    return 1.217 * lobe(l, 437.0, 11.8, 36.0) + 0.681 * lobe(l, 459.0, 26.0, 13.8);
}

} // namespace

Color spectrum_to_rgb(const std::vector<float> &wl, const std::vector<float> &val) {
    constexpr double lo = 360, hi = 830;
    constexpr int steps = 2000;
    double X = 0, Y = 0, Z = 0, Ynorm = 0;
    for (int i = 0; i < steps; ++i) {
        double l = lo + (i + 0.5) * (hi - lo) / steps;
        Ynorm += cie_y(l);
        if (l < wl.front() || l > wl.back()) continue;
        size_t k = 0;
        while (k + 2 < wl.size() && l > wl[k + 1]) ++k;
        double span = wl[k + 1] - wl[k];
        double t = span > 0 ? (l - wl[k]) / span : 0;
        double v = (1 - t) * val[k] + t * val[k + 1];
        X += v * cie_x(l), Y += v * cie_y(l), Z += v * cie_z(l);
    }
    X /= Ynorm, Y /= Ynorm, Z /= Ynorm;
    return {float(3.240479 * X - 1.537150 * Y - 0.498535 * Z),
            float(-0.969256 * X + 1.875991 * Y + 0.041556 * Z),
            float(0.055648 * X - 0.204043 * Y + 1.057311 * Z)};
}

} // namespace radiant
