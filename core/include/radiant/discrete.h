// A discrete distribution sampled in constant time through an alias table (Walker, Vose).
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
    /// Picks an index for `u` in [0,1) and rescales `u` to [0,1) for reuse. O(1); an index of
    /// zero weight is never picked.
    uint32_t sample(float &u) const;

private:
    /// Bucket i of the table keeps i with probability m_keep[i], else gives m_alias[i].
    std::vector<double> m_keep;
    std::vector<uint32_t> m_alias;
    std::vector<float> m_pmf;
    float m_sum = 0;
};

} // namespace radiant
