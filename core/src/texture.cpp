#include "radiant/texture.h"

namespace radiant {

Vector2f Texture::eval_1_grad(const SurfaceInteraction &si) const {
    // Small against any texture's feature size in uv, large against float rounding of uv.
    constexpr float h = 1e-3f;
    SurfaceInteraction s = si;
    auto at = [&](float du, float dv) {
        s.uv = {si.uv.x + du, si.uv.y + dv};
        return eval_1(s);
    };
    return {(at(h, 0) - at(-h, 0)) / (2 * h), (at(0, h) - at(0, -h)) / (2 * h)};
}

} // namespace radiant
