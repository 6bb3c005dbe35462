// The relMSE estimate behind `--target-error`: each pixel's own samples split by sample index
// into two halves, the variance of one half over the squared mean of the other.
#pragma once

#include "radiant/color.h"

#include <cstdint>
#include <vector>

namespace radiant {

/// Per-pixel sums of a tile for the estimate: for the even and the odd sample indices, the
/// sum and sum of squares of each channel and the count. Allocated only with an error budget.
class ErrorTile {
public:
    ErrorTile(int w, int h) : m_w(w), m_sums(size_t(w) * h * Stride, 0.0) {}
    /// Adds sample `s` of pixel (x, y) of the tile (tile-relative coordinates).
    void add(int x, int y, uint32_t s, Color L) {
        double *p = &m_sums[(size_t(y) * m_w + x) * Stride + (s & 1) * Half];
        for (int k = 0; k < 3; ++k) p[k] += L[k], p[3 + k] += double(L[k]) * L[k];
        p[6] += 1;
    }
    /// The sum over the tile's pixels and channels of the estimated var / (mean + 0.01)^2 of
    /// each pixel's mean; `count` receives the pixel-channels that entered it.
    double relmse_sum(uint64_t &count) const;
    std::vector<double> &sums() { return m_sums; }
    const std::vector<double> &sums() const { return m_sums; }

private:
    static constexpr int Half = 7, Stride = 2 * Half;
    int m_w;
    std::vector<double> m_sums;
};

} // namespace radiant
