#include "radiant/discrete.h"
#include "radiant/error.h"

#include <algorithm>
#include <cmath>

namespace radiant {

DiscreteDistribution::DiscreteDistribution(const std::vector<float> &weights) {
    double total = 0;
    for (float w : weights) {
        if (!(w >= 0) || !std::isfinite(w))
            throw Error("distribution weights must be finite and non-negative");
        total += w;
    }
    m_sum = float(total);
    const size_t n = weights.size();
    m_pmf.resize(n);
    for (size_t i = 0; i < n; ++i) m_pmf[i] = total > 0 ? float(weights[i] / total) : 0.f;
    if (!(total > 0)) return;
    // Vose's construction: each bucket holds 1/n of the mass, its own share topped up from
    // one larger entry.
    m_keep.assign(n, 1.0);
    m_alias.resize(n);
    std::vector<double> scaled(n);
    std::vector<uint32_t> small, large;
    for (size_t i = 0; i < n; ++i) {
        scaled[i] = weights[i] / total * double(n);
        m_alias[i] = uint32_t(i);
        (scaled[i] < 1 ? small : large).push_back(uint32_t(i));
    }
    while (!small.empty() && !large.empty()) {
        uint32_t s = small.back(), l = large.back();
        small.pop_back();
        m_keep[s] = scaled[s], m_alias[s] = l;
        scaled[l] -= 1 - scaled[s];
        if (scaled[l] < 1) large.pop_back(), small.push_back(l);
    }
    // What rounding leaves in either list keeps its whole bucket, unless its weight is zero:
    // then the bucket goes to the heaviest entry.
    uint32_t heaviest =
        uint32_t(std::max_element(weights.begin(), weights.end()) - weights.begin());
    for (size_t i = 0; i < n; ++i)
        if (weights[i] == 0) m_keep[i] = 0, m_alias[i] = m_alias[i] == i ? heaviest : m_alias[i];
}

uint32_t DiscreteDistribution::sample(float &u) const {
    const uint32_t n = uint32_t(m_keep.size());
    // One entry (one emitter, a one-triangle light) keeps its whole bucket: u comes back as
    // the general path would give it.
    if (n == 1) {
        u = std::clamp(u, 0.f, 0.99999994f);
        return 0;
    }
    double x = double(u) * n;
    uint32_t i = std::min(uint32_t(x), n - 1);
    double f = std::clamp(x - i, 0.0, 1.0), keep = m_keep[i];
    if (f < keep || keep >= 1) {
        u = float(std::min(f / keep, 0.99999994));
        return i;
    }
    u = float(std::min((f - keep) / (1 - keep), 0.99999994));
    return m_alias[i];
}

} // namespace radiant
