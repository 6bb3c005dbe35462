// Shared by the stratified samplers (`stratified`, `multijitter`, `ldsampler`): hashing of (seed,
// pixel, sample index, dimension) and Kensler's hashed permutation. Every number a sampler returns
// is a function of those four values only, so images never depend on thread scheduling.
#pragma once

#include "radiant/properties.h"
#include "radiant/sampler.h"

#include <algorithm>
#include <cstdint>

namespace radiant {

/// SplitMix64's finalizer: a bijective 64-bit mix with good avalanche.
inline uint64_t mix64(uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

/// A float in [0, 1) from the top 24 bits of a hash (every value exactly representable).
inline float hash_to_float(uint64_t h) {
    return float(h >> 40) * 0x1p-24f;
}

/// `x` kept below 1: (stratum + jitter) / N rounds to 1 in float for the last stratum when N
/// is large and the jitter close to 1, and samplers must return values in [0, 1).
inline float below_one(float x) {
    return std::min(x, 0x1.fffffep-1f);
}

/// Element `i` of a pseudo-random permutation of [0, n) chosen by `seed` (Kensler 2013,
/// "Correlated Multi-Jittered Sampling": a hash over the next power of two, cycle-walked
/// until it lands below n, which keeps it a bijection of [0, n)).
inline uint32_t permute(uint32_t i, uint32_t n, uint32_t seed) {
    uint32_t w = n - 1;
    w |= w >> 1, w |= w >> 2, w |= w >> 4, w |= w >> 8, w |= w >> 16;
    do {
        i ^= seed;
        i *= 0xe170893d;
        i ^= seed >> 16;
        i ^= (i & w) >> 4;
        i ^= seed >> 8;
        i *= 0x0929eb3f;
        i ^= seed >> 23;
        i ^= (i & w) >> 1;
        i *= 1 | seed >> 27;
        i *= 0x6935fa69;
        i ^= (i & w) >> 11;
        i *= 0x74dcb303;
        i ^= (i & w) >> 2;
        i *= 0x9e501cc3;
        i ^= (i & w) >> 2;
        i *= 0xc860a3df;
        i &= w;
        i ^= i >> 5;
    } while (i >= n);
    return (i + seed) % n;
}

/// The state both stratified samplers keep: sample `index` of a pixel is sample `index % N` of
/// round `index / N` of the pixel's N-sample pattern (N = sample_count), and each call draws
/// its pattern from a permutation seeded by (seed, pixel, round, dimension).
class PatternSampler : public Sampler {
public:
    /// Reads sample_count (default 4), seed (0) and, where Mitsuba's sampler has it
    /// (`has_jitter`), jitter (true).
    explicit PatternSampler(const Properties &props, bool has_jitter = true) {
        int64_t n = props.get_int("sample_count", 4);
        if (n < 1) throw props.error("sample_count", "sample_count must be at least 1");
        m_sample_count = uint32_t(n);
        m_seed = uint64_t(props.get_int<int64_t>("seed", 0));
        m_jitter = has_jitter && props.get_bool("jitter", true);
    }

    /// Restarts at sample `index` of pixel (x, y), dimension 0.
    void start(uint32_t x, uint32_t y, uint32_t index) override {
        m_pixel = mix64(mix64(m_seed ^ 0x2545f4914f6cdd1dull) ^ (uint64_t(x) << 32 | y));
        m_index = index % m_sample_count;
        m_round = index / m_sample_count;
        m_sample = mix64(m_pixel ^ index);
        m_dim = 0;
    }

    /// Stratum permute(index) of the N strata of [0, 1), jittered within it.
    float next_1d() override {
        uint32_t p = permute(m_index, m_sample_count, next_pattern());
        return below_one((float(p) + jitter(0)) / float(m_sample_count));
    }

protected:
    /// The permutation seed of the current dimension (the same for every sample of the
    /// pixel's round), and then the next dimension.
    uint32_t next_pattern() {
#ifdef RADIANT_TEST_REUSE_DIMENSION
        // A deliberate error for the tests (a `_reusedim` build): every draw reuses the first
        // dimension's pattern and jitter.
        m_dim = 0;
#endif
        return uint32_t(mix64(m_pixel ^ (uint64_t(m_round) << 32 | ++m_dim)) >> 32);
    }
    /// A jitter in [0, 1) for `axis` of the current dimension of this sample (0.5 without
    /// jitter).
    float jitter(uint32_t axis) const {
        if (!m_jitter) return 0.5f;
        return hash_to_float(
            mix64(m_sample ^ (0xd1b54a32d192ed03ull * (uint64_t(m_dim) * 4 + axis))));
    }

    bool m_jitter = true;
    uint64_t m_pixel = 0, m_sample = 0;
    uint32_t m_index = 0, m_round = 0, m_dim = 0;
};

} // namespace radiant
