// Catmull-Rom reconstruction filter (Mitsuba 3 `catmullrom`): the Mitchell-Netravali cubic
// with B = 0 and C = 1/2, which interpolates (weight 1 at 0, 0 at every other integer), radius
// 2 pixels. It takes no parameters.
#include "mitchell_netravali.h"
#include "radiant/plugin.h"
#include "radiant/rfilter.h"

namespace radiant {

class CatmullRomFilter final : public ReconstructionFilter {
public:
    explicit CatmullRomFilter(const Properties &) { m_radius = 2; }
    /// The Catmull-Rom spline's weight at offset `x`.
    float eval(float x) const override { return mitchell_netravali(x, 0.f, 0.5f); }
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::CatmullRomFilter, "Catmull-Rom reconstruction filter")
