// Emitter interface. Direction sampling works towards a reference point (next-event
// estimation); ray sampling leaves the emitter (light tracing, photon mapping, radiosity).
#pragma once

#include "radiant/color.h"
#include "radiant/interaction.h"
#include "radiant/object.h"
#include "radiant/ray.h"

namespace radiant {

class Scene;
class Shape;

enum EmitterFlags : uint32_t {
    EmitterDeltaPosition = 1u << 0,
    EmitterDeltaDirection = 1u << 1,
    EmitterInfinite = 1u << 2,
    EmitterSurface = 1u << 3,
};

/// A point on an emitter as seen from a reference point.
struct DirectionSample {
    Point3f p;
    Normal3f n;
    /// Surface coordinates of `p` (for textured emitters).
    Point2f uv;
    /// Unit direction from the reference point to `p`.
    Vector3f d;
    float dist = 0;
    /// Solid-angle density (or the discrete probability of a delta emitter).
    float pdf = 0;
    bool delta = false;
};

/// What `Emitter::sample_direction` (and `Scene::sample_emitter_direction`) returns.
struct WeightedDirectionSample {
    DirectionSample ds;
    /// The radiance arriving at the reference point from `ds.p`, divided by `ds.pdf`; zero
    /// when sampling failed (or, from the scene, when the sample is occluded).
    Color weight;
};

/// What `Emitter::sample_ray` returns: a ray leaving the emitter.
struct EmitterRaySample {
    Ray ray;
    /// Power/pdf: the flux the ray carries, whose mean over samples is the emitter's power
    /// (`power()` returns its channel mean); zero when sampling failed.
    Color weight;
};

/// The sample of a light at point `p` seen from `ref`: delta, pdf 1, facing `ref`. Its `dist`
/// is 0 when `p` coincides with `ref.p`.
DirectionSample point_direction_sample(const SurfaceInteraction &ref, Point3f p);
/// The sample with which `sample_direction` from `ref` would have produced `si`, a point of a
/// surface emitter that a ray from `ref` hit, for the emitter density of that ray in MIS
/// (`pdf` is left 0 for the density query to fill).
DirectionSample hit_direction_sample(const SurfaceInteraction &ref, const SurfaceInteraction &si);

class Emitter : public Object {
public:
    static constexpr PluginKind Kind = PluginKind::Emitter;
    PluginKind kind() const override { return Kind; }

    /// Samples a point on the emitter seen from `ref`; returns it with radiance/pdf (zero when
    /// the sample failed). Visibility is not tested.
    virtual WeightedDirectionSample sample_direction(const SurfaceInteraction &ref,
                                                     Point2f u) const = 0;
    /// Density with which `sample_direction` from `ref` produces `ds` (zero for delta lights).
    virtual float pdf_direction(const SurfaceInteraction &ref, const DirectionSample &ds) const = 0;
    /// Radiance leaving a surface emitter at `si` towards `si.wi` (zero for a delta emitter,
    /// which integrators may leave uncalled).
    virtual Color eval(const SurfaceInteraction &si) const { return {}; }
    /// Radiance arriving along `ray` from an infinite emitter (the scene calls it for those
    /// that are not delta emitters only).
    virtual Color eval_environment(const Ray &ray) const { return {}; }
    /// Density of `sample_direction` for an infinite emitter in world direction `d`.
    virtual float pdf_environment(const Vector3f &d) const { return 0; }
    /// Samples a ray leaving the emitter; returns it with power/pdf.
    virtual EmitterRaySample sample_ray(Point2f u1, Point2f u2) const = 0;
    /// Total emitted power (photon emission picks emitters by it).
    virtual float power() const = 0;
    /// Relative share of the scene's emitter samples (next-event estimation, light tracing)
    /// this emitter gets: Mitsuba's `sampling_weight` parameter, default 1.
    float sampling_weight() const { return m_sampling_weight; }
    /// Called by the scene loader with the `sampling_weight` parameter.
    void set_sampling_weight(float weight) { m_sampling_weight = weight; }

    /// Called once when the scene is built (infinite emitters need its bounds).
    virtual void set_scene(const Scene &scene) {}
    /// Called for an emitter nested in a shape.
    virtual void set_shape(const Shape *shape) {}
    uint32_t flags() const { return m_flags; }
    bool is_delta() const { return m_flags & (EmitterDeltaPosition | EmitterDeltaDirection); }

protected:
    uint32_t m_flags = 0;

private:
    float m_sampling_weight = 1;
};

} // namespace radiant
