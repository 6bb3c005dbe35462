// Bump mapping (Mitsuba 3 `bumpmap`): a height texture tilts the shading normal of a nested BSDF.
#include "common/perturbed_frame.h"
#include "radiant/plugin.h"
#include "radiant/texture.h"

namespace radiant {

class BumpMap final : public PerturbedFrameBSDF {
public:
    explicit BumpMap(const Properties &props) : PerturbedFrameBSDF(props) {
        auto textures = props.take_objects(PluginKind::Texture);
        if (textures.size() != 1)
            throw props.error("", "bumpmap takes exactly one nested <texture> (the height)");
        m_height = std::static_pointer_cast<Texture>(textures[0]);
        m_scale = props.get_float("scale", 1.f);
    }

protected:
    /// Mitsuba's construction: the tangents get the height's uv gradient as their normal
    /// component (the derivative of the base normal is neglected, so constant offsets of the
    /// height change nothing), the new normal is their cross product turned towards the
    /// geometric normal. Mitsuba 3.9.1 orthogonalises the world-space dp/du's components
    /// against the new normal's shading-frame ones (measured: a frame turned 45 degrees about
    /// the normal turns the lobe of an anisotropic nested BSDF 90 degrees); the tangent below
    /// is that vector, so that anisotropic nested BSDFs match.
    Perturbation perturbation(const SurfaceInteraction &si) const override {
        Vector2f grad = m_height->eval_1_grad(si) * m_scale;
        Vector3f n = si.sh_frame.n;
        Vector3f dp_du = si.dp_du + n * (grad.x - dot(n, si.dp_du));
        Vector3f dp_dv = si.dp_dv + n * (grad.y - dot(n, si.dp_dv));
        Vector3f bumped = cross(dp_du, dp_dv);
        if (dot(si.n, bumped) < 0) bumped = -bumped;
        return {si.to_local(bumped), si.to_world(si.dp_du)};
    }

private:
    std::shared_ptr<Texture> m_height;
    float m_scale;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::BumpMap,
                      "Bump map adapter: a height texture perturbs a nested BSDF's normal")
