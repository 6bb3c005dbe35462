#include "radiant/discrete.h"
#include "radiant/error.h"

#include <algorithm>
#include <cmath>

namespace radiant {

DiscreteDistribution::DiscreteDistribution(const std::vector<float> &weights) {
    m_cdf.resize(weights.size() + 1, 0.0);
    for (size_t i = 0; i < weights.size(); ++i) {
        if (!(weights[i] >= 0) || !std::isfinite(weights[i]))
            throw Error("distribution weights must be finite and non-negative");
        m_cdf[i + 1] = m_cdf[i] + weights[i];
    }
    m_sum = float(m_cdf.back());
    m_pmf.resize(weights.size());
    for (size_t i = 0; i < weights.size(); ++i)
        m_pmf[i] = m_sum > 0 ? float(weights[i] / m_cdf.back()) : 0.f;
}

uint32_t DiscreteDistribution::sample(float &u) const {
    double target = double(u) * m_cdf.back();
    auto it = std::upper_bound(m_cdf.begin() + 1, m_cdf.end(), target);
    uint32_t i = uint32_t(std::min<ptrdiff_t>(it - m_cdf.begin() - 1, m_pmf.size() - 1));
    // Skip zero-weight entries that an exact boundary can land on.
    while (m_pmf[i] == 0 && i + 1 < m_pmf.size()) ++i;
    double w = m_cdf[i + 1] - m_cdf[i];
    u = w > 0 ? float(std::clamp((target - m_cdf[i]) / w, 0.0, 0.99999994)) : 0.f;
    return i;
}

} // namespace radiant
