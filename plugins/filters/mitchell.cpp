// Mitchell-Netravali reconstruction filter (Mitsuba 3 `mitchell`): the separable cubic of
// parameters B and C (default 1/3 each, the paper's recommendation), radius 2 pixels. Its
// negative lobes sharpen; the film divides by the weight sum, as Mitsuba's does.
#include "mitchell_netravali.h"
#include "radiant/plugin.h"
#include "radiant/rfilter.h"

namespace radiant {

class MitchellFilter final : public ReconstructionFilter {
public:
    explicit MitchellFilter(const Properties &props) {
        m_b = props.get_float("B", 1.f / 3.f);
        m_c = props.get_float("C", 1.f / 3.f);
        if (!std::isfinite(m_b)) throw props.error("B", "B must be finite");
        if (!std::isfinite(m_c)) throw props.error("C", "C must be finite");
        m_radius = 2;
    }
    /// The cubic's weight at offset `x`.
    float eval(float x) const override { return mitchell_netravali(x, m_b, m_c); }

private:
    float m_b, m_c;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::MitchellFilter, "Mitchell-Netravali reconstruction filter")
