// Procedural checkerboard (Mitsuba 3 `checkerboard`): color0 where the fractional parts of u and
// v are both at most 1/2 or both above it, color1 elsewhere, after the 2D affine `to_uv`.
#include "radiant/plugin.h"
#include "radiant/texture.h"
#include "uv_transform.h"

#include <cmath>

namespace radiant {

class Checkerboard final : public Texture {
public:
    explicit Checkerboard(const Properties &props) : m_to_uv(props) {
        m_color0 = props.get_texture("color0", Color(0.4f));
        m_color1 = props.get_texture("color1", Color(0.2f));
    }

    Color eval(const SurfaceInteraction &si) const override { return pick(si).eval(si); }

    /// The pattern read as a float (a roughness, a weight) has the two colours swapped: Mitsuba
    /// 3.9.1's eval_1 does so (measured: color1 where eval gives color0), and scenes that texture
    /// a float with a checkerboard render as there only with the same choice.
    float eval_1(const SurfaceInteraction &si) const override { return pick(si, true).eval_1(si); }

    /// The pattern is piecewise constant: only the nested textures vary.
    Vector2f eval_1_grad(const SurfaceInteraction &si) const override {
        return pick(si, true).eval_1_grad(si);
    }

    Color mean() const override { return (m_color0->mean() + m_color1->mean()) * 0.5f; }

    std::optional<Color> maximum() const override {
        auto a = m_color0->maximum(), b = m_color1->maximum();
        if (!a || !b) return std::nullopt;
        return Color(std::max(a->r, b->r), std::max(a->g, b->g), std::max(a->b, b->b));
    }

private:
    /// The texture of the square `si` lies in; `swapped` exchanges the two.
    const Texture &pick(const SurfaceInteraction &si, bool swapped = false) const {
        Point2f uv = m_to_uv.apply(si.uv);
        bool hu = uv.x - std::floor(uv.x) > 0.5f, hv = uv.y - std::floor(uv.y) > 0.5f;
        return (hu == hv) != swapped ? *m_color0 : *m_color1;
    }

    UvTransform m_to_uv;
    std::shared_ptr<Texture> m_color0, m_color1;
};

} // namespace radiant

RADIANT_EXPORT_PLUGIN(radiant::Checkerboard, "Two-colour checkerboard in uv")
