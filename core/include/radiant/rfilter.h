// Reconstruction filter interface: separable, evaluated per axis.
#pragma once

#include "radiant/object.h"

namespace radiant {

class ReconstructionFilter : public Object {
public:
    static constexpr PluginKind Kind = PluginKind::Filter;
    PluginKind kind() const override { return Kind; }

    /// Half-width of the support in pixels.
    float radius() const { return m_radius; }
    /// The 1D filter weight at offset `x` from a pixel centre.
    virtual float eval(float x) const = 0;
    /// True when eval is 1 at every offset within the radius (the box): the film then spends no
    /// call on the weights.
    bool is_constant() const { return m_constant; }

protected:
    float m_radius = 0.5f;
    bool m_constant = false;
};

} // namespace radiant
