// Truncated Gaussian reconstruction filter (Mitsuba 3 `gaussian`, the default of hdrfilm):
// radius 4 standard deviations, shifted down so it reaches zero at the radius.
#include "radiant/plugin.h"
#include "radiant/rfilter.h"

#include <algorithm>
#include <cmath>

namespace radiant {

class GaussianFilter final : public ReconstructionFilter {
public:
    explicit GaussianFilter(const Properties &props) {
        float stddev = props.get_float("stddev", 0.5f);
        if (!(stddev > 0)) throw props.error("stddev", "stddev must be positive");
        m_radius = 4 * stddev;
        m_alpha = -1.f / (2 * stddev * stddev);
        m_bias = std::exp(m_alpha * m_radius * m_radius);
    }
    float eval(float x) const override { return std::max(0.f, std::exp(m_alpha * x * x) - m_bias); }

private:
    float m_alpha, m_bias;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::GaussianFilter, "Gaussian reconstruction filter")
