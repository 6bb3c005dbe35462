// Tent reconstruction filter (Mitsuba 3 `tent`).
#include "radiant/plugin.h"
#include "radiant/rfilter.h"

#include <algorithm>
#include <cmath>

namespace radiant {

class TentFilter final : public ReconstructionFilter {
public:
    explicit TentFilter(const Properties &props) {
        m_radius = props.get_float("radius", 1.f);
        if (!(m_radius > 0)) throw props.error("radius", "radius must be positive");
    }
    float eval(float x) const override { return std::max(0.f, 1.f - std::abs(x) / m_radius); }
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::TentFilter, "Tent (triangle) reconstruction filter")
