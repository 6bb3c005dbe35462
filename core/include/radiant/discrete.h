// A discrete distribution sampled by inverting its cumulative sum.
#pragma once

#include <cstdint>
#include <vector>

namespace radiant {

class DiscreteDistribution {
public:
    DiscreteDistribution() = default;
    /// Non-negative weights; an all-zero table is allowed and samples nothing.
    explicit DiscreteDistribution(const std::vector<float> &weights);
    bool empty() const { return m_sum <= 0; }
    uint32_t size() const { return uint32_t(m_pmf.size()); }
    float sum() const { return m_sum; }
    float pmf(uint32_t i) const { return m_pmf[i]; }
    /// Picks an index for `u` in [0,1) and rescales `u` to [0,1) for reuse.
    uint32_t sample(float &u) const;

private:
    std::vector<double> m_cdf;
    std::vector<float> m_pmf;
    float m_sum = 0;
};

} // namespace radiant
