// Sensor interface: turns a film position into a ray. Owns the film and the sampler.
#pragma once

#include "radiant/color.h"
#include "radiant/film.h"
#include "radiant/interaction.h"
#include "radiant/object.h"
#include "radiant/properties.h"
#include "radiant/ray.h"
#include "radiant/sampler.h"

#include <memory>

namespace radiant {

class Medium;
class Scene;
class Shape;

/// A point of the sensor seen from a scene point (light tracing connects each vertex of a
/// light path to the sensor through it).
struct SensorDirectionSample {
    /// Where the connection lands on the film: [0,1]^2, x right, y down, as `sample_ray` takes.
    Point2f film_pos;
    /// The point on the sensor (the pinhole, a point of the lens or of the orthographic plane).
    Point3f p;
    /// Unit direction from the reference point towards `p`, and the distance to it.
    Vector3f d;
    float dist = 0;
};

/// What `Sensor::sample_direction` returns.
struct WeightedSensorDirectionSample {
    SensorDirectionSample ds;
    /// The importance weight, importance/pdf of the lens sample: a path arriving at the
    /// reference point with throughput beta adds beta * f * weight at `ds.film_pos` (units as
    /// `Sensor::sample_direction` says); zero where the point is outside the view.
    Color weight;
};

/// What `Sensor::sample_ray` returns.
struct SensorRaySample {
    Ray ray;
    /// The importance weight, importance/pdf of the ray, by which the radiance it brings back
    /// is scaled (1 for the built-in sensors, which sample rays by their importance).
    Color weight;
};

class Sensor : public Object {
public:
    static constexpr PluginKind Kind = PluginKind::Sensor;
    PluginKind kind() const override { return Kind; }

    /// Takes the nested film, sampler and medium, or creates the defaults (hdrfilm,
    /// independent, no medium).
    explicit Sensor(const Properties &props);

    /// A ray through `film_pos` in [0,1]^2 (x right, y down) with an aperture sample; returns
    /// the ray and its importance weight.
    virtual SensorRaySample sample_ray(Point2f film_pos, Point2f aperture) const = 0;

    /// Connects `ref` to the sensor with a lens sample `u` (light tracing). Returns the sensor
    /// point and the importance weight: what a path arriving at `ref` with throughput beta
    /// adds to the image, beta * f(ref.wi, d) * weight, lands at `film_pos` in units where a
    /// pixel's value is (width * height / light paths) times the sum of what lands in it. The
    /// weight is zero where `ref` is outside the view (and for sensors that cannot be reached
    /// from a point, the default). Visibility is not tested.
    virtual WeightedSensorDirectionSample sample_direction(const SurfaceInteraction &ref,
                                                           Point2f u) const {
        return {{}, {}};
    }

    /// The shape a sensor is nested in (`irradiancemeter`), given by the scene loader before
    /// `set_scene`; not called for sensors at the top of the file.
    virtual void set_shape(const Shape *shape) {}
    /// Re-derives the projection for a film of `width` x `height` pixels: a `batch` sensor
    /// renders each of its sensors into a slice of its own film, a size their own films do not
    /// have. Sensors whose rays do not depend on the film's aspect ignore it (the default).
    virtual void set_film_aspect(int width, int height) {}
    /// Called once the scene is built, before rendering (`distant` reads its bounds); a sensor
    /// that cannot work in the scene (an irradiancemeter outside a shape) throws here.
    virtual void set_scene(const Scene &scene) {}

    /// The render target, which integrators write through a const sensor.
    Film &film() const { return *m_film; }
    /// The prototype sampler that renders clone; changing it (its sample count) needs a mutable
    /// sensor.
    const Sampler &sampler() const { return *m_sampler; }
    Sampler &sampler() { return *m_sampler; }
    /// The medium the sensor sits in (null: vacuum).
    const Medium *medium() const { return m_medium.get(); }

protected:
    std::shared_ptr<Film> m_film;
    std::shared_ptr<Sampler> m_sampler;
    std::shared_ptr<Medium> m_medium;
};

} // namespace radiant
