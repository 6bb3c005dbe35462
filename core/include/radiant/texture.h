// Texture interface: a colour that varies over a surface.
#pragma once

#include "radiant/color.h"
#include "radiant/interaction.h"
#include "radiant/object.h"

namespace radiant {

class Texture : public Object {
public:
    static constexpr PluginKind Kind = PluginKind::Texture;
    PluginKind kind() const override { return Kind; }

    /// The colour at the surface point (uses `si.uv`).
    virtual Color eval(const SurfaceInteraction &si) const = 0;
    /// The average over the texture's domain (for power estimates and albedo guesses).
    virtual Color mean() const = 0;
};

/// A uniform colour; what plain values of texture parameters become.
class ConstantTexture final : public Texture {
public:
    explicit ConstantTexture(Color c) : m_value(c) {}
    Color eval(const SurfaceInteraction &) const override { return m_value; }
    Color mean() const override { return m_value; }

private:
    Color m_value;
};

} // namespace radiant
