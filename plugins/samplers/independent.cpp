// Independent uniform random numbers (Mitsuba 3 `independent`). Each number is a hash of
// (seed, pixel, sample index, dimension), so images never depend on thread scheduling.
#include "radiant/plugin.h"
#include "radiant/sampler.h"

namespace radiant {

class Independent final : public Sampler {
public:
    explicit Independent(const Properties &props) {
        int64_t n = props.get_int("sample_count", 4);
        if (n < 1) throw props.error("sample_count", "sample_count must be at least 1");
        int64_t seed = props.get_int<int64_t>("seed", 0);
        m_sample_count = uint32_t(n);
        m_seed = uint64_t(seed);
    }

    std::unique_ptr<Sampler> clone() const override { return std::make_unique<Independent>(*this); }

    void start(uint32_t x, uint32_t y, uint32_t index) override {
        m_key = mix(mix(mix(m_seed ^ 0x9e3779b97f4a7c15ull) ^ (uint64_t(x) << 32 | y)) ^ index);
        m_dim = 0;
    }

    float next_1d() override {
        uint64_t h = mix(m_key ^ (0xd1b54a32d192ed03ull * ++m_dim));
        // The top 24 bits give a float in [0, 1) with every value exactly representable.
        return float(h >> 40) * 0x1p-24f;
    }

    /// Two numbers in one call, in next_1d's order (the base class makes two virtual calls).
    Point2f next_2d() override {
        float a = next_1d();
        return {a, next_1d()};
    }

private:
    /// SplitMix64's finalizer: a bijective 64-bit mix with good avalanche.
    static uint64_t mix(uint64_t z) {
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }

    uint64_t m_key = 0;
    uint64_t m_dim = 0;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::Independent, "Independent uniform random samples")
