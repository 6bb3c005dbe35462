// Sampler interface. A sampler is a pure function of (seed, pixel, sample index, dimension):
// thread scheduling can never change an image.
#pragma once

#include "radiant/math.h"
#include "radiant/object.h"

#include <memory>

namespace radiant {

class Sampler : public Object {
public:
    static constexpr PluginKind Kind = PluginKind::Sampler;
    PluginKind kind() const override { return Kind; }

    /// Samples per pixel the scene asks for.
    uint32_t sample_count() const { return m_sample_count; }
    void set_sample_count(uint32_t n) { m_sample_count = n; }
    uint64_t seed() const { return m_seed; }
    void set_seed(uint64_t seed) { m_seed = seed; }

    /// An independent copy for one thread.
    virtual std::unique_ptr<Sampler> clone() const = 0;
    /// Restarts the sequence for sample `index` of pixel (x, y); resets the dimension to 0.
    virtual void start(uint32_t x, uint32_t y, uint32_t index) = 0;
    /// The next dimension, uniform in [0, 1).
    virtual float next_1d() = 0;
    /// The next two dimensions.
    virtual Point2f next_2d() {
        float a = next_1d();
        return {a, next_1d()};
    }

protected:
    uint32_t m_sample_count = 4;
    uint64_t m_seed = 0;
};

} // namespace radiant
