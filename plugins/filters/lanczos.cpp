// Lanczos reconstruction filter (Mitsuba 3 `lanczos`): sinc(x) windowed by sinc(x / lobes),
// radius `lobes` pixels (default 3). The sharpest of Mitsuba's filters, and the one that rings
// most around bright edges.
#include "radiant/plugin.h"
#include "radiant/rfilter.h"

#include <cmath>
#include <numbers>

namespace radiant {

class LanczosFilter final : public ReconstructionFilter {
public:
    explicit LanczosFilter(const Properties &props) {
        int64_t lobes = props.get_int("lobes", 3);
        // The film takes filters of radius up to 15 pixels.
        if (lobes < 1 || lobes > 15) throw props.error("lobes", "lobes must be in [1, 15]");
        m_radius = float(lobes);
    }
    /// sinc(x) sinc(x / lobes), 1 at 0 and 0 beyond the radius.
    float eval(float x) const override {
        x = std::abs(x);
        if (x > m_radius) return 0;
        if (x < 1e-6f) return 1;
        float a = std::numbers::pi_v<float> * x, b = a / m_radius;
        return std::sin(a) * std::sin(b) / (a * b);
    }
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::LanczosFilter, "Lanczos (windowed sinc) reconstruction filter")
