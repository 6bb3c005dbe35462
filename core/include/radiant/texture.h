// Texture interface: a colour that varies over a surface.
#pragma once

#include "radiant/color.h"
#include "radiant/interaction.h"
#include "radiant/object.h"

#include <optional>

namespace radiant {

/// What `Texture::resolution` returns.
struct TextureResolution {
    /// Texels across and down.
    int width = 1;
    int height = 1;
};

class Texture : public Object {
public:
    static constexpr PluginKind Kind = PluginKind::Texture;
    PluginKind kind() const override { return Kind; }

    /// The colour at the surface point (uses `si.uv`).
    virtual Color eval(const SurfaceInteraction &si) const = 0;
    /// The average over the texture's domain (for power estimates and albedo guesses).
    virtual Color mean() const = 0;
    /// A scalar value (roughness, weight, opacity, height): the colour's luminance, which is
    /// the value itself for grey textures.
    virtual float eval_1(const SurfaceInteraction &si) const { return eval(si).luminance(); }
    /// Gradient of `eval_1` with respect to (u, v), for bump mapping. The default takes
    /// central differences; textures with a closed form override it.
    virtual Vector2f eval_1_grad(const SurfaceInteraction &si) const;
    /// The largest value of each channel over the domain, where the texture knows it before
    /// rendering (Mitsuba 0.6's energy-conservation checks need it); empty otherwise.
    virtual std::optional<Color> maximum() const { return std::nullopt; }
    /// Width and height in texels of a bitmap-backed texture, (1, 1) otherwise, as Mitsuba's
    /// Texture::resolution (the `projector` emitter takes its aspect ratio from it).
    virtual TextureResolution resolution() const { return {1, 1}; }
};

/// A uniform colour; what plain values of texture parameters become.
class ConstantTexture final : public Texture {
public:
    explicit ConstantTexture(Color c) : m_value(c) {}
    Color eval(const SurfaceInteraction &) const override { return m_value; }
    Color mean() const override { return m_value; }
    std::optional<Color> maximum() const override { return m_value; }
    Vector2f eval_1_grad(const SurfaceInteraction &) const override { return {0, 0}; }

private:
    Color m_value;
};

} // namespace radiant
