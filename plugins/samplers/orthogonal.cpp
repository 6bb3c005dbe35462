// Orthogonal-array samples (Mitsuba 3 `orthogonal`; Jarosz et al. 2019, "Orthogonal Array
// Sampling for Monte Carlo Rendering"): the pixel's N = p^2 samples (p prime) are the rows of
// Bose's orthogonal array of strength 2, whose column j is dimension j. Any two of its first
// p + 1 dimensions are stratified together on the p x p grid, and each dimension alone in N
// strata (each cell's p samples spread over its p substrata, as in multi-jittering). A 2D draw
// is two consecutive dimensions. The rows' order is shuffled per pixel and round, the strata
// per dimension. As in Mitsuba, sample_count is rounded up to the square of a prime (with a
// warning); strengths other than 2 (Bush's construction) are not supported yet.
#include "radiant/logging.h"
#include "radiant/plugin.h"
#include "stratification.h"

namespace radiant {

class Orthogonal final : public PatternSampler {
public:
    explicit Orthogonal(const Properties &props) : PatternSampler(props) {
        if (props.get_int("strength", 2) != 2)
            throw props.error("strength", "orthogonal: strengths other than 2 are not supported "
                                          "yet");
        m_p = 2;
        while (m_p * m_p < m_sample_count || !is_prime(m_p)) ++m_p;
        if (m_p * m_p != m_sample_count) {
            warn("{}: orthogonal: sample_count {} is not the square of a prime; rounded up to {}",
                 props.location().str(), m_sample_count, m_p * m_p);
            m_sample_count = m_p * m_p;
        }
    }

    std::unique_ptr<Sampler> clone() const override { return std::make_unique<Orthogonal>(*this); }

    /// Column j (the dimension) of the shuffled row, in its stratum and substratum.
    float next_1d() override {
        uint32_t pattern = next_pattern(), j = m_dim - 1;
        // Rows beyond the array's p^2 (a larger set_sample_count) wrap onto it: each row stays
        // a uniform pick, so the estimate stays unbiased.
        uint32_t n = m_p * m_p;
        uint32_t row_seed =
            uint32_t(mix64(m_pixel ^ (uint64_t(m_round) << 32) ^ 0x7f4a7c15u) >> 32);
        uint32_t i = permute(m_index % n, n, row_seed);
        uint32_t a0 = i / m_p, a1 = i % m_p, a_j, a_k;
        if (j < 2) {
            a_j = j == 0 ? a0 : a1, a_k = j == 0 ? a1 : a0;
        } else {
            // Bose: column j is a0 + (j - 1) a1 mod p; the substratum comes from the paired
            // column k = j -+ 1, which with column j determines the row.
            uint32_t k = j % 2 ? j - 1 : j + 1;
            a_j = (a0 + (j - 1) % m_p * a1) % m_p, a_k = (a0 + (k - 1) % m_p * a1) % m_p;
        }
        uint32_t stratum = permute(a_j, m_p, pattern * 0x51633e2du),
                 sub = permute(a_k, m_p, pattern * 0x68bc21ebu);
        return below_one((float(stratum) + (float(sub) + jitter(0)) / float(m_p)) / float(m_p));
    }

    /// Two consecutive dimensions.
    Point2f next_2d() override {
        float x = next_1d();
        return {x, next_1d()};
    }

private:
    static bool is_prime(uint32_t x) {
        for (uint32_t d = 2; d * d <= x; ++d)
            if (x % d == 0) return false;
        return x >= 2;
    }

    uint32_t m_p = 2;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::Orthogonal, "Orthogonal-array samples (Bose, strength 2)")
