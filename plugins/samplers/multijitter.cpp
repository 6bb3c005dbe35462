// Correlated multi-jittered samples (Mitsuba 3 `multijitter`; Kensler 2013): a 2D draw puts
// the pixel's N = m x n samples one per cell of an m x n grid and, at once, one per 1/N-wide
// column and row (an N-rooks pattern), by shuffling the canonical multi-jittered arrangement's
// columns and rows with permutations shared by all cells (Kensler's correlation, which
// spreads the samples further); 1D draws fall one per 1/N stratum. Per pixel and dimension
// the pattern is shuffled anew. As in Mitsuba, sample_count is rounded up to m x n, m and n
// as close to square as it allows (with a warning).
#include "radiant/logging.h"
#include "radiant/plugin.h"
#include "stratification.h"

#include <cmath>

namespace radiant {

class Multijitter final : public PatternSampler {
public:
    explicit Multijitter(const Properties &props) : PatternSampler(props) {
        auto [m, n] = grid(m_sample_count);
        if (m * n != m_sample_count) {
            warn("{}: multijitter: sample_count {} rounded up to {} x {} = {}",
                 props.location().str(), m_sample_count, m, n, m * n);
            m_sample_count = m * n;
        }
    }

    std::unique_ptr<Sampler> clone() const override { return std::make_unique<Multijitter>(*this); }

    /// Kensler's correlated multi-jittered point of the shuffled sample index.
    Point2f next_2d() override {
        auto [m, n] = grid(m_sample_count);
        uint32_t pattern = next_pattern();
        uint32_t s = permute(m_index, m * n, pattern * 0x51633e2du);
        uint32_t sx = permute(s % m, m, pattern * 0xa511e9b3u),
                 sy = permute(s / m, n, pattern * 0x63d83595u);
        float x = (float(s % m) + (float(sy) + jitter(0)) / float(n)) / float(m);
        float y = (float(s / m) + (float(sx) + jitter(1)) / float(m)) / float(n);
        return {below_one(x), below_one(y)};
    }

private:
    /// Columns m and rows n, m = floor(sqrt(count)) and n the fewest rows that hold count.
    static std::pair<uint32_t, uint32_t> grid(uint32_t count) {
        auto m = uint32_t(std::sqrt(double(count)));
        while ((m + 1) * (m + 1) <= count) ++m;
        while (m * m > count) --m;
        return {m, (count + m - 1) / m};
    }
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::Multijitter, "Correlated multi-jittered samples (Kensler 2013)")
