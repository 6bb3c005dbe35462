// The `to_uv` parameter of Mitsuba 3's `bitmap` and `checkerboard`: a 2D affine map applied to
// the surface's uv before the lookup. Shared by the texture plugins of this folder.
#pragma once

#include "radiant/properties.h"

namespace radiant {

class UvTransform {
public:
    /// Reads `to_uv` (identity when absent). Mitsuba keeps rows x, y and columns x, y,
    /// translation of the 4x4 transform, so a <translate> moves the pattern (and a 3x3
    /// <matrix> loses its last column, as there).
    explicit UvTransform(const Properties &props) {
        Matrix4 m = props.get_transform("to_uv", Transform()).matrix();
        for (int r = 0; r < 2; ++r)
            for (int c = 0; c < 3; ++c) m_m[r][c] = float(m.m[r][c == 2 ? 3 : c]);
    }

    /// The transformed uv.
    Point2f apply(Point2f uv) const {
        return {m_m[0][0] * uv.x + m_m[0][1] * uv.y + m_m[0][2],
                m_m[1][0] * uv.x + m_m[1][1] * uv.y + m_m[1][2]};
    }

    /// A gradient with respect to the transformed uv taken back to the surface's uv (the
    /// chain rule, J^T g, as Mitsuba's bitmap does: measured with a rotated to_uv).
    Vector2f pull_back(Vector2f g) const {
        return {m_m[0][0] * g.x + m_m[1][0] * g.y, m_m[0][1] * g.x + m_m[1][1] * g.y};
    }

private:
    float m_m[2][3];
};

} // namespace radiant
