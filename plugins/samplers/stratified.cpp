// Stratified samples (Mitsuba 3 `stratified`): in each dimension the pixel's sample_count
// samples fall one per stratum, 1/N wide for a 1D draw and a cell of a sqrt(N) x sqrt(N) grid
// for a 2D one, in an order shuffled per pixel and dimension, jittered within the stratum.
// As in Mitsuba, sample_count is rounded up to a square (with a warning).
#include "radiant/logging.h"
#include "radiant/plugin.h"
#include "stratification.h"

#include <cmath>

namespace radiant {

class Stratified final : public PatternSampler {
public:
    explicit Stratified(const Properties &props) : PatternSampler(props) {
        uint32_t res = grid(m_sample_count);
        if (res * res != m_sample_count) {
            warn("{}: stratified: sample_count {} is not a square; rounded up to {}",
                 props.location().str(), m_sample_count, res * res);
            m_sample_count = res * res;
        }
    }

    std::unique_ptr<Sampler> clone() const override { return std::make_unique<Stratified>(*this); }

    /// Cell permute(index) of the grid (a set_sample_count that is not a square leaves some
    /// cells empty; each sample's cell is still uniform over all of them), jittered.
    Point2f next_2d() override {
        uint32_t res = grid(m_sample_count);
        uint32_t p = permute(m_index, res * res, next_pattern());
        return {below_one((float(p % res) + jitter(0)) / float(res)),
                below_one((float(p / res) + jitter(1)) / float(res))};
    }

private:
    /// The side of the smallest square grid with at least n cells.
    static uint32_t grid(uint32_t n) {
        auto r = uint32_t(std::sqrt(double(n)));
        while (r * r < n) ++r;
        return r;
    }
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::Stratified, "Stratified samples, one per stratum and dimension")
