// Sensor interface: turns a film position into a ray. Owns the film and the sampler.
#pragma once

#include "radiant/color.h"
#include "radiant/film.h"
#include "radiant/object.h"
#include "radiant/properties.h"
#include "radiant/ray.h"
#include "radiant/sampler.h"

#include <memory>
#include <utility>

namespace radiant {

class Sensor : public Object {
public:
    static constexpr PluginKind Kind = PluginKind::Sensor;
    PluginKind kind() const override { return Kind; }

    /// Takes the nested film and sampler, or creates the defaults (hdrfilm, independent).
    explicit Sensor(const Properties &props);

    /// A ray through `film_pos` in [0,1]^2 (x right, y down) with an aperture sample; returns
    /// the ray and its importance weight.
    virtual std::pair<Ray, Color> sample_ray(Point2f film_pos, Point2f aperture) const = 0;

    Film &film() const { return *m_film; }
    Sampler &sampler() const { return *m_sampler; }

protected:
    std::shared_ptr<Film> m_film;
    std::shared_ptr<Sampler> m_sampler;
};

} // namespace radiant
