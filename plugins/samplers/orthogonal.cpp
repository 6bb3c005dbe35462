// Orthogonal-array samples (Mitsuba 3 `orthogonal`; Jarosz et al. 2019, "Orthogonal Array
// Sampling for Monte Carlo Rendering"): the pixel's N = p^2 samples (p prime) are the rows of
// Bose's orthogonal array of strength 2, whose column j is dimension j. Any two of its first
// p + 1 dimensions are stratified together on the p x p grid, and each dimension alone in N
// strata (each cell's p samples spread over its p substrata, as in multi-jittering). A 2D draw
// is two consecutive dimensions. The rows' order is shuffled per pixel and round, the strata
// per dimension. As in Mitsuba, sample_count is rounded up to the square of a prime (with a
// warning). Other strengths t use Bush's construction: row i's base-p digits are the
// coefficients of a polynomial of degree < t, column j is its value at j mod p, so any t of the
// first p dimensions are stratified together on the p^t grid, and each alone in p^t strata.
// There sample_count is rounded up to p^t, a whole array per pixel (Mitsuba keeps p^2 rows of
// the p^t array, which loses the strength-t stratification).
#include "radiant/logging.h"
#include "radiant/plugin.h"
#include "stratification.h"

namespace radiant {

class Orthogonal final : public PatternSampler {
public:
    explicit Orthogonal(const Properties &props) : PatternSampler(props) {
        int64_t strength = props.get_int("strength", 2);
        if (strength < 1 || strength > 24)
            throw props.error("strength", "strength must be in [1, 24]");
        m_strength = uint32_t(strength);
        for (m_p = 2;; ++m_p) {
            if (!is_prime(m_p)) continue;
            uint64_t n = 1;
            for (uint32_t k = 0; k < m_strength; ++k) n *= m_p;
            if (n > (uint64_t(1) << 24))
                throw props.error("sample_count",
                                  fmt::format("an array of strength {} with at "
                                              "least {} rows exceeds 2^24 samples a pixel",
                                              m_strength, m_sample_count));
            if (n >= m_sample_count) {
                m_rows = uint32_t(n);
                break;
            }
        }
        if (m_rows != m_sample_count) {
            warn("{}: orthogonal: sample_count {} is not p^{} for a prime p; rounded up to {}",
                 props.location().str(), m_sample_count, m_strength, m_rows);
            m_sample_count = m_rows;
        }
    }

    std::unique_ptr<Sampler> clone() const override { return std::make_unique<Orthogonal>(*this); }

    /// Column j (the dimension) of the shuffled row, in its stratum and substratum.
    float next_1d() override {
        uint32_t pattern = next_pattern(), j = m_dim - 1;
        // Rows beyond the array's (a larger set_sample_count) wrap onto it: each row stays a
        // uniform pick, so the estimate stays unbiased.
        uint32_t row_seed =
            uint32_t(mix64(m_pixel ^ (uint64_t(m_round) << 32) ^ 0x7f4a7c15u) >> 32);
        uint32_t i = permute(m_index % m_rows, m_rows, row_seed);
        if (m_strength != 2) return bush(i, j, pattern);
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
    /// Bush: the stratum is row i's polynomial at j mod p; the other digits of i, which with
    /// it determine the row, give the substratum among the p^(t-1) rows of that stratum.
    float bush(uint32_t i, uint32_t j, uint32_t pattern) const {
        const uint32_t x = j % m_p, sub_count = m_rows / m_p;
        uint32_t digits[24];
        for (uint32_t k = 0, rest = i; k < m_strength; ++k, rest /= m_p) digits[k] = rest % m_p;
        // Horner's rule from the leading coefficient, mod p.
        uint64_t value = 0;
        for (uint32_t k = m_strength; k-- > 0;) value = (value * x + digits[k]) % m_p;
        uint32_t stratum = permute(uint32_t(value), m_p, pattern * 0x51633e2du),
                 sub = permute((i / m_p) % sub_count, sub_count, pattern * 0x68bc21ebu);
        return below_one((float(stratum) + (float(sub) + jitter(0)) / float(sub_count)) /
                         float(m_p));
    }

    static bool is_prime(uint32_t x) {
        for (uint32_t d = 2; d * d <= x; ++d)
            if (x % d == 0) return false;
        return x >= 2;
    }

    uint32_t m_p = 2, m_strength = 2, m_rows = 4;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::Orthogonal,
                      "Orthogonal-array samples (Bose for strength 2, Bush otherwise)")
