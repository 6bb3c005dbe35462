// The scene: every object of a scene file, the Embree BVH over its shapes and the
// emitter-sampling table.
#pragma once

#include "radiant/discrete.h"
#include "radiant/emitter.h"
#include "radiant/integrator.h"
#include "radiant/interaction.h"
#include "radiant/ray_query.h"
#include "radiant/sensor.h"
#include "radiant/shape.h"

#include <memory>
#include <vector>

namespace radiant {

/// The objects a scene file declares, before acceleration structures exist.
struct SceneObjects {
    std::shared_ptr<Integrator> integrator;
    /// The sensor that renders: one of `sensors`, or set alone.
    std::shared_ptr<Sensor> sensor;
    /// Every sensor of the scene file in file order, those nested in shapes included.
    std::vector<std::shared_ptr<Sensor>> sensors;
    std::vector<std::shared_ptr<Shape>> shapes;
    std::vector<std::shared_ptr<Emitter>> emitters;
};

struct BoundingSphere {
    Point3f center;
    float radius = 1e-3f;
};

/// What `Scene::sample_emitter` returns.
struct EmitterChoice {
    /// Null when the scene has no emitter to pick.
    const Emitter *emitter = nullptr;
    /// The probability of picking `emitter`.
    float pmf = 0;
    /// The input sample rescaled to [0,1) within the picked emitter's share, for reuse: it is
    /// independent of the pick.
    float u = 0;
};

class Scene {
public:
    /// Builds the BVH and the emitter table. The scene keeps the objects alive.
    explicit Scene(SceneObjects objects);
    ~Scene();
    Scene(const Scene &) = delete;
    Scene &operator=(const Scene &) = delete;

    /// Closest hit along the ray among the shapes `visibility` admits; `is_valid()` is false
    /// on a miss.
    SurfaceInteraction ray_intersect(const Ray &ray,
                                     RayVisibility visibility = RayVisibility::All) const;
    /// The most rays `ray_intersect_packet` traces together.
    static constexpr int PacketSize = 8;
    /// `ray_intersect` of `n` <= PacketSize rays traced together, as one Embree packet: `out[i]`
    /// is what `ray_intersect(rays[i], visibility)` returns (in part, as `detail` says).
    /// Coherent rays (a pixel's camera rays) trace several times faster so than one by one,
    /// more so with `coherent` (Embree's coherent traversal), which slows incoherent ones.
    void ray_intersect_packet(const Ray *rays, int n, SurfaceInteraction *out,
                              RayVisibility visibility = RayVisibility::All,
                              HitDetail detail = HitDetail::Full, bool coherent = false) const;
    /// Whether anything blocks the ray within (tmin, tmax).
    bool ray_test(const Ray &ray) const;
    /// `ray_test` of `n` <= PacketSize rays traced together: `blocked[i] = ray_test(rays[i])`.
    /// Shadow rays from neighbouring points to one light trace about twice as fast so.
    void ray_test_packet(const Ray *rays, int n, bool *blocked) const;
    /// Whether nothing blocks the way from `ref` to the emitter sample `ds` (up to just short
    /// of its point, or along its direction for an infinitely distant one).
    bool unoccluded(const SurfaceInteraction &ref, const DirectionSample &ds) const;
    /// The shadow ray that `unoccluded(ref, ds)` tests.
    static Ray shadow_ray(const SurfaceInteraction &ref, const DirectionSample &ds);

    /// Picks an emitter for `u` in [0,1) in proportion to the emitters' sampling weights; returns
    /// it with its probability and the reusable sample.
    EmitterChoice sample_emitter(float u) const;
    /// Probability with which `sample_emitter` picks `e` (0 for an emitter not in the scene).
    float pdf_emitter(const Emitter *e) const;
    /// Picks an emitter and a point on it; returns the sample (pdf includes the pick) and
    /// radiance/pdf, zero when occluded and `test_visibility` is set.
    WeightedDirectionSample sample_emitter_direction(const SurfaceInteraction &ref, Point2f u,
                                                     bool test_visibility) const;
    /// Solid-angle density of `sample_emitter_direction` for a point found by a ray.
    float pdf_emitter_direction(const SurfaceInteraction &ref, const DirectionSample &ds,
                                const Emitter *e) const;
    /// Radiance of the infinite emitters along an escaping ray.
    Color eval_environment(const Ray &ray) const;
    /// Density of the environment emitters for an escaping direction (pick included).
    float pdf_environment(const Vector3f &d) const;
    /// Whether a ray can find emission: false when every emitter is a delta light (point,
    /// spot, directional ...), whose `eval` and `eval_environment` are zero for any ray.
    bool has_hittable_emitters() const { return m_hittable_emitters; }

    const std::vector<std::shared_ptr<Shape>> &shapes() const { return m_obj.shapes; }
    const std::vector<std::shared_ptr<Emitter>> &emitters() const { return m_obj.emitters; }
    /// The camera. A const scene gives a const sensor, whose film is still the render target
    /// that `Integrator::render` writes.
    const Sensor &sensor() const { return *m_obj.sensor; }
    Sensor &sensor() { return *m_obj.sensor; }
    /// The integrator; `preprocess` and `render` change it, so they need a mutable scene's.
    const Integrator &integrator() const { return *m_obj.integrator; }
    Integrator &integrator() { return *m_obj.integrator; }
    const BoundingBox &bbox() const { return m_bbox; }
    /// Bytes Embree holds for this scene (BVHs and its copies of the geometry); a shapegroup's
    /// count once however many instances show it.
    int64_t accel_bytes() const;
    /// The sphere around the bounding box; infinite emitters put their samples and rays on it.
    const BoundingSphere &bounding_sphere() const { return m_sphere; }

private:
    SceneObjects m_obj;
    /// The infinite emitters that a ray can find (not the delta ones: `directional`), and the
    /// probability with which `sample_emitter` picks each.
    std::vector<const Emitter *> m_environment;
    std::vector<float> m_environment_pmf;
    DiscreteDistribution m_emitter_distr;
    BoundingBox m_bbox;
    BoundingSphere m_sphere;
    bool m_hittable_emitters = false;
    struct Embree;
    std::unique_ptr<Embree> m_embree;
};

} // namespace radiant
