// Low-discrepancy samples (Mitsuba 3 `ldsampler`; Kollig and Keller 2002): every 2D draw takes
// the pixel's N points of the (0, 2)-sequence (van der Corput in x, Sobol's second dimension
// in y) and every 1D draw the van der Corput sequence, each in an order shuffled and with a
// random digital scramble (an XOR of the bits) chosen per pixel and dimension. For N a power
// of four the points form a (0, 2)-net: one per 1/N stratum in x and in y and one per
// elementary interval of area 1/N; the scramble keeps each point uniform, so any N is
// unbiased. As in Mitsuba, sample_count is rounded up to a power of four (with a warning); it
// takes no jitter.
#include "radiant/logging.h"
#include "radiant/plugin.h"
#include "stratification.h"

namespace radiant {

class LowDiscrepancy final : public PatternSampler {
public:
    explicit LowDiscrepancy(const Properties &props) : PatternSampler(props, false) {
        uint32_t res = 2;
        while (res * res < m_sample_count) res *= 2;
        if (res * res != m_sample_count) {
            warn("{}: ldsampler: sample_count {} is not a power of four; rounded up to {}",
                 props.location().str(), m_sample_count, res * res);
            m_sample_count = res * res;
        }
    }

    std::unique_ptr<Sampler> clone() const override {
        return std::make_unique<LowDiscrepancy>(*this);
    }

    /// The scrambled van der Corput point of the shuffled index.
    float next_1d() override {
        uint32_t pattern = next_pattern();
        uint32_t i = permute(m_index, m_sample_count, pattern);
        return to_float(van_der_corput(i) ^ scramble(pattern, 0));
    }

    /// The scrambled (0, 2)-sequence point of the shuffled index.
    Point2f next_2d() override {
        uint32_t pattern = next_pattern();
        uint32_t i = permute(m_index, m_sample_count, pattern);
        return {to_float(van_der_corput(i) ^ scramble(pattern, 0)),
                to_float(sobol_2(i) ^ scramble(pattern, 1))};
    }

private:
    /// The base-2 radical inverse of i as 32 fraction bits: i's bits mirrored.
    static uint32_t van_der_corput(uint32_t i) {
        i = (i << 16) | (i >> 16);
        i = ((i & 0x00ff00ffu) << 8) | ((i & 0xff00ff00u) >> 8);
        i = ((i & 0x0f0f0f0fu) << 4) | ((i & 0xf0f0f0f0u) >> 4);
        i = ((i & 0x33333333u) << 2) | ((i & 0xccccccccu) >> 2);
        return ((i & 0x55555555u) << 1) | ((i & 0xaaaaaaaau) >> 1);
    }
    /// Sobol's second dimension as 32 fraction bits: its generator matrix is Pascal's triangle
    /// mod 2, whose column k is the previous one XOR itself shifted right.
    static uint32_t sobol_2(uint32_t i) {
        uint32_t r = 0;
        for (uint32_t v = 1u << 31; i; i >>= 1, v ^= v >> 1)
            if (i & 1) r ^= v;
        return r;
    }
    /// The scramble of `axis` for a dimension's pattern seed.
    static uint32_t scramble(uint32_t pattern, uint32_t axis) {
        return uint32_t(mix64(uint64_t(pattern) << 1 | axis) >> 32);
    }
    /// 32 fraction bits as a float in [0, 1) (the top 24, exactly representable).
    static float to_float(uint32_t bits) { return float(bits >> 8) * 0x1p-24f; }
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::LowDiscrepancy, "Scrambled (0, 2)-sequence samples (Kollig-Keller)")
