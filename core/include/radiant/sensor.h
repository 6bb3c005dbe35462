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

class Medium;

class Sensor : public Object {
public:
    static constexpr PluginKind Kind = PluginKind::Sensor;
    PluginKind kind() const override { return Kind; }

    /// Takes the nested film, sampler and medium, or creates the defaults (hdrfilm,
    /// independent, no medium).
    explicit Sensor(const Properties &props);

    /// A ray through `film_pos` in [0,1]^2 (x right, y down) with an aperture sample; returns
    /// the ray and its importance weight.
    virtual std::pair<Ray, Color> sample_ray(Point2f film_pos, Point2f aperture) const = 0;

    Film &film() const { return *m_film; }
    Sampler &sampler() const { return *m_sampler; }
    /// The medium the sensor sits in (null: vacuum).
    const Medium *medium() const { return m_medium.get(); }

protected:
    std::shared_ptr<Film> m_film;
    std::shared_ptr<Sampler> m_sampler;
    std::shared_ptr<Medium> m_medium;
};

} // namespace radiant
