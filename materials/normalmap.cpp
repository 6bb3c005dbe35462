// Normal mapping (Mitsuba 3 `normalmap`): an RGB texture gives the shading normal of a nested
// BSDF in the tangent space of the surface's own shading frame.
#include "common/perturbed_frame.h"
#include "radiant/plugin.h"
#include "radiant/texture.h"

namespace radiant {

class NormalMap final : public PerturbedFrameBSDF {
public:
    explicit NormalMap(const Properties &props) : PerturbedFrameBSDF(props) {
        m_normalmap = props.get_texture("normalmap");
    }

protected:
    /// The texel encodes the normal as (n + 1) / 2 per channel; the texture should be read raw
    /// (bitmap `raw` = true), as Mitsuba's documentation says. Unlike `bumpmap`, Mitsuba does not
    /// turn the result towards the geometric normal. Its first axis follows the unperturbed
    /// shading tangent (Mitsuba 3.9.1, measured: dp/du changes nothing once the frame is given).
    Perturbation perturbation(const SurfaceInteraction &si) const override {
        Color c = m_normalmap->eval(si);
#ifdef RADIANT_TEST_FLIP_GREEN
        // Built only into the test plugin `normalmap_flipgreen`: the green channel read as the
        // other tangent-space convention (y down), a deliberate error for the reference tests.
        c.g = 1 - c.g;
#endif
        return {Vector3f(2 * c.r - 1, 2 * c.g - 1, 2 * c.b - 1), si.sh_frame.s};
    }

private:
    std::shared_ptr<Texture> m_normalmap;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::NormalMap,
                      "Normal map adapter: an RGB texture sets a nested BSDF's normal")
