// Tabulated phase function (Mitsuba 3 `tabphase`): `values`, a comma- or space-separated list of
// the phase function at cosines of the scattering angle spaced regularly from -1 (backward) to
// 1 (forward: the cosine between -wi and wo), linear in between and normalised over the sphere
// as Mitsuba normalises it. Sampled exactly: an interval by its share of the integral, then the
// cosine within it by inverting the linear density's quadratic CDF.
#include "radiant/medium.h"
#include "radiant/phase.h"
#include "radiant/plugin.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace radiant {

class TabulatedPhase final : public PhaseFunction {
public:
    explicit TabulatedPhase(const Properties &props) {
        std::string text = props.get_string("values");
        std::replace(text.begin(), text.end(), ',', ' ');
        std::istringstream in(text);
        std::string token;
        while (in >> token) {
            size_t used = 0;
            double v = 0;
            try {
                v = std::stod(token, &used);
            } catch (const std::exception &) {
            }
            if (used != token.size() || !std::isfinite(v) || v < 0)
                throw props.error("values", fmt::format("'{}' is not a finite value >= 0", token));
            m_values.push_back(v);
        }
        if (m_values.size() < 2)
            throw props.error("values", "values needs at least two entries (cos -1 and 1)");
#ifdef RADIANT_TEST_MIRROR_TABLE
        // The reference tests' deliberate error: the table read from forward to backward.
        std::reverse(m_values.begin(), m_values.end());
#endif
        const size_t n = m_values.size() - 1;
        m_step = 2.0 / double(n);
        m_cdf.assign(n + 1, 0.0);
        for (size_t i = 0; i < n; ++i)
            m_cdf[i + 1] = m_cdf[i] + 0.5 * m_step * (m_values[i] + m_values[i + 1]);
        const double total = m_cdf.back();
        if (!(total > 0)) throw props.error("values", "values must not all be zero");
        // Normalised so that the density in cos integrates to 1 over [-1, 1].
        for (double &v : m_values) v /= total;
        for (double &c : m_cdf) c /= total;
        m_flags = PhaseAnisotropic;
    }

    PhaseFunctionSample sample(const PhaseFunctionContext &, const MediumInteraction &mi, float,
                               Point2f u) const override {
        const size_t n = m_values.size() - 1;
        const double x = std::clamp(double(u.x), 0.0, 1.0);
        size_t i =
            size_t(std::upper_bound(m_cdf.begin() + 1, m_cdf.end() - 1, x) - (m_cdf.begin() + 1));
        i = std::min(i, n - 1);
        const double a = m_values[i], b = m_values[i + 1];
        const double share = m_cdf[i + 1] - m_cdf[i];
        const double r = share > 0 ? std::clamp((x - m_cdf[i]) / share, 0.0, 1.0) : 0.5;
        // The root in [0, 1] of (b - a) t^2 / 2 + a t = r (a + b) / 2, in the form that stays
        // accurate when a and b are close.
        const double t = a + b > 0 ? r * (a + b) / (a + std::sqrt(a * a + (b * b - a * a) * r)) : r;
        const float cos = std::clamp(float(-1 + m_step * (double(i) + t)), -1.f, 1.f);
        const float sin = safe_sqrt(1 - cos * cos), phi = 2 * Pi * u.y;
        Vector3f wo = Frame(-mi.wi).to_world({sin * std::cos(phi), sin * std::sin(phi), cos});
        const float p = density(cos);
        return {wo, p > 0 ? 1.f : 0.f, p};
    }

    PhaseFunctionEval eval_pdf(const PhaseFunctionContext &, const MediumInteraction &mi,
                               Vector3f wo) const override {
        float p = density(-dot(wo, mi.wi));
        return {p, p};
    }

private:
    /// The phase function at the forward cosine `cos`: the table's density over 2 pi.
    float density(float cos) const {
        const size_t n = m_values.size() - 1;
        const double x = (std::clamp(double(cos), -1.0, 1.0) + 1) / m_step;
        const size_t i = std::min(size_t(x), n - 1);
        const double t = x - double(i);
        return float((m_values[i] * (1 - t) + m_values[i + 1] * t) / (2 * Pi));
    }

    std::vector<double> m_values, m_cdf;
    double m_step = 0;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::TabulatedPhase, "Tabulated phase function")
