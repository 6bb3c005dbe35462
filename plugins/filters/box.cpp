// Box reconstruction filter (Mitsuba 3 `box`): each sample lands in the one pixel it falls in.
#include "radiant/plugin.h"
#include "radiant/rfilter.h"

#include <cmath>

namespace radiant {

class BoxFilter final : public ReconstructionFilter {
public:
    explicit BoxFilter(const Properties &) {
        m_radius = 0.5f;
        m_constant = true; // eval is 1 for every |x| <= radius
    }
    float eval(float x) const override { return std::abs(x) <= 0.5f ? 1.f : 0.f; }
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::BoxFilter, "Box reconstruction filter")
